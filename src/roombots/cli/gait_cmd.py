"""``roombots gait eval`` and ``roombots gait random``."""

from __future__ import annotations

import os
from pathlib import Path

import typer

from roombots.cli.apps import gait_app
from roombots.cli.common import (
    check_count,
    check_duration,
    check_output,
    check_seed,
    check_threads,
    emit,
    err_console,
    flag_short_window,
    gait_for_robot,
    progress,
)

RANDOM_BATCHES = 50
"""``gait random`` evaluates its gaits in about this many batches (at least one gait per thread
each), so that the progress advances; each gait's result does not depend on its batch."""


@gait_app.command("eval")
def gait_eval(robot: str = typer.Argument(..., metavar="ROBOT", help="Built-in name or robot file."),
              gait: Path = typer.Option(..., "--gait", help="Gait file (JSON)."),
              threads: int = typer.Option(0, help="MuJoCo threads (0: one per core)."),
              robustness: bool = typer.Option(False, "--robustness", help=(
                  "Also re-evaluate at floor friction 0.6 / 0.8 / 1.2, with the elliptic cone and at "
                  "timestep / 4, and measure the foot slip speed (docs/gaits.md).")),
              json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """Fitness, status and distance of one gait, under the evaluation settings in its file."""
    from roombots.physics.options import PHYSICS_MODEL_VERSION
    from roombots.sim.engine import GaitEngine

    check_threads(threads)
    desc, gf = gait_for_robot(robot, gait)
    engine = GaitEngine.build(desc, gf.settings, threads=threads or None)
    engine.controller.check(gf.gait, source=str(gait))
    result = engine.evaluate([gf.gait])[0]
    engine.close()
    doc: dict[str, object] = {"robot": desc.name, "fitness": result.fitness, "status": result.status,
                              "distance_m": result.distance_m, "speed_cm_s": 100 * result.fitness,
                              "physics_model_version": PHYSICS_MODEL_VERSION}
    flag_short_window(doc, gf.settings)
    text = (f"{desc.name}: fitness {result.fitness:.4f} m/s ({100 * result.fitness:.1f} cm/s), "
            f"status {result.status}, distance {result.distance_m:.3f} m")
    if robustness:
        from roombots.sim.robustness import robustness_report

        with err_console.status(f"robustness of {gait}: 5 re-evaluations and the foot slip"):
            report = robustness_report(desc, gf.gait, gf.settings, threads=threads or None)
        doc["robustness"] = report.to_json()
        text += "\n" + report.table()
    emit(doc, text, as_json=json_out)


@gait_app.command("random")
def gait_random(robot: str = typer.Argument(..., metavar="ROBOT"),
                n: int = typer.Option(..., "-n", help="Number of random gaits."),
                seed: int = typer.Option(..., "--seed", help="Root seed."),
                scheduler: str = typer.Option("", "--scheduler", help="Dask scheduler address."),
                threads: int = typer.Option(0, help="MuJoCo threads (0: one per core)."),
                duration: float = typer.Option(12.0, help="Simulated seconds per gait (settling included)."),
                best: Path | None = typer.Option(None, "--best", help="Write the best gait file here."),
                json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """N random gaits (all modes allowed) and their fitness."""
    from roombots.robot.loader import load_robot
    from roombots.sim.controller import GaitController
    from roombots.sim.executors import make_executor
    from roombots.sim.gait import GaitFile
    from roombots.sim.random_gaits import random_gaits
    from roombots.sim.settings import EvaluationSettings

    check_count(n, flag="-n", maximum=100_000)
    check_seed(seed)
    check_threads(threads)
    check_duration(duration)
    if best is not None:
        check_output(best, flag="--best", suffixes=(".json",))
    desc = load_robot(robot)
    settings = EvaluationSettings(duration_s=duration, settle_s=min(2.0, duration / 2))
    gaits = random_gaits(GaitController.build(desc, settings), n, seed)
    executor = make_executor(desc, settings, scheduler=scheduler or None, threads=threads or None)
    res = []
    batch = max(threads or os.cpu_count() or 1, -(-n // RANDOM_BATCHES))
    with progress(f"gait random {desc.name}", total=n, unit="gaits") as bar:
        for start in range(0, n, batch):
            res.extend(executor.evaluate(gaits[start:start + batch]))
            bar.update(len(res))
    executor.close()
    k = max(range(n), key=lambda i: res[i].fitness)
    if best is not None:
        GaitFile(gait=gaits[k], settings=settings, result=res[k].to_json()).save(best)
    doc = {"robot": desc.name, "seed": seed, "fitness": [r.fitness for r in res],
           "status": [r.status for r in res], "best_index": k}
    flag_short_window(doc, settings)
    emit(doc, f"{desc.name}: best {100 * res[k].fitness:.1f} cm/s (gait {k}); "
              f"{sum(r.status != 'ok' for r in res)} of {n} zeroed "
              f"({', '.join(sorted({r.status for r in res if r.status != 'ok'})) or 'none'})", as_json=json_out)
