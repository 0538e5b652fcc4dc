"""``roombots demo``: the stages, their outcome lines, the report, the budgets and the CLI."""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from roombots.errors import RoombotsError
from roombots.paper.demo import run as demo_run
from roombots.paper.demo.profiles import DEFAULT, FULL, QUICK, DemoProfile
from roombots.paper.demo.robots import DRIFT_LIMIT_M, stand_still

MAIN = [sys.executable, "-c", "from roombots.cli.main import main; main()"]


def _cli(*args: str | Path, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    # A fresh process: MUJOCO_GL must be chosen before mujoco is first imported.
    return subprocess.run([*MAIN, *map(str, args)], capture_output=True, text=True, timeout=timeout,
                          env={**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")})


def test_budgets_grow_from_quick_to_full() -> None:
    def evaluations(p: DemoProfile) -> int:
        return p.random_gaits + p.hybrid_particles * p.hybrid_iterations

    assert evaluations(QUICK) < evaluations(DEFAULT) < evaluations(FULL)
    assert QUICK.hybrid_duration_s <= DEFAULT.hybrid_duration_s <= FULL.hybrid_duration_s
    assert DEFAULT.hybrid_video and FULL.random_video and FULL.hybrid_video  # one video at least


def test_a_profile_with_no_budget_is_refused() -> None:
    with pytest.raises(RoombotsError, match="demo profile default"):
        dataclasses.replace(DEFAULT, hybrid_iterations=0)
    with pytest.raises(RoombotsError, match="settling"):
        dataclasses.replace(DEFAULT, random_duration_s=1.0, random_settle_s=2.0)


def test_a_builtin_module_stands_still_and_is_rendered(tmp_path: Path) -> None:
    check = stand_still("module", tmp_path / "module.png", stand_s=0.5)
    assert check.stable and 0.0 <= check.drift_m < DRIFT_LIMIT_M
    assert check.picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert json.loads(json.dumps(check.to_json()))["robot"] == "module"


def test_the_furniture_stage_assembles_its_library_piece(tmp_path: Path) -> None:
    from roombots.furniture.library import load_goal

    doc, line = demo_run.furniture_stage(tmp_path, QUICK, lambda _: None)
    assert doc is not None and doc["success"], line
    goal = sorted(tuple(c) for c in load_goal("side-table").cells)
    assert sorted(tuple(c) for c in doc["final_cells"]) == goal  # success means exactly the goal's cells
    assert line == f"side-table assembled: {doc['moves']} moves, {doc['collisions']} collisions"
    assert Path(doc["files"]["trace"]).stat().st_size > 0


def test_run_demo_logs_each_outcome_and_writes_the_report(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def fake(name: str) -> demo_run.Stage:
        def stage(out: Path, profile: DemoProfile, log: demo_run.Log) -> tuple[dict[str, str], str]:
            log(f"working in {out.name}")
            return {"profile": profile.name}, f"{name} done"
        return stage

    monkeypatch.setattr(demo_run, "STAGES", (("one", "a", "first", fake("one")), ("two", "b", "second", fake("two"))))
    lines: list[str] = []
    report = demo_run.run_demo(tmp_path, QUICK, log=lines.append)
    assert lines[:3] == ["one: first", "working in a", lines[2]] and lines[2].startswith("  -> one done [")
    assert lines[2].endswith(" s CPU]") and lines[-1].startswith("  -> two done")
    on_disk = json.loads((tmp_path / "report.json").read_text())
    assert on_disk == report and report["one"] == {"profile": "quick"}
    assert set(report["cpu_s"]) == {"one", "two", "total"}
    assert report["cpu_s"]["total"] >= report["cpu_s"]["one"] >= 0.0


def test_quick_and_full_exclude_each_other(tmp_path: Path) -> None:
    done = _cli("demo", "--quick", "--full", "-o", tmp_path)
    assert done.returncode == 2 and done.stderr.strip().count("\n") == 0 and "--full" in done.stderr
    assert not any(tmp_path.iterdir())  # refused before any work


@pytest.mark.slow
def test_quick_demo_end_to_end(tmp_path: Path) -> None:
    done = _cli("demo", "--quick", "--json", "-o", tmp_path, timeout=900)
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report == json.loads((tmp_path / "report.json").read_text())
    assert all(r["stable"] for r in report["robots"]) and len(report["robots"]) == 7
    assert report["reconfig"]["assembled"] and Path(report["reconfig"]["animation"]).stat().st_size > 0
    assert report["hybrid"]["evaluations"] == QUICK.hybrid_particles * QUICK.hybrid_iterations
    assert report["hybrid"]["video_speed_m_s"] == report["hybrid"]["best_speed_m_s"]  # re-simulated exactly
    for outcome in ("robots: 7 of 7 stand still", "random search: best of 8 PER gaits", "hybrid PSO: best",
                    "cube assembled: ", "side-table assembled: "):
        assert outcome in done.stderr, outcome
