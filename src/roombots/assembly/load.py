"""The finished piece under a seat load (issue 14, point 7; docs/assembly.md "The piece holds").

The load (``--load N``, e.g. 700 N: a sitting adult) is spread equally over the seat cells, each
share a vertical force at the centre of the cell's top face, applied to the hemisphere that owns
that face (``xfrc_applied``: the force at the body's centre of mass plus the moment of its
offset). It is ramped up over ``LOAD_RAMP_S`` and then held. Measured: the deflection (cube
centres against their positions when the load started), the largest latch load (force and
moment of the weld equalities) and the largest servo torques against the joints' limits.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from roombots.assembly.control import JOINT_TORQUE_LIMIT, OUTER
from roombots.assembly.frames import LatticeState, point_m
from roombots.assembly.report import LoadRecord
from roombots.assembly.world import AssemblyModel
from roombots.lattice.cells import CELL_EDGE_M, Cell
from roombots.robot.metamodule import METAMODULE_JOINTS

if TYPE_CHECKING:
    from roombots.assembly.execute import Executor

LIMIT_SHARE = 0.98
"""A servo at this share of its limit or more is reported at the limit."""

LOAD_RAMP_S = 0.5
"""The load grows linearly from 0 to its full value over this time (s)."""
UP = (0, 0, 1)


def seat_cells(cells: Iterable[Cell]) -> tuple[Cell, ...]:
    """The seat of a piece: of its cells with no cell above them (the top surface), those of the
    layer that has the most of them (ties: the higher layer); sorted."""
    occupied = set(cells)
    top = [c for c in occupied if (c[0], c[1], c[2] + 1) not in occupied]
    if not top:
        return ()
    counts: dict[int, int] = {}
    for c in top:
        counts[c[2]] = counts.get(c[2], 0) + 1
    z = max(counts, key=lambda k: (counts[k], k))
    return tuple(sorted(c for c in top if c[2] == z))


@dataclass(frozen=True, kw_only=True)
class LoadPoint:
    """One share of the load."""

    body: int
    """Hemisphere body that owns the cell's top face."""
    local_m: np.ndarray
    """Point of application in the body's frame (m): the top face's centre."""
    force_n: float
    """Downward force at full load (N)."""


def load_points(am: AssemblyModel, data: mujoco.MjData, states: Sequence[LatticeState], cells: Sequence[Cell],
                total_n: float) -> list[LoadPoint]:
    """The shares of ``total_n`` on ``cells`` (equal), on the hemispheres whose socket faces up there."""
    points = []
    for cell in cells:
        owner = next(((i, h) for i, s in enumerate(states) if (h := s.socket_owner(cell, UP)) is not None), None)
        if owner is None:
            raise ValueError(f"seat cell {cell}: no metamodule's top face there")
        body = am.body(*owner)
        world = point_m(cell) + np.array([0.0, 0.0, CELL_EDGE_M / 2])
        local = data.xmat[body].reshape(3, 3).T @ (world - data.xpos[body])
        points.append(LoadPoint(body=body, local_m=local, force_n=total_n / len(cells)))
    return points


def apply_load(data: mujoco.MjData, points: Sequence[LoadPoint], share: float) -> None:
    """Write the loads (``share`` of full, 0..1) into ``xfrc_applied``: F = (0, 0, -share f) at the
    point p, i.e. F and the moment (p - c) x F at the body's centre of mass c."""
    for p in points:
        data.xfrc_applied[p.body] = 0.0
    for p in points:
        world = data.xpos[p.body] + data.xmat[p.body].reshape(3, 3) @ p.local_m
        force = np.array([0.0, 0.0, -share * p.force_n])
        data.xfrc_applied[p.body, :3] += force
        data.xfrc_applied[p.body, 3:] += np.cross(world - data.xipos[p.body], force)


def latch_load(data: mujoco.MjData, eq: int) -> tuple[float, float]:
    """(force N, moment Nm) a closed weld transmits: the norm of its three translational
    constraint forces, and half the norm of its three rotational ones (MuJoCo's weld rotation rows
    carry the Jacobian 0.5 J_rot, so the moment they exert is 0.5 f_rot)."""
    rows = np.flatnonzero((data.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY) & (data.efc_id == eq))
    if rows.size < 6:
        return 0.0, 0.0
    f = data.efc_force[rows]
    return float(np.linalg.norm(f[:3])), float(0.5 * np.linalg.norm(f[3:6]))


def hold_load(ex: Executor, total_n: float, duration_s: float) -> LoadRecord:
    """Ramp ``total_n`` up on the seat cells of the finished piece and hold it ``duration_s``:
    deflection, latch loads and servo torques under it (the run's own peaks are not touched)."""
    finals = ex.plan.final_states()
    cells = seat_cells(c for s in finals for c in s.cube_cells())
    points = load_points(ex.am, ex.data, finals, cells, total_n)
    sites = ex.am.cube_sites.ravel()
    start = ex.data.site_xpos[sites].copy()
    ex.peak[:] = 0.0
    t0, worst, force, moment = ex.time_s, 0.0, 0.0, 0.0
    eqs = [eq for held in ex.latched for eq, _ in held.values()]
    while ex.time_s < t0 + LOAD_RAMP_S + duration_s:
        apply_load(ex.data, points, min(1.0, (ex.time_s - t0) / LOAD_RAMP_S))
        ex._step()
        worst = max(worst, float(np.linalg.norm(ex.data.site_xpos[sites] - start, axis=1).max()))
        for eq in eqs:
            f, mo = latch_load(ex.data, eq)
            force, moment = max(force, f), max(moment, mo)
    apply_load(ex.data, points, 0.0)
    hot = np.nonzero(ex.peak >= LIMIT_SHARE * JOINT_TORQUE_LIMIT)
    return LoadRecord(total_n=total_n, seat_cells=list(cells), duration_s=duration_s, max_deflection_m=worst,
                      final_deflection_m=float(np.linalg.norm(ex.data.site_xpos[sites] - start, axis=1).max()),
                      max_latch_force_n=force, max_latch_moment_nm=moment,
                      max_torque_nm={"outer": float(ex.peak[:, OUTER].max()),
                                     "centre": float(ex.peak[:, ~OUTER].max())},
                      joints_at_limit=[f"m{i}:{METAMODULE_JOINTS[k]}" for i, k in zip(*hot, strict=True)],
                      torque_limit_nm={"outer": float(JOINT_TORQUE_LIMIT[OUTER].max()),
                                       "centre": float(JOINT_TORQUE_LIMIT[~OUTER].max())})
