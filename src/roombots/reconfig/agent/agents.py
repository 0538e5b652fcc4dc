"""One controller per metamodule: it knows its own state, the recipe and what it was told.

Cycle (paper, Section IV-A c-e): at each decision, so before each transition, the controller
broadcasts a status message (with the state its transition will take it to, when it moves);
it keeps what it heard for one step (messages older than the start of its last
transition, or than 15 s, are dropped) and only from metamodules within 8 cells. Seed messages
are kept for the whole run. Its decision, in order:

0. make way: an unclaimed metamodule whose neighbour's last status names it among the
   metamodules that leave that neighbour nothing free steps away from it (``away_from``);
1. target: the seed it has claimed, else the first seed (in recipe order) not known as taken.
   Seeds activate one after another as the previous ones are filled: while its target is not
   active yet, a metamodule waits 5 to 7 cells from it (staging: closer, it backs off). For
   the active seed, a metamodule that hears of a neighbour nearer the seed's position stages
   the same way and lets that leader go first (a local priority rule; ties: lower id);
2. fill: when it can fold into the active target, land on its site and fold, or step into
   one of the seed's *approach layers* (states 1 to 3 steps before the arrival, computed from
   the recipe and the structure, ``planner.approach_layers``), with clouds free of what it
   knows, it claims the seed (broadcast "taken") and takes that move (``planner.plan_fill``);
   a claimed metamodule blocked only by neighbours waits for them (3 times, then it walks on);
   with the reserve protocol the layers go 6 steps out (``run.simulation.RESERVE_PLAN_DEPTH``), a claimant
   only descends through them (``AgentOptions.layer_descent``: from layer k into layers below k,
   a detour inward before a direct step of the walk);
3. greedy pause: with alpha-greedy, a walking metamodule pauses while a lower id is within
   4 cells; the lock is released by the blocker's next status message (it then steps once
   before the rule applies again), so two metamodules never wait for each other forever;
4. walk: otherwise it reaches for the connector in the direction of the force vector V_f
   (eq. 1; the seed's position is its foot cell, or for the active seed the nearest foot
   cell of its approach states): candidate steps sorted by the foot's displacement projected
   on V_f (``step_order``); floor steps into states from which no step is possible
   (``roombots.reconfig.grid.mobility``) are left out; the first step whose cloud is free is taken,
   unless it leads into a state with no free step out given what it knows, or leaves a
   neighbour near its end that has a free step now with none (``locks.locks_in``), or (reserve,
   ``AgentOptions.future_exits``) leads into a state the seeds still to be filled before its
   own would close in; a metamodule staging where they would close it in backs off instead;
5. wait when nothing is free, naming in its next status the neighbours without which it would
   have a free step (``blocking``: they make way, 0); after 3 such waits any free step is taken
   (the filters of 4 are dropped, every candidate is tried, waypoint exits count), which gets it
   out of pockets, but never one of the lock steps of 4: two metamodules side by side whose
   every step sweeps through the other would wait for each other forever.

Waypoint transitions (``roombots.reconfig.grid.waypoints``): 2 to 4 run first with direct paths only
(each changed joint turns once; the approach layers and mobility tables of direct steps), which
is exactly the controller as it was before waypoint paths. Only when that finds nothing free,
2 to 4 run again from the same state with waypoint paths allowed (layers and tables with
detours; at each stage direct moves before waypoint moves, ``planner.PREFERENCE``). So a
metamodule detours through waypoints only where it would otherwise have waited.

After a collision (its transition aborted) it waits for news of the metamodule it hit: two
status messages when that one has priority (lower id), one otherwise (at most 30 s).
"""

from __future__ import annotations

from collections.abc import Container
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Literal

import numpy as np

from roombots.lattice.cells import Cell
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.agent.agent_options import AgentOptions, Decision
from roombots.reconfig.agent.beliefs import own_knowledge, public_knowledge, with_future_structure
from roombots.reconfig.agent.forcefield import MESSAGE_RANGE_CELLS, Strategy, away_from, force_vector, greedy_pause
from roombots.reconfig.agent.locks import asked_to_make_way, blockers, fill_blockers, fill_locks, locks_in
from roombots.reconfig.agent.messages import Pose, SeedMessage, StatusMessage
from roombots.reconfig.agent.step_order import ranked_steps
from roombots.reconfig.grid.knowledge import Knowledge
from roombots.reconfig.grid.motion import Move
from roombots.reconfig.grid.ports import rotation_of_frame
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.approach import APPROACH_DEPTH, approach_layers, plan_fill
from roombots.reconfig.planning.planner import PREFERENCE, Candidate, State, Tables, after, has_exit, realize
from roombots.reconfig.planning.recipe import Seed
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType
from roombots.robot.metamodule import cells as _cells

__all__ = ["AgentOptions", "Controller", "Decision", "cells"]


@lru_cache(maxsize=1 << 16)
def cells(kind: MetamoduleType, config: LatticeConfiguration, foot: LatticeTransform) -> tuple[Cell, Cell, Cell, Cell]:
    """The four cells of ``config`` at foot frame ``foot`` (``robot.metamodule.cells``, memoised:
    the kinematics is pure and the simulation asks for the same states again and again)."""
    return _cells(kind, config, foot)


@dataclass
class Controller:
    """The distributed controller of metamodule ``ident``."""

    ident: int
    kind: MetamoduleType
    state: State
    seeds: tuple[Seed, ...]
    world: World
    tables: Tables
    options: AgentOptions
    foot_end: Literal["A", "B"] = "A"
    moves: int = 0
    claimed: int | None = None
    settled: bool = False
    heard: dict[int, tuple[StatusMessage, float]] = field(default_factory=dict)
    taken: dict[int, int] = field(default_factory=dict)
    filled: set[int] = field(default_factory=set)
    structure: dict[int, StatusMessage] = field(default_factory=dict)
    """Final state of each filled seed's metamodule (from the "filled" broadcasts)."""
    window_start_s: float = 0.0
    """Start of its last transition: status messages heard before it are dropped."""
    now_s: float = 0.0
    """Time of its current (or last) decision."""
    recent: list[Cell] = field(default_factory=list)
    paused_by: dict[int, float] = field(default_factory=dict)
    """Greedy pause: the blockers and the time of their message that started the pause."""
    blocked_waits: int = 0
    bumped_into: dict[int, list[float]] = field(default_factory=dict)
    """Metamodules its last transition hit: [time of the last news, messages still awaited]."""
    stuck: int = 0
    """Consecutive decisions that found no free step."""
    plan: list[Move] = field(default_factory=list)
    """The rest of its current fill plan (re-checked before each move)."""
    blockers: tuple[int, ...] = ()
    """Neighbours that leave it nothing free (set when it waits for that; in its status)."""
    given_up: set[Cell] = field(default_factory=set)
    """Approach feet of its claimed seed it gave up (``AgentOptions.retarget_moves``)."""
    aim_moves: int = 0
    """Moves since its claim or its last change of aim (``AgentOptions.retarget_moves``)."""
    future: tuple[tuple[int, frozenset[int]], Knowledge] | None = None
    """The structure-to-be of its last future-exit test (``closed_in``): (target, seeds filled
    by then) and their public knowledge, kept until a seed message changes either."""

    # -- messages -------------------------------------------------------------------------
    def cells(self) -> tuple[Cell, Cell, Cell, Cell]:
        """The four cells it occupies (from its own state)."""
        return cells(self.kind, self.state.config, self.state.foot)

    def status(self, time_s: float, move: Move | None = None, *, state: State | None = None) -> StatusMessage:
        """The status message broadcast at a decision; ``move``: the transition it is about to
        start (announced as the message's destination); ``state``: another state than its own
        (what it would say standing there)."""
        destination = None
        if move is not None:
            end = after(self.kind, self.tables, move)
            destination = Pose(foot=end.site, rotation=rotation_of_frame(end.foot), config=end.config,
                               cells=cells(self.kind, end.config, end.foot))
        at = state or self.state
        return StatusMessage(sender=self.ident, time_s=time_s, foot=at.site,
                             rotation=rotation_of_frame(at.foot), kind=self.kind,
                             config=at.config, cells=cells(self.kind, at.config, at.foot),
                             destination=destination, blocking=self.blockers)

    def receive(self, message: StatusMessage | SeedMessage, time_s: float) -> None:
        """Store a message (status: latest per sender; seeds: for the whole run)."""
        if isinstance(message, SeedMessage):
            if message.status == "taken":
                self.taken.setdefault(message.seed, message.sender)
            else:
                self.filled.add(message.seed)
                self.taken.setdefault(message.seed, message.sender)
                self.heard.pop(message.sender, None)
                if message.final is not None:
                    self.structure[message.seed] = message.final
            return
        if message.sender != self.ident:
            self.heard[message.sender] = (message, time_s)

    def neighbours(self) -> dict[int, StatusMessage]:
        """Status messages still valid: heard during its last step and at most
        ``message_ttl_s`` before its current decision, sender within range."""
        foot = np.asarray(self.state.site.cell, float)
        out = {}
        for ident, (msg, received) in sorted(self.heard.items()):
            if received < self.window_start_s or self.now_s - received > self.options.message_ttl_s:
                continue
            if float(np.linalg.norm(np.asarray(msg.foot.cell, float) - foot)) <= MESSAGE_RANGE_CELLS:
                out[ident] = msg
        return out

    # -- knowledge ------------------------------------------------------------------------
    def knowledge(self, target: int | None, *, leave_out: Container[int] = (),
                  claims: bool = True) -> Knowledge:
        """What it knows: obstacles, standing metamodules (hemispheres), sockets
        (``beliefs.own_knowledge``); the neighbours in ``leave_out`` are ignored; without
        ``claims`` the cells of seeds others claimed are not obstacles (only no place to stand)."""
        heard = [m for i, m in self.neighbours().items() if i not in leave_out]
        standing = list(self.structure.values()) + heard
        return own_knowledge(ident=self.ident, seeds=self.seeds, world=self.world, tables=self.tables,
                             target=target, filled=self.filled, taken=self.taken if claims else {},
                             standing=standing)

    def follower(self, seed: Seed, neighbours: dict[int, StatusMessage]) -> bool:
        """True when a neighbour it heard of is nearer the seed's position than it is (ties: the
        lower id leads): it then lets the leader go first and stages (the leader has priority)."""
        where = np.asarray(self.seed_position(seed), float)
        mine = float(np.linalg.norm(np.asarray(self.state.site.cell, float) - where))
        for ident, msg in neighbours.items():
            theirs = float(np.linalg.norm(np.asarray(msg.foot.cell, float) - where))
            if theirs < mine - 1e-9 or (abs(theirs - mine) <= 1e-9 and ident < self.ident):
                return True
        return False

    def active(self, seed: int) -> bool:
        """Seeds activate one after another: a seed is active once every earlier one is filled."""
        return all(i in self.filled for i in range(seed))

    def target(self) -> int | None:
        """The claimed seed, else the first seed not known as taken."""
        if self.claimed is not None:
            return self.claimed
        return next((s.index for s in self.seeds if s.index not in self.taken), None)

    # -- decision ------------------------------------------------------------------------
    def seed_position(self, seed: Seed) -> Cell:
        """D_seed of eq. 1: the seed's foot cell, or, once the seed is active, the nearest foot
        cell of its approach layers (where a metamodule must stand to get into it)."""
        if not self.active(seed.index):
            return seed.foot.cell
        feet: list[Cell] = []
        for detours in self.passes():  # the direct approach states, else those with detours
            layers = approach_layers(self.kind, self.tables, seed, self.static_knowledge(seed.index),
                                     detours=detours)
            feet = sorted({f.translation for f in layers[0]})
            if feet:
                break
        if not feet:
            return seed.foot.cell
        if seed.index == self.claimed and self.given_up:
            if self.given_up.issuperset(feet):
                self.given_up.clear()  # every one given up: all again
            feet = [f for f in feet if f not in self.given_up]
        here = np.asarray(self.state.site.cell, float)
        return min(feet, key=lambda c: (float(np.linalg.norm(np.asarray(c, float) - here)), c))

    def count_aim(self) -> None:
        """After a move of a claimant: give up the approach foot it walks to when it has made
        ``AgentOptions.retarget_moves`` moves since its claim or last change of aim."""
        limit = self.options.retarget_moves
        if limit is None or self.claimed is None or self.settled:
            return
        self.aim_moves += 1
        if self.aim_moves >= limit:
            self.given_up.add(self.seed_position(self.seeds[self.claimed]))
            self.aim_moves = 0

    def field(self, seed: Seed, neighbours: dict[int, StatusMessage]) -> np.ndarray:
        """V_f (eq. 1) at the foot: attraction of the active seed, repulsion of neighbours."""
        return force_vector(self.state.site.cell, [self.seed_position(seed)],
                            [m.foot.cell for m in neighbours.values()], self.options.strategy)

    def passes(self) -> tuple[bool, ...]:
        """The ``detours`` flag of each pass of a choice (``planner.PREFERENCE``)."""
        return PREFERENCE if self.options.detours else PREFERENCE[:1]

    def ordered(self, knowledge: Knowledge, v: np.ndarray, walking: bool = False,
                careful: bool = True, detours: bool = False) -> list[Candidate]:
        """Candidate steps, best first for V_f ``v`` (``step_order.ranked_steps``)."""
        return ranked_steps(kind=self.kind, tables=self.tables, state=self.state, knowledge=knowledge,
                            field=v, recent=self.recent, options=self.options, walking=walking,
                            careful=careful, detours=detours)

    def decide(self, time_s: float) -> Decision:
        """Choose the next action from its own state and knowledge only.

        The decision runs with direct paths only first (exactly the controller without waypoint
        transitions); only when that finds nothing free, it runs again from the same state with
        waypoint paths allowed (``AgentOptions.detours``), direct moves still first at each
        stage."""
        self.now_s = time_s
        if self.settled:
            return Decision(action="idle")
        target = self.target()
        if target is None:
            return Decision(action="idle", wait_s=5.0)
        if self.waiting_for_news(time_s):
            return Decision(action="wait", wait_s=self.options.wait_s, target=target)
        seed = self.seeds[target]
        neighbours = self.neighbours()
        asked = asked_to_make_way(self, neighbours)
        v = self.field(seed, neighbours)
        vt = (float(v[0]), float(v[1]), float(v[2]))
        self.blockers = ()
        making_way = bool(asked)
        if asked:  # it blocks metamodules that have nothing free: step away from them
            v = away_from(self.state.site.cell, [neighbours[i].foot.cell for i in asked])
            fill = False
        else:
            where = self.staging_point(seed, neighbours)
            if where is not None:
                gap = float(np.linalg.norm(np.subtract(self.state.site.cell, where)))
                if gap < self.options.staging_cells[0]:
                    v = -v  # too close to a seed that is not active yet: back off
                    making_way = True
                elif gap <= self.options.staging_cells[1]:
                    if not self.closed_in(self.state, target, self.knowledge(target)):
                        return Decision(action="wait", wait_s=self.options.wait_s, target=target, field=vt)
                    v = -v  # the structure would close it in where it stands: back off
                    making_way = True
        # a metamodule making way may pass through a claimed seed's empty cells (never stand there)
        claims = not (making_way and self.options.make_way_through_claims)
        knowledge = self.knowledge(target, claims=claims)
        if not asked:
            fill = where is None and (knowledge.site_available(seed.foot) or self.state.site == seed.foot)
        saved = (self.plan, self.blocked_waits, self.paused_by, self.stuck)
        decision = self._act(seed, neighbours, knowledge, v, vt, fill, detours=False, may_pause=not asked)
        if decision is None and self.options.detours:
            self.plan, self.blocked_waits, self.paused_by, self.stuck = saved
            decision = self._act(seed, neighbours, knowledge, v, vt, fill, detours=True, may_pause=not asked)
        if decision is None:
            self.stuck += 1
            self.blockers = tuple(dict.fromkeys(self.blockers + blockers(self, target, neighbours, claims=claims)))
            decision = Decision(action="wait", wait_s=self.options.wait_s, target=target, field=vt)
        return decision

    def _act(self, seed: Seed, neighbours: dict[int, StatusMessage], knowledge: Knowledge,
             v: np.ndarray, vt: tuple[float, float, float], fill: bool,
             detours: bool, may_pause: bool = True) -> Decision | None:
        """Fill, greedy pause (``may_pause``) or walk (module doc, 2 to 5) with direct paths
        only, or with waypoint paths too (``detours``); None when nothing is free."""
        target = seed.index
        claim = None if self.claimed is not None else target
        if fill:
            plan = self.fill_plan(seed, knowledge, v, detours)
            if plan is None and not detours and self.options.layer_descent and self.options.detours:
                plan = self.fill_plan(seed, knowledge, v, detours=True)  # a detour inward before a walk
            locked: tuple[int, ...] = ()
            if plan is not None and self.options.fill_exits:
                locked = fill_locks(self, plan, neighbours)
                if locked or self.into_pocket(plan, knowledge):
                    plan = None
                if locked:  # it has the priority of a claimant: the locked ones make way
                    self.blockers = tuple(dict.fromkeys(self.blockers + locked))
            if plan is not None:
                self.plan = plan[1:]
                if not plan:
                    return Decision(action="settle", claim=claim, target=target, field=vt)
                return Decision(action="move", move=plan[0], claim=claim, target=target, field=vt)
            if self.claimed is not None and self.blocked_waits < self.options.patience:
                bare = self.knowledge_without_neighbours(target)
                if self.fill_plan(seed, bare, v, detours) is not None:
                    self.blocked_waits += 1
                    if self.options.fill_exits:  # the claimant goes first: unclaimed ones make way
                        self.blockers = locked or fill_blockers(self, seed, v, detours)
                    return Decision(action="wait", wait_s=self.options.wait_s, target=target, field=vt)
            self.blocked_waits = 0
        if (may_pause and self.options.strategy is Strategy.GREEDY and self.claimed is None
                and self.pause(neighbours)):
            return Decision(action="pause", wait_s=self.options.pause_s, target=target, field=vt)
        careful = self.stuck < self.options.patience  # stuck for long: any free step will do
        steps = self.ordered(knowledge, v, walking=careful, careful=careful, detours=detours)
        limit = self.options.max_candidates if careful else len(steps)  # stuck: try every step
        for waypoints in PREFERENCE[: 2 if detours else 1]:  # direct steps first
            for cand in steps[:limit]:
                move = realize(self.kind, self.tables, self.state, CONFIGURATIONS[cand.index],
                               cand.site, knowledge, waypoints)
                if move is None:
                    continue
                end = after(self.kind, self.tables, move)
                if not has_exit(self.kind, self.tables, end, knowledge, detours=detours or not careful):
                    continue  # a step into a pocket it could not leave
                if locks_in(self, end, neighbours):
                    continue  # a step that leaves a neighbour nothing free
                if careful and self.closed_in(end, target, knowledge):
                    continue  # a step beside the growing structure, where it would close it in
                self.stuck = 0
                return Decision(action="move", move=move, target=target, field=vt)
        return None

    def closed_in(self, state: State, target: int, knowledge: Knowledge) -> bool:
        """True when ``state`` would have no free step out once the seeds before ``target`` are
        filled (``AgentOptions.future_exits``; False when the option is off or the target is
        active: then nothing is still to be built before its own seed)."""
        if not self.options.future_exits or self.active(target):
            return False
        before = frozenset(self.filled) | frozenset(range(target))
        if self.future is None or self.future[0] != (target, before):  # changes only with a seed message
            self.future = ((target, before), public_knowledge(kind=self.kind, seeds=self.seeds, world=self.world,
                                                              tables=self.tables, target=target, filled=before))
        future = self.future[1]
        return not has_exit(self.kind, self.tables, state, with_future_structure(knowledge, future), detours=True)

    def into_pocket(self, plan: list[Move], knowledge: Knowledge) -> bool:
        """True when ``plan`` is a single step into an approach layer whose end state has no
        free step out given ``knowledge`` (``AgentOptions.fill_exits``)."""
        if len(plan) != 1 or plan[0].latch is None:
            return False  # a fold, or an arrival with its fold
        return not has_exit(self.kind, self.tables, after(self.kind, self.tables, plan[0]), knowledge, detours=True)

    def staging_point(self, seed: Seed, neighbours: dict[int, StatusMessage]) -> Cell | None:
        """Where an unclaimed metamodule keeps its distance from, or None when it may go in.

        The active seed's position while another metamodule has claimed it; its own target's
        foot while that is not active yet; the active target's position when a neighbour is
        nearer to it (the leader goes first).
        """
        if self.claimed is not None:
            return None
        active = next((s for s in self.seeds if s.index not in self.filled), None)
        if active is not None and active.index != seed.index and active.index in self.taken:
            return self.seed_position(active)
        if not self.active(seed.index):
            return seed.foot.cell
        if self.follower(seed, neighbours):
            return self.seed_position(seed)
        return None

    def pause(self, neighbours: dict[int, StatusMessage]) -> bool:
        """Greedy's pause rule; the lock is released by the next status message of the blocker."""
        if not greedy_pause(self.ident, self.state.site.cell,
                            {i: m.foot.cell for i, m in neighbours.items()}):
            self.paused_by = {}
            return False
        if any(i in neighbours and neighbours[i].time_s > t for i, t in self.paused_by.items()):
            self.paused_by = {}
            return False  # released: step once before the rule applies again
        if not self.paused_by:
            self.paused_by = {i: m.time_s for i, m in neighbours.items() if i < self.ident}
        return True

    def static_knowledge(self, target: int) -> Knowledge:
        """The public knowledge every controller shares (``beliefs.public_knowledge``)."""
        return public_knowledge(kind=self.kind, seeds=self.seeds, world=self.world, tables=self.tables,
                                target=target, filled=self.filled)

    def fill_plan(self, seed: Seed, knowledge: Knowledge, v: np.ndarray,
                  detours: bool = False) -> list[Move] | None:
        """A plan filling ``seed``: the rest of the last plan if its next move is still free,
        else a new search (``planner.plan_fill``) through the approach layers, candidates in the
        order of V_f ``v``; direct paths and layers only unless ``detours``."""
        if self.plan and self.plan[0].foot == self.state.foot and self.plan[0].start == self.state.config:
            nxt = self.plan[0]
            again = realize(self.kind, self.tables, self.state, nxt.end, nxt.latch, knowledge, detours)
            if again is not None:
                return [again, *self.plan[1:]]
        layers = self.planned_layers(seed, detours)
        descent = self.options.layer_descent
        if descent:  # only inward: from layer k into layers 0 .. k - 1
            layers = layers[: self.approach_level(seed)]
        return plan_fill(self.kind, self.tables, self.state, seed, knowledge,
                         self.ordered(knowledge, v, careful=not descent, detours=detours), layers, detours)

    def planned_layers(self, seed: Seed, detours: bool) -> list[dict[LatticeTransform, frozenset[int]]]:
        """The ``plan_depth`` approach layers of ``seed`` a fill plan descends through."""
        layers = approach_layers(self.kind, self.tables, seed, self.static_knowledge(seed.index),
                                 depth=max(self.options.plan_depth, APPROACH_DEPTH), detours=detours)
        return layers[: self.options.plan_depth]

    def approach_level(self, seed: Seed) -> int:
        """The innermost approach layer of ``seed`` its state is in (with detours when it may
        take them: the fewest steps to the arrival), else ``plan_depth`` (outside them all)."""
        layers = self.planned_layers(seed, self.options.detours)
        index = CONFIG_INDEX[self.state.config]
        return next((k for k, layer in enumerate(layers) if index in layer.get(self.state.foot, ())), len(layers))

    def knowledge_without_neighbours(self, target: int) -> Knowledge:
        """Its knowledge with the neighbours' cells left out (are they what blocks it?)."""
        return self.knowledge(target, leave_out=self.heard.keys())

    # -- outcomes ------------------------------------------------------------------------
    def bumped(self, others: list[int], time_s: float) -> None:
        """Its transition hit ``others`` and was aborted (contact is felt): it waits for news,
        two status messages from a metamodule of higher priority (lower id), one otherwise."""
        self.bumped_into = {i: [time_s, 2 if i < self.ident else 1] for i in others}

    def waiting_for_news(self, time_s: float) -> bool:
        """True while a metamodule it bumped into has not broadcast enough (at most 30 s)."""
        for ident, (when, left) in list(self.bumped_into.items()):
            heard = self.heard.get(ident)
            if heard is not None and heard[0].time_s > when:
                self.bumped_into[ident] = [heard[0].time_s, left - 1]
                left -= 1
            if left <= 0 or time_s - when > 30.0:
                del self.bumped_into[ident]
        return bool(self.bumped_into)

    def started(self, time_s: float) -> None:
        """A transition began: the knowledge window restarts here."""
        self.window_start_s = time_s
        self.moves += 1

    def completed(self, move: Move) -> None:
        """The transition ended: latch, unlatch, swap ends (or stay for a fold)."""
        self.recent = ([self.state.site.cell] + self.recent)[: self.options.memory]
        self.state = after(self.kind, self.tables, move)
        if move.latch is not None:
            self.foot_end = "B" if self.foot_end == "A" else "A"
        self.count_aim()

    def fills(self, seed: Seed) -> bool:
        """True when it stands latched at the seed's site in exactly the seed's cells."""
        return self.state.site == seed.foot and set(self.cells()) == set(seed.cells)
