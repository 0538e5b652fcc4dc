"""Search spaces: layouts of the CPG gait space, restriction to the paper's modes, fixed types."""

from __future__ import annotations

import itertools
import math

import pytest

from roombots.errors import RoombotsError
from roombots.optimize import (
    MOVEMENT_TYPES,
    OPTIMISATION_MODES,
    GaitSearchSpace,
    ParameterLayout,
    restrict_space,
)
from roombots.optimize.core.space import RestrictedSpace, SearchSpace

from .problems import chain_space


def test_gait_layout_of_one_combination() -> None:
    space = chain_space(3)
    lay = space.layout(("oscillation", "rotation", "locked"))
    assert lay.names == ("R:j0", "X:j0", "X:j2", "psi:j0|j1", "psi:j1|j2")
    assert lay.bounds_of("R:j0") == (0.0, math.pi / 2, False)
    for name in ("X:j0", "X:j2", "psi:j0|j1", "psi:j1|j2"):
        assert lay.bounds_of(name) == (-math.pi, math.pi, True)


def test_psi_always_present_and_names_stable() -> None:
    space = chain_space(4)
    sup = space.superset_layout()
    for modes in itertools.product(MOVEMENT_TYPES, repeat=4):
        lay = space.layout(modes)
        assert {"psi:j0|j1", "psi:j1|j2", "psi:j2|j3"} <= set(lay.names)
        assert set(lay.names) <= set(sup.names)
        for name in lay.names:
            assert lay.bounds_of(name) == sup.bounds_of(name)
        n_osc = modes.count("oscillation")
        n_lock = modes.count("locked")
        assert lay.size == 2 * n_osc + n_lock + 3
    assert space.combination_count() == 81


def test_r_max_option() -> None:
    space = GaitSearchSpace.build(["a"], [], r_max=1.0)
    assert space.layout(("oscillation",)).bounds_of("R:a") == (0.0, 1.0, False)
    with pytest.raises(RoombotsError):
        GaitSearchSpace.build(["a"], [], r_max=4.0)


def test_bad_spaces_raise() -> None:
    with pytest.raises(RoombotsError):
        GaitSearchSpace.build(["a", "a"], [])
    with pytest.raises(RoombotsError):
        GaitSearchSpace.build(["a", "b"], [("a", "c")])
    with pytest.raises(RoombotsError):
        GaitSearchSpace.build(["a", "b"], [("a", "b"), ("b", "a")])
    with pytest.raises(RoombotsError):
        chain_space(2).layout(("oscillation",))


@pytest.mark.parametrize("mode", list(OPTIMISATION_MODES))
def test_modes_restrict_allowed_types(mode: str) -> None:
    space = restrict_space(chain_space(3), mode)
    assert all(a == OPTIMISATION_MODES[mode] for a in space.allowed)
    sup = space.superset_layout()
    if mode == "rotation":
        assert sup.names == ("psi:j0|j1", "psi:j1|j2")
    if mode == "hybrid-rotation":
        assert not any(n.startswith("R:") for n in sup.names)
        assert sum(n.startswith("X:") for n in sup.names) == 3


def test_fixed_types() -> None:
    space = restrict_space(chain_space(3), "hybrid", {"j1": "locked"})
    assert space.allowed == (MOVEMENT_TYPES, ("locked",), MOVEMENT_TYPES)
    with pytest.raises(RoombotsError):
        restrict_space(chain_space(3), "rotation", {"j1": "locked"})
    with pytest.raises(RoombotsError):
        restrict_space(chain_space(3), "hybrid", {"nope": "locked"})
    with pytest.raises(RoombotsError):
        restrict_space(chain_space(3), "walking")


class _Generic(SearchSpace):
    """A space relying on the default (enumerating) superset and restriction."""

    @property
    def joints(self) -> tuple[str, ...]:
        return ("a", "b")

    @property
    def allowed(self) -> tuple[tuple[str, ...], ...]:
        return (MOVEMENT_TYPES, MOVEMENT_TYPES)

    def layout(self, modes: tuple[str, ...]) -> ParameterLayout:
        names = tuple(f"p:{j}" for j, m in zip(self.joints, modes, strict=True) if m != "rotation")
        return ParameterLayout(names=names, lower=(0.0,) * len(names),
                               upper=(1.0,) * len(names), periodic=(False,) * len(names))


def test_generic_space_defaults() -> None:
    space = _Generic()
    assert space.superset_layout().names == ("p:a", "p:b")
    narrow = restrict_space(space, "hybrid-rotation", {"a": "rotation"})
    assert isinstance(narrow, RestrictedSpace)
    assert narrow.allowed == (("rotation",), ("rotation", "locked"))
    assert narrow.superset_layout().names == ("p:b",)
    with pytest.raises(RoombotsError):
        narrow.layout(("oscillation", "locked"))
