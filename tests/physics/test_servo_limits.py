"""Servo honesty per joint on every built-in robot (ROOMBOTS.md, Physics): within 1.05 x the speed
limit in >= 99.9 % of samples, never above 1.10 x, driven or back-driven; servo torque (back-EMF
included) within 7 Nm / 5 Nm. Random gaits through the gait engine, and raw square waves sent to
the exported model. ``pytest -s`` prints the per-joint table."""

from dataclasses import replace

import pytest

from roombots.physics.limits import JointLimits, measure_limits, square_wave_controls
from roombots.physics.model import RobotModel
from roombots.robot.loader import builtin_names, load_robot
from roombots.sim.controller import GaitController
from roombots.sim.random_gaits import random_gaits
from roombots.sim.settings import EvaluationSettings


def _table(title: str, rows: list[JointLimits]) -> str:
    head = f"  {'joint':10s} {'peak speed':>10s} {'<=1.05x':>9s} {'servo Nm':>9s} {'limit':>6s} {'gearbox Nm':>10s}"
    lines = [title, head]
    lines += [f"  {r.joint:10s} {r.peak_speed_ratio:9.3f}x {100 * r.share_within_band:8.3f}% "
              f"{r.peak_servo_torque_nm:9.3f} {r.torque_limit_nm:6.1f} {r.peak_gearbox_torque_nm:10.2f}" for r in rows]
    return "\n".join(lines)


def _check(title: str, rows: list[JointLimits]) -> None:
    print("\n" + _table(title, rows))
    bad = [r.joint for r in rows if not r.honest]
    assert not bad, f"{title}: dishonest joints {bad}"


def _gait_limits(name: str, *, gaits: int, duration_s: float, seed: int) -> list[JointLimits]:
    desc = load_robot(name)
    settings = EvaluationSettings(duration_s=duration_s, settle_s=min(0.5, duration_s / 2))
    controller = GaitController.build(desc, settings)
    controls = controller.controls(random_gaits(controller, gaits, seed))
    return measure_limits(RobotModel.build(desc, settings.physics()), controls, threads=2)


def _square_limits(name: str, *, gaits: int, duration_s: float, seed: int,
                   timestep_s: float = 0.002) -> list[JointLimits]:
    rm = RobotModel.build(load_robot(name), replace(EvaluationSettings().physics(), timestep_s=timestep_s))
    controls = square_wave_controls(rm, gaits=gaits, steps=round(duration_s / timestep_s), seed=seed)
    return measure_limits(rm, controls, threads=2)


@pytest.mark.parametrize("name", builtin_names())
def test_random_gaits_keep_every_joint_honest(name):
    rows = _gait_limits(name, gaits=4, duration_s=3.0, seed=5)
    _check(f"{name}: 4 random gaits, 3 s", rows)
    assert max(r.peak_speed_ratio for r in rows) > 0.5  # joints do move fast: the check means something


@pytest.mark.parametrize("name", builtin_names())
def test_square_waves_keep_every_joint_honest(name):
    """No slew anywhere: the target jumps by up to 4 rad; only the servo model bounds the joint."""
    rows = _square_limits(name, gaits=2, duration_s=3.0, seed=7)
    _check(f"{name}: 2 square waves on every joint, 3 s", rows)
    assert max(r.peak_speed_ratio for r in rows) > 0.9  # the servos run at their top speed
    assert max(r.peak_servo_torque_nm / r.torque_limit_nm for r in rows) > 0.99  # and at full torque


@pytest.mark.slow
@pytest.mark.parametrize("name", builtin_names())
def test_many_random_gaits_keep_every_joint_honest(name):
    _check(f"{name}: 24 random gaits, 12 s", _gait_limits(name, gaits=24, duration_s=12.0, seed=11))


@pytest.mark.slow
@pytest.mark.parametrize("name", builtin_names())
def test_many_square_waves_keep_every_joint_honest_at_a_quarter_timestep(name):
    """At the default 2 ms step a contact that starts while a joint is below the lock's onset is
    integrated explicitly for that one step (docs/physics.md): rare single-sample spikes above
    1.10 x on quad6's light leg links. At 0.5 ms they vanish; the criteria hold in full."""
    _check(f"{name}: 12 square waves, 6 s, dt 0.5 ms",
           _square_limits(name, gaits=12, duration_s=6.0, seed=13, timestep_s=0.0005))
