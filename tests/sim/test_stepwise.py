"""Stepwise evaluation (CPG in the loop) against the batch engine, and its sensors."""

from __future__ import annotations

import numpy as np
import pytest

from roombots.cpg import ContactPhaseReset, NoFeedback
from roombots.robot.loader import load_robot
from roombots.sim.controller import slew_limit
from roombots.sim.engine import GaitEngine
from roombots.sim.random_gaits import random_gaits
from roombots.sim.settings import EvaluationSettings
from roombots.sim.stepwise import SensorLayout, evaluate_stepwise, quat_to_rpy, slew_step

SHORT = EvaluationSettings(duration_s=1.0, settle_s=0.2)


@pytest.fixture(scope="module")
def engine() -> GaitEngine:
    e = GaitEngine.build(load_robot("PER"), SHORT, threads=2)
    yield e
    e.close()


def test_slew_step_repeated_equals_slew_limit() -> None:
    rng = np.random.default_rng(0)
    targets = rng.uniform(-3, 3, size=(4, 50, 6))
    start = rng.uniform(-1, 1, size=6)
    max_step = rng.uniform(0.01, 0.2, size=6)
    current = np.broadcast_to(start, (4, 6)).astype(float)
    out = np.empty_like(targets)
    for k in range(targets.shape[1]):
        current = slew_step(targets[:, k], current, max_step)
        out[:, k] = current
    np.testing.assert_array_equal(out, slew_limit(targets, start, max_step))


def test_without_feedback_stepwise_equals_batch_rollout(engine: GaitEngine) -> None:
    gaits = random_gaits(engine.controller, 4, seed=3)
    # The stepwise loop integrates the CPG on the general path (CpgRunner); a rollout of the
    # controls of that same path must reproduce it bit for bit: same controls, same physics,
    # same records.
    general = engine.controller.controls(gaits, fast=False)
    batch = engine.analyse(*engine.simulate_controls(general))
    for fb in (None, NoFeedback()):
        step = evaluate_stepwise(engine, gaits, fb)
        for a, b in zip(batch, step, strict=True):
            assert a.status == b.status
            assert a.fitness == b.fitness
            assert a.distance_m == b.distance_m
    # The engine's own controls come from the fast CPG path: equal to round-off, and over this
    # short run the fitness too (longer runs amplify round-off through the contacts).
    fast = engine.controller.controls(gaits)
    np.testing.assert_allclose(fast, general, rtol=0, atol=1e-12)
    for a, b in zip(engine.evaluate(gaits), batch, strict=True):
        assert a.status == b.status
        assert a.fitness == pytest.approx(b.fitness, rel=1e-9, abs=1e-12)


def test_contact_phase_reset_is_wired_in(engine: GaitEngine) -> None:
    gaits = random_gaits(engine.controller, 3, seed=3)
    layout = SensorLayout.of(engine.robot)
    # every oscillator listens to a part that lies on the floor at the start (PER lies flat)
    feet = layout.part_index("A/outer0")
    fb = ContactPhaseReset(contact_of=(feet,) * len(engine.robot.description.actuated), sigma=20.0)
    plain = evaluate_stepwise(engine, gaits, None)
    reset = evaluate_stepwise(engine, gaits, fb)
    assert any(abs(a.distance_m - b.distance_m) > 1e-6 for a, b in zip(plain, reset, strict=True))
    # a reset listening to no part (-1) is exactly no feedback
    silent = ContactPhaseReset(contact_of=(-1,) * len(engine.robot.description.actuated), sigma=20.0)
    assert [r.fitness for r in evaluate_stepwise(engine, gaits, silent)] == [r.fitness for r in plain]


def test_sensors_of_the_robot_resting_in_its_initial_pose(engine: GaitEngine) -> None:
    import mujoco

    m = engine.robot.model
    d = mujoco.MjData(m)
    d.ctrl[:] = engine.robot.initial_ctrl()
    for _ in range(100):  # settle onto the floor (0.2 s)
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    s = SensorLayout.of(engine.robot).read([d])
    desc = engine.robot.description
    np.testing.assert_allclose(s.joint_angles[0], [desc.initial_angle(j) for j in desc.actuated], atol=1e-2)
    assert s.contacts is not None and s.contacts.shape == (1, 4 * len(desc.modules))
    assert 0 < s.contacts.sum() <= s.contacts.size and set(np.unique(s.contacts)) <= {0.0, 1.0}
    assert s.orientation is not None and s.orientation.shape == (1, 3)


def test_quat_to_rpy_of_known_rotations() -> None:
    a = 0.3
    np.testing.assert_allclose(quat_to_rpy(np.array([1.0, 0, 0, 0])), [0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(quat_to_rpy(np.array([np.cos(a / 2), np.sin(a / 2), 0, 0])), [a, 0, 0])
    np.testing.assert_allclose(quat_to_rpy(np.array([np.cos(a / 2), 0, np.sin(a / 2), 0])), [0, a, 0])
    np.testing.assert_allclose(quat_to_rpy(np.array([np.cos(a / 2), 0, 0, np.sin(a / 2)])), [0, 0, a])
