"""``roombots reproduce fig9 -o fig9.png``."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

import roombots.cli.optimize_cmd  # noqa: F401  (registers the command)
from roombots.cli.apps import app


def test_fig9_writes_png_and_json(tmp_path: Path) -> None:
    out = tmp_path / "fig9.png"
    result = CliRunner().invoke(app, ["reproduce", "fig9", "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    doc = json.loads(result.stdout)
    assert doc["iterations"] == 100 and len(doc["P_e"]) == 100
    sums = [a + b + c for a, b, c in zip(doc["P_e"], doc["P_l"], doc["P_g"], strict=True)]
    assert max(sums) <= 1.0
