"""One controller per metamodule: it knows its own state, the recipe and what it was told.

Cycle (paper, Section IV-A c-e): before each transition the controller broadcasts a status
message; it keeps what it heard for one step (messages older than the start of its last
transition are dropped) and only from metamodules within 8 cells. Seed messages are kept for the
whole run. Its decision, in order:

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
3. greedy pause: with alpha-greedy, a walking metamodule pauses while a lower id is within
   4 cells; the lock is released by the blocker's next status message (it then steps once
   before the rule applies again), so two metamodules never wait for each other forever;
4. walk: otherwise it reaches for the connector in the direction of the force vector V_f
   (eq. 1; the seed's position is its foot cell, or for the active seed the nearest foot cell
   of its approach states): candidate steps sorted by the foot's displacement projected on V_f (a small
   penalty for each time the new foot cell is among its last 12; floor steps into states from which no step is
   possible, ``roombots.reconfig.mobility``, are left out, and so are steps into states with
   no free step out given what it knows); the first step whose cloud is free is taken;
5. wait when nothing is free; after 3 such waits any free step is taken (the filters of 4 are
   dropped), which gets it out of pockets.

Waypoint transitions (``roombots.reconfig.waypoints``): 2 to 4 run first with direct paths only
(each changed joint turns once; the approach layers and mobility tables of direct steps), which
is exactly the controller as it was before waypoint paths. Only when that finds nothing free,
2 to 4 run again from the same state with waypoint paths allowed (layers and tables with
detours; at each stage direct moves before waypoint moves, ``planner.PREFERENCE``). So a
metamodule detours through waypoints only where it would otherwise have waited.

After a collision (its transition aborted) it waits for news of the metamodule it hit: two
status messages when that one has priority (lower id), one otherwise (at most 30 s).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from roombots.lattice.cells import Cell
from roombots.reconfig.approach import approach_layers, plan_fill
from roombots.reconfig.cloud_cache import HalfCell, apply_halfcells
from roombots.reconfig.forcefield import MESSAGE_RANGE_CELLS, Strategy, force_vector, greedy_pause
from roombots.reconfig.messages import SeedMessage, StatusMessage
from roombots.reconfig.mobility import step_offsets, viable_states
from roombots.reconfig.motion import Move
from roombots.reconfig.planner import (
    PREFERENCE,
    Candidate,
    Knowledge,
    State,
    Tables,
    after,
    candidates,
    compose,
    has_exit,
    realize,
    seed_goals,
)
from roombots.reconfig.ports import FLOOR_NORMAL, frame_of, rotation_of_frame
from roombots.reconfig.reach import CONFIG_INDEX, CONFIGURATIONS
from roombots.reconfig.recipe import Seed
from roombots.reconfig.world import World, socket_sites
from roombots.robot.metamodule import MetamoduleType, cells


@dataclass(frozen=True, kw_only=True)
class AgentOptions:
    """Behaviour parameters of a controller."""

    strategy: Strategy
    plan_depth: int = 3
    """Approach layers used (steps before the arrival on the seed's site)."""
    pause_s: float = 1.0
    """Greedy pause: time before checking again, s (own clock)."""
    wait_s: float = 2.0
    """Time before trying again when no move is free, s (own clock)."""
    lookahead: float = 1.0
    """Weight of the next floor step's projection on V_f in a step's score."""
    revisit_penalty: float = 0.75
    """Score penalty (cells) per time a step's new foot cell is among its last foot cells."""
    memory: int = 12
    """Number of its last foot cells it remembers (against walking in circles)."""
    max_candidates: int = 60
    """Candidate steps tried per decision (best first)."""
    staging_cells: tuple[float, float] = (5.0, 7.0)
    """A metamodule whose target is not active yet backs off when closer to it than the first
    distance and waits when within the second, cells."""
    patience: int = 3
    """Waits of a claimed metamodule whose plan only neighbours block, before it walks on."""
    detours: bool = True
    """Waypoint transitions allowed, after direct ones (False: direct paths only, the controller
    as it was before waypoint transitions)."""


@dataclass(frozen=True, kw_only=True)
class Decision:
    """What a controller does next."""

    action: Literal["move", "wait", "pause", "settle", "idle"]
    move: Move | None = None
    wait_s: float = 0.0
    claim: int | None = None
    """Seed claimed by this decision (broadcast "taken")."""
    target: int | None = None
    field: tuple[float, float, float] | None = None
    """V_f at the decision (eq. 1)."""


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
    recent: list[Cell] = field(default_factory=list)
    paused_by: dict[int, float] = field(default_factory=dict)
    blocked_waits: int = 0
    bumped_into: dict[int, list[float]] = field(default_factory=dict)
    """Metamodules its last transition hit: [time of the last news, messages still awaited]."""
    stuck: int = 0
    """Consecutive decisions that found no free step."""
    plan: list[Move] = field(default_factory=list)
    """The rest of its current fill plan (re-checked before each move)."""
    """Greedy pause: the blockers and the time of their message that started the pause."""

    # -- messages -------------------------------------------------------------------------
    def cells(self) -> tuple[Cell, Cell, Cell, Cell]:
        """The four cells it occupies (from its own state)."""
        return cells(self.kind, self.state.config, self.state.foot)

    def status(self, time_s: float) -> StatusMessage:
        """The status message broadcast before a transition."""
        return StatusMessage(sender=self.ident, time_s=time_s, foot=self.state.site,
                             rotation=rotation_of_frame(self.state.foot), kind=self.kind,
                             config=self.state.config, cells=self.cells())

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
        """Status messages still valid: heard during its last step, sender within range."""
        foot = np.asarray(self.state.site.cell, float)
        out = {}
        for ident, (msg, received) in sorted(self.heard.items()):
            if received < self.window_start_s:
                continue
            if float(np.linalg.norm(np.asarray(msg.foot.cell, float) - foot)) <= MESSAGE_RANGE_CELLS:
                out[ident] = msg
        return out

    # -- knowledge ------------------------------------------------------------------------
    def knowledge(self, target: int | None) -> Knowledge:
        """What it knows: obstacles, standing metamodules (hemispheres), sockets."""
        structure = {c for i in self.filled for c in self.seeds[i].cells}
        occupied: set[Cell] = set()
        for i, who in self.taken.items():
            if i not in self.filled and who != self.ident:
                occupied.update(self.seeds[i].cells)
        standing = list(self.structure.values()) + list(self.neighbours().values())
        bodies: set[HalfCell] = set()
        body_cells = set(structure)
        for msg in standing:
            frame = frame_of(msg.foot, msg.rotation)
            bodies.update(apply_halfcells(frame, self.tables.clouds.halfcells(msg.kind, msg.config)))
            body_cells.update(msg.cells)
        no_stand = {c for s in self.seeds if s.index not in self.filled and s.index != target
                    for c in s.cells}
        return Knowledge(world=self.world, occupied=frozenset(occupied - body_cells),
                         bodies=frozenset(bodies), body_cells=frozenset(body_cells),
                         no_stand=frozenset(no_stand - occupied - body_cells),
                         sockets=frozenset(socket_sites(structure, self.world)))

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
        here = np.asarray(self.state.site.cell, float)
        return min(feet, key=lambda c: (float(np.linalg.norm(np.asarray(c, float) - here)), c))

    def field(self, seed: Seed, neighbours: dict[int, StatusMessage]) -> np.ndarray:
        """V_f (eq. 1) at the foot: attraction of the active seed, repulsion of neighbours."""
        return force_vector(self.state.site.cell, [self.seed_position(seed)],
                            [m.foot.cell for m in neighbours.values()], self.options.strategy)

    def passes(self) -> tuple[bool, ...]:
        """The ``detours`` flag of each pass of a choice (``planner.PREFERENCE``)."""
        return PREFERENCE if self.options.detours else PREFERENCE[:1]

    def ordered(self, knowledge: Knowledge, v: np.ndarray, walking: bool = False,
                careful: bool = True, detours: bool = False) -> list[Candidate]:
        """Candidate steps, best first (see the module doc).

        Score: the foot's displacement projected on V_f, plus the best projection of the next
        floor step from the state it leads to (look-ahead with ``mobility.step_offsets``), minus
        a penalty for revisits. Floor steps into states that cannot step on (``mobility``) are
        left out; ``walking`` keeps only steps onto upward-facing ports (the floor and the top
        of the structure) when there are any. The mobility tables count direct floor steps only
        unless ``detours`` (the pass that allows waypoint paths).
        """
        foot = np.asarray(self.state.site.cell, float)
        n = float(np.linalg.norm(v))
        direction = v / n if n > 0 else np.zeros(3)
        viable = viable_states(self.kind, self.tables.clouds, detours)
        offsets = step_offsets(self.kind, self.tables.clouds, detours)
        reach = self.tables.reach(self.kind)
        on_floor = self.state.site.normal == FLOOR_NORMAL

        def dead_end(c: Candidate) -> bool:
            level = on_floor and c.site.normal == FLOOR_NORMAL and c.site.cell[2] == foot[2]
            return level and CONFIG_INDEX[CONFIGURATIONS[c.index].reversed()] not in viable

        def score(c: Candidate) -> tuple[float, int]:
            s = float((np.asarray(c.site.cell, float) - foot) @ direction)
            nxt = CONFIG_INDEX[CONFIGURATIONS[c.index].reversed()]
            if c.site.normal == FLOOR_NORMAL and nxt in offsets and len(offsets[nxt]):
                rotation = np.asarray(compose(self.state.foot, reach.entries[c.index].head).rotation, float)
                s += self.options.lookahead * float(np.max(offsets[nxt] @ rotation.T @ direction))
            s -= self.options.revisit_penalty * self.recent.count(c.site.cell)
            return (-round(s, 9), c.index)

        found = [c for c in candidates(self.kind, self.tables, self.state, knowledge)
                 if not (careful and dead_end(c))]
        if walking:
            found = [c for c in found if c.site.normal == FLOOR_NORMAL] or found
        return sorted(found, key=score)

    def decide(self, time_s: float) -> Decision:
        """Choose the next action from its own state and knowledge only.

        The decision runs with direct paths only first (exactly the controller without waypoint
        transitions); only when that finds nothing free, it runs again from the same state with
        waypoint paths allowed (``AgentOptions.detours``), direct moves still first at each
        stage."""
        if self.settled:
            return Decision(action="idle")
        target = self.target()
        if target is None:
            return Decision(action="idle", wait_s=5.0)
        if self.waiting_for_news(time_s):
            return Decision(action="wait", wait_s=self.options.wait_s, target=target)
        seed = self.seeds[target]
        neighbours = self.neighbours()
        knowledge = self.knowledge(target)
        v = self.field(seed, neighbours)
        vt = (float(v[0]), float(v[1]), float(v[2]))
        where = self.staging_point(seed, neighbours)
        if where is not None:
            gap = float(np.linalg.norm(np.subtract(self.state.site.cell, where)))
            if gap < self.options.staging_cells[0]:
                v = -v  # too close to a seed that is not active yet: back off
            elif gap <= self.options.staging_cells[1]:
                return Decision(action="wait", wait_s=self.options.wait_s, target=target, field=vt)
        fill = where is None and (knowledge.site_available(seed.foot) or self.state.site == seed.foot)
        saved = (self.plan, self.blocked_waits, self.paused_by, self.stuck)
        decision = self._act(seed, neighbours, knowledge, v, vt, fill, detours=False)
        if decision is None and self.options.detours:
            self.plan, self.blocked_waits, self.paused_by, self.stuck = saved
            decision = self._act(seed, neighbours, knowledge, v, vt, fill, detours=True)
        if decision is None:
            self.stuck += 1
            decision = Decision(action="wait", wait_s=self.options.wait_s, target=target, field=vt)
        return decision

    def _act(self, seed: Seed, neighbours: dict[int, StatusMessage], knowledge: Knowledge,
             v: np.ndarray, vt: tuple[float, float, float], fill: bool,
             detours: bool) -> Decision | None:
        """Fill, greedy pause or walk (module doc, 2 to 5) with direct paths only, or with
        waypoint paths too (``detours``); None when nothing is free."""
        target = seed.index
        claim = None if self.claimed is not None else target
        if fill:
            plan = self.fill_plan(seed, knowledge, v, detours)
            if plan is not None:
                self.plan = plan[1:]
                if not plan:
                    return Decision(action="settle", claim=claim, target=target, field=vt)
                return Decision(action="move", move=plan[0], claim=claim, target=target, field=vt)
            if self.claimed is not None and self.blocked_waits < self.options.patience:
                bare = self.knowledge_without_neighbours(target)
                if self.fill_plan(seed, bare, v, detours) is not None:
                    self.blocked_waits += 1
                    return Decision(action="wait", wait_s=self.options.wait_s, target=target, field=vt)
            self.blocked_waits = 0
        if self.options.strategy is Strategy.GREEDY and self.claimed is None and self.pause(neighbours):
            return Decision(action="pause", wait_s=self.options.pause_s, target=target, field=vt)
        careful = self.stuck < self.options.patience  # stuck for long: any free step will do
        steps = self.ordered(knowledge, v, walking=careful, careful=careful, detours=detours)
        for waypoints in PREFERENCE[: 2 if detours else 1]:  # direct steps first
            for cand in steps[: self.options.max_candidates]:
                move = realize(self.kind, self.tables, self.state, CONFIGURATIONS[cand.index],
                               cand.site, knowledge, waypoints)
                if move is None:
                    continue
                if careful and not has_exit(self.kind, self.tables, after(self.kind, self.tables, move),
                                            knowledge, detours=detours):
                    continue  # a step into a pocket it could not leave
                self.stuck = 0
                return Decision(action="move", move=move, target=target, field=vt)
        return None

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
        """Public data only: the world, the filled seeds and the seeds' cells (no neighbours, no
        claims). A filled seed counts as the union of the hemispheres of every configuration
        that fills it, so the result is the same for every controller and every run (a sound,
        conservative stand-in for the exact structure: the approach layers built on it)."""
        structure = {c for i in self.filled for c in self.seeds[i].cells}
        bodies: set[HalfCell] = set()
        for i in sorted(self.filled):
            for frame, configs in seed_goals(self.kind, self.seeds[i]).items():
                for index in configs:
                    bodies.update(apply_halfcells(
                        frame, self.tables.clouds.halfcells(self.kind, CONFIGURATIONS[index])))
        no_stand = {c for s in self.seeds if s.index not in self.filled and s.index != target
                    for c in s.cells}
        return Knowledge(world=self.world, bodies=frozenset(bodies), body_cells=frozenset(structure),
                         no_stand=frozenset(no_stand - structure),
                         sockets=frozenset(socket_sites(structure, self.world)))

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
        layers = approach_layers(self.kind, self.tables, seed, self.static_knowledge(seed.index),
                                 detours=detours)
        return plan_fill(self.kind, self.tables, self.state, seed, knowledge,
                         self.ordered(knowledge, v, detours=detours),
                         layers[: self.options.plan_depth], detours)

    def knowledge_without_neighbours(self, target: int) -> Knowledge:
        """Its knowledge with the neighbours' cells left out (are they what blocks it?)."""
        saved = self.heard
        self.heard = {}
        try:
            return self.knowledge(target)
        finally:
            self.heard = saved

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

    def fills(self, seed: Seed) -> bool:
        """True when it stands latched at the seed's site in exactly the seed's cells."""
        return self.state.site == seed.foot and set(self.cells()) == set(seed.cells)
