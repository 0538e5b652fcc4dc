"""Joint transitions between lattice configurations, and the move (a step) as data.

Convention: in a transition the joints move **one at a time**, each at its hardware speed limit
(outer joints 2 s per turn, center joint 3 s per turn). The *order* is part of the transition:
a tuple of the joints that turn (indices 0..5 = a0..b2, counted from the latched end). The
metamodule picks the first order, in lexicographic order of joint indices, whose every
sub-move is free (``roombots.reconfig.orders``). One joint moving at a time makes every
sub-move a rigid rotation of the distal part about one axis, which keeps the swept clouds
exact to compose (``roombots.reconfig.clouds``); it also lets a metamodule lying on the floor
first lift its body with one joint, reshape in the air and land with another.

Each joint takes the shortest way to its new lattice angle: outer joints turn -120, 0 or +120
deg (never a tie); the center joint turns -90, 0, +90 or, for a half turn, **+180 deg** (the
documented tie-break: positive, right-handed about the axis as written).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.ports import Site
from roombots.robot.metamodule import LatticeConfiguration
from roombots.robot.module import JOINTS

LATCH_TIME_S = 0.5
"""Time to close the free end's ACM on its new connector (assumption)."""
UNLATCH_TIME_S = 0.5
"""Time to open the old foot's ACM (assumption)."""


Order = tuple[int, ...]
"""Joints (0..5 = a0..b2) in the order they turn; only joints that change are listed."""

FOOT_FIRST: Order = (0, 1, 2, 3, 4, 5)
"""Joint index order from the latched end (unchanged joints are skipped)."""


@dataclass(frozen=True, slots=True)
class SubMove:
    """One joint turning: metamodule joint index 0..5 (a0..b2), from ``start`` by ``delta`` steps."""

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


def sub_moves(start: LatticeConfiguration, end: LatticeConfiguration,
              order: Order = FOOT_FIRST) -> tuple[SubMove, ...]:
    """The joints that turn, in ``order`` (joints not listed or unchanged are skipped)."""
    out = []
    for j in order:
        d = shortest_delta(j, start.steps[j], end.steps[j])
        if d:
            out.append(SubMove(j, start.steps[j], d))
    if {m.joint for m in out} != set(moving_joints(start, end)):
        raise ValueError(f"order {order} does not turn every joint of {start.steps} -> {end.steps}")
    return tuple(out)


def with_step(config: LatticeConfiguration, joint: int, step: int) -> LatticeConfiguration:
    """``config`` with joint ``joint`` set to lattice step ``step`` (normalised)."""
    n = JOINTS[joint % 3].lattice_steps
    s = list(config.steps)
    value = step % n
    s[joint] = value - 3 if n == 3 and value == 2 else value
    return LatticeConfiguration(tuple(s))  # type: ignore[arg-type]


def transition_time_s(start: LatticeConfiguration, end: LatticeConfiguration) -> float:
    """Joint time of a transition (joints in sequence at their speed limits; any order), s."""
    return sum(m.duration_s for m in sub_moves(start, end))


def angles_at(start: LatticeConfiguration, end: LatticeConfiguration, order: Order,
              elapsed_s: float) -> tuple[float, ...]:
    """The six joint angles (rad) ``elapsed_s`` after the transition began (clamped)."""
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
    order: Order
    latch: Site | None
    free_cells: frozenset[tuple[int, int, int]]
    """World cells the swept cloud touches: they must be free of anything known."""
    local_halfcells: frozenset[tuple[int, int, int, int]]
    """Half-cells the swept solid enters, in the canonical foot frame."""
    joint_time_s: float

    @cached_property
    def free_halfcells(self) -> frozenset[tuple[int, int, int, int]]:
        """World half-cells the swept solid enters (checked against standing metamodules)."""
        from roombots.reconfig.cloud_cache import apply_halfcells

        return frozenset(apply_halfcells(self.foot, self.local_halfcells))
