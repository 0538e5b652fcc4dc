"""Forward kinematics of one module: exact on the lattice, continuous for any angles.

Joint sign (ROOMBOTS.md): a positive angle turns the distal part right-handed about the axis
as written; axes move with the parts proximal to them. So with the module's base (outer0)
frame ``B``, each hemisphere frame is

    T(outer0) = B
    T(inner0) = T(outer0) J0(q0)
    T(inner1) = T(inner0) J1(q1)
    T(outer1) = T(inner1) J2(q2)

with ``Jk(q)`` the rotation by ``q`` about joint k's home-pose axis (through its pivot). At home
every hemisphere frame equals the module frame. Continuous poses are 4x4 homogeneous matrices
whose translation is in cells (multiply by ``CELL_EDGE_M`` for metres).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from roombots.lattice.transform import LatticeTransform
from roombots.robot.module import HEMISPHERES, JOINTS, JointSpec


def axis_angle_matrix(axis: Sequence[float], angle: float) -> np.ndarray:
    """3x3 rotation by ``angle`` (rad) right-handed about unit ``axis`` (Rodrigues' formula).

    R = I + sin(q) K + (1 - cos(q)) K^2, with K the cross-product matrix of the axis.
    """
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


def joint_matrix(joint: JointSpec, angle: float) -> np.ndarray:
    """4x4 transform turning the distal side of ``joint`` by ``angle`` about its home axis."""
    r = axis_angle_matrix(joint.unit_axis, angle)
    p = np.asarray(joint.pivot, dtype=float)
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = p - r @ p
    return m


def module_poses(angles: Sequence[float], base: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Continuous FK: hemisphere name -> 4x4 pose, for joint angles (q0, q1, q2) in radians."""
    current = np.eye(4) if base is None else np.asarray(base, dtype=float)
    poses = {HEMISPHERES[0]: current}
    for joint, angle in zip(JOINTS, angles, strict=True):
        current = current @ joint_matrix(joint, float(angle))
        poses[joint.distal] = current
    return poses


def module_lattice_poses(
    steps: Sequence[int], base: LatticeTransform | None = None
) -> dict[str, LatticeTransform]:
    """Exact lattice FK: hemisphere name -> transform, for integer joint steps (k0, k1, k2).

    A step is 120 deg on M0/M2 and 90 deg on M1.
    """
    current = LatticeTransform() if base is None else base
    poses = {HEMISPHERES[0]: current}
    for joint, k in zip(JOINTS, steps, strict=True):
        current = current @ joint.step_transform(int(k))
        poses[joint.distal] = current
    return poses


def chain_to(hemisphere: str, angles: Sequence[float]) -> np.ndarray:
    """Pose of ``hemisphere`` relative to the module base (outer0) at the given angles."""
    return module_poses(angles)[hemisphere]


def steps_to_angles(steps: Sequence[int]) -> tuple[float, float, float]:
    """Lattice steps -> joint angles in radians."""
    return tuple(float(k) * j.step_rad for j, k in zip(JOINTS, steps, strict=True))  # type: ignore[return-value]
