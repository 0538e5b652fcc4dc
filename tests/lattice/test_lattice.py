"""The lattice layer against group theory: 24 rotations, exact compositions, transforms."""

import itertools

import numpy as np

from roombots.lattice import ROTATIONS, LatticeTransform, quarter_turn, third_turn_diagonal
from roombots.lattice import rotations as rot
from roombots.lattice.faces import FACE_NORMALS, face_tangent


def test_twenty_four_distinct_proper_rotations():
    assert len(set(ROTATIONS)) == 24
    for r in ROTATIONS:
        m = rot.as_array(r)
        assert round(np.linalg.det(m)) == 1
        assert np.array_equal(m @ m.T, np.eye(3, dtype=int))


def test_closed_under_composition_and_inverse():
    group = set(ROTATIONS)
    for a, b in itertools.product(ROTATIONS, repeat=2):
        assert rot.compose(a, b) in group
    for a in ROTATIONS:
        assert rot.compose(a, rot.inverse(a)) == rot.IDENTITY


def test_quarter_turn_is_right_handed_and_of_order_four():
    assert rot.apply(quarter_turn((1, 0, 0), 1), (0, 1, 0)) == (0, 0, 1)
    assert rot.apply(quarter_turn((0, 0, 1), 1), (1, 0, 0)) == (0, 1, 0)
    for axis in FACE_NORMALS.values():
        assert quarter_turn(axis, 4) == rot.IDENTITY
        assert quarter_turn(axis, 1) != rot.IDENTITY


def test_third_turn_about_diagonal_matches_rodrigues():
    axis = np.ones(3) / np.sqrt(3)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    angle = 2 * np.pi / 3
    expected = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
    assert np.allclose(rot.as_array(third_turn_diagonal(1)), expected)
    assert third_turn_diagonal(3) == rot.IDENTITY
    assert third_turn_diagonal(-1) == third_turn_diagonal(2)


def test_transform_composition_and_inverse():
    a = LatticeTransform(quarter_turn((0, 1, 0), 1), (1, 2, 3))
    b = LatticeTransform.about_point(third_turn_diagonal(1), (1, 0, 0))
    p = (4, -1, 2)
    assert (a @ b).point(p) == a.point(b.point(p))
    assert (a.inverse() @ a).point(p) == p
    assert b.point((1, 0, 0)) == (1, 0, 0)  # the pivot stays


def test_reference_tangents_are_perpendicular_to_their_faces():
    for name, n in FACE_NORMALS.items():
        assert np.dot(n, face_tangent(name)) == 0
