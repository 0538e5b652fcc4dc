"""``furniture reshape FROM TO``: a standing FROM becomes TO without being taken down.

Run in two phases (``reshape_plan`` decides who stays, leaves and comes):

1. *Leave*: the leaving metamodules step off one at a time, in the planned order, each by its
   planned steps (unfold onto a site, step off, walk off a few cells); every transition is
   found with the project's own move search (``planner.realize``: the first free direct order,
   else the shortest free waypoint path) against the exact hemispheres of everything standing
   and parked, and counts as a move (its joint time plus latch and unlatch).
2. *Come*: the distributed reconfiguration (``reconfig.run.simulation``) on TO's recipe, with
   the staying metamodules settled in its first seeds from the start (every controller is told,
   as by a "filled" broadcast), the freed metamodules walking from where they parked, and
   metamodules from the start row on the floor when more are needed.

Compared with building TO from scratch (``build``) with the same seed and strategy.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from roombots.furniture.build import BuildOptions, BuildResult, build, resolve_self_contact, settled_cells
from roombots.furniture.goal import Goal
from roombots.furniture.kinds import as_transform
from roombots.furniture.placements import Placement
from roombots.furniture.plan import PlanOptions, contact_tables
from roombots.furniture.reshape_plan import ReshapePlan, plan_reshape
from roombots.lattice.cells import Cell
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.cloud_cache import HalfCell, apply_halfcells
from roombots.reconfig.grid.knowledge import Knowledge
from roombots.reconfig.grid.motion import LATCH_TIME_S, UNLATCH_TIME_S, Move
from roombots.reconfig.grid.ports import site_of_frame
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.world import World, socket_sites
from roombots.reconfig.planning.planner import State, Tables, after, compose, realize
from roombots.reconfig.run.outcomes import RunResult
from roombots.reconfig.run.simulation import RunConfig, Simulation
from roombots.robot.metamodule import MetamoduleType, cells


@dataclass(frozen=True, kw_only=True)
class ReshapeOptions:
    """Options of a reshape run."""

    seed: int = 0
    """Seed of the distributed phase (and of the build from scratch)."""
    strategy: Strategy = Strategy.SLOPE
    coordination: Coordination = Coordination.RESERVE
    """As ``BuildOptions.coordination`` (default ``reserve``, issue 13)."""
    self_contact: bool | None = None
    """As ``BuildOptions.self_contact`` (None: on with ``reserve``): in both plans, the leaving
    steps and both runs."""
    scratch: bool = True
    """Also build TO from scratch with the same seed and strategy, to compare."""
    plan: PlanOptions = field(default_factory=PlanOptions)


@dataclass(frozen=True, kw_only=True)
class ReshapeResult:
    """The outcome of a reshape, beside TO built from scratch."""

    plan: ReshapePlan
    leave_moves: tuple[Move, ...]
    leave_s: float
    """Time of the leave phase (one metamodule moving at a time), s."""
    result: RunResult
    final_cells: tuple[Cell, ...]
    scratch: BuildResult | None
    seed: int
    strategy: Strategy

    @property
    def moves(self) -> int:
        """Every transition of both phases."""
        return len(self.leave_moves) + self.result.moves

    @property
    def success(self) -> bool:
        """The settled metamodules fill exactly TO's cells."""
        return self.result.success and set(self.final_cells) == set(self.plan.target.goal.cells)

    def to_json(self) -> dict[str, Any]:
        """The JSON document of ``furniture reshape --json``."""
        p, r = self.plan, self.result
        doc: dict[str, Any] = {
            "from": p.source.goal.name, "to": p.target.goal.name, "type": p.target.kind.name,
            "seed": self.seed, "strategy": self.strategy.value,
            "stay": [_piece(q) for q in p.stays], "leave": [_piece(q) for q, _ in p.leaving],
            "come": {"freed": min(len(p.leaving), p.new_seeds), "floor": p.from_floor},
            "success": self.success, "outcome": "reshaped" if self.success else f"dead-lock: {r.reason}",
            "moves": self.moves, "leave_moves": len(self.leave_moves), "assembly_moves": r.moves,
            "collisions": r.collisions, "simulated_s": round(self.leave_s + r.sim_time_s, 3),
            "final_cells": [list(c) for c in self.final_cells],
            "scratch": None,
        }
        if self.scratch is not None:
            s = self.scratch.to_json()
            doc["scratch"] = {k: s[k] for k in ("success", "outcome", "metamodules", "moves", "collisions",
                                                 "simulated_s")}
        return doc

    def summary(self) -> str:
        """One line for the terminal."""
        p = self.plan
        line = (f"{p.source.goal.name} -> {p.target.goal.name} {p.target.kind.name} seed {self.seed}: "
                f"{'reshaped' if self.success else 'dead-lock (' + self.result.reason + ')'}; "
                f"{len(p.stays)} stay, {len(p.leaving)} leave, {p.from_floor} from the floor; {self.moves} moves "
                f"({len(self.leave_moves)} leaving), {self.result.collisions} collisions")
        if self.scratch is not None:
            line += f"; from scratch: {self.scratch.outcome}, {self.scratch.result.moves} moves"
        return line


def _piece(p: Placement) -> dict[str, Any]:
    return {"shape": p.shape.value, "foot": {"cell": list(p.foot), "normal": list(p.normal)},
            "cells": [list(c) for c in p.cells]}


def _stand(p: Placement) -> State:
    """A standing state of a staying placement: its first connector rotation and configuration."""
    r, configs = p.goals[0]
    return State(as_transform((r, p.foot)), CONFIGURATIONS[configs[0]])


def _knowledge(kind: MetamoduleType, tables: Tables, world: World, standing: list[State],
               parked: list[State]) -> Knowledge:
    bodies: set[HalfCell] = set()
    body_cells: set[Cell] = set()
    structure: set[Cell] = set()
    for i, s in enumerate(standing + parked):
        bodies.update(apply_halfcells(s.foot, tables.clouds.halfcells(kind, s.config)))
        here = cells(kind, s.config, s.foot)
        body_cells.update(here)
        if i < len(standing):
            structure.update(here)
    return Knowledge(world=world, view=tables.clouds.VIEW, bodies=frozenset(bodies), body_cells=frozenset(body_cells),
                     sockets=frozenset(socket_sites(structure, world)))


def leave_phase(kind: MetamoduleType, tables: Tables, plan: ReshapePlan) -> tuple[list[Move], list[State]]:
    """The planned leaving steps as moves (exact knowledge), and where the leavers park."""
    world = plan.source.world
    standing: dict[int, State] = {id(p): _stand(p) for p in plan.stays}
    for p, how in plan.leaving:
        standing[id(p)] = State(as_transform(how.frame), CONFIGURATIONS[how.config])
    moves: list[Move] = []
    parked: list[State] = []
    for p, how in plan.leaving:
        state = standing.pop(id(p))
        knowledge = _knowledge(kind, tables, world, list(standing.values()), parked)
        for end in how.steps:  # unfold onto a site, step off, walk off
            latch = site_of_frame(compose(state.foot, tables.reach(kind).entries[end].head))
            move = realize(kind, tables, state, CONFIGURATIONS[end], latch, knowledge)
            if move is None:  # the planner's test is sound: a failure is a bug, not bad input
                raise RuntimeError(f"reshape: the planned leaving step of {list(p.cells)} is not free")
            moves.append(move)
            state = after(kind, tables, move)
        parked.append(state)
    return moves, parked


def come_phase(kind: MetamoduleType, tables: Tables, plan: ReshapePlan, parked: list[State],
               options: ReshapeOptions) -> tuple[RunResult, tuple[Cell, ...]]:
    """The distributed run on TO's recipe with the stays settled and the leavers parked."""
    stays = [_stand(p) for p in plan.stays]
    count = len(stays) + len(parked) + plan.from_floor
    sim = Simulation(RunConfig(recipe=plan.target.recipe, kind=kind, strategy=options.strategy,
                               seed=options.seed, metamodules=count, coordination=options.coordination,
                               self_contact=resolve_self_contact(options.self_contact, options.coordination)),
                     tables)
    for i, state in enumerate(stays):  # TO's first seeds, settled (indexes and controllers told)
        sim.place(i, state, settled_in=i)
    for i, state in enumerate(parked, start=len(stays)):
        sim.place(i, state)
    sim.start()
    while sim.step():
        pass
    return sim.finish(), settled_cells(sim)


def reshape(a: Goal, b: Goal, kind: MetamoduleType, tables: Tables,
            options: ReshapeOptions | None = None) -> ReshapeResult:
    """Plan and run FROM ``a`` -> TO ``b``; with ``options.scratch``, build ``b`` from scratch too."""
    opts = options or ReshapeOptions()
    check = resolve_self_contact(opts.self_contact, opts.coordination)
    popts = replace(opts.plan, self_contact=check)
    planned = plan_reshape(a, b, kind, tables, popts)
    moves, parked = leave_phase(kind, contact_tables(tables, check), planned)
    leave_s = sum(m.joint_time_s + LATCH_TIME_S + UNLATCH_TIME_S for m in moves)
    result, final = come_phase(kind, tables, planned, parked, replace(opts, self_contact=check))
    scratch = None
    if opts.scratch:
        scratch = build(b, kind, tables, BuildOptions(seed=opts.seed, strategy=opts.strategy,
                                                      coordination=opts.coordination, self_contact=check),
                        popts)
    return ReshapeResult(plan=planned, leave_moves=tuple(moves), leave_s=leave_s, result=result,
                         final_cells=final, scratch=scratch, seed=opts.seed, strategy=opts.strategy)
