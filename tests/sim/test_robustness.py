"""The robustness report (``gait eval --robustness``): its re-evaluations, the foot slip, the CLI."""

import functools
import json
import subprocess
import sys

import numpy as np
import pytest

from roombots.physics.options import PHYSICS_MODEL_VERSION
from roombots.robot.loader import load_robot
from roombots.sim.engine import GaitEngine
from roombots.sim.gait import Gait, GaitFile
from roombots.sim.random_gaits import random_gaits
from roombots.sim.robustness import RobustnessOptions, foot_slip, robustness_report
from roombots.sim.settings import EvaluationSettings

SHORT = EvaluationSettings(duration_s=1.5, settle_s=0.3)


@functools.cache
def _moving_gait() -> Gait:
    """The fastest of 6 random PER gaits (short settings): one that moves without colliding."""
    engine = GaitEngine.build(load_robot("PER"), SHORT, threads=1)
    gaits = random_gaits(engine.controller, 6, seed=9)
    results = engine.evaluate(gaits)
    engine.close()
    best = max(range(len(gaits)), key=lambda k: results[k].fitness)
    assert results[best].status == "ok" and results[best].fitness > 0.005
    return gaits[best]


def test_the_report_re_evaluates_under_each_perturbation():
    desc = load_robot("PER")
    gait = _moving_gait()
    report = robustness_report(desc, gait, SHORT, threads=1)
    labels = [v.label for v in report.variants]
    assert labels == ["floor friction 0.6", "floor friction 0.8", "floor friction 1.2",
                      "pyramidal friction cone", "timestep / 4 (0.5 ms)"]
    engine = GaitEngine.build(desc, SHORT, threads=1)
    assert report.stored.speed_m_s == engine.evaluate([gait])[0].fitness  # the stored settings, bit for bit
    # friction 0.8 is the stored friction: the same model, the same number
    assert report.variants[1].speed_m_s == report.stored.speed_m_s and report.variants[1].ratio == 1.0
    assert len({v.speed_m_s for v in report.variants}) >= 4  # the perturbations change the physics
    doc = report.to_json()
    assert doc["worst_ratio"] == min(v["ratio"] for v in doc["variants"])
    assert doc["physics_model_version"] == PHYSICS_MODEL_VERSION


def test_a_robot_holding_still_does_not_slip():
    desc = load_robot("quad6")
    engine = GaitEngine.build(desc, SHORT, threads=1)
    still = Gait(robot=desc.name, modes={j: "locked" for j in desc.actuated},
                 X={j: desc.initial_angle(j) for j in desc.actuated}, psi={e: 0.0 for e in engine.controller.edge_keys})
    slip, share = foot_slip(engine, still, RobustnessOptions())
    assert share == 1.0  # it stands on the floor all the time
    assert slip < 1e-3  # and its feet do not move (m/s)


def test_slip_is_a_speed_of_loaded_contact_points():
    """A moving gait: its contact points move (slip > 0) but no faster than the fastest material
    point of the robot can (|v| <= max over bodies of |v_com| + |omega| r_max)."""
    desc = load_robot("PER")
    engine = GaitEngine.build(desc, SHORT, threads=1)
    gait = _moving_gait()
    slip, share = foot_slip(engine, gait, RobustnessOptions())
    state, _ = engine.simulate_controls(engine.controller.controls([gait]))
    m = engine.robot.model
    qvel = state[0, :, 1 + m.nq:1 + m.nq + m.nv]
    bound = float(np.abs(qvel).max()) * (1.0 + 4 * 0.11 * 2)  # generous: angular speeds times the robot's extent
    assert 0.0 < slip < bound and share > 0.5


def test_cli_robustness_json_is_one_document(tmp_path):
    path = tmp_path / "gait.json"
    GaitFile(gait=_moving_gait(), settings=SHORT).save(path)
    argv = [sys.executable, "-m", "roombots.cli.main", "gait", "eval", "PER", "--gait", str(path), "--robustness",
            "--json", "--threads", "1"]
    doc = json.loads(subprocess.run(argv, capture_output=True, text=True, check=True).stdout)
    rob = doc["robustness"]
    assert {"stored", "variants", "worst_ratio", "foot_slip_m_s", "slip_to_speed"} <= set(rob)
    assert rob["stored"]["speed_m_s"] == doc["fitness"] and len(rob["variants"]) == 5


def test_the_printed_table_has_a_row_per_setting():
    report = robustness_report(load_robot("PER"), _moving_gait(), SHORT, threads=1)
    text = report.table()
    for row in ("stored: elliptic", "floor friction 0.6", "floor friction 1.2", "pyramidal friction cone",
                "timestep / 4", "foot slip"):
        assert row in text
    assert all(len(line) <= 80 for line in text.splitlines())  # fits a terminal


@pytest.mark.parametrize("robot, gait", [("PER", "missing.json"), ("SRZ", "{gait}")])
def test_cli_bad_input_is_one_line_before_any_simulation(robot, gait, tmp_path):
    path = tmp_path / "gait.json"
    GaitFile(gait=_moving_gait(), settings=SHORT).save(path)
    gait = gait.replace("{gait}", str(path))  # a PER gait for SRZ
    proc = subprocess.run([sys.executable, "-m", "roombots.cli.main", "gait", "eval", robot, "--gait", gait,
                           "--robustness"], capture_output=True, text=True)
    assert proc.returncode == 2 and proc.stdout == ""
    assert len(proc.stderr.strip().splitlines()) == 1
