"""A handful of refusals as real processes of the installed entry point: exit code 2, one stderr
line, nothing on stdout, nothing written (the in-process tests cover the rest)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

CASES = {
    "seed -1": (["gait", "optimize", "PER", "--mode", "hybrid", "--seed", "-1", "--db", "{root}/o.db"], "--seed"),
    "seed 2**63": (["gait", "optimize", "PER", "--mode", "hybrid", "--seed", str(2**63), "--db", "{root}/o.db"],
                   "--seed"),
    "cpg 745 GiB": (["cpg", "run", "{net}", "--duration", "1e9", "--dt", "0.01", "-o", "{root}/o.csv"], "GiB"),
    "render to /proc": (["robot", "render", "PER", "-o", "/proc/x.png"], "/proc/x.png"),
    "not an integer": (["gait", "random", "PER", "-n", "abc", "--seed", "1"], "-n"),
}
NETWORK = ('{"format": "roombots-cpg-network/1", "oscillators": [{"name": "a", "mode": "oscillation", '
           '"nu_hz": 0.26, "R": 0.5, "X": 0.1, "a": 10}], "couplings": []}')


@pytest.mark.parametrize("case", sorted(CASES))
def test_refusal_as_a_process(tmp_path: Path, case: str) -> None:
    net = tmp_path / "net.json"
    net.write_text(NETWORK, encoding="utf-8")
    args, names = CASES[case]
    argv = [a.format(root=tmp_path, net=net) for a in args]
    done = subprocess.run([sys.executable, "-m", "roombots.cli.main", *argv], capture_output=True, text=True,
                          timeout=300)
    lines = done.stderr.splitlines()
    assert done.returncode == 2 and done.stdout == "" and len(lines) == 1, done.stderr
    assert lines[0].startswith("error: ") and names in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["net.json"]
