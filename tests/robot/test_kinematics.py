"""Module and metamodule kinematics against the conventions of ROOMBOTS.md."""

import numpy as np
import pytest

from roombots.lattice import LatticeTransform, rotations
from roombots.robot.kinematics import module_lattice_poses, module_poses, steps_to_angles
from roombots.robot.metamodule import (
    LatticeConfiguration,
    MetamoduleType,
    all_configurations,
    cells,
    continuous_poses,
    head_frame,
    lattice_poses,
)
from roombots.robot.module import CUBE_CENTRE, JOINTS, SOCKET_FACES
from roombots.robot.shapes import Shape, classify, shape_counts

CONFIGS = list(all_configurations())
MIRROR = np.array([[1, 0, 0], [0, 0, 1], [0, 1, 0]])  # the plane y = z


def test_ten_sockets_and_home_axes():
    assert sum(len(f) for f in SOCKET_FACES.values()) == 10
    assert [j.axis for j in JOINTS] == [(1, 1, 1), (1, 0, 0), (1, 1, 1)]


def test_cube_b_depends_on_m0_alone():
    for k0 in (-1, 0, 1):
        cells_b = {module_lattice_poses((k0, k1, k2))["outer1"].point(CUBE_CENTRE["B"])
                   for k1 in range(4) for k2 in (-1, 0, 1)}
        assert len(cells_b) == 1


def test_positive_angle_is_right_handed_on_the_distal_part():
    # +120 deg about (1,1,1) takes x to y: cube B moves from (1,0,0) to (0,1,0)
    assert module_lattice_poses((1, 0, 0))["outer1"].point((1, 0, 0)) == (0, 1, 0)
    # +90 deg about +x takes the +y face of cube B to +z
    assert module_lattice_poses((0, 1, 0))["outer1"].vector((0, 1, 0)) == (0, 0, 1)


def test_continuous_equals_exact_lattice_fk_for_every_module_configuration():
    for k0 in (-1, 0, 1):
        for k1 in range(4):
            for k2 in (-1, 0, 1):
                exact = module_lattice_poses((k0, k1, k2))
                cont = module_poses(steps_to_angles((k0, k1, k2)))
                for h in exact:
                    assert np.allclose(exact[h].matrix(), cont[h], atol=1e-12)


def test_configuration_count_is_1296():
    assert len(CONFIGS) == 3 * 4 * 3 * 3 * 4 * 3 == 1296
    assert len(set(CONFIGS)) == 1296


@pytest.mark.parametrize("kind", list(MetamoduleType))
def test_cells_form_a_path_of_adjacent_distinct_cells(kind):
    for c in CONFIGS:
        path = cells(kind, c)
        assert len(set(path)) == 4
        for a, b in zip(path, path[1:], strict=False):
            assert sum(abs(x - y) for x, y in zip(a, b, strict=True)) == 1
        cont = continuous_poses(kind, c.angles)
        exact = lattice_poses(kind, c)
        assert np.allclose(cont["B/outer1"], exact["B/outer1"].matrix(), atol=1e-9)


@pytest.mark.parametrize("kind", list(MetamoduleType))
def test_head_foot_reversal_gives_the_same_posture(kind):
    for c in CONFIGS:
        fwd = lattice_poses(kind, c)
        rev = lattice_poses(kind, c.reversed(), head_frame(kind, c))
        assert cells(kind, c.reversed(), head_frame(kind, c)) == tuple(reversed(cells(kind, c)))
        # every hemisphere maps to its mirror partner with the end-swapping symmetry
        from roombots.robot.module import END_SWAP

        pairs = {"A/outer0": "B/outer1", "A/inner0": "B/inner1", "A/inner1": "B/inner0",
                 "A/outer1": "B/outer0"}
        for a, b in pairs.items():
            assert rev[a] == fwd[b] @ END_SWAP
            assert rev[b] == fwd[a] @ END_SWAP


def test_srs_mirrored_in_plane_y_eq_z_is_srz_at_negated_angles():
    for c in CONFIGS:
        neg = LatticeConfiguration(tuple(-k for k in c.steps))
        srs = lattice_poses(MetamoduleType.SRS, c)
        srz = lattice_poses(MetamoduleType.SRZ, neg)
        for name in srs:
            mirrored = MIRROR @ rotations.as_array(srs[name].rotation) @ MIRROR
            assert np.array_equal(mirrored, rotations.as_array(srz[name].rotation))
            assert tuple(MIRROR @ np.array(srs[name].translation)) == srz[name].translation


def test_home_pose_is_a_straight_line_for_all_types():
    home = LatticeConfiguration((0, 0, 0, 0, 0, 0))
    for kind in MetamoduleType:
        assert cells(kind, home) == ((0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0))


def test_shape_classification_on_hand_made_paths():
    assert classify([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)]) is Shape.I
    assert classify([(0, 0, 0), (1, 0, 0), (1, 1, 0), (1, 2, 0)]) is Shape.L
    assert classify([(0, 0, 0), (1, 0, 0), (1, 1, 0), (2, 1, 0)]) is Shape.S
    assert classify([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]) is Shape.U
    assert classify([(0, 0, 0), (1, 0, 0), (1, 1, 0), (1, 1, 1)]) is Shape.S3D


def test_shape_counts_sum_to_1296_and_par_per_limits():
    for kind in MetamoduleType:
        counts = shape_counts(kind)
        assert sum(counts.values()) == 1296
        assert counts["I"] > 0 and counts["L"] > 0 and counts["3D-S"] > 0
    assert shape_counts(MetamoduleType.PAR)["U"] == 0
    assert shape_counts(MetamoduleType.PER)["S"] == 0
    # SRS and SRZ are mirror images: same counts
    assert shape_counts(MetamoduleType.SRS) == shape_counts(MetamoduleType.SRZ)


def test_foot_transform_moves_the_whole_metamodule():
    foot = LatticeTransform(rotations.quarter_turn((0, 0, 1), 1), (5, 5, 0))
    c = CONFIGS[500]
    moved = cells(MetamoduleType.PER, c, foot)
    assert moved == tuple(foot.point(p) for p in cells(MetamoduleType.PER, c))
