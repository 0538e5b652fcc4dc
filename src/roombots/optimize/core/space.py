"""Mixed search spaces: a movement type per joint plus continuous parameters per combination.

The abstract interface the gait layer implements is :class:`SearchSpace`; the concrete CPG
space is :class:`roombots.optimize.core.gait_space.GaitSearchSpace`.
"""

from __future__ import annotations

import abc
import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from roombots.errors import RoombotsError
from roombots.optimize.core.angles import BoolArray, FloatArray

OSCILLATION = "oscillation"
ROTATION = "rotation"
LOCKED = "locked"
#: The three movement types of paper eq. 5, in their canonical order (index = type code).
MOVEMENT_TYPES: tuple[str, ...] = (OSCILLATION, ROTATION, LOCKED)

Modes = tuple[str, ...]
"""A combination of movement types, one per joint, in the space's joint order."""

_ENUMERATION_LIMIT = 100_000


@dataclass(frozen=True, kw_only=True)
class ParameterLayout:
    """Continuous parameters of one combination: names, bounds and which ones wrap.

    A periodic parameter lives in [lower, upper) and wraps with period upper - lower (angles:
    [-pi, pi)); a bounded one lives in [lower, upper].
    """

    names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    periodic: tuple[bool, ...]

    def __post_init__(self) -> None:
        n = len(self.names)
        if not len(self.lower) == len(self.upper) == len(self.periodic) == n:
            raise RoombotsError("parameter layout: names, bounds and periodic differ in length")
        if len(set(self.names)) != n:
            raise RoombotsError(f"parameter layout: duplicate names in {self.names}")
        for name, lo, hi in zip(self.names, self.lower, self.upper, strict=True):
            if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
                raise RoombotsError(f"parameter layout: {name} has bad bounds [{lo}, {hi}]")

    @property
    def size(self) -> int:
        """Number of continuous parameters."""
        return len(self.names)

    def lower_array(self) -> FloatArray:
        """Lower bounds as an array."""
        return np.asarray(self.lower, dtype=float)

    def upper_array(self) -> FloatArray:
        """Upper bounds as an array."""
        return np.asarray(self.upper, dtype=float)

    def periodic_array(self) -> BoolArray:
        """Periodic flags as an array."""
        return np.asarray(self.periodic, dtype=bool)

    def bounds_of(self, name: str) -> tuple[float, float, bool]:
        """(lower, upper, periodic) of one parameter."""
        i = self.names.index(name)
        return self.lower[i], self.upper[i], self.periodic[i]


def union_layout(layouts: Sequence[ParameterLayout]) -> ParameterLayout:
    """Union of layouts (names in order of first appearance); same name, same bounds."""
    seen: dict[str, tuple[float, float, bool]] = {}
    for layout in layouts:
        for name in layout.names:
            spec = layout.bounds_of(name)
            if seen.setdefault(name, spec) != spec:
                raise RoombotsError(f"search space: parameter {name} changes bounds with modes")
    return ParameterLayout(
        names=tuple(seen),
        lower=tuple(s[0] for s in seen.values()),
        upper=tuple(s[1] for s in seen.values()),
        periodic=tuple(s[2] for s in seen.values()),
    )


class SearchSpace(abc.ABC):
    """Abstract mixed space: joints, allowed movement types per joint, a layout per combination.

    Implementations must give stable parameter names across combinations (the same name means
    the same quantity with the same bounds), so that values carry over when a particle changes
    combination.
    """

    @property
    @abc.abstractmethod
    def joints(self) -> tuple[str, ...]:
        """Names of the actuated joints, in a fixed order."""

    @property
    @abc.abstractmethod
    def allowed(self) -> tuple[tuple[str, ...], ...]:
        """For each joint, its allowed movement types (a non-empty subset of MOVEMENT_TYPES)."""

    @abc.abstractmethod
    def layout(self, modes: Modes) -> ParameterLayout:
        """Continuous parameters for one combination of types (one type per joint)."""

    def with_allowed(self, allowed: Sequence[Sequence[str]]) -> SearchSpace:
        """The same space with narrower allowed types (default: a delegating wrapper)."""
        return RestrictedSpace(self, allowed)

    def superset_layout(self) -> ParameterLayout:
        """Every parameter of any allowed combination (default: enumerate the combinations)."""
        if self.combination_count() > _ENUMERATION_LIMIT:
            raise RoombotsError(
                f"search space: {self.combination_count()} combinations are too many to "
                "enumerate; override superset_layout()"
            )
        return union_layout([self.layout(m) for m in itertools.product(*self.allowed)])

    def combination_count(self) -> int:
        """Number of allowed combinations of movement types."""
        return int(np.prod([len(a) for a in self.allowed], dtype=np.int64))

    def check_modes(self, modes: Modes) -> None:
        """Raise RoombotsError unless ``modes`` is an allowed combination."""
        if len(modes) != len(self.joints):
            raise RoombotsError(f"modes {modes}: expected one type per joint {self.joints}")
        for joint, mode, allowed in zip(self.joints, modes, self.allowed, strict=True):
            if mode not in allowed:
                raise RoombotsError(f"modes: joint {joint} cannot take type {mode!r}")

    def fingerprint(self) -> dict[str, object]:
        """JSON description used to check that a checkpoint belongs to this space."""
        sup = self.superset_layout()
        return {
            "joints": list(self.joints),
            "allowed": [list(a) for a in self.allowed],
            "names": list(sup.names),
            "lower": list(sup.lower),
            "upper": list(sup.upper),
            "periodic": list(sup.periodic),
        }


def check_allowed(joints: Sequence[str], allowed: Sequence[Sequence[str]]) -> None:
    """Raise RoombotsError unless every joint has a non-empty set of known types."""
    if len(allowed) != len(joints):
        raise RoombotsError("search space: allowed types must be given for every joint")
    for joint, types in zip(joints, allowed, strict=True):
        if not types:
            raise RoombotsError(f"search space: joint {joint} has no allowed movement type")
        for t in types:
            if t not in MOVEMENT_TYPES:
                raise RoombotsError(f"search space: joint {joint}: unknown movement type {t!r}")
        if len(set(types)) != len(types):
            raise RoombotsError(f"search space: joint {joint}: repeated movement types {types}")


class RestrictedSpace(SearchSpace):
    """A space whose allowed types are a subset of another space's; layouts are delegated."""

    def __init__(self, base: SearchSpace, allowed: Sequence[Sequence[str]]) -> None:
        check_allowed(base.joints, allowed)
        for joint, narrow, wide in zip(base.joints, allowed, base.allowed, strict=True):
            if not set(narrow) <= set(wide):
                raise RoombotsError(f"search space: joint {joint} cannot take types {narrow}")
        self._base = base
        self._allowed = tuple(tuple(t for t in MOVEMENT_TYPES if t in a) for a in allowed)

    @property
    def joints(self) -> tuple[str, ...]:
        return self._base.joints

    @property
    def allowed(self) -> tuple[tuple[str, ...], ...]:
        return self._allowed

    def layout(self, modes: Modes) -> ParameterLayout:
        self.check_modes(modes)
        return self._base.layout(modes)

    def with_allowed(self, allowed: Sequence[Sequence[str]]) -> SearchSpace:
        RestrictedSpace(self, allowed)  # checks that ``allowed`` narrows this space
        return RestrictedSpace(self._base, allowed)

    @cached_property
    def _superset(self) -> ParameterLayout:
        return super().superset_layout()

    def superset_layout(self) -> ParameterLayout:
        return self._superset
