"""``roombots reproduce fig10`` at a tiny budget: PNG, CSV, JSON; a second call resumes to no work."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
from typer.testing import CliRunner

import roombots.cli.optimize_cmd  # noqa: F401  (registers the command)
from roombots.cli.apps import app
from roombots.optimize.runs.store import ExperimentStore
from roombots.paper.figure10 import Fig10Options, run_seed

ARGS = ["reproduce", "fig10", "--robots", "PER,SRZ", "--modes", "oscillation,hybrid", "--runs", "2",
        "--particles", "4", "--iterations", "2", "--duration", "0.6"]


def test_fig10_tiny_end_to_end_and_resume(tmp_path: Path) -> None:
    db, out = tmp_path / "fig10.db", tmp_path / "fig10.png"
    runner = CliRunner()
    res = runner.invoke(app, [*ARGS, "--db", str(db), "-o", str(out), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["new_evaluations"] == 2 * 2 * 2 * 4 * 2
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    on_disk = json.loads(out.with_suffix(".json").read_text())
    assert on_disk["rows"] == doc["rows"]
    rows = list(csv.DictReader(out.with_suffix(".csv").open()))
    assert [(r["robot"], r["mode"]) for r in rows] == [("PER", "oscillation"), ("PER", "hybrid"),
                                                        ("SRZ", "oscillation"), ("SRZ", "hybrid")]
    assert rows[0]["paper_best_m_s"] == "0.11" and rows[1]["paper_best_m_s"] == ""
    options = Fig10Options(robots=("PER", "SRZ"), modes=("oscillation", "hybrid"), runs=2, particles=4,
                           iterations=2, duration_s=0.6)
    with ExperimentStore.open(db) as store:
        for row in doc["rows"]:  # mean, std and best against the stored runs, computed independently
            bests = []
            for k in range(2):
                run_id = store.find_run(options.spec(row["robot"], row["mode"], k).to_json())
                assert run_id is not None
                bests.append(max(e.fitness for e in store.evaluations(run_id)))
            assert row["runs"] == 2 and row["best_m_s"] == max(bests)
            assert np.isclose(row["mean_m_s"], np.mean(bests)) and np.isclose(row["std_m_s"], np.std(bests, ddof=1))
        count = store.count()
        assert {r.seed for r in store.runs()} == {run_seed(0, 0), run_seed(0, 1)}
    again = runner.invoke(app, [*ARGS, "--db", str(db), "-o", str(out), "--json"])
    assert again.exit_code == 0, again.output
    assert json.loads(again.stdout)["new_evaluations"] == 0
    with ExperimentStore.open(db) as store:
        assert store.count() == count


def test_fig10_rejects_unknown_mode(tmp_path: Path) -> None:
    res = CliRunner().invoke(app, ["reproduce", "fig10", "--db", str(tmp_path / "f.db"), "--modes", "walk",
                                   "-o", str(tmp_path / "f.png")])
    assert res.exit_code != 0 and "walk" in str(res.exception)
