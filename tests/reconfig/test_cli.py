"""The CLI commands of the reconfiguration (small, fast invocations)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

SMALL = str(Path(__file__).with_name("small.yaml"))


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=600)


def test_run_json_and_trace(tmp_path: Path) -> None:
    trace = tmp_path / "t.jsonl"
    done = _cli("reconfig", "run", "--recipe", SMALL, "--type", "SRZ", "--strategy", "slope",
                "--seed", "1", "--trace", str(trace), "--json", "--no-check")
    assert done.returncode == 0, done.stderr
    doc = json.loads(done.stdout)
    for key in ("success", "moves", "moves_per_metamodule", "collisions", "deadlock", "sim_time_s"):
        assert key in doc
    assert doc["moves"] == sum(doc["moves_per_metamodule"])
    assert trace.exists() and trace.read_text().count("\n") > 10


def test_bad_strategy_is_exit_2() -> None:
    done = _cli("reconfig", "run", "--recipe", SMALL, "--type", "SRZ", "--strategy", "zigzag")
    assert done.returncode == 2 and "zigzag" in done.stderr


def test_clouds_show_json() -> None:
    done = _cli("reconfig", "clouds", "show", "--json", "--type", "SRZ",
                "--from", "-1,0,0,0,2,-1", "--to", "0,0,1,1,2,0")
    assert done.returncode == 0, done.stderr
    doc = json.loads(done.stdout)
    assert doc["format_version"] == 1 and len(doc["geometry_hash"]) == 16
    assert doc["transition"]["self_collision"] is False
    assert [0, 0, 0] in doc["transition"]["cells"]
