"""Demo: a short fully hybrid optimisation of PER, writing its best gait file."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from roombots.optimize.runs.experiment import Experiment, RunSpec, best_gait_file
from roombots.optimize.runs.store import ExperimentStore


def demo_spec(*, quick: bool) -> RunSpec:
    """quick: 6 particles x 4 iterations of 2 s gaits; otherwise 20 x 30 of 12 s (about 2 min)."""
    if quick:
        return RunSpec(robot="PER", mode="hybrid", seed=1, particles=6, iterations=4, duration_s=2.0)
    return RunSpec(robot="PER", mode="hybrid", seed=1, particles=20, iterations=30, duration_s=12.0)


def demo_hybrid_per(out_dir: Path, *, quick: bool) -> dict[str, Any]:
    """Run (or resume) the demo optimisation in ``out_dir/hybrid_per.db`` and write the best gait
    to ``out_dir/PER_hybrid_best.json``; returns a JSON summary (speed in m/s)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    spec = demo_spec(quick=quick)
    db = out_dir / "hybrid_per.db"
    gait_path = out_dir / "PER_hybrid_best.json"
    with ExperimentStore.open(db) as store:
        with Experiment.open(store, spec) as experiment:
            experiment.run()
        gait_file, best = best_gait_file(store, experiment.run_id)
        evaluations = store.count(experiment.run_id)
    gait_file.save(gait_path)
    return {"robot": "PER", "mode": spec.mode, "db": str(db), "run_id": experiment.run_id,
            "particles": spec.particles, "iterations": spec.iterations, "duration_s": spec.duration_s,
            "evaluations": evaluations, "best_speed_m_s": best.fitness, "best_modes": dict(best.modes),
            "gait_file": str(gait_path)}
