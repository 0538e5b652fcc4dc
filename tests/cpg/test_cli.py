"""`roombots cpg run` and `roombots cpg figure7` end to end."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
from typer.testing import CliRunner

import roombots.cli.cpg_cmd  # noqa: F401  (registers the commands)
from roombots.cli.apps import app
from roombots.cpg.files import load_network
from roombots.cpg.integrate import simulate

from .test_files import GOOD

MAIN = [sys.executable, "-c", "from roombots.cli.main import main; main()"]


def _cli(*args: str | Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*MAIN, *map(str, args)], capture_output=True, text=True, timeout=120)


def test_run_writes_one_row_per_step(tmp_path: Path) -> None:
    network = tmp_path / "net.json"
    network.write_text(json.dumps(GOOD))
    out = tmp_path / "out.csv"
    result = CliRunner().invoke(app, ["cpg", "run", str(network), "--duration", "3",
                                      "--dt", "0.01", "-o", str(out)])
    assert result.exit_code == 0, result.output
    header = out.read_text().splitlines()[0].split(",")
    assert header == ["t", "theta:a", "phi:a", "r:a", "theta:b", "phi:b", "r:b"]
    table = np.loadtxt(out, delimiter=",", skiprows=1)
    assert table.shape == (301, 7)
    assert table[0, 0] == 0.0 and table[-1, 0] == 3.0
    np.testing.assert_allclose(np.diff(table[:, 0]), 0.01, atol=1e-12)
    traj = simulate(load_network(network), duration=3.0, dt=0.01)
    np.testing.assert_array_equal(table[:, 1], traj.theta[0, :, 0])  # full precision
    np.testing.assert_array_equal(table[:, 5], traj.phi[0, :, 1])


def test_run_json_summary(tmp_path: Path) -> None:
    network = tmp_path / "net.json"
    network.write_text(json.dumps(GOOD))
    result = CliRunner().invoke(app, ["cpg", "run", str(network), "--duration", "1", "--dt",
                                      "0.5", "-o", str(tmp_path / "o.csv"), "--json"])
    assert result.exit_code == 0
    assert json.loads(result.stdout)["rows"] == 3


def test_user_errors_exit_2_with_one_line(tmp_path: Path) -> None:
    bad = dict(GOOD, couplings=[{"i": "a", "j": "ghost", "w": 2, "psi": 0}])
    network = tmp_path / "bad.json"
    network.write_text(json.dumps(bad))
    good = tmp_path / "good.json"
    good.write_text(json.dumps(GOOD))
    out = tmp_path / "o.csv"
    for args, words in (
        ((network, "--duration", "1", "--dt", "0.1"), ("bad.json", "couplings[0]", "ghost")),
        ((good, "--duration", "1", "--dt", "-0.1"), ("good.json", "dt must be")),
    ):
        result = _cli("cpg", "run", *args, "-o", out)
        assert result.returncode == 2, result.stderr
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and all(word in lines[0] for word in words), result.stderr
    assert not out.exists()


def test_figure7(tmp_path: Path) -> None:
    png, net = tmp_path / "fig7.png", tmp_path / "fig7.json"
    result = CliRunner().invoke(app, ["cpg", "figure7", "-o", str(png), "--save-network",
                                      str(net)])
    assert result.exit_code == 0, result.output
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
    network = load_network(net)  # the saved network is a valid file: Fig. 7 is reproducible
    assert network.names == ("osc1", "osc2", "rot") and len(network.modulations) == 5
