"""``furniture build``: plan a goal, lay the metamodules out on the floor, assemble, report.

The plan's recipe (``plan.Plan.recipe``) runs in the project's distributed reconfiguration
(``roombots.reconfig.run.simulation``): the start metamodules lie straight in the recipe's
``start:`` row (``reconfig.run.start``), as many as the plan needs or ``metamodules`` with
spares. Success: the cells the settled metamodules fill at the end (``final_cells``, in the goal
file's own frame: the recipe keeps that frame) equal the goal's cells.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from roombots.furniture.goal import Goal
from roombots.furniture.plan import Plan, PlanOptions, plan
from roombots.lattice.cells import Cell
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.run.outcomes import RunResult
from roombots.reconfig.run.simulation import RunConfig, Simulation
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType


@dataclass(frozen=True, kw_only=True)
class BuildOptions:
    """Options of one assembly run."""

    seed: int = 0
    """Seed of the run's random generator (clocks, jitter, start offsets)."""
    strategy: Strategy = Strategy.SLOPE
    metamodules: int | None = None
    """Start metamodules (default: as many as the plan needs)."""
    trace: Path | None = None
    """Write the JSON-lines trace here."""
    coordination: Coordination = Coordination.RESERVE
    """The reserve protocol (default, as for ``reconfig run``: a move starts once every
    metamodule in range granted its cloud), or ``none``, the paper's free-running controllers."""
    self_contact: bool | None = None
    """No leg passing more than 2 mm into its own metamodule (``RunConfig.self_contact``), in the
    run and in the plan; None: on with ``reserve``, off with ``none`` (as ``reconfig run``)."""

    @property
    def checks_self_contact(self) -> bool:
        """``self_contact`` resolved against the coordination."""
        return resolve_self_contact(self.self_contact, self.coordination)


def resolve_self_contact(flag: bool | None, coordination: Coordination) -> bool:
    """``--self-contact``: check -> True, ignore -> False, unset -> on with ``reserve`` only."""
    return coordination is Coordination.RESERVE if flag is None else flag


@dataclass(frozen=True, kw_only=True)
class BuildResult:
    """The outcome of one assembly."""

    plan: Plan
    result: RunResult
    final_cells: tuple[Cell, ...]
    metamodules: int
    strategy: Strategy
    seed: int
    coordination: Coordination = Coordination.RESERVE
    self_contact: bool = True

    @property
    def success(self) -> bool:
        """The settled metamodules fill exactly the goal's cells."""
        return self.result.success and set(self.final_cells) == set(self.plan.goal.cells)

    @property
    def outcome(self) -> str:
        """"assembled", or why the run ended without the goal."""
        return "assembled" if self.success else f"dead-lock: {self.result.reason}"

    def to_json(self) -> dict[str, Any]:
        """The JSON document of ``furniture build --json``."""
        r = self.result
        return {
            "goal": self.plan.goal.name, "type": self.plan.kind.name, "strategy": self.strategy.value,
            "coordination": self.coordination.value, "self_contact": self.self_contact, "seed": self.seed,
            "success": self.success,
            "outcome": self.outcome,
            "metamodules": self.metamodules, "moves": r.moves, "collisions": r.collisions,
            "simulated_s": round(r.sim_time_s, 3), "seeds_filled": r.seeds_filled,
            "seeds_total": r.seeds_total, "moves_per_metamodule": list(r.moves_per_metamodule),
            "final_cells": [list(c) for c in self.final_cells],
            "planning_s": round(self.plan.planning_s, 3),
        }


def settled_cells(sim: Simulation) -> tuple[Cell, ...]:
    """Cells of the settled metamodules of a finished run, sorted."""
    return tuple(sorted(c for b in sim.bodies if b.controller.settled for c in b.controller.cells()))


def build(goal: Goal, kind: MetamoduleType, tables: Tables, options: BuildOptions | None = None,
          plan_options: PlanOptions | None = None) -> BuildResult:
    """Plan ``goal`` for ``kind`` and assemble it from metamodules lying on the floor."""
    opts = options or BuildOptions()
    popts = plan_options or PlanOptions()
    popts = replace(popts, self_contact=opts.checks_self_contact)  # plan the legs the run may take
    if opts.metamodules is not None:
        popts = replace(popts, metamodules=opts.metamodules)
    return assemble(plan(goal, kind, tables, popts), tables, opts)


def assemble(planned: Plan, tables: Tables, options: BuildOptions | None = None) -> BuildResult:
    """Assemble a planned goal from metamodules lying on the floor (the run of ``build``; a
    plan is deterministic for its goal and type, so one plan serves every seed of a sweep)."""
    opts = options or BuildOptions()
    kind = planned.kind
    count = opts.metamodules or len(planned.seeds)
    writer = TraceWriter(opts.trace) if opts.trace else None
    sim = Simulation(RunConfig(recipe=planned.recipe, kind=kind, strategy=opts.strategy, seed=opts.seed,
                               metamodules=count, coordination=opts.coordination,
                               self_contact=opts.checks_self_contact), tables, writer)
    result = sim.run()
    return BuildResult(plan=planned, result=result, final_cells=settled_cells(sim), metamodules=count,
                       strategy=opts.strategy, seed=opts.seed, coordination=opts.coordination,
                       self_contact=opts.checks_self_contact)
