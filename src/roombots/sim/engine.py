"""The batch evaluation engine: CPG targets for a whole batch in one vectorised pass, then
MuJoCo's multithreaded batch rollout (``mujoco.rollout``), in chunks that bound memory.

The simulated model is exactly the one ``roombots robot export`` writes (autoreset disabled, so
a diverging run shows up as NaN; collisions come from the compiled contact sensor).
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco
import numpy as np
from mujoco import rollout

from roombots.physics.model import RobotModel
from roombots.robot.description import RobotDescription
from roombots.sim.controller import GaitController
from roombots.sim.fitness import GaitResult, results
from roombots.sim.gait import Gait
from roombots.sim.settings import EvaluationSettings

STATE_SPEC = mujoco.mjtState.mjSTATE_FULLPHYSICS
CONTROL_BATCH = 256
"""Gaits whose servo targets are computed in one vectorised CPG pass."""


def default_threads() -> int:
    """MuJoCo threads: one per core."""
    return max(1, os.cpu_count() or 1)


@dataclass(kw_only=True)
class GaitEngine:
    """Evaluates batches of gaits of one robot; build once, call :meth:`evaluate` many times."""

    robot: RobotModel
    controller: GaitController
    threads: int = field(default_factory=default_threads)
    chunk: int = 32
    """Gaits simulated per rollout call (memory: chunk x steps x state size doubles)."""
    _pool: rollout.Rollout | None = field(default=None, repr=False)
    _datas: list[mujoco.MjData] = field(default_factory=list, repr=False)
    _initial: np.ndarray | None = field(default=None, repr=False)

    @classmethod
    def build(cls, description: RobotDescription, settings: EvaluationSettings | None = None, *,
              threads: int | None = None, chunk: int = 32) -> GaitEngine:
        """Compile the robot's model for these settings."""
        s = settings or EvaluationSettings()
        return cls(robot=RobotModel.build(description, s.physics()),
                   controller=GaitController.build(description, s),
                   threads=threads or default_threads(), chunk=chunk)

    @property
    def settings(self) -> EvaluationSettings:
        """The evaluation settings."""
        return self.controller.settings

    def initial_state(self) -> np.ndarray:
        """Full physics state at qpos0 (the robot's initial pose on the floor); a fresh copy."""
        if self._initial is None:
            m = self.robot.model
            d = mujoco.MjData(m)
            mujoco.mj_forward(m, d)
            state = np.empty(mujoco.mj_stateSize(m, STATE_SPEC))
            mujoco.mj_getState(m, d, state, STATE_SPEC)
            self._initial = state  # computed once: an MjData and mj_forward cost about 0.5 ms
        return self._initial.copy()

    def _rollout(self, controls: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        m = self.robot.model
        if self._pool is None:
            self._pool = rollout.Rollout(nthread=self.threads)
            self._datas = [mujoco.MjData(m) for _ in range(self.threads)]
        init = np.tile(self.initial_state(), (controls.shape[0], 1))
        state, sensordata = self._pool.rollout(m, self._datas, init, controls)
        return state, sensordata

    def simulate_controls(self, controls: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Raw rollout of given servo targets (batch, steps, n_joints): (state, sensordata)."""
        return self._rollout(np.ascontiguousarray(controls, dtype=float))

    def evaluate(self, gaits: Sequence[Gait]) -> list[GaitResult]:
        """Fitness of every gait, in order; never raises for an unstable simulation."""
        out: list[GaitResult] = []
        # The CPG pass costs per call, not per gait: one pass for up to CONTROL_BATCH gaits,
        # then the rollout in chunks that bound the recorded state's memory.
        for start in range(0, len(gaits), CONTROL_BATCH):
            t0 = time.perf_counter()
            controls = self.controller.controls(gaits[start:start + CONTROL_BATCH])
            share = (time.perf_counter() - t0) / max(len(controls), 1)
            for c in range(0, len(controls), self.chunk):
                t1 = time.perf_counter()
                state, sensordata = self._rollout(controls[c:c + self.chunk])
                seconds = time.perf_counter() - t1 + share * len(state)
                out.extend(self.analyse(state, sensordata, seconds=seconds))
        return out

    def analyse(self, state: np.ndarray, sensordata: np.ndarray, *, seconds: float = 0.0) -> list[GaitResult]:
        """Fitness and status from recorded rollout outputs."""
        m = self.robot.model
        qvel = state[:, :, 1 + m.nq:1 + m.nq + m.nv]
        com = sensordata[:, :, self.robot.com_sensor_slice()]
        contact = sensordata[:, :, self.robot.collision_sensor_slice()]
        return results(com=com, found=contact[..., 0], dist=contact[..., 1], qvel=qvel,
                       settings=self.settings, seconds=seconds)

    def close(self) -> None:
        """Stop the thread pool."""
        if self._pool is not None:
            self._pool.close()
            self._pool = None
