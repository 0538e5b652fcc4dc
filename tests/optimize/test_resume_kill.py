"""kill -9 a real optimisation process, resume it, and compare with an uninterrupted run."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

ARGS = ["gait", "optimize", "PER", "--mode", "hybrid", "--particles", "6", "--iterations", "6", "--seed", "5",
        "--duration", "1.0"]
TOTAL = 36


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "roombots.cli.main", *args]


def _count(db: Path) -> int:
    if not db.exists():
        return 0
    try:
        con = sqlite3.connect(db, timeout=5.0)
        try:
            return int(con.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0])
        finally:
            con.close()
    except sqlite3.OperationalError:  # schema not there yet
        return 0


def _table(db: Path) -> list[tuple[object, ...]]:
    con = sqlite3.connect(db)
    rows = con.execute("SELECT iteration, particle, modes, params, fitness, status FROM evaluations"
                       " ORDER BY iteration, particle").fetchall()
    con.close()
    return rows


def _killed_run(db: Path) -> int:
    """Start the run, kill -9 it once >= 2 iterations are stored; evaluations stored at the kill."""
    proc = subprocess.Popen(_cli(*ARGS, "--db", str(db), "--threads", "1"), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while _count(db) < 12 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.002)
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    return _count(db)


def test_kill_minus_nine_then_resume_equals_uninterrupted(tmp_path: Path) -> None:
    reference = tmp_path / "reference.db"
    ref = subprocess.run(_cli(*ARGS, "--db", str(reference), "--json"), capture_output=True, text=True, timeout=120)
    assert ref.returncode == 0, ref.stderr
    ref_doc = json.loads(ref.stdout)
    for attempt in range(3):  # the run is short: retry if it finished before the kill landed
        db = tmp_path / f"killed{attempt}.db"
        stored = _killed_run(db)
        if stored < TOTAL:
            break
    assert 12 <= stored < TOTAL, f"never interrupted mid-run ({stored} evaluations stored)"
    assert stored % 6 == 0  # whole iterations only: an iteration is one transaction
    res = subprocess.run(_cli(*ARGS, "--db", str(db), "--resume", "--json"), capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["resumed"] and doc["new_evaluations"] == TOTAL - stored and doc["evaluations"] == TOTAL
    assert _table(db) == _table(reference)
    for key in ("best_speed_m_s", "best_modes", "best_gait", "best_iteration", "best_particle"):
        assert doc[key] == ref_doc[key], key


def test_resume_with_other_settings_exits_2(tmp_path: Path) -> None:
    db = tmp_path / "r.db"
    args = ["gait", "optimize", "PER", "--mode", "oscillation", "--particles", "2", "--iterations", "1",
            "--seed", "1", "--duration", "0.5", "--db", str(db)]
    assert subprocess.run(_cli(*args), capture_output=True, timeout=120).returncode == 0
    res = subprocess.run(_cli(*args[:-4], "--seed", "2", "--duration", "0.5", "--db", str(db), "--resume"),
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "other settings" in lines[0] and "seed 1 -> 2" in lines[0]
