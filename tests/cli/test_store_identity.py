"""Run identity in the experiment store: a run is its robot's content (not the file's path), its
settings and the physics-model version; a mismatch, a run another process drives and an old
database are refused with one line, and no stored evaluation is ever lost."""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path
from unittest.mock import patch

import pytest
import yaml

from roombots.optimize.runs.experiment import Experiment, RunSpec
from roombots.optimize.runs.store import STORE_FORMAT, ExperimentStore

from ._files import ROBOT, copy_doc, error_line, run_cli

TINY = ("--mode", "hybrid", "--seed", "5", "--particles", "2", "--iterations", "2", "--duration", "0.1",
        "--threads", "1")


def _optimize(robot: Path | str, db: Path, *extra: str) -> dict[str, object]:
    out = run_cli("gait", "optimize", robot, *TINY, "--db", db, "--json", *extra)
    assert out.code == 0, out
    doc: dict[str, object] = json.loads(out.stdout)
    return doc


def _stored(db: Path) -> list[tuple[object, ...]]:
    with sqlite3.connect(db) as con:
        return con.execute("SELECT * FROM evaluations ORDER BY run_id, iteration, particle").fetchall()


def _half_run(robot: Path, db: Path) -> None:
    """The run of ``TINY`` stopped after its first iteration (as after a crash)."""
    spec = RunSpec(robot=str(robot), mode="hybrid", seed=5, particles=2, iterations=2, duration_s=0.1)
    with ExperimentStore.open(db) as store, Experiment.create(store, spec, threads=1) as experiment:
        experiment.step()


@pytest.fixture
def robot(tmp_path: Path) -> Path:
    path = tmp_path / "pair.yaml"
    path.write_text(yaml.safe_dump(ROBOT, sort_keys=False), encoding="utf-8")
    return path


def test_identity_is_content_not_path(tmp_path: Path, robot: Path) -> None:
    db = tmp_path / "runs.db"
    first = _optimize(robot, db)
    moved = tmp_path / "elsewhere" / "same-robot.yaml"
    moved.parent.mkdir()
    moved.write_text(robot.read_text(encoding="utf-8"), encoding="utf-8")
    again = _optimize(moved, db, "--resume")  # the same content from another path: the same run, complete
    assert again["run_id"] == first["run_id"] and again["new_evaluations"] == 0 and again["resumed"] is True
    with ExperimentStore.open(db, create=False) as store:
        settings = store.run(1).settings
    assert settings["robot"] == "pair" and str(robot) not in json.dumps(settings)
    assert len(settings["robot_sha256"]) == 64 and settings["physics_model_version"] >= 1


def test_resume_after_editing_the_robot_is_refused(tmp_path: Path, robot: Path) -> None:
    db = tmp_path / "runs.db"
    _half_run(robot, db)
    before = _stored(db)
    doc = copy_doc(ROBOT)
    doc["initial_angles"] = {"A/M0": 0.25}  # another geometry, same file name
    robot.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    line = error_line(run_cli("gait", "optimize", robot, *TINY, "--db", db, "--resume"))
    assert "run 1 was made with another robot 'pair'" in line and "content sha256" in line
    assert _stored(db) == before and len(before) == 2


def test_resume_under_another_physics_model_is_refused(tmp_path: Path, robot: Path) -> None:
    db = tmp_path / "runs.db"
    _half_run(robot, db)
    before = _stored(db)
    with patch("roombots.optimize.runs.experiment.PHYSICS_MODEL_VERSION", 999):
        line = error_line(run_cli("gait", "optimize", robot, *TINY, "--db", db, "--resume"))
    assert "physics model" in line and "this is 999" in line
    assert _stored(db) == before


def test_resume_of_a_run_in_use_is_one_line(tmp_path: Path, robot: Path) -> None:
    db = tmp_path / "runs.db"
    _half_run(robot, db)
    before = _stored(db)
    holder = textwrap.dedent(f"""
        import sys, time
        from roombots.optimize.runs.store import ExperimentStore
        store = ExperimentStore.open({str(db)!r})
        store.claim(1)
        print("claimed", flush=True)
        sys.stdin.read()
    """)
    proc = subprocess.Popen([sys.executable, "-c", holder], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "claimed"
        line = error_line(run_cli("gait", "optimize", robot, *TINY, "--db", db, "--resume"))
        assert "run 1 in use" in line
        assert _stored(db) == before
    finally:
        proc.communicate("", timeout=60)
    done = _optimize(robot, db, "--resume")  # the lock went with the process: the run completes
    assert done["evaluations"] == 4 and done["new_evaluations"] == 2
    assert _stored(db)[:2] == before


def _legacy_db(path: Path, robot: Path) -> None:
    """A database as roombots-runs/1 wrote it: one run identified by the robot file's path."""
    with ExperimentStore.open(path) as store:
        store.db.execute("UPDATE meta SET value = 'roombots-runs/1' WHERE key = 'format'")
    settings = {"robot": str(robot), "mode": "hybrid", "optimizer": "hybrid-pso", "seed": 5, "particles": 2,
                "iterations": 2, "fixed": [], "r_max": 1.5707963267948966,
                "evaluation": {"duration_s": 0.1, "settle_s": 0.05}}
    with sqlite3.connect(path) as con:
        con.execute("INSERT INTO runs (robot, mode, optimizer, seed, particles, iterations, settings, status,"
                    " created, updated) VALUES (?, 'hybrid', 'hybrid-pso', 5, 2, 2, ?, 'running', 'x', 'x')",
                    (str(robot), json.dumps(settings, sort_keys=True)))
        for k, fitness in enumerate((0.01, 0.03)):
            con.execute("INSERT INTO evaluations VALUES (1, 0, ?, ?, ?, ?, 'ok', 0.1, 0.2)",
                        (k, json.dumps({"A/M0": "oscillation", "B/M2": "rotation"}),
                         json.dumps({"R:A/M0": 0.5, "X:A/M0": 0.1, "X:B/M2": 0.0, "psi:A/M0|B/M2": 0.3}),
                         fitness))


def test_old_database_is_read_and_migrated_never_lost(tmp_path: Path, robot: Path) -> None:
    db = tmp_path / "old.db"
    _legacy_db(db, robot)
    before = _stored(db)
    best = run_cli("gait", "best", "--db", db, "-o", tmp_path / "best.json", "--json")  # read-only: unchanged
    assert best.code == 0 and json.loads(best.stdout)["fitness"] == 0.03
    with sqlite3.connect(db) as con:
        assert con.execute("SELECT value FROM meta").fetchone()[0] == "roombots-runs/1"
    line = error_line(run_cli("gait", "optimize", robot, *TINY, "--db", db, "--resume"))
    assert "roombots-runs/1" in line and "cannot be resumed" in line
    with sqlite3.connect(db) as con:  # opened for writing: migrated, every row kept
        assert con.execute("SELECT value FROM meta").fetchone()[0] == STORE_FORMAT
    assert _stored(db) == before
    fresh = _optimize(robot, db)  # a new run beside the old one
    assert fresh["run_id"] == 2 and _stored(db)[:2] == before


def test_newer_database_is_refused(tmp_path: Path) -> None:
    db = tmp_path / "new.db"
    with ExperimentStore.open(db) as store:
        store.db.execute("UPDATE meta SET value = 'roombots-runs/9' WHERE key = 'format'")
    for args in (("gait", "best", "--db", db, "-o", tmp_path / "b.json"),
                 ("gait", "optimize", "PER", *TINY, "--db", db)):
        assert "roombots-runs/9" in error_line(run_cli(*args))


def test_refused_numbers_store_nothing(tmp_path: Path) -> None:
    db = tmp_path / "runs.db"
    for flag, value in (("--threads", "-2"), ("--seed", "-1"), ("--particles", "0"), ("--duration", "nan")):
        args = list(TINY)
        args[args.index(flag) + 1] = value
        assert flag in error_line(run_cli("gait", "optimize", "PER", *args, "--db", db))
    assert not db.exists()


def test_read_only_commands_create_no_files(tmp_path: Path, robot: Path) -> None:
    db = tmp_path / "runs.db"
    _optimize(robot, db)
    files = sorted(p.name for p in tmp_path.iterdir())
    for args, out in ((("gait", "best", "--db", db), "best.json"), (("gait", "export", "--db", db), "e.csv")):
        assert run_cli(*args, "-o", tmp_path / out).code == 0
        assert sorted(p.name for p in tmp_path.iterdir()) == sorted([*files, out])
        (tmp_path / out).unlink()
    for missing in ("gait best", "gait export"):
        error_line(run_cli(*missing.split(), "--db", tmp_path / "none.db", "-o", tmp_path / "x.json"))
    assert sorted(p.name for p in tmp_path.iterdir()) == files
