"""``roombots bench eval``: the engine's evaluations per second against plain MuJoCo's
(the measurement is :func:`roombots.paper.bench_eval.measure_eval`)."""

from __future__ import annotations

import typer

from roombots.cli.apps import bench_app
from roombots.cli.common import check_count, check_duration, check_threads, emit, progress


@bench_app.command("eval")
def bench_eval(robot: str = typer.Argument(..., metavar="ROBOT", help="Built-in name or robot file."),
               gaits: int = typer.Option(16, "--gaits", help="Random gaits per batch."),
               repeats: int = typer.Option(5, "--repeats", help="Alternating engine/raw pairs (median ratio)."),
               duration: float = typer.Option(4.0, "--duration", help="Simulated seconds per evaluation."),
               threads: int = typer.Option(0, "--threads", help="MuJoCo threads (0: one per core)."),
               json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """Evaluations per second of the gait engine against plain MuJoCo rollouts on the same model."""
    from roombots.paper.bench_eval import measure_eval

    check_count(gaits, flag="--gaits", maximum=10_000)
    check_count(repeats, flag="--repeats", maximum=1_000)
    check_duration(duration)
    check_threads(threads)
    with progress(f"bench eval {robot} ({gaits} gaits a batch)", total=2 + 2 * repeats, unit="batches") as bar:
        doc = measure_eval(robot, gaits=gaits, repeats=repeats, duration_s=duration, threads=threads,
                           on_pass=lambda done, total: bar.update(done, total=total))
    emit(doc, f"{doc['robot']}: engine {doc['engine_evals_per_s']:.2f} evals/s, raw MuJoCo "
              f"{doc['raw_evals_per_s']:.2f} evals/s, ratio {doc['ratio']:.3f} (median of {repeats}; CPU-time "
              f"ratio {doc['cpu_ratio']:.3f}; {doc['threads']} threads, {doc['steps_per_eval']} steps of "
              f"{doc['timestep']} s)", as_json=json_out)
