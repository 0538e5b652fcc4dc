"""Discrete-event simulation of a reconfiguration run: the ground truth around the controllers.

The simulator owns the true state of every metamodule and a seeded event queue; controllers
only see messages. Timing: each metamodule's clock runs at its own rate (1 +- ``clock_spread``,
drawn once) and every step takes (joint time + latch + unlatch) on that clock plus a seeded
jitter, so knowledge can be out of date; the joint time is the sum of the transition's legs (a
waypoint path takes longer than a direct one). Collisions: when a transition starts, its swept cloud
is checked against the cells of every standing metamodule and the clouds of every metamodule
in motion, at hemisphere resolution (half-cells, ``roombots.reconfig.grid.clouds``), and its end
cells against the cells every other metamodule stands in or is moving to; on overlap the one
starting later (this one) aborts and returns to its start (counted once; going half way along
its legs and back takes its joint time), so static states never overlap.

Coordination (``RunConfig.coordination``): with NONE (the default here, the paper's behaviour)
a controller starts its transition at once; with RESERVE it first asks the metamodules in
range (``reserve_layer``, ``roombots.reconfig.agent.reservation``) and starts only on their
grants, so the collision check above never fires. Faults (``RunConfig.faults``): lost and late
local messages, a metamodule that stops for ever.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from roombots.lattice.cells import Cell, manhattan
from roombots.reconfig.agent.agent_options import AgentOptions, Decision
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.agents import cells as config_cells
from roombots.reconfig.agent.coordination import Coordination, ReserveOptions
from roombots.reconfig.agent.forcefield import MESSAGE_RANGE_CELLS, Strategy
from roombots.reconfig.agent.messages import SeedMessage, StatusMessage
from roombots.reconfig.grid.cloud_cache import HalfCell, apply_halfcells
from roombots.reconfig.grid.motion import LATCH_TIME_S, UNLATCH_TIME_S, Move
from roombots.reconfig.grid.spatial import BODY_REACH_CELLS, CellHash
from roombots.reconfig.planning.approach import APPROACH_DEPTH
from roombots.reconfig.planning.planner import State, Tables
from roombots.reconfig.planning.recipe import Recipe
from roombots.reconfig.run.faults import Faults, blame, check_faults, run_extras
from roombots.reconfig.run.outcomes import DeadlockRule, ProgressTracker, RunResult
from roombots.reconfig.run.reserve_layer import ReserveLayer
from roombots.reconfig.run.start import start_states, states_at
from roombots.reconfig.run.trace import TraceWriter, state_fields
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import classify

RETARGET_MOVES = 12
"""``AgentOptions.retarget_moves`` of the reserve protocol's runs (the paper's: never)."""

RESERVE_PLAN_DEPTH = 6
"""``AgentOptions.plan_depth`` of the reserve protocol's runs (the paper's: 3, ``APPROACH_DEPTH``)."""


@dataclass(frozen=True, kw_only=True)
class RunConfig:
    """Parameters of one run."""

    recipe: Recipe
    kind: MetamoduleType
    strategy: Strategy
    seed: int = 0
    """Seed of the run's random generator (clocks, jitter, start offsets)."""
    metamodules: int | None = None
    """Number of metamodules (default: the recipe's start layout)."""
    shift: tuple[int, int] = (0, 0)
    """Shift of the start layout (x, y), cells."""
    clock_spread: float = 0.1
    """Metamodule clock rates are drawn uniformly in 1 +- this."""
    step_jitter_s: float = 0.5
    """Each step lasts up to this much longer (uniform), s."""
    start_spread_s: float = 3.0
    """First decisions are spread uniformly over this time, s."""
    rule: DeadlockRule = DeadlockRule()
    plan_depth: int | None = None
    """Approach layers a claimant descends through (``AgentOptions.plan_depth``); None: 3, the
    paper's runs as before, or ``RESERVE_PLAN_DEPTH`` with the reserve protocol."""
    feet: tuple[tuple[int, int], ...] | None = None
    """Explicit start foot cells (x, y) instead of the recipe's row layout."""
    coordination: Coordination = Coordination.NONE
    """NONE: the paper's free-running controllers (traces as before); RESERVE: a move starts
    only once every metamodule in range granted its cloud (``reserve_layer``)."""
    reserve: ReserveOptions = ReserveOptions()
    faults: Faults = Faults()
    self_contact: bool = False
    """True: no leg that passes more than 2 mm into its own metamodule (physics solids,
    ``roombots.reconfig.grid.self_contact``); False: the clouds' self test only (as before)."""


@dataclass
class _Body:
    """True state of one metamodule."""

    controller: Controller
    clock: float
    moving: Move | None = None
    failed: bool = False

    def solid(self, tables: Tables) -> frozenset[HalfCell]:
        """Half-cells it fills now: its swept cloud while moving, else its hemispheres."""
        if self.moving is not None:
            return self.moving.free_halfcells
        c = self.controller
        return frozenset(apply_halfcells(c.state.foot, tables.clouds.halfcells(c.kind, c.state.config)))

    def claimed_cells(self) -> frozenset[Cell]:
        """Cells it stands in now, or will stand in at the end of its transition."""
        cells = set(self.controller.cells())
        if self.moving is not None:
            m = self.moving
            cells |= set(config_cells(self.controller.kind, m.end, m.foot))
        return frozenset(cells)


class Simulation:
    """One run; :meth:`run` returns the outcome and writes the trace."""

    def __init__(self, config: RunConfig, tables: Tables, trace: TraceWriter | None = None) -> None:
        from roombots.reconfig.run.scheduler import EventQueue

        self.config = config
        if config.self_contact:
            from roombots.reconfig.grid.self_contact import with_self_contact

            tables = Tables(with_self_contact(tables.clouds))
        self.tables = tables
        self.trace = trace or TraceWriter()
        self.rng = np.random.default_rng(config.seed)
        self.queue = EventQueue()
        self.seeds = config.recipe.seeds_for(config.kind)
        self.collisions = 0
        self.backoff: dict[int, float] = {}
        self.filled: set[int] = set()
        self.tracker = ProgressTracker(config.rule)
        self.layer: ReserveLayer | None = None
        reserve = config.coordination is Coordination.RESERVE  # the protocol's controller rules
        depth = config.plan_depth or (RESERVE_PLAN_DEPTH if reserve else APPROACH_DEPTH)
        options = AgentOptions(strategy=config.strategy, plan_depth=depth, fill_exits=reserve,
                               make_way_through_claims=reserve, future_exits=reserve, layer_descent=reserve,
                               retarget_moves=RETARGET_MOVES if reserve else None)
        n = config.metamodules or config.recipe.start.metamodules
        if config.feet is not None:
            states = states_at(config.kind, config.recipe, list(config.feet))
        else:
            states = start_states(config.kind, config.recipe, n, config.shift)
        self.bodies = [
            _Body(Controller(ident=i, kind=config.kind, state=s, seeds=self.seeds,
                             world=config.recipe.world, tables=tables, options=options),
                  clock=float(1.0 + self.rng.uniform(-config.clock_spread, config.clock_spread)))
            for i, s in enumerate(states)
        ]
        check_faults(config.faults, len(self.bodies), config.coordination, config.reserve,
                     clock_spread=config.clock_spread, step_jitter_s=config.step_jitter_s)
        self.live = CellHash()
        """Foot cells of the metamodules not settled (who hears a local message)."""
        self.feet = CellHash()
        """Foot cells of every metamodule (whose body a starting transition may meet)."""
        for b in self.bodies:
            self.live.put(b.controller.ident, b.controller.state.site.cell)
            self.feet.put(b.controller.ident, b.controller.state.site.cell)
        self._active = [False] * len(self.bodies)
        self.active_count = 0
        """Metamodules not settled that still have a target (kept up to date by the seed messages,
        the only events that change a target or settle a metamodule)."""
        self._refresh_active(self.bodies)
        if reserve:
            self.layer = ReserveLayer(self)

    def place(self, ident: int, state: State, *, settled_in: int | None = None) -> None:
        """Put metamodule ``ident`` at ``state`` before :meth:`start` (a reshape's standing and
        parked metamodules). With ``settled_in``, it stands settled in that seed: the seed counts
        as filled and every controller is told, as by the metamodule's "filled" broadcast. The
        spatial indexes and the count of active metamodules follow."""
        c = self.bodies[ident].controller
        c.state = state
        self.feet.put(ident, state.site.cell)
        if settled_in is None:
            if not c.settled:
                self.live.put(ident, state.site.cell)
            return
        c.settled, c.claimed = True, settled_in
        self.live.remove(ident)  # a settled metamodule hears no local message, grants nothing
        self.filled.add(self._seed_key(ident, settled_in))
        message = SeedMessage(sender=ident, time_s=0.0, seed=settled_in, status="filled", final=c.status(0.0))
        for b in self.bodies:
            b.controller.receive(message, 0.0)
        self._refresh_active(self.bodies)

    # -- helpers ------------------------------------------------------------------------
    def _refresh_active(self, bodies: list[_Body]) -> None:
        """Recount ``bodies`` among the active metamodules (not settled, with a target)."""
        for b in bodies:
            c = b.controller
            now = not c.settled and c.target() is not None
            if now != self._active[c.ident]:
                self._active[c.ident] = now
                self.active_count += 1 if now else -1

    def _seed_group(self, sender: int) -> list[_Body]:
        """Who hears the seed messages of ``sender``: every metamodule."""
        return self.bodies

    def _seed_key(self, sender: int, seed: int) -> int:
        """The run-wide number of ``sender``'s seed ``seed`` (the same number here)."""
        return seed

    def _fields(self, body: _Body) -> dict[str, Any]:
        c = body.controller
        return state_fields(c.kind, c.state, c.foot_end)

    def _broadcast_seed(self, time_s: float, sender: int, seed: int, status: str,
                        final: StatusMessage | None = None) -> None:
        msg = SeedMessage(sender=sender, time_s=time_s, seed=seed, status=status,  # type: ignore[arg-type]
                          final=final)
        group = self._seed_group(sender)
        for b in group:
            b.controller.receive(msg, time_s)
        self._refresh_active(group)
        self.trace.write(time_s, sender, f"seed_{status}", seed=self._seed_key(sender, seed))
        self.tracker.progress(time_s)

    def _broadcast_status(self, time_s: float, body: _Body, move: Move | None) -> None:
        if self.layer is not None:
            msg = self.layer.broadcast_status(time_s, body, move)
            self.trace.write(time_s, msg.sender, "status", foot={"cell": list(msg.foot.cell),
                                                                 "rotation": msg.rotation})
            return
        msg = body.controller.status(time_s, move)
        for i in self.live.within(msg.foot.cell, MESSAGE_RANGE_CELLS):  # the not settled, in range
            if i != msg.sender:
                self.bodies[i].controller.receive(msg, time_s)
        self.trace.write(time_s, msg.sender, "status", foot={"cell": list(msg.foot.cell),
                                                             "rotation": msg.rotation})

    def _settle(self, time_s: float, body: _Body, seed: int) -> None:
        c = body.controller
        c.settled = True
        self.live.remove(c.ident)
        self.filled.add(self._seed_key(c.ident, seed))
        self.trace.write(time_s, c.ident, "settled", seed=self._seed_key(c.ident, seed), **self._fields(body))
        self._broadcast_seed(time_s, c.ident, seed, "filled", final=c.status(time_s))

    def _fail(self, time_s: float, body: _Body) -> None:
        """The metamodule stops for ever (a transition in progress still ends)."""
        body.failed = True
        if self.layer is not None:
            self.layer.protocols[body.controller.ident].pending = None
        self.trace.write(time_s, body.controller.ident, "failed")

    # -- events -------------------------------------------------------------------------
    def _tick(self, time_s: float, body: _Body) -> None:
        c = body.controller
        if c.settled or body.failed:
            return
        decision = c.decide(time_s)
        self._broadcast_status(time_s, body, decision.move if decision.action == "move" else None)
        if decision.claim is not None and c.claimed is None:
            c.claimed = decision.claim
            self._broadcast_seed(time_s, c.ident, decision.claim, "taken")
        if decision.action == "settle" and c.claimed is not None:
            self._settle(time_s, body, c.claimed)
        elif decision.action == "move" and decision.move is not None:
            if self.layer is not None:
                self.layer.request(time_s, body, decision)
            else:
                self._start_move(time_s, body, decision)
        else:
            wait = max(decision.wait_s, 0.5) * body.clock
            self.trace.write(time_s, c.ident, decision.action, wait_s=round(wait, 6))
            self.queue.push(time_s + wait, c.ident, "tick")

    def _start_move(self, time_s: float, body: _Body, decision: Decision) -> None:
        c = body.controller
        move = decision.move
        assert move is not None
        end_cells = frozenset(config_cells(c.kind, move.end, move.foot))
        near = self.feet.within(c.state.site.cell, 2 * BODY_REACH_CELLS)  # the only ones it can meet
        hits = [o.controller.ident for o in (self.bodies[i] for i in near) if o is not body and (
            not move.free_halfcells.isdisjoint(o.solid(self.tables))
            or not end_cells.isdisjoint(o.claimed_cells()))]
        duration = (move.joint_time_s + LATCH_TIME_S + UNLATCH_TIME_S) * body.clock
        duration += float(self.rng.uniform(0.0, self.config.step_jitter_s))
        c.started(time_s)
        body.moving = move
        self.trace.write(time_s, c.ident, "move_start", to=list(move.end.steps),
                         order=list(move.order), legs=[[j, d] for j, d in move.path],
                         latch=move.latch.to_json() if move.latch else None,
                         duration_s=round(duration, 6), field=decision.field, target=decision.target,
                         cloud=sorted(list(x) for x in move.free_cells), **self._fields(body))
        if hits:
            self.collisions += 1
            back = move.joint_time_s * body.clock
            self.trace.write(time_s, c.ident, "abort", **{"with": hits})
            c.bumped(hits, time_s)
            self.queue.push(time_s + back, c.ident, "abort_end")
            self.backoff[c.ident] = float(self.rng.uniform(1.0, 4.0)) * body.clock
        else:
            self.queue.push(time_s + duration, c.ident, "move_end")

    def _end_move(self, time_s: float, body: _Body, aborted: bool) -> None:
        c = body.controller
        move = body.moving
        body.moving = None
        if self.layer is not None:  # released as the joints stop, from where it asked (its old foot)
            self.layer.finished(time_s, body)
        if move is not None and not aborted:
            c.completed(move)
            self.feet.put(c.ident, c.state.site.cell)
            if not c.settled:
                self.live.put(c.ident, c.state.site.cell)
        self.trace.write(time_s, c.ident, "abort_end" if aborted else "move_end", **self._fields(body))
        target = c.target()
        dist = manhattan(c.state.site.cell, c.seeds[target].foot.cell) if target is not None else 0
        self.tracker.moved(time_s, c.ident, target, dist)
        if c.claimed is not None and c.fills(c.seeds[c.claimed]):
            self._settle(time_s, body, c.claimed)
        elif not body.failed:
            self.queue.push(time_s + self.backoff.pop(c.ident, 0.0), c.ident, "tick")

    # -- run ----------------------------------------------------------------------------
    def start(self) -> None:
        """Write the run header, place the metamodules and schedule their first ticks."""
        cfg = self.config
        self.trace.write(0.0, None, "run_start", recipe=cfg.recipe.name, type=cfg.kind.name,
                         strategy=cfg.strategy.value, seed=cfg.seed, metamodules=len(self.bodies),
                         seeds=[{"shape": s.shape.value, "foot": s.foot.to_json(),
                                 "cells": [list(c) for c in s.cells]} for s in self.seeds],
                         **run_extras(cfg.faults, cfg.coordination, cfg.clock_spread))
        for b in self.bodies:
            self.trace.write(0.0, b.controller.ident, "placed", **self._fields(b))
            self.queue.push(float(self.rng.uniform(0.0, cfg.start_spread_s)), b.controller.ident,
                            "tick")
        if cfg.faults.fail_metamodule is not None:
            self.queue.push(cfg.faults.fail_at_s, cfg.faults.fail_metamodule, "fail")
        self.reason = ""

    def step(self) -> bool:
        """Process one event; False once the run is over (success, dead-lock or no events)."""
        if not len(self.queue):
            return False
        ev = self.queue.pop()
        body = self.bodies[ev.agent]
        if ev.kind == "tick":
            self._tick(ev.time_s, body)
        elif ev.kind in ("move_end", "abort_end"):
            self._end_move(ev.time_s, body, aborted=ev.kind == "abort_end")
        elif ev.kind == "fail":
            self._fail(ev.time_s, body)
        elif self.layer is not None:
            self.layer.handle(ev.time_s, body, ev.kind, ev.data)
        if len(self.filled) == len(self.seeds):
            return False
        active = self.active_count
        if active == 0:
            self.reason = "no metamodule left to fill the remaining seeds"
            return False
        stalled = self.tracker.stalled(ev.time_s, active)
        if stalled:
            self.reason = stalled
            return False
        return True

    def finish(self) -> RunResult:
        """The outcome; writes the last events and closes the trace."""
        success = len(self.filled) == len(self.seeds) and self._verify()
        deadlock = not success
        t = self.queue.now_s
        if deadlock:
            self.reason = self.reason + blame(self.layer, [b.controller.ident for b in self.bodies if b.failed])
            self.trace.write(t, None, "deadlock", reason=self.reason)
        result = RunResult(success=success, deadlock=deadlock, reason=self.reason or "assembled",
                           collisions=self.collisions,
                           moves_per_metamodule=tuple(b.controller.moves for b in self.bodies),
                           sim_time_s=t, seeds_filled=len(self.filled), seeds_total=len(self.seeds),
                           protocol=self.layer.summary() if self.layer is not None else None)
        self.trace.write(t, None, "run_end", **result.to_json())
        self.trace.close()
        return result

    def run(self) -> RunResult:
        """Simulate until success, dead-lock or the time limit."""
        self.start()
        while self.step():
            pass
        return self.finish()

    def _verify(self) -> bool:
        """Every seed holds a settled metamodule in exactly its cells, with the right shape."""
        settled = {frozenset(b.controller.cells()): b for b in self.bodies if b.controller.settled}
        for s in self.seeds:
            b = settled.get(frozenset(s.cells))
            if b is None or classify(b.controller.cells()) is not s.shape:
                return False
        return True


def run(config: RunConfig, tables: Tables, trace: TraceWriter | None = None) -> RunResult:
    """Run one simulation."""
    return Simulation(config, tables, trace).run()


