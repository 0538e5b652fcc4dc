"""``roombots reconfig replay TRACE --physics --json`` and its bad-input handling."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from roombots.robot.metamodule import MetamoduleType

from .conftest import single_step_events

MAIN = [sys.executable, "-c", "from roombots.cli.main import main; main()"]
KEYS = {"moves", "moves_failed", "latch_failures", "physical_collisions", "max_cell_error_m", "max_torque_nm",
        "simulated_s", "wall_s", "success"}


def _trace(tmp_path: Path) -> Path:
    path = tmp_path / "step.jsonl"
    path.write_text("".join(json.dumps(e) + "\n" for e in single_step_events(MetamoduleType.PER)))
    return path


def test_replay_physics_json(tmp_path: Path) -> None:
    out = subprocess.run([*MAIN, "reconfig", "replay", str(_trace(tmp_path)), "--physics", "--json"],
                         capture_output=True, text=True, check=True)
    doc = json.loads(out.stdout)  # exactly one JSON document
    assert set(doc) >= KEYS
    assert doc["success"] and doc["moves"] == 1 and doc["moves_failed"] == 0
    assert set(doc["max_torque_nm"]) == {"outer", "centre"}
    assert doc["max_cell_error_m"] < 0.002


def test_bad_trace_is_one_line_exit_2(tmp_path: Path) -> None:
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"t": 0, "id": null, "event": "placed"}\n')
    for args in (["reconfig", "replay", str(bad), "--physics"], ["reconfig", "replay", str(tmp_path / "no.jsonl"),
                                                                  "--physics"]):
        out = subprocess.run([*MAIN, *args], capture_output=True, text=True)
        assert out.returncode == 2
        assert len(out.stderr.strip().splitlines()) == 1 and "trace" in out.stderr
        assert out.stdout == ""


def test_bad_load_and_video_flags_are_one_line_exit_2(tmp_path: Path) -> None:
    trace = _trace(tmp_path)
    for flag, value in (("--load", "-700"), ("--load", "nan"), ("--fps", "0"), ("--video-width", "10")):
        extra = ["--video", str(tmp_path / "v.mp4")] if flag != "--load" else []
        out = subprocess.run([*MAIN, "reconfig", "replay", str(trace), "--physics", flag, value, *extra],
                             capture_output=True, text=True)
        assert out.returncode == 2, (flag, value, out.stderr)
        assert len(out.stderr.strip().splitlines()) == 1 and flag in out.stderr
        assert out.stdout == ""
