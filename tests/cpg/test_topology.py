"""Neighbours in the joint tree: the path between them crosses no other actuated joint."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from roombots.cpg.topology import (
    cpg_topology,
    lag_inconsistency,
    lag_matrix,
    locked_phases,
    weight_matrix,
)
from roombots.errors import DescriptionError


def test_chain_skips_unactuated_joints() -> None:
    topo = cpg_topology(joints=["a", "b", "c", "d"],
                        adjacency=[("a", "b"), ("b", "c"), ("c", "d")], actuated=["a", "c", "d"])
    assert topo.oscillators == ("a", "c", "d")
    assert topo.edge_names() == (("a", "c"), ("c", "d"))
    assert topo.is_tree()


def test_an_actuated_joint_blocks_the_path() -> None:
    topo = cpg_topology(joints="abc", adjacency=[("a", "b"), ("b", "c")], actuated="abc")
    assert topo.edge_names() == (("a", "b"), ("b", "c"))


def test_unactuated_hub_couples_all_its_actuated_neighbours() -> None:
    topo = cpg_topology(joints=["h", "x", "y", "z"],
                        adjacency=[("h", "x"), ("h", "y"), ("h", "z")], actuated=["x", "y", "z"])
    assert topo.edge_names() == (("x", "y"), ("x", "z"), ("y", "z"))
    assert not topo.is_tree()


def test_disconnected_parts_and_metamodule_chain() -> None:
    joints = ["A.M0", "A.M1", "A.M2", "B.M0", "B.M1", "B.M2"]
    chain = list(zip(joints[:-1], joints[1:], strict=True))
    topo = cpg_topology(joints=joints, adjacency=chain, actuated=joints)
    assert topo.n_edges == 5 and topo.is_tree()  # Fig. 3b: nearest-neighbour chain
    split = cpg_topology(joints=joints, adjacency=chain[:2] + chain[3:], actuated=joints)
    assert ("A.M2", "B.M0") not in split.edge_names()


def test_unknown_joint_is_an_error() -> None:
    with pytest.raises(DescriptionError, match="unknown joint 'q'"):
        cpg_topology(joints="ab", adjacency=[("a", "q")], actuated="a")
    with pytest.raises(DescriptionError, match="actuated"):
        cpg_topology(joints="ab", adjacency=[("a", "b")], actuated="z")


def test_lag_and_weight_matrices() -> None:
    topo = cpg_topology(joints="abc", adjacency=[("a", "b"), ("b", "c")], actuated="abc")
    psi = lag_matrix(topo, np.array([[0.3, -1.2], [1.0, 2.0]]))
    assert psi.shape == (2, 3, 3)
    np.testing.assert_allclose(psi, -np.swapaxes(psi, -1, -2))
    assert psi[0, 0, 1] == 0.3 and psi[0, 2, 1] == 1.2 and psi[0, 0, 2] == 0.0
    w = weight_matrix(topo, np.array([2.0, 3.0]))
    np.testing.assert_allclose(w, w.T)
    assert w[1, 2] == 3.0 and w[0, 2] == 0.0
    phases = locked_phases(topo, np.array([0.3, -1.2]))
    np.testing.assert_allclose(phases, [0.0, 0.3, -0.9])


@st.composite
def joint_trees(draw: st.DrawFn) -> tuple[int, list[int], set[int]]:
    n = draw(st.integers(1, 12))
    parents = [draw(st.integers(0, k - 1)) for k in range(1, n)]  # parent of joint k
    actuated = set(draw(st.lists(st.integers(0, n - 1), unique=True)))
    return n, parents, actuated


def _tree_path(parents: list[int], u: int, v: int) -> list[int]:
    def up(k: int) -> list[int]:
        out = [k]
        while k:
            k = parents[k - 1]
            out.append(k)
        return out

    pu, pv = up(u), up(v)
    common = next(k for k in pu if k in pv)
    return pu[: pu.index(common) + 1] + pv[: pv.index(common)][::-1]


@settings(max_examples=150, deadline=None)
@given(joint_trees())
def test_random_trees_match_the_path_definition(tree: tuple[int, list[int], set[int]]) -> None:
    n, parents, actuated = tree
    names = [f"j{k}" for k in range(n)]
    adjacency = [(names[k], names[p]) for k, p in enumerate(parents, start=1)]
    topo = cpg_topology(joints=names, adjacency=adjacency, actuated=[names[k] for k in actuated])
    order = sorted(actuated)
    expected = set()
    for a_pos, u in enumerate(order):
        for v in order[a_pos + 1:]:
            interior = _tree_path(parents, u, v)[1:-1]
            if not actuated.intersection(interior):
                expected.add((a_pos, order.index(v)))
    assert set(topo.edges) == expected
    # Lags built from phase potentials are consistent on any graph, cycles included.
    potentials = np.arange(len(order)) * 0.7
    lags = np.array([potentials[j] - potentials[i] for i, j in topo.edges])
    assert np.all(lag_inconsistency(topo, lags) < 1e-9)


def test_lag_inconsistency_on_a_cycle() -> None:
    # An unactuated hub with three actuated joints gives a triangle: lags must sum to 0.
    topo = cpg_topology(joints=["h", "x", "y", "z"],
                        adjacency=[("h", "x"), ("h", "y"), ("h", "z")], actuated=["x", "y", "z"])
    consistent = np.array([0.5, 1.25, 0.75])  # (x,y), (x,z), (y,z): 0.5 + 0.75 = 1.25
    assert lag_inconsistency(topo, consistent) < 1e-12
    assert lag_inconsistency(topo, np.array([0.5, 1.25 + 2 * np.pi, 0.75])) < 1e-9
    assert lag_inconsistency(topo, np.array([0.5, 0.25, 0.75])) > 0.3
