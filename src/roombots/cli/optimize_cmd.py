"""``roombots reproduce fig9`` (mutation probabilities, paper Fig. 9), ``roombots gait optimize``,
``gait best``, ``gait export`` and ``roombots reproduce fig10`` (the experiment store)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from roombots.cli.apps import gait_app, reproduce_app
from roombots.cli.common import (
    IMAGE_SUFFIXES,
    check_count,
    check_duration,
    check_output,
    check_seed,
    check_threads,
    emit,
    flag_short_window,
    progress,
)
from roombots.errors import RoombotsError

if TYPE_CHECKING:
    from roombots.optimize.runs.experiment import IterationReport


@reproduce_app.command("fig9")
def fig9_command(
    out: Annotated[Path, typer.Option("-o", "--out", help="Output image (PNG).")] = Path(
        "fig9.png"
    ),
    iterations: Annotated[
        int, typer.Option("--iterations", help="Iterations N of the run (paper: 100).")
    ] = 100,
    as_json: Annotated[bool, typer.Option("--json", help="Print the curves as JSON.")] = False,
) -> None:
    """Plot P_e (exploration), P_l (local) and P_g (global) over the iterations of a run,
    with the default schedule of the hybrid optimizer (docs/optimize.md)."""
    from roombots.paper.figure9 import reproduce_figure9

    check_count(iterations, flag="--iterations", maximum=100_000)
    check_output(out, flag="-o", suffixes=IMAGE_SUFFIXES)
    doc = reproduce_figure9(out, iterations=iterations)
    emit(doc, f"wrote {out}", as_json=as_json)


def _snapshots(figure: str, out: Path, gait: Path | None, frames: int, as_json: bool) -> None:
    from roombots.paper.snapshots import SnapshotOptions, reproduce_snapshots

    check_count(frames, flag="--frames", maximum=24)
    check_output(out, flag="-o", suffixes=IMAGE_SUFFIXES)
    if gait is not None and not gait.is_file():
        raise RoombotsError(f"--gait: {gait}: no such gait file")
    doc = reproduce_snapshots(figure, out, gait=gait, options=SnapshotOptions(frames=frames))
    emit(doc, f"wrote {out} ({100 * doc['speed_m_s']:.1f} cm/s)", as_json=as_json)


@reproduce_app.command("fig11")
def fig11_command(
    out: Annotated[Path, typer.Option("-o", "--out", help="Output image (PNG).")] = Path("fig11.png"),
    gait: Annotated[Path | None, typer.Option("--gait", help="Gait file (default: the packaged best PER "
                                                             "gait).")] = None,
    frames: Annotated[int, typer.Option("--frames", help="Snapshots in the strip.")] = 6,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON document on stdout.")] = False,
) -> None:
    """Snapshot strip of the best PER gait (paper Fig. 11), floor cells as ground markers."""
    _snapshots("fig11", out, gait, frames, as_json)


@reproduce_app.command("fig12")
def fig12_command(
    out: Annotated[Path, typer.Option("-o", "--out", help="Output image (PNG).")] = Path("fig12.png"),
    gait: Annotated[Path | None, typer.Option("--gait", help="Gait file (default: the packaged quad6 "
                                                             "gait).")] = None,
    frames: Annotated[int, typer.Option("--frames", help="Snapshots in the strip.")] = 6,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON document on stdout.")] = False,
) -> None:
    """Snapshot strip of the quad6 gait (paper Fig. 12), floor cells as ground markers."""
    _snapshots("fig12", out, gait, frames, as_json)


# -- gait optimize / best / export, reproduce fig10 (experiment store) ---------------------


def _info(report: IterationReport) -> str:
    best = report.best_fitness
    best_text = f"{100 * best:.2f} cm/s" if math.isfinite(best) else "-"
    return f"best {best_text}  {report.evals_per_s:.1f} eval/s"


def _fixed(items: list[str]) -> tuple[tuple[str, str], ...]:
    out: dict[str, str] = {}
    for item in items:
        joint, sep, mode = item.partition("=")
        if not sep or not joint or not mode:
            raise RoombotsError(f"--fix {item}: expected JOINT=MODE (mode: oscillation, rotation, locked)")
        if joint in out:
            raise RoombotsError(f"--fix {item}: joint {joint} is fixed twice")
        out[joint] = mode
    return tuple(sorted(out.items()))


@gait_app.command("optimize")
def optimize_command(
    robot: Annotated[str, typer.Argument(metavar="ROBOT", help="Built-in name or robot file.")],
    mode: Annotated[str, typer.Option("--mode", help="rotation, hybrid-rotation, oscillation or hybrid.")],
    seed: Annotated[int, typer.Option("--seed", help="Root seed of all randomness.")],
    db: Annotated[Path, typer.Option("--db", help="Experiment database (SQLite).")],
    optimizer: Annotated[str, typer.Option("--optimizer", help="pso (hybrid PSO), catcma or random.")] = "pso",
    particles: Annotated[int, typer.Option("--particles", help="Particles P per iteration.")] = 50,
    iterations: Annotated[int, typer.Option("--iterations", help="Iterations N (P x N evaluations).")] = 100,
    resume: Annotated[bool, typer.Option("--resume", help="Continue the newest run in --db (or --run).")] = False,
    run_id: Annotated[int | None, typer.Option("--run", help="Run to resume (default: the newest).")] = None,
    scheduler: Annotated[str, typer.Option("--scheduler", help="Dask scheduler address.")] = "",
    fix: Annotated[list[str] | None, typer.Option("--fix", help="Pre-assign JOINT=MODE (repeatable).")] = None,
    duration: Annotated[float, typer.Option("--duration", help="Simulated s per gait, settling included.")] = 12.0,
    threads: Annotated[int, typer.Option("--threads", help="MuJoCo threads (0: one per core).")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON document on stdout.")] = False,
) -> None:
    """Optimise a gait (paper Section V) and store every evaluation in --db; --resume continues
    a run after a crash with exactly the evaluations of an uninterrupted run."""
    from roombots.optimize.runs.experiment import Experiment, RunSpec, run_summary
    from roombots.optimize.runs.store import ExperimentStore

    _check_budget(seed=seed, particles=particles, iterations=iterations, duration=duration, threads=threads)
    check_output(db, flag="--db")
    spec = RunSpec(robot=robot, mode=mode, seed=seed, optimizer=optimizer, particles=particles,
                   iterations=iterations, fixed=_fixed(fix or []), duration_s=duration)
    if run_id is not None and not resume:
        raise RoombotsError("--run: only with --resume")
    with ExperimentStore.open(db) as store:
        target = run_id if run_id is not None else store.latest_run()
        if resume and target is not None:
            experiment = Experiment.resume(store, target, spec, scheduler=scheduler or None,
                                              threads=threads or None)
        else:
            experiment = Experiment.create(store, spec, scheduler=scheduler or None, threads=threads or None)
        with experiment, progress(f"{experiment.description.name} {mode} run {experiment.run_id}",
                                  total=spec.iterations, unit="iterations") as bar:
            bar.update(experiment.optimizer.iteration, info=_info(experiment.report()))

            def update(report: IterationReport) -> None:
                bar.update(report.iteration, info=_info(report))

            experiment.run(on_iteration=update)
            summary = run_summary(store, experiment)
    flag_short_window(summary, spec.evaluation)
    emit(summary, f"run {summary['run_id']}: {summary['evaluations']} evaluations, best "
                  f"{100 * (summary['best_speed_m_s'] or 0.0):.2f} cm/s ({db})", as_json=as_json)


@gait_app.command("best")
def best_command(
    db: Annotated[Path, typer.Option("--db", help="Experiment database (SQLite).")],
    out: Annotated[Path, typer.Option("-o", "--out", help="Gait file to write (JSON).")],
    run_id: Annotated[int | None, typer.Option("--run", help="Run id (default: the newest).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON document on stdout.")] = False,
) -> None:
    """Write the best gait of a run as a gait file (``roombots gait eval`` reproduces its fitness)."""
    from roombots.optimize.runs.experiment import best_gait_file
    from roombots.optimize.runs.store import ExperimentStore

    check_output(out, flag="-o", suffixes=(".json",))
    with ExperimentStore.open(db, create=False) as store:
        target = run_id if run_id is not None else store.latest_run()
        if target is None:
            raise RoombotsError(f"{db}: no runs stored")
        gait_file, best = best_gait_file(store, target)
    try:
        gait_file.save(out)
    except OSError as exc:
        raise RoombotsError(f"{out}: cannot write the gait file: {exc.strerror}") from exc
    doc = {"run_id": target, "out": str(out), "fitness": best.fitness, "iteration": best.iteration,
           "particle": best.particle}
    emit(doc, f"run {target}: best {100 * best.fitness:.2f} cm/s (iteration {best.iteration}, "
              f"particle {best.particle}) -> {out}", as_json=as_json)


@gait_app.command("export")
def export_command(
    db: Annotated[Path, typer.Option("--db", help="Experiment database (SQLite).")],
    out: Annotated[Path, typer.Option("-o", "--out", help="evals.csv, or .parquet (needs pyarrow).")],
    run_id: Annotated[list[int] | None, typer.Option("--run", help="Runs to export (default: all).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON document on stdout.")] = False,
) -> None:
    """Export the stored evaluations, one row each (a column per joint type and parameter)."""
    from roombots.optimize.runs.export import export_evaluations
    from roombots.optimize.runs.store import ExperimentStore

    check_output(out, flag="-o", suffixes=(".csv", ".parquet"))
    with ExperimentStore.open(db, create=False) as store:
        rows = export_evaluations(store, out, run_ids=run_id or None)
    emit({"out": str(out), "rows": rows}, f"wrote {rows} evaluations to {out}", as_json=as_json)


@reproduce_app.command("fig10")
def fig10_command(
    db: Annotated[Path, typer.Option("--db", help="Experiment database (resumed when it exists).")],
    out: Annotated[Path, typer.Option("-o", "--out", help="Output image (PNG); .csv and .json beside it.")] = Path(
        "fig10.png"),
    runs: Annotated[int, typer.Option("--runs", help="Runs per robot and mode (paper: 10).")] = 10,
    particles: Annotated[int, typer.Option("--particles", help="Particles (paper: 50).")] = 50,
    iterations: Annotated[int, typer.Option("--iterations", help="Iterations (paper: 100).")] = 100,
    duration: Annotated[float, typer.Option("--duration", help="Simulated s per gait.")] = 12.0,
    robots: Annotated[str, typer.Option("--robots", help="Comma-separated robots.")] = "PAR,PER,SRS,SRZ,quad6",
    modes: Annotated[str, typer.Option("--modes", help="Comma-separated modes.")] = (
        "rotation,hybrid-rotation,oscillation,hybrid"),
    seed: Annotated[int, typer.Option("--seed", help="Root seed (run r gets a seed derived from it).")] = 0,
    scheduler: Annotated[str, typer.Option("--scheduler", help="Dask scheduler address.")] = "",
    threads: Annotated[int, typer.Option("--threads", help="MuJoCo threads (0: one per core).")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON document on stdout.")] = False,
) -> None:
    """Best speed per robot and optimisation mode over repeated runs (paper Fig. 10)."""
    from roombots.optimize.runs.experiment import evaluation_settings
    from roombots.paper.figure10 import Fig10Options, reproduce_figure10

    _check_budget(seed=seed, particles=particles, iterations=iterations, duration=duration, threads=threads)
    check_count(runs, flag="--runs", maximum=10_000)
    check_output(db, flag="--db")
    check_output(out, flag="-o", suffixes=IMAGE_SUFFIXES)
    for beside in (out.with_suffix(".csv"), out.with_suffix(".json")):
        check_output(beside, flag="-o")
    options = Fig10Options(robots=_names(robots), modes=_names(modes), runs=runs, particles=particles,
                           iterations=iterations, duration_s=duration, seed=seed)
    with progress("fig10", total=options.total_iterations, unit="iterations") as bar:

        def update(label: str, done: int, report: IterationReport | None) -> None:
            bar.update(done, info=f"{label} {_info(report)}" if report is not None else label)

        doc = reproduce_figure10(db, out, options, on_progress=update, scheduler=scheduler or None,
                                 threads=threads or None)
    flag_short_window(doc, evaluation_settings(duration))
    emit(doc, f"wrote {doc['out']}, {doc['csv']}, {doc['json']} ({doc['new_evaluations']} new evaluations)",
         as_json=as_json)


def _check_budget(*, seed: int, particles: int, iterations: int, duration: float, threads: int) -> None:
    """The numbers of a run, checked before the store is opened (nothing is stored on a refusal)."""
    check_seed(seed)
    check_count(particles, flag="--particles", maximum=100_000)
    check_count(iterations, flag="--iterations", maximum=100_000)
    check_duration(duration)
    check_threads(threads)


def _names(text: str) -> tuple[str, ...]:
    """Comma-separated names, blanks dropped."""
    return tuple(n.strip() for n in text.split(",") if n.strip())
