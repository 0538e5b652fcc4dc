"""Demo stage 3: a short fully hybrid optimisation of PER, its best gait file and video."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from roombots.optimize.runs.experiment import Experiment, RunSpec, best_gait_file
from roombots.optimize.runs.store import ExperimentStore
from roombots.paper.demo.profiles import QUICK, DemoProfile


def demo_spec(profile: DemoProfile) -> RunSpec:
    """The hybrid PSO run of a profile (quick: 6 x 4 with 2 s gaits; default: 12 x 10 with 8 s;
    full: 20 x 30 with 12 s)."""
    return RunSpec(robot="PER", mode="hybrid", seed=profile.hybrid_seed, particles=profile.hybrid_particles,
                   iterations=profile.hybrid_iterations, duration_s=profile.hybrid_duration_s)


def demo_hybrid_per(out_dir: Path, profile: DemoProfile = QUICK) -> dict[str, Any]:
    """Run (or resume) the demo optimisation in ``out_dir/hybrid_per.db`` and write the best gait
    to ``out_dir/PER_hybrid_best.json``; returns a JSON summary (speed in m/s)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    spec = demo_spec(profile)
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


def hybrid_per_with_video(out_dir: Path, profile: DemoProfile) -> dict[str, Any]:
    """:func:`demo_hybrid_per`, then (when ``profile.hybrid_video``) the video of its best gait,
    re-simulated under the settings of its gait file."""
    from roombots.paper.demo.gaits import gait_video
    from roombots.robot.loader import load_robot
    from roombots.sim.engine import GaitEngine
    from roombots.sim.gait import load_gait

    summary = demo_hybrid_per(out_dir, profile)
    if profile.hybrid_video:
        gf = load_gait(Path(str(summary["gait_file"])))
        engine = GaitEngine.build(load_robot("PER"), gf.settings)
        try:
            summary.update(gait_video(engine, gf.gait, out_dir / "PER_hybrid_best", profile))
        finally:
            engine.close()
    return summary
