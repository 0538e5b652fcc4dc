"""Stepwise gait evaluation: a Python loop per physics step, for CPGs with sensory feedback.

Each step k (t_k = k dt) of each gait: ``mj_step1`` computes positions, contacts and sensors of
the state at t_k; the sensors s(t_k) are read (joint angles of the actuated joints, per-part
floor contacts, body orientation); the CPG advances from t_{k-1} to t_k with the sensors of
t_{k-1} held over the step (sample and hold, :class:`roombots.cpg.CpgRunner`; k = 0 uses the
initial outputs); the servo targets are slewed at the speed limit (:func:`slew_step`), written
to ``ctrl``, and ``mj_step2`` integrates. What is recorded after step k (state, ``sensordata``)
is what :mod:`mujoco.rollout` records, so with ``feedback=None`` the results equal a rollout of
the general-path targets ``GaitController.controls(gaits, fast=False)`` exactly
(:meth:`roombots.sim.engine.GaitEngine.evaluate` uses the fast path, equal to round-off).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from roombots.cpg import CpgRunner, Feedback, Sensors
from roombots.physics.model import RobotModel
from roombots.sim.engine import STATE_SPEC, GaitEngine
from roombots.sim.fitness import GaitResult
from roombots.sim.gait import Gait


def slew_step(target: np.ndarray, current: np.ndarray, max_step: np.ndarray) -> np.ndarray:
    """One step of the servo slew limit of :func:`roombots.sim.controller.slew_limit`.

    u_k = u_{k-1} + clip(theta_k - u_{k-1}, -omega_max dt, +omega_max dt)  (rad).
    """
    out: np.ndarray = current + np.clip(target - current, -max_step, max_step)
    return out


def quat_to_rpy(quat: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (rad, ZYX Tait-Bryan) of unit quaternions (..., 4) in MuJoCo's (w, x, y, z)."""
    w, x, y, z = np.moveaxis(np.asarray(quat, dtype=float), -1, 0)
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.stack([roll, pitch, yaw], axis=-1)


@dataclass(frozen=True, kw_only=True)
class SensorLayout:
    """Where the sensor vector of :class:`roombots.cpg.Sensors` comes from in a MuJoCo model."""

    joint_qpos: np.ndarray
    """``qpos`` address of each actuated joint (CPG oscillator order)."""
    part_geoms: np.ndarray
    """Geom id of each robot part (hemisphere), in body order; contact index k is part k."""
    parts: tuple[str, ...]
    """Part names ``<module>/<hemisphere>``, in the order of ``Sensors.contacts``."""
    floor_geom: int
    root_body: int

    @classmethod
    def of(cls, robot: RobotModel) -> SensorLayout:
        """The layout of a compiled robot model."""
        m = robot.model
        names = tuple(m.body(b).name for b in range(1, m.nbody))
        geoms = np.array([m.geom(n).id for n in names], dtype=np.int64)
        return cls(joint_qpos=np.array([robot.joint_qpos_index(j) for j in robot.description.actuated]),
                   part_geoms=geoms, parts=names, floor_geom=int(m.geom("floor").id), root_body=1)

    def part_index(self, part: str) -> int:
        """Index of a part (``<module>/<hemisphere>``) in ``Sensors.contacts``."""
        return self.parts.index(part)

    def floor_contacts(self, data: mujoco.MjData) -> np.ndarray:
        """1 for each part touching the floor (a contact in ``data.contact``), else 0 (n_parts,)."""
        out = np.zeros(len(self.parts))
        if data.ncon:
            g1, g2 = data.contact.geom1[:data.ncon], data.contact.geom2[:data.ncon]
            other = np.concatenate([g2[g1 == self.floor_geom], g1[g2 == self.floor_geom]])
            out[np.isin(self.part_geoms, other)] = 1.0
        return out

    def read(self, datas: Sequence[mujoco.MjData]) -> Sensors:
        """The sensors of a batch, from positions and contacts computed by ``mj_step1``/``mj_forward``."""
        return Sensors(joint_angles=np.stack([d.qpos[self.joint_qpos] for d in datas]),
                       contacts=np.stack([self.floor_contacts(d) for d in datas]),
                       orientation=quat_to_rpy(np.stack([d.xquat[self.root_body] for d in datas])))


def _warned(data: mujoco.MjData) -> bool:
    return any(w.number for w in data.warning)


def evaluate_stepwise(engine: GaitEngine, gaits: Sequence[Gait], feedback: Feedback | None) -> list[GaitResult]:
    """Fitness of every gait, simulated step by step with the CPG in the loop (sensors fed back).

    Like :mod:`mujoco.rollout`, a run that raises a MuJoCo warning (divergence) holds its last
    state for the remaining steps; the fitness then marks it unstable (non-finite) or not.
    """
    t0 = time.perf_counter()
    m, s, ctl = engine.robot.model, engine.settings, engine.controller
    layout = SensorLayout.of(engine.robot)
    batch, steps, dt = len(gaits), s.steps, s.timestep_s
    runner = CpgRunner(ctl.network(gaits), feedback=feedback)
    joints = ctl.description.joints
    columns = np.array([joints.index(j) for j in ctl.description.actuated], dtype=np.int64)
    initial = engine.robot.initial_ctrl()[:len(joints)]  # servo targets (the gearbox inputs stay 0)
    max_step = ctl.max_step()
    init_state = engine.initial_state()
    datas = [mujoco.MjData(m) for _ in range(batch)]
    for d in datas:
        mujoco.mj_setState(m, d, init_state, STATE_SPEC)
        d.qacc_warmstart[:] = 0.0
    nstate = init_state.size
    state = np.empty((batch, steps, nstate))
    sensordata = np.empty((batch, steps, m.nsensordata))
    current = np.broadcast_to(initial, (batch, len(joints))).copy()
    live = [True] * batch
    held: Sensors | None = None
    for k in range(steps):
        for b, d in enumerate(datas):
            if live[b] and _warned(d):
                live[b] = False
            if live[b]:
                mujoco.mj_step1(m, d)
        sensed = layout.read(datas)
        theta = runner.theta() if k == 0 else runner.step(dt, held)
        held = sensed
        target = np.broadcast_to(initial, current.shape).copy()
        target[:, columns] = theta
        current = slew_step(target, current, max_step)
        for b, d in enumerate(datas):
            if live[b]:
                d.ctrl[:len(joints)] = current[b]
                mujoco.mj_step2(m, d)
            mujoco.mj_getState(m, d, state[b, k], STATE_SPEC)
            sensordata[b, k] = d.sensordata
    return engine.analyse(state, sensordata, seconds=time.perf_counter() - t0)
