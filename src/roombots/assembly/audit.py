"""Kinematic audit of a trace's legs with the physics solids: no dynamics, no servo.

Every leg of every move is turned in steps of at most :data:`AUDIT_STEP_RAD` with the others
standing at their lattice states when the move starts (one still moving: at its move's start); MuJoCo's collision
detection (the hemisphere meshes of the physics model) gives the deepest penetration of the
moving metamodule into itself (non-adjacent parts: adjacent ones are excluded pairs) and into the
others. A leg deeper than 2 mm (ROOMBOTS.md) cannot be executed by rigid parts: the joint stalls
against the contact. This is how physics execution's self-collision failures are traced back to
the lattice plan (docs/assembly.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from roombots.assembly.execute import _pieces
from roombots.assembly.frames import LatticeState
from roombots.assembly.latch import body_pose
from roombots.assembly.plan import ExecutionPlan
from roombots.assembly.world import AssemblyModel, build_world
from roombots.robot.metamodule import METAMODULE_JOINTS
from roombots.robot.solid import PENETRATION_TOLERANCE_M

AUDIT_STEP_RAD = math.radians(1.0)


@dataclass(frozen=True, kw_only=True)
class LegFinding:
    """A leg whose sweep passes deeper than 2 mm into a robot part."""

    ident: int
    move: int
    line: int
    leg: int
    joint: str
    angle_deg: float
    self_depth_m: float
    """Deepest penetration into the moving metamodule itself (m)."""
    other_depth_m: float
    """Deepest penetration into another metamodule (m)."""
    geoms: tuple[str, str]

    def to_json(self) -> dict[str, object]:
        """JSON form."""
        return {"id": self.ident, "move": self.move, "trace_line": self.line, "leg": self.leg, "joint": self.joint,
                "angle_deg": self.angle_deg, "self_depth_m": self.self_depth_m, "other_depth_m": self.other_depth_m,
                "geoms": list(self.geoms)}


def audit_legs(plan: ExecutionPlan) -> list[LegFinding]:
    """Every leg deeper than 2 mm, in trace order."""
    am = build_world(plan.world, plan.kind, plan.count, plates=[])
    m, d = am.model, mujoco.MjData(am.model)
    moves = sorted((mv for ms in plan.moves for mv in ms), key=lambda mv: (mv.start_s, mv.line))
    out = []
    for mv in moves:
        i = mv.ident
        for j in range(plan.count):
            am.place(d, j, mv.start if j == i else _state_at(plan, j, mv.start_s))
        q = d.qpos[am.qpos_adr[i]].copy()
        mujoco.mj_kinematics(m, d)
        fixed = body_pose(d, am.body(i, "B/outer1"))
        for k, (p, angle) in enumerate(_pieces(mv)):
            worst = {True: 0.0, False: 0.0}  # self, other
            pair = ("", "")
            n = max(1, math.ceil(abs(angle) / AUDIT_STEP_RAD))
            for f in np.linspace(0.0, 1.0, n + 1)[1:]:
                qq = q.copy()
                qq[p] += f * angle
                d.qpos[am.qpos_adr[i]] = qq
                mujoco.mj_kinematics(m, d)
                if mv.start.foot_end == "B":  # the latched end stays put: move the free root
                    _keep(am, d, i, fixed)
                mujoco.mj_collision(m, d)
                geom = np.asarray(d.contact.geom[:d.ncon])
                dist = np.asarray(d.contact.dist[:d.ncon])
                o1, o2 = am.geom_owner[geom[:, 0]], am.geom_owner[geom[:, 1]]
                mine = ((o1 == i) & (o2 >= 0)) | ((o2 == i) & (o1 >= 0))
                for c in np.flatnonzero(mine):
                    depth, is_self = float(-dist[c]), bool(o1[c] == o2[c])
                    if depth > max(worst.values()):
                        pair = (m.geom(int(geom[c, 0])).name, m.geom(int(geom[c, 1])).name)
                    worst[is_self] = max(worst[is_self], depth)
            worst_self, worst_other = worst[True], worst[False]
            q[p] += angle
            if max(worst_self, worst_other) > PENETRATION_TOLERANCE_M:
                out.append(LegFinding(ident=i, move=mv.index, line=mv.line, leg=k, joint=METAMODULE_JOINTS[p],
                                      angle_deg=math.degrees(angle), self_depth_m=worst_self,
                                      other_depth_m=worst_other, geoms=pair))
    return out


def _keep(am: AssemblyModel, d: mujoco.MjData, i: int, fixed: np.ndarray) -> None:
    """Re-place metamodule ``i``'s free root so that its B/outer1 is back at pose ``fixed``."""
    root = body_pose(d, am.body(i, "A/outer0"))
    new = fixed @ np.linalg.inv(body_pose(d, am.body(i, "B/outer1"))) @ root
    adr = int(am.model.jnt_qposadr[am.model.body_jntadr[am.body(i, "A/outer0")]])
    d.qpos[adr:adr + 3] = new[:3, 3]
    mujoco.mju_mat2Quat(d.qpos[adr + 3:adr + 7], np.ascontiguousarray(new[:3, :3]).ravel())
    mujoco.mj_kinematics(am.model, d)


def _state_at(plan: ExecutionPlan, j: int, time_s: float) -> LatticeState:
    """Metamodule ``j``'s lattice state at a trace time (the start of a move still under way)."""
    state = plan.placed[j]
    for mv in plan.moves[j]:
        if mv.end_s <= time_s:
            state = mv.end
        elif mv.start_s <= time_s:
            state = mv.start
    return state
