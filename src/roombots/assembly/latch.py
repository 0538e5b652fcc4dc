"""The active connection mechanism (ACM) as a weld equality switched with ``eq_active``.

A latch closes only when the active connector's face lies on the target plate or socket within
:data:`POSITION_TOLERANCE_M` (distance of the two face centres) and :data:`ANGLE_TOLERANCE_RAD`
(rotation between the end's frame and the nearest of the four frames the 4-fold connector admits
at that site). It then welds the end to the target at the exact lattice pose of that frame (the
fingers pull the faces together). Closing takes ``LATCH_TIME_S`` and opening ``UNLATCH_TIME_S``
(0.5 s each: the figure the lattice simulation uses, docs/reconfig.md). Tolerances and timing:
docs/assembly.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from roombots.assembly.frames import FACE_CENTRE_CELLS, pose_m
from roombots.assembly.world import WORLD, AssemblyModel
from roombots.lattice.cells import CELL_EDGE_M
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.motion import LATCH_TIME_S, UNLATCH_TIME_S

POSITION_TOLERANCE_M = 0.005
"""Largest distance (m) between the connector's face centre and the target's for a latch to close."""
ANGLE_TOLERANCE_RAD = math.radians(5.0)
"""Largest rotation (rad) between the end and the nearest admissible latched frame."""
__all__ = ["ANGLE_TOLERANCE_RAD", "LATCH_TIME_S", "POSITION_TOLERANCE_M", "UNLATCH_TIME_S", "Alignment",
           "align", "body_pose", "close", "open_latch"]


@dataclass(frozen=True, kw_only=True)
class Alignment:
    """How far an end is from latching into its target."""

    position_error_m: float
    """Distance between the face centres (m)."""
    angle_error_rad: float
    """Rotation to the nearest of the four latched frames (rad)."""
    relpose: np.ndarray
    """Pose (4x4, m) of the end body in the target body's frame when latched in that frame."""

    @property
    def ok(self) -> bool:
        """Both within the documented tolerances."""
        return self.position_error_m <= POSITION_TOLERANCE_M and self.angle_error_rad <= ANGLE_TOLERANCE_RAD

    def to_json(self) -> dict[str, float]:
        """JSON form (m, deg at the edge)."""
        return {"position_error_m": self.position_error_m, "angle_error_deg": math.degrees(self.angle_error_rad)}


def body_pose(data: mujoco.MjData, body: int) -> np.ndarray:
    """World pose (4x4, m) of a body (the world body is the identity)."""
    t = np.eye(4)
    t[:3, :3] = data.xmat[body].reshape(3, 3)
    t[:3, 3] = data.xpos[body]
    return t


def _face_turn(conn: str, k: int) -> np.ndarray:
    """Turn of the end frame by k quarter turns about its connector's normal (the x axis) through
    the face centre: the four frames of the 4-fold ACM."""
    c, s = round(math.cos(k * math.pi / 2)), round(math.sin(k * math.pi / 2))
    turn = np.eye(4)
    turn[1:3, 1:3] = [[c, -s], [s, c]]
    centre = np.eye(4)
    centre[:3, 3] = CELL_EDGE_M * np.array(FACE_CENTRE_CELLS[conn])
    return centre @ turn @ np.linalg.inv(centre)


def _angle(r: np.ndarray) -> float:
    """Rotation angle of a rotation matrix (rad)."""
    return math.acos(max(-1.0, min(1.0, (float(np.trace(r)) - 1.0) / 2.0)))


def align(am: AssemblyModel, data: mujoco.MjData, i: int, conn: str, target: str,
          end_lattice: LatticeTransform, target_lattice: LatticeTransform | None) -> Alignment:
    """Alignment of metamodule ``i``'s connector ``conn`` with ``target`` (``world`` or a body
    ``m<j>:<hemisphere>`` at lattice pose ``target_lattice``), the end's lattice pose being
    ``end_lattice`` (the hemisphere's module frame, cells)."""
    from roombots.assembly.frames import END_BODY

    end = body_pose(data, am.body(i, END_BODY[conn]))
    tgt_now = np.eye(4) if target == WORLD else body_pose(data, am.body_ids[target])
    tgt_lat = np.eye(4) if target_lattice is None else pose_m(target_lattice)
    rel = np.linalg.inv(tgt_lat) @ pose_m(end_lattice)
    centre = np.append(CELL_EDGE_M * np.array(FACE_CENTRE_CELLS[conn]), 1.0)
    best: Alignment | None = None
    for k in range(4):
        rel_k = rel @ _face_turn(conn, k)
        want = tgt_now @ rel_k
        a = Alignment(position_error_m=float(np.linalg.norm((want @ centre - end @ centre)[:3])),
                      angle_error_rad=_angle(want[:3, :3].T @ end[:3, :3]), relpose=rel_k)
        if best is None or a.angle_error_rad < best.angle_error_rad:
            best = a
    assert best is not None
    return best


def close(am: AssemblyModel, data: mujoco.MjData, eq: int, alignment: Alignment) -> None:
    """Switch a latch on at the aligned lattice pose (MuJoCo weld ``relpose``: body2 in body1)."""
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(alignment.relpose[:3, :3]).ravel())
    am.model.eq_data[eq, 3:6] = alignment.relpose[:3, 3]
    am.model.eq_data[eq, 6:10] = quat
    data.eq_active[eq] = 1


def open_latch(data: mujoco.MjData, eq: int) -> None:
    """Switch a latch off."""
    data.eq_active[eq] = 0
