"""``--coordination`` and the fault options on the command line: checked before any work."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

SMALL = str(Path(__file__).with_name("small.yaml"))


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=600)


@pytest.mark.parametrize("extra,message", [
    (["--coordination", "token"], "--coordination: unknown coordination 'token'"),
    (["--message-loss", "1.5"], "--message-loss: expected 0 <= P < 1"),
    (["--message-delay", "-1"], "--message-delay: expected a finite number in [0, 3600] s, got -1"),
    (["--drift", "0.2"], "--drift: the reserve protocol assumes clocks within +-0.1"),
    (["--fail-metamodule", "1"], "--fail-metamodule and --fail-at go together"),
])
def test_bad_coordination_options_exit_2_with_one_line(extra: list[str], message: str) -> None:
    done = _cli("reconfig", "run", "--recipe", SMALL, "--type", "SRZ", *extra)
    assert done.returncode == 2
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and message in lines[0], done.stderr


def test_table1_refuses_a_bad_coordination() -> None:
    done = _cli("reproduce", "table1", "--coordination", "maybe")
    assert done.returncode == 2 and "--coordination" in done.stderr
