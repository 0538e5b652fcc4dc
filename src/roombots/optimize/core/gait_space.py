"""The CPG gait search space: R, X per joint and psi per coupling edge (paper eqs. 3-5)."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from roombots.errors import RoombotsError
from roombots.optimize.core.space import (
    LOCKED,
    MOVEMENT_TYPES,
    OSCILLATION,
    Modes,
    ParameterLayout,
    SearchSpace,
    check_allowed,
)


def amplitude_name(joint: str) -> str:
    """Name of the amplitude R of an oscillating joint: ``"R:<joint>"``."""
    return f"R:{joint}"


def offset_name(joint: str) -> str:
    """Name of the offset X of an oscillating or locked joint: ``"X:<joint>"``."""
    return f"X:{joint}"


def lag_name(a: str, b: str) -> str:
    """Name of the phase lag psi_ab of edge (a, b): ``"psi:<a>|<b>"`` (psi_ba = -psi_ab)."""
    return f"psi:{a}|{b}"


@dataclass(frozen=True, kw_only=True)
class GaitSearchSpace(SearchSpace):
    """Search space of CPG gaits.

    joints: actuated joint names (one oscillator each); edges: undirected coupling edges (a, b),
    one phase lag psi_ab each; allowed: per joint the allowed types (default: all three);
    r_max: upper bound of the amplitude R in radians (default pi/2: a swing of +-90 deg).

    Parameters of a combination: ``R:<j>`` in [0, r_max] (bounded) for each oscillating joint,
    ``X:<j>`` in [-pi, pi) (periodic) for each oscillating or locked joint, ``psi:<a>|<b>`` in
    [-pi, pi) (periodic) for every edge whatever the types (a rotating joint has neither R nor X:
    theta = phi, eq. 5b).
    """

    joint_names: tuple[str, ...]
    edges: tuple[tuple[str, str], ...]
    allowed_types: tuple[tuple[str, ...], ...] | None = None
    r_max: float = field(default=math.pi / 2)

    def __post_init__(self) -> None:
        if len(set(self.joint_names)) != len(self.joint_names):
            raise RoombotsError(f"gait space: duplicate joint names in {self.joint_names}")
        seen: set[frozenset[str]] = set()
        for a, b in self.edges:
            if a not in self.joint_names or b not in self.joint_names:
                raise RoombotsError(f"gait space: edge ({a}, {b}) names an unknown joint")
            if a == b or frozenset((a, b)) in seen:
                raise RoombotsError(f"gait space: edge ({a}, {b}) is a loop or a duplicate")
            seen.add(frozenset((a, b)))
        if self.allowed_types is None:
            object.__setattr__(self, "allowed_types", (MOVEMENT_TYPES,) * len(self.joint_names))
        assert self.allowed_types is not None
        check_allowed(self.joint_names, self.allowed_types)
        canonical = tuple(tuple(t for t in MOVEMENT_TYPES if t in a) for a in self.allowed_types)
        object.__setattr__(self, "allowed_types", canonical)
        if not 0.0 < self.r_max <= math.pi:
            raise RoombotsError(f"gait space: r_max = {self.r_max} rad must lie in (0, pi]")

    @classmethod
    def build(
        cls,
        joints: Sequence[str],
        edges: Sequence[tuple[str, str]],
        *,
        r_max: float = math.pi / 2,
    ) -> GaitSearchSpace:
        """A space where every joint may take every type."""
        pairs = tuple((str(a), str(b)) for a, b in edges)
        return cls(joint_names=tuple(joints), edges=pairs, r_max=r_max)

    @property
    def joints(self) -> tuple[str, ...]:
        return self.joint_names

    @property
    def allowed(self) -> tuple[tuple[str, ...], ...]:
        assert self.allowed_types is not None
        return self.allowed_types

    def with_allowed(self, allowed: Sequence[Sequence[str]]) -> GaitSearchSpace:
        check_allowed(self.joint_names, allowed)
        for joint, narrow, wide in zip(self.joint_names, allowed, self.allowed, strict=True):
            if not set(narrow) <= set(wide):
                raise RoombotsError(f"gait space: joint {joint} cannot take types {narrow}")
        return dataclasses.replace(self, allowed_types=tuple(tuple(a) for a in allowed))

    def _layout_for(self, per_joint: Sequence[Sequence[str]]) -> ParameterLayout:
        names: list[str] = []
        lower: list[float] = []
        upper: list[float] = []
        periodic: list[bool] = []
        for joint, types in zip(self.joint_names, per_joint, strict=True):
            if OSCILLATION in types:
                names.append(amplitude_name(joint))
                lower.append(0.0)
                upper.append(self.r_max)
                periodic.append(False)
            if OSCILLATION in types or LOCKED in types:
                names.append(offset_name(joint))
                lower.append(-math.pi)
                upper.append(math.pi)
                periodic.append(True)
        for a, b in self.edges:
            names.append(lag_name(a, b))
            lower.append(-math.pi)
            upper.append(math.pi)
            periodic.append(True)
        return ParameterLayout(
            names=tuple(names), lower=tuple(lower), upper=tuple(upper), periodic=tuple(periodic)
        )

    def layout(self, modes: Modes) -> ParameterLayout:
        self.check_modes(modes)
        return self._layout_for([(m,) for m in modes])

    def superset_layout(self) -> ParameterLayout:
        return self._layout_for(self.allowed)
