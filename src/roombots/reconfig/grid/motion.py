"""Joint transitions between lattice configurations, and the move (a step) as data.

Convention: in a transition the joints move **one at a time**, each at its hardware speed limit
(outer joints 2 s per turn, center joint 3 s per turn). A transition is a *path*: a sequence of
*legs* ``(joint, delta)``, each one joint (0..5 = a0..b2, counted from the latched end) turning
the shortest way from one of its lattice angles to a neighbouring one: outer joints -1 or +1
step (-120 or +120 deg; between two outer lattice angles that is always the shortest way),
center joints -1 or +1 step (-90, +90 deg) or +2 (a half turn, **+180 deg**: the documented
tie-break, positive, right-handed about the axis as written). Between legs the metamodule passes
through lattice configurations (*waypoints*).

A *direct* path turns each joint that changes exactly once, the shortest way to its end angle,
in some joint *order* (``Order``, a tuple of joint indices); the metamodule takes the first
order, in lexicographic order of joint indices, whose every sub-move is free
(``roombots.reconfig.grid.orders``). Only when no direct order is free it falls back to the shortest
waypoint path (``roombots.reconfig.grid.waypoints``). One joint moving at a time makes every leg a
rigid rotation of the distal part about one axis, which keeps the swept clouds exact to compose
(``roombots.reconfig.grid.clouds``); it also lets a metamodule lying on the floor first lift its body
with one joint, reshape in the air and land with another.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.ports import Site
from roombots.robot.metamodule import LatticeConfiguration
from roombots.robot.module import JOINTS

LATCH_TIME_S = 0.5
"""Time to close the free end's ACM on its new connector (assumption)."""
UNLATCH_TIME_S = 0.5
"""Time to open the old foot's ACM (assumption)."""


Order = tuple[int, ...]
"""Joints (0..5 = a0..b2) of a direct transition in the order they turn (unchanged joints are
skipped): shorthand for the direct path, each listed joint turning once the shortest way."""

Leg = tuple[int, int]
"""One leg of a transition: (joint 0..5, signed lattice steps turned, see ``leg_deltas``)."""

LegPath = tuple[Leg, ...]
"""The legs of a transition in the order they run (a joint may appear more than once)."""

FOOT_FIRST: Order = (0, 1, 2, 3, 4, 5)
"""Joint index order from the latched end (unchanged joints are skipped)."""


def leg_deltas(joint: int) -> tuple[int, ...]:
    """Step counts of one leg of ``joint``, in tie-break order: outer (-1, +1), center (-1, +1, +2)."""
    return (-1, 1) if JOINTS[joint % 3].lattice_steps == 3 else (-1, 1, 2)


@dataclass(frozen=True, slots=True)
class SubMove:
    """One leg: metamodule joint index 0..5 (a0..b2), from step ``start`` by ``delta`` steps."""

    joint: int
    start: int
    delta: int

    @property
    def angle_rad(self) -> float:
        """Signed angle turned, rad."""
        return self.delta * JOINTS[self.joint % 3].step_rad

    @property
    def duration_s(self) -> float:
        """Time at the joint's speed limit, s."""
        joint = JOINTS[self.joint % 3]
        return abs(self.angle_rad) / joint.speed_limit_rad_s


def shortest_delta(joint: int, start: int, end: int) -> int:
    """Signed step count of the shortest turn from step ``start`` to ``end`` (tie: +180 deg)."""
    n = JOINTS[joint % 3].lattice_steps
    d = (end - start) % n
    if 2 * d > n:
        d -= n
    return d


def moving_joints(start: LatticeConfiguration, end: LatticeConfiguration) -> tuple[int, ...]:
    """Joints whose lattice step differs between ``start`` and ``end``, in index order."""
    return tuple(j for j in range(6) if shortest_delta(j, start.steps[j], end.steps[j]))


def with_step(config: LatticeConfiguration, joint: int, step: int) -> LatticeConfiguration:
    """``config`` with joint ``joint`` set to lattice step ``step`` (normalised)."""
    n = JOINTS[joint % 3].lattice_steps
    s = list(config.steps)
    value = step % n
    s[joint] = value - 3 if n == 3 and value == 2 else value
    return LatticeConfiguration(tuple(s))  # type: ignore[arg-type]


def after_leg(config: LatticeConfiguration, leg: Leg) -> LatticeConfiguration:
    """The waypoint reached from ``config`` by one leg."""
    joint, delta = leg
    return with_step(config, joint, config.steps[joint] + delta)


def direct_path(start: LatticeConfiguration, end: LatticeConfiguration,
                order: Order = FOOT_FIRST) -> LegPath:
    """The direct path of ``order``: each joint that changes once, the shortest way."""
    legs: list[Leg] = []
    for j in order:
        d = shortest_delta(j, start.steps[j], end.steps[j])
        if d and all(j != k for k, _ in legs):
            legs.append((j, d))
    if {j for j, _ in legs} != set(moving_joints(start, end)):
        raise ValueError(f"order {order} does not turn every joint of {start.steps} -> {end.steps}")
    return tuple(legs)


def as_path(start: LatticeConfiguration, end: LatticeConfiguration,
            order: LegPath | Order = FOOT_FIRST) -> LegPath:
    """``order`` as a path: a joint order means its direct path; a path is checked (every leg
    one of ``leg_deltas``, and the legs lead from ``start`` to ``end``)."""
    if all(isinstance(x, int) for x in order):
        return direct_path(start, end, tuple(int(x) for x in order))  # type: ignore[arg-type]
    path: list[Leg] = []
    config = start
    for item in order:
        if isinstance(item, int):
            raise ValueError(f"order {order} mixes joints and legs")
        joint, delta = int(item[0]), int(item[1])
        if not 0 <= joint < 6 or delta not in leg_deltas(joint):
            raise ValueError(f"leg {item} is not one joint turning one lattice step the shortest way")
        path.append((joint, delta))
        config = after_leg(config, (joint, delta))
    if config != end:
        raise ValueError(f"path {order} leads {start.steps} to {config.steps}, not {end.steps}")
    return tuple(path)


def waypoints(start: LatticeConfiguration, path: LegPath) -> tuple[LatticeConfiguration, ...]:
    """The lattice configurations after each leg of ``path`` (the last one is the end)."""
    out = []
    config = start
    for leg in path:
        config = after_leg(config, leg)
        out.append(config)
    return tuple(out)


def path_joints(path: LegPath) -> Order:
    """The joints of a path's legs, in order (a joint may repeat)."""
    return tuple(j for j, _ in path)


def sub_moves(start: LatticeConfiguration, end: LatticeConfiguration,
              order: LegPath | Order = FOOT_FIRST) -> tuple[SubMove, ...]:
    """The legs of ``order`` (a path, or a joint order for its direct path) as sub-moves."""
    out = []
    config = start
    for joint, delta in as_path(start, end, order):
        out.append(SubMove(joint, config.steps[joint], delta))
        config = after_leg(config, (joint, delta))
    return tuple(out)


def path_time_s(path: LegPath) -> float:
    """Joint time of a path: the sum of its legs at the joints' speed limits, s (summed in joint
    order, so that a direct path takes the same time, to the last bit, in any order)."""
    return sum(SubMove(j, 0, d).duration_s for j, d in sorted(path))


def transition_time_s(start: LatticeConfiguration, end: LatticeConfiguration,
                      order: LegPath | Order = FOOT_FIRST) -> float:
    """Joint time of a transition (legs in sequence at their speed limits), s; a direct path
    takes the same time in any order."""
    return path_time_s(as_path(start, end, order))


def angles_at(start: LatticeConfiguration, end: LatticeConfiguration, order: LegPath | Order,
              elapsed_s: float) -> tuple[float, ...]:
    """The six joint angles (rad) ``elapsed_s`` after the transition began (clamped).

    Angles are continuous: a joint that turns more than once accumulates its legs (the result
    may differ from the lattice angle of ``end`` by whole turns)."""
    angles = list(start.angles)
    t = max(0.0, elapsed_s)
    for m in sub_moves(start, end, order):
        if t >= m.duration_s:
            angles[m.joint] += m.angle_rad
            t -= m.duration_s
        else:
            angles[m.joint] += m.angle_rad * t / m.duration_s
            break
    return tuple(angles)


@dataclass(frozen=True, kw_only=True)
class Move:
    """A motion rule instance: pivot about the latched end, the cells that must be free.

    After the joints reach ``end`` the free end latches at ``latch`` (if any), the foot
    unlatches and the two ends swap roles: the new foot frame is the head frame of ``end``.
    A move with ``latch=None`` is the final fold into a seed (the foot stays).
    """

    foot: LatticeTransform
    """Frame of the latched end (the pivot)."""
    start: LatticeConfiguration
    end: LatticeConfiguration
    path: LegPath
    """The legs of the transition, in order (``start`` to ``end`` through waypoints)."""
    latch: Site | None
    free_cells: frozenset[tuple[int, int, int]]
    """World cells the swept cloud touches: they must be free of anything known."""
    local_halfcells: frozenset[tuple[int, int, int, int]]
    """Half-cells the swept solid enters, in the canonical foot frame."""
    joint_time_s: float
    """Sum of the legs' times at the joints' speed limits, s."""

    @property
    def order(self) -> Order:
        """The joints of the legs, in the order they turn (a joint may repeat)."""
        return path_joints(self.path)

    @property
    def direct(self) -> bool:
        """True when every joint turns at most once (no waypoint detour)."""
        return len(set(self.order)) == len(self.path)

    @cached_property
    def free_halfcells(self) -> frozenset[tuple[int, int, int, int]]:
        """World half-cells the swept solid enters (checked against standing metamodules)."""
        from roombots.reconfig.grid.cloud_cache import apply_halfcells

        return frozenset(apply_halfcells(self.foot, self.local_halfcells))
