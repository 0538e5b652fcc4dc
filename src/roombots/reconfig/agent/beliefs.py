"""What a controller believes about the world, as a ``planner.Knowledge``.

Two views: its own (the structure built so far from the "filled" broadcasts, the seeds others
have claimed, the metamodules it heard of), and the public one that every controller shares
(the world and the filled seeds only), on which the approach layers are built.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Iterable, Mapping, Sequence

from roombots.lattice.cells import Cell
from roombots.reconfig.agent.messages import StatusMessage
from roombots.reconfig.grid.cloud_cache import HalfCell, apply_halfcells
from roombots.reconfig.grid.knowledge import Knowledge, shared
from roombots.reconfig.grid.ports import frame_of
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.world import World, socket_sites
from roombots.reconfig.planning.planner import Tables, seed_goals
from roombots.reconfig.planning.recipe import Seed
from roombots.robot.metamodule import MetamoduleType


def _no_stand(seeds: Sequence[Seed], filled: Iterable[int], target: int | None) -> set[Cell]:
    """Cells of the seeds still to fill other than the target: no metamodule stands there."""
    done = set(filled)
    return {c for s in seeds if s.index not in done and s.index != target for c in s.cells}


def own_knowledge(*, ident: int, seeds: Sequence[Seed], world: World, tables: Tables, target: int | None,
                  filled: Iterable[int], taken: Mapping[int, int],
                  standing: Iterable[StatusMessage]) -> Knowledge:
    """Metamodule ``ident``'s knowledge: obstacles, the hemispheres of the ``standing``
    metamodules (the structure's and the neighbours' last status: where each stands and, if it
    announced a transition, where that takes it), the cells of seeds claimed by
    others (``taken``: seed -> claimer) and the sockets of the filled seeds."""
    done = set(filled)
    structure = {c for i in done for c in seeds[i].cells}
    occupied: set[Cell] = set()
    for i, who in taken.items():
        if i not in done and who != ident:
            occupied.update(seeds[i].cells)
    bodies: set[HalfCell] = set()
    body_cells = set(structure)
    for msg in standing:  # where it stands, and where it said it is going
        for pose in (msg, msg.destination):
            if pose is None:
                continue
            frame = frame_of(pose.foot, pose.rotation)
            bodies.update(apply_halfcells(frame, tables.clouds.halfcells(msg.kind, pose.config)))
            body_cells.update(pose.cells)
    return shared(Knowledge(world=world, occupied=frozenset(occupied - body_cells), view=tables.clouds.VIEW,
                            bodies=frozenset(bodies), body_cells=frozenset(body_cells),
                            no_stand=frozenset(_no_stand(seeds, done, target) - occupied - body_cells),
                            sockets=frozenset(socket_sites(structure, world))))


def with_future_structure(own: Knowledge, future: Knowledge) -> Knowledge:
    """``own`` with the structure of ``future`` added (its hemispheres, cells and sockets): what
    a metamodule standing where it is would meet once the seeds before its own are filled."""
    cells = own.body_cells | future.body_cells
    return shared(Knowledge(world=own.world, occupied=own.occupied - cells, view=own.view,
                            bodies=own.bodies | future.bodies, body_cells=cells,
                            no_stand=own.no_stand - cells, sockets=own.sockets | future.sockets))


_PUBLIC: OrderedDict[tuple[object, ...], Knowledge] = OrderedDict()
PUBLIC_SIZE = 64
"""Public knowledges kept, least recently used dropped (asked for at every decision; a few per
seed and structure; each holds the memos of its approach-layer computation, so few are kept)."""


def public_knowledge(*, kind: MetamoduleType, seeds: Sequence[Seed], world: World, tables: Tables,
                     target: int, filled: Iterable[int]) -> Knowledge:
    """Public data only (see :func:`_public_knowledge`), memoised on what it depends on."""
    done = frozenset(filled)
    key = (kind, tables.clouds, tuple(seeds), world, target, done)
    found = _PUBLIC.get(key)
    if found is None:
        found = _PUBLIC[key] = _public_knowledge(kind=kind, seeds=seeds, world=world, tables=tables,
                                                 target=target, filled=done)
        if len(_PUBLIC) > PUBLIC_SIZE:
            _PUBLIC.popitem(last=False)
    else:
        _PUBLIC.move_to_end(key)
    return found


def _public_knowledge(*, kind: MetamoduleType, seeds: Sequence[Seed], world: World, tables: Tables,
                      target: int, filled: Iterable[int]) -> Knowledge:
    """Public data only: the world, the filled seeds and the seeds' cells (no neighbours, no
    claims). A filled seed counts as the union of the hemispheres of every configuration that
    fills it, so the result is the same for every controller and every run (a sound,
    conservative stand-in for the exact structure: the approach layers are built on it)."""
    done = sorted(set(filled))
    structure = {c for i in done for c in seeds[i].cells}
    bodies: set[HalfCell] = set()
    for i in done:
        for frame, configs in seed_goals(kind, seeds[i]).items():
            for index in configs:
                bodies.update(apply_halfcells(frame, tables.clouds.halfcells(kind, CONFIGURATIONS[index])))
    return shared(Knowledge(world=world, bodies=frozenset(bodies), body_cells=frozenset(structure),
                            view=tables.clouds.VIEW,
                            no_stand=frozenset(_no_stand(seeds, done, target) - structure),
                            sockets=frozenset(socket_sites(structure, world))))
