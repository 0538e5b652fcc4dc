"""The evaluation engine against the fitness definition and its invariants."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from roombots.robot.loader import load_robot
from roombots.robot.module import JOINT_BY_NAME
from roombots.sim.controller import GaitController, slew_limit
from roombots.sim.engine import GaitEngine
from roombots.sim.fitness import OK, SELF_COLLISION, UNSTABLE
from roombots.sim.gait import Gait, GaitFile
from roombots.sim.random_gaits import random_gaits
from roombots.sim.settings import EvaluationSettings

SHORT = EvaluationSettings(duration_s=1.5, settle_s=0.3)


def _locked_gait(controller: GaitController) -> Gait:
    d = controller.description
    return Gait(robot=d.name, modes={j: "locked" for j in d.actuated},
                X={j: d.initial_angle(j) for j in d.actuated},
                psi={e: 0.0 for e in controller.edge_keys})


def test_a_robot_holding_still_has_zero_fitness():
    engine = GaitEngine.build(load_robot("quad6"), SHORT, threads=1)
    result = engine.evaluate([_locked_gait(engine.controller)])[0]
    assert result.status == OK
    assert result.fitness == pytest.approx(0.0, abs=1e-3)


def test_fitness_is_window_displacement_over_window_duration():
    engine = GaitEngine.build(load_robot("PER"), SHORT, threads=1)
    gait = random_gaits(engine.controller, 1, seed=11)[0]
    controls = engine.controller.controls([gait])
    state, sensordata = engine.simulate_controls(controls)
    com = sensordata[0, :, engine.robot.com_sensor_slice()]
    s = SHORT
    expected = np.linalg.norm(com[-1, :2] - com[s.settle_steps, :2]) / ((s.steps - 1 - s.settle_steps) * s.timestep_s)
    result = engine.evaluate([gait])[0]
    if result.status == OK:
        assert result.fitness == pytest.approx(expected, rel=1e-12)


def test_batch_membership_and_threads_do_not_change_results():
    desc = load_robot("SRZ")
    one = GaitEngine.build(desc, SHORT, threads=1, chunk=3)
    two = GaitEngine.build(desc, SHORT, threads=2, chunk=8)
    gaits = random_gaits(one.controller, 6, seed=4)
    a = [r.fitness for r in one.evaluate(gaits)]
    b = [r.fitness for r in two.evaluate(gaits)]
    c = [two.evaluate([g])[0].fitness for g in gaits]
    assert a == b == c
    assert len({x for x in a if x > 0}) >= 3  # distinct, non-zero: equality means something


def test_self_collision_zeroes_fitness():
    desc = load_robot("SRZ")
    engine = GaitEngine.build(desc, EvaluationSettings(duration_s=3.0, settle_s=0.5), threads=2)
    rng = np.random.default_rng(1)
    gaits = [Gait(robot="SRZ", modes={j: "rotation" for j in desc.actuated},
                  psi={e: float(rng.uniform(-3, 3)) for e in engine.controller.edge_keys}) for _ in range(12)]
    res = engine.evaluate(gaits)
    collided = [r for r in res if r.status == SELF_COLLISION]
    assert collided and all(r.fitness == 0.0 for r in collided)


def test_unstable_simulation_is_a_status_not_a_crash():
    # a 200 ms timestep cannot hold stiff contacts: the run diverges; autoreset is disabled
    settings = EvaluationSettings(duration_s=6.0, settle_s=0.5, timestep_s=0.2)
    engine = GaitEngine.build(load_robot("PER"), settings, threads=1)
    gaits = random_gaits(engine.controller, 4, seed=0)
    res = engine.evaluate(gaits)
    assert any(r.status == UNSTABLE for r in res)
    assert all(r.fitness == 0.0 for r in res if r.status == UNSTABLE)
    assert 'autoreset="disable"' in engine.robot.xml


def test_slew_limit_formula():
    targets = np.array([[[0.0], [1.0], [1.0], [-1.0]]])
    out = slew_limit(targets, np.array([0.0]), np.array([0.4]))
    assert np.allclose(out[0, :, 0], [0.0, 0.4, 0.8, 0.4])


@pytest.mark.parametrize("per_member_start", [False, True])
def test_slew_limit_numba_equals_numpy(per_member_start: bool):
    rng = np.random.default_rng(5)
    targets = rng.uniform(-3, 3, size=(5, 400, 7))
    targets[2, 100:110, 3] = np.nan  # NaN propagates through both
    start = rng.uniform(-1, 1, size=(5, 7) if per_member_start else 7)
    max_step = rng.uniform(0.001, 0.2, size=7)
    compiled = slew_limit(targets, start, max_step, backend="numba")
    reference = slew_limit(targets, start, max_step, backend="numpy")
    np.testing.assert_allclose(compiled, reference, rtol=0, atol=1e-12)  # NaN where NaN
    assert np.isnan(compiled[2, 100:, 3]).all() and not np.isnan(np.delete(compiled, 2, axis=0)).any()
    # Independent truth: no step moves by more than max_step.
    ok = np.delete(compiled, 2, axis=0)
    steps = np.abs(np.diff(ok, axis=1))
    assert (steps <= max_step + 1e-15).all()


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_slew_limit_formula_per_backend(backend):
    out = slew_limit(np.array([[[0.0], [1.0], [1.0], [-1.0]]]), np.array([0.0]), np.array([0.4]), backend=backend)
    np.testing.assert_allclose(out[0, :, 0], [0.0, 0.4, 0.8, 0.4], rtol=0, atol=1e-15)


def test_joints_driven_by_gaits_stay_within_5_percent_of_the_speed_limit():
    """Under gravity and contacts, every joint of the engine's own model keeps within 1.05 x its
    limit in >= 99.9 % of samples and never exceeds 1.10 x (per joint, not pooled; the servo
    model's full check is tests/physics/test_servo_limits.py)."""
    desc = load_robot("PER")
    engine = GaitEngine.build(desc, EvaluationSettings(duration_s=4.0, settle_s=0.5), threads=2)
    gaits = random_gaits(engine.controller, 8, seed=2)
    state, _ = engine.simulate_controls(engine.controller.controls(gaits))
    m = engine.robot.model
    ratios = np.stack([np.abs(state[:, :, 1 + m.nq + engine.robot.joint_dof_index(j)])
                       / JOINT_BY_NAME[j.split("/")[1]].speed_limit_rad_s for j in desc.joints])
    assert (ratios <= 1.05).mean(axis=(1, 2)).min() >= 0.999
    assert float(ratios.max()) <= 1.10
    assert float(np.median(ratios.max(axis=(1, 2)))) > 0.5  # joints do move fast


def test_gait_file_round_trip_reproduces_fitness_exactly(tmp_path):
    desc = load_robot("PER")
    engine = GaitEngine.build(desc, SHORT, threads=1)
    gait = random_gaits(engine.controller, 1, seed=9)[0]
    result = engine.evaluate([gait])[0]
    path = tmp_path / "gait.json"
    GaitFile(gait=gait, settings=SHORT, result=result.to_json()).save(path)
    proc = subprocess.run([sys.executable, "-m", "roombots.cli.main", "gait", "eval", "PER", "--gait", str(path),
                           "--json"], capture_output=True, text=True, check=True)
    assert json.loads(proc.stdout)["fitness"] == result.fitness


BAD_GAITS = {
    "unknown joint": (lambda d: d["modes"].__setitem__("Z/M9", "locked"), "unknown joint"),
    "wrong mode": (lambda d: d["modes"].__setitem__("A/M0", "spin"),
                   "modes.A/M0: must be 'oscillation', 'rotation' or 'locked', got \"spin\""),
    "missing parameter": (lambda d: d["psi"].pop("A/M0|A/M1"), "missing phase lag"),
    "not a number": (lambda d: d["psi"].__setitem__("A/M0|A/M1", "x"), "finite number"),
}


@pytest.mark.parametrize("case", sorted(BAD_GAITS))
def test_bad_gait_files_exit_2_with_one_line(case, tmp_path):
    engine = GaitEngine.build(load_robot("PER"), SHORT, threads=1)
    gait = random_gaits(engine.controller, 1, seed=1)[0]
    doc = GaitFile(gait=gait, settings=SHORT).to_json()
    mutate, needle = BAD_GAITS[case]
    mutate(doc)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    proc = subprocess.run([sys.executable, "-m", "roombots.cli.main", "gait", "eval", "PER", "--gait", str(path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and str(path) in lines[0]


def test_random_gaits_cover_all_modes_and_bounds():
    ctrl = GaitController.build(load_robot("quad6"), SHORT)
    gaits = random_gaits(ctrl, 50, seed=0)
    modes = {m for g in gaits for m in g.modes.values()}
    assert modes == {"oscillation", "rotation", "locked"}
    assert all(0 <= r <= math.pi / 2 for g in gaits for r in g.R.values())
    assert all(-math.pi <= p < math.pi for g in gaits for p in g.psi.values())
