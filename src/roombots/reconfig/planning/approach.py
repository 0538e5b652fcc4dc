"""Approach layers of a seed and the fill plan that descends through them.

The *approach states* of a seed are the standing states from which one step lands the free
end on the seed's site with a fold into the seed possible afterwards; layer k + 1 holds the
states one step before layer k. The layers are computed from static, public data only (the
world, the structure built so far, the seeds' cells: ``Knowledge`` without neighbours), so every
controller computes the same ones; they are memoised on everything they depend on.

A step counts when ``planner.realize`` would find it: a free direct order or (with
``detours``) a free waypoint path. The layers ask it for many start configurations at once
(every latched configuration at one foot frame, towards one end), so they read it off the
waypoint distances to the end (``Knowledge.waypoints``): a free path exists exactly when a
realized move does, and a free direct order exactly when the shortest free path has one leg per
changed joint. Each layer comes in two versions for the controller's two passes
(``planner.PREFERENCE``): direct steps only (as before waypoint paths) and with detours.
"""

from __future__ import annotations

import numpy as np

from roombots.lattice.cells import Cell, manhattan
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.motion import Move
from roombots.reconfig.grid.ports import Site, site_of_frame
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS
from roombots.reconfig.planning.layer_memo import LAYERS
from roombots.reconfig.planning.planner import (
    PREFERENCE,
    REACH_RADIUS,
    Candidate,
    Knowledge,
    State,
    Tables,
    apply,
    arrival_plan,
    compose,
    finish_plan,
    fold,
    realize,
    seed_goals,
)
from roombots.reconfig.planning.recipe import Seed
from roombots.robot.metamodule import MetamoduleType


def latched_configs(kind: MetamoduleType, tables: Tables, frame: LatticeTransform,
                    knowledge: Knowledge) -> list[int]:
    """Configurations at foot ``frame`` whose free end rests on an available site and whose
    cells may be stood in: the states a step can end in, seen from the new foot (memoised in
    ``knowledge``)."""

    def compute() -> list[int]:
        reach = tables.reach(kind)
        out: list[int] = []
        for site, indices in reach.by_site.items():
            world = Site(apply(frame, [site.cell])[0], _rotate(frame, site.normal))
            if knowledge.site_available(world):
                out.extend(i for i in indices
                           if knowledge.can_stand(apply(frame, reach.entries[i].cells)))
        return sorted(out)

    return knowledge.cached(("latched", kind, frame), compute)


_STEPS = np.array([c.steps for c in CONFIGURATIONS])


def steps_into(kind: MetamoduleType, tables: Tables, frame: LatticeTransform, end: int,
               knowledge: Knowledge, detours: bool = True) -> list[int]:
    """Latched configurations at foot ``frame`` from which a free transition reaches
    configuration ``end``: those ``realize`` finds a move for (``detours``: direct or through
    waypoints; else direct only, which is exactly when the shortest free path has one leg per
    changed joint)."""
    backs = np.array(latched_configs(kind, tables, frame, knowledge), dtype=np.int64)
    if not len(backs):
        return []
    dist = knowledge.waypoints(kind, tables.clouds, frame).distances_to(end)[backs]
    ok = dist >= 0 if detours else dist == (_STEPS[backs] != _STEPS[end]).sum(axis=1)
    return [int(b) for b in backs[ok & (backs != end)]]


def _rotate(frame: LatticeTransform, v: Cell) -> Cell:
    r = frame.rotation
    return (r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
            r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
            r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2])


Approach = dict[LatticeTransform, frozenset[int]]
"""Foot frame -> configurations of the states from which one step lands on a seed's site and
a fold then fills it (the *approach states* of the seed)."""

_APPROACH: dict[tuple[object, ...], Approach] = {}


def approach_states(kind: MetamoduleType, tables: Tables, seed: Seed,
                    knowledge: Knowledge, detours: bool = True) -> Approach:
    """The approach states of ``seed`` given static knowledge (world, structure, no-stand cells).

    A state qualifies when its free end is latched (it can be the end of a step), it may stand
    where it is, its step onto the seed's site is free and a fold from there fills the seed
    (with direct paths only unless ``detours``). Memoised on everything it depends on (it is a
    pure function of public data).
    """
    key = (kind, tables.clouds, seed, detours, knowledge.world, knowledge.occupied, knowledge.bodies,
           knowledge.body_cells, knowledge.no_stand, knowledge.sockets)
    found = _APPROACH.get(key)
    if found is not None:
        return found
    reach = tables.reach(kind)
    out: dict[LatticeTransform, set[int]] = {}
    for frame in seed_goals(kind, seed):
        for entry in reach.entries:
            prev_frame = compose(frame, entry.head)
            if not knowledge.site_available(site_of_frame(prev_frame)):
                continue
            if not knowledge.all_free(apply(frame, entry.cells)):
                continue
            if fold(kind, tables, State(frame, CONFIGURATIONS[entry.index]), seed, knowledge,
                    detours) is None:
                continue
            _add_steps_into(out, kind, tables, prev_frame, entry.index, knowledge, detours)
    return _memoise(key, out)


def predecessors(kind: MetamoduleType, tables: Tables, layer: Approach,
                 knowledge: Knowledge, detours: bool = True) -> Approach:
    """States from which one free step (static knowledge; direct only unless ``detours``) ends
    in a state of ``layer``."""
    key = ("pre", kind, tables.clouds, detours, frozenset(layer.items()),
           knowledge.world, knowledge.bodies, knowledge.body_cells, knowledge.no_stand,
           knowledge.sockets)
    found = _APPROACH.get(key)
    if found is not None:
        return found
    reach = tables.reach(kind)
    out: dict[LatticeTransform, set[int]] = {}
    for frame, configs in layer.items():
        for a in configs:
            prev_frame = compose(frame, reach.entries[a].head)
            _add_steps_into(out, kind, tables, prev_frame, a, knowledge, detours)
    return _memoise(key, out)


def _add_steps_into(out: dict[LatticeTransform, set[int]], kind: MetamoduleType, tables: Tables,
                    prev_frame: LatticeTransform, config_index: int, knowledge: Knowledge,
                    detours: bool) -> None:
    """Add to ``out[prev_frame]`` the latched configurations at ``prev_frame`` from which a free
    transition reaches the reverse of configuration ``config_index`` (the state that lands with
    its new foot where ``config_index`` is seen from)."""
    end = CONFIG_INDEX[CONFIGURATIONS[config_index].reversed()]
    backs = steps_into(kind, tables, prev_frame, end, knowledge, detours)
    if backs:
        out.setdefault(prev_frame, set()).update(backs)


def _memoise(key: tuple[object, ...], out: dict[LatticeTransform, set[int]]) -> Approach:
    result = {f: frozenset(v) for f, v in out.items()}
    _APPROACH[key] = result
    return result


APPROACH_DEPTH = 3
"""Number of approach layers: states 1, 2 and 3 steps before the arrival on the seed's site."""


def approach_layers(kind: MetamoduleType, tables: Tables, seed: Seed,
                    knowledge: Knowledge, depth: int = APPROACH_DEPTH,
                    detours: bool = True) -> list[Approach]:
    """The approach states of a seed and their predecessors, layer by layer outwards (with
    direct steps and folds only unless ``detours``); seeds whose surroundings are translated
    copies of each other share one computation (``layer_memo``)."""
    return LAYERS.get(kind, seed, knowledge, depth, detours,
                      lambda: compute_layers(kind, tables, seed, knowledge, depth, detours))


def compute_layers(kind: MetamoduleType, tables: Tables, seed: Seed, knowledge: Knowledge,
                   depth: int, detours: bool) -> list[Approach]:
    """:func:`approach_layers` computed for this seed (its layers memoised on their own keys)."""
    layers = [approach_states(kind, tables, seed, knowledge, detours)]
    while len(layers) < depth:
        layers.append(predecessors(kind, tables, layers[-1], knowledge, detours))
    return layers


def _into(kind: MetamoduleType, tables: Tables, state: State, cand: Candidate,
          approach: Approach) -> bool:
    """True when candidate step ``cand`` from ``state`` ends in an approach state."""
    frame = compose(state.foot, tables.reach(kind).entries[cand.index].head)
    configs = approach.get(frame)
    return configs is not None and CONFIG_INDEX[CONFIGURATIONS[cand.index].reversed()] in configs


def plan_fill(kind: MetamoduleType, tables: Tables, state: State, seed: Seed,
              knowledge: Knowledge, ordered: list[Candidate],
              layers: list[Approach], detours: bool = True) -> list[Move] | None:
    """The next moves towards filling ``seed``, or None when it cannot get closer.

    In order: the fold, when it stands on the seed's site; an arrival step onto the site and
    the fold; else one step into the innermost approach layer it can reach (the layers are
    computed with static knowledge: from a state of layer k a step leads into layer k - 1, and
    from layer 0 the arrival). Step candidates are tried in the given order (the force field's),
    and every move is checked with ``knowledge``; the descent is re-planned at each decision.
    Direct paths only unless ``detours``; with ``detours``, direct steps before waypoint steps
    at each stage (``planner.PREFERENCE``).
    """
    if state.site == seed.foot:
        done = finish_plan(kind, tables, state, seed, knowledge, detours)
        if done is not None:
            return done
    if manhattan(state.site.cell, seed.foot.cell) <= REACH_RADIUS:
        plan = arrival_plan(kind, tables, state, seed, knowledge, detours)
        if plan is not None:
            return plan
    for layer in layers:
        into = [cand for cand in ordered if _into(kind, tables, state, cand, layer)]
        for waypoints in PREFERENCE[: 2 if detours else 1]:
            for cand in into:
                m = realize(kind, tables, state, CONFIGURATIONS[cand.index], cand.site, knowledge,
                            waypoints)
                if m is not None:
                    return [m]
    return None
