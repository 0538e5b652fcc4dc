"""``bench_paper_budget.py --report --json`` against a small database made here: the results
document (runs, best gaits that re-evaluate to their speed, unfinished runs marked, claims, per
robot summaries with servo and robustness checks) and the refusal to create a database."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from roombots.optimize.runs.experiment import Experiment, RunSpec
from roombots.optimize.runs.store import ExperimentStore
from roombots.paper.figure10 import run_seed
from roombots.robot.loader import load_robot
from roombots.sim.engine import GaitEngine
from roombots.sim.gait import parse_gait

BENCH = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_paper_budget.py"
sys.path.insert(0, str(BENCH.parent))
from paper_budget_report import results_document  # noqa: E402  (benchmarks/ is no package)

P, N, DURATION = 2, 2, 1.0


def spec(mode: str, r: int, optimizer: str = "hybrid-pso") -> RunSpec:
    return RunSpec(robot="PER", mode=mode, seed=run_seed(0, r), optimizer=optimizer, particles=P,
                   iterations=N, duration_s=DURATION)


def bench(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(BENCH), *args, "--particles", str(P), "--iterations", str(N),
                           "--duration", str(DURATION)], capture_output=True, text=True, timeout=600)


def test_results_document_small(tmp_path: Path) -> None:
    """Default-run version: two one-iteration runs, the document without the gait checks."""
    from bench_paper_budget import ROBOTS, plan

    with ExperimentStore.open(tmp_path / "tiny.db") as store:
        specs = plan(P, 1, 0.5, 0)
        per = [s for s in specs if s.robot == "PER" and s.optimizer == "hybrid-pso" and s.seed == run_seed(0, 0)]
        for s in per:
            if s.mode in ("hybrid", "oscillation"):
                with Experiment.open(store, s) as exp:
                    exp.run()
        doc = results_document(store, specs, ROBOTS, checks=False)
    claims = {(c["robot"], c["mode"]): c for c in doc["claims"]}
    runs = {(r["robot"], r["mode"], r["optimizer"], r["seed"]): r for r in doc["runs"]}
    h = runs[("PER", "hybrid", "hybrid-pso", run_seed(0, 0))]
    o = runs[("PER", "oscillation", "hybrid-pso", run_seed(0, 0))]
    assert h["finished"] and o["finished"] and h["evaluations"] == P
    assert claims[("PER", "oscillation")]["holds"] is (h["best_cm_s"] >= o["best_cm_s"])
    assert claims[("quad6", "oscillation")]["holds"] is None
    assert doc["robots"]["PER"]["hybrid"]["mean_cm_s"] == h["best_cm_s"]


@pytest.mark.slow
def test_report_json_writes_the_results_document(tmp_path: Path) -> None:
    db = tmp_path / "small.db"
    with ExperimentStore.open(db) as store:
        for s in (spec("hybrid", 0), spec("hybrid", 1), spec("oscillation", 0)):
            with Experiment.open(store, s) as exp:
                exp.run()
        with Experiment.open(store, spec("rotation", 0)) as exp:
            exp.step()  # one of two iterations: unfinished
    out = tmp_path / "results" / "paper_budget.json"
    proc = bench("--db", str(db), "--report", "--json", "--results", str(out))
    assert proc.returncode == 0, proc.stderr
    json.loads(proc.stdout)  # stdout: exactly one JSON document
    doc = json.loads(out.read_text())
    assert len(doc["runs"]) == 2 * 18  # the plan: 3 seeds of 6 groups on PER and quad6
    by = {(r["robot"], r["mode"], r["optimizer"], r["seed"]): r for r in doc["runs"]}
    rot = by[("PER", "rotation", "hybrid-pso", run_seed(0, 0))]
    assert not rot["finished"] and rot["evaluations"] == P and rot["state"] == f"unfinished: {P} of {P * N} evaluations"
    absent = by[("quad6", "hybrid", "hybrid-pso", run_seed(0, 0))]
    assert absent["state"] == "not started" and absent["best_gait"] is None
    hybrid = [by[("PER", "hybrid", "hybrid-pso", run_seed(0, r))] for r in (0, 1)]
    osc = by[("PER", "oscillation", "hybrid-pso", run_seed(0, 0))]
    desc = load_robot("PER")
    for run in (*hybrid, osc):
        assert run["finished"] and run["evaluations"] == P * N
        gf = parse_gait(run["best_gait"])  # a gait file document ...
        assert gf.result is not None and gf.result["physics_model_version"] == doc["physics_model_version"]
        engine = GaitEngine.build(desc, gf.settings)
        try:  # ... that re-evaluates to the run's best speed
            assert engine.evaluate([gf.gait])[0].fitness == run["best_m_s"]
        finally:
            engine.close()
    claims = {(c["robot"], c["mode"]): c for c in doc["claims"]}
    assert set(claims) == {(r, m) for r in ("PER", "quad6")
                           for m in ("oscillation", "rotation", "catcma", "random", "hybrid-rotation")}
    mean = (hybrid[0]["best_cm_s"] + hybrid[1]["best_cm_s"]) / 2
    c = claims[("PER", "oscillation")]
    assert c["hybrid_mean_cm_s"] == mean and c["mode_mean_cm_s"] == osc["best_cm_s"]
    assert c["holds"] is (mean >= osc["best_cm_s"]) and c["hybrid_seeds"] == 2
    assert claims[("PER", "rotation")]["holds"] is None  # no finished rotation run yet
    per = doc["robots"]["PER"]
    assert per["hybrid"]["finished"] == 2 and per["hybrid"]["best_cm_s"] == max(h["best_cm_s"] for h in hybrid)
    checks = per["oscillation"]["best_gait_checks"]
    assert 0.0 < checks["peak_speed_ratio"] <= 1.10  # honest servos on the best gait
    labels = [v["label"] for v in checks["robustness"]["variants"]]
    assert labels[:3] == ["floor friction 0.6", "floor friction 0.8", "floor friction 1.2"] and len(labels) == 5
    assert "best_gait_checks" not in per["rotation"]  # nothing finished


def test_report_never_creates_a_database(tmp_path: Path) -> None:
    db = tmp_path / "absent.db"
    proc = bench("--db", str(db), "--report", "--json")
    assert proc.returncode == 2 and proc.stdout == ""
    assert len(proc.stderr.strip().splitlines()) == 1 and "absent.db" in proc.stderr
    assert not db.exists() and list(tmp_path.iterdir()) == []
