"""``roombots reproduce fig9`` (mutation probabilities, paper Fig. 9), ``roombots gait optimize``,
``gait best``, ``gait export`` and ``roombots reproduce fig10`` (the experiment store)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from roombots.cli.apps import gait_app, reproduce_app
from roombots.cli.common import emit_json, err_console
from roombots.errors import RoombotsError
from roombots.optimize.hybrid.schedule import ScheduleOptions, schedule_curves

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
    if iterations < 2:
        raise RoombotsError(f"--iterations: need at least 2 iterations, got {iterations}")
    options = ScheduleOptions()
    pe, pl, pg = schedule_curves(iterations, options)
    try:
        draw_fig9(pe, pl, pg, out)
    except OSError as exc:
        raise RoombotsError(f"{out}: cannot write the image: {exc.strerror}") from exc
    if as_json:
        emit_json({"out": str(out), "iterations": iterations, "P_e": pe, "P_l": pl, "P_g": pg})
    else:
        typer.echo(f"wrote {out}")


def draw_fig9(pe: list[float], pl: list[float], pg: list[float], out: Path) -> None:
    """One panel: the three probabilities and their sum against the iteration."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = list(range(len(pe)))
    total = [a + b + c for a, b, c in zip(pe, pl, pg, strict=True)]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, pe, lw=1.8, label="P_e exploration (sigmoid)")
    ax.plot(t, pl, lw=1.8, label="P_l local best (gaussian)")
    ax.plot(t, pg, lw=1.8, label="P_g global best (sigmoid)")
    ax.plot(t, total, lw=1.0, ls="--", color="0.4", label="P_e + P_l + P_g")
    ax.set_xlabel("iteration")
    ax.set_ylabel("probability per joint and iteration")
    ax.set_xlim(0, len(pe) - 1)
    ax.set_ylim(0, max(max(total) * 1.4, 0.05))
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title("Mutation probabilities of the hybrid optimizer (paper Fig. 9)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


# -- gait optimize / best / export, reproduce fig10 (experiment store) ---------------------


def _progress_columns() -> tuple[Any, ...]:
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    return (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[info]}"),
            TimeElapsedColumn(), TimeRemainingColumn())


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
    from rich.progress import Progress

    from roombots.optimize.runs.experiment import Experiment, RunSpec, run_summary
    from roombots.optimize.runs.store import ExperimentStore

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
        with experiment, Progress(*_progress_columns(), console=err_console, transient=as_json) as progress:
            task = progress.add_task(f"{experiment.description.name} {mode} run {experiment.run_id}",
                                     total=spec.iterations, completed=experiment.optimizer.iteration,
                                     info=_info(experiment.report()))

            def update(report: IterationReport) -> None:
                progress.update(task, completed=report.iteration, info=_info(report))

            experiment.run(on_iteration=update)
            summary = run_summary(store, experiment)
    if as_json:
        emit_json(summary)
    else:
        typer.echo(f"run {summary['run_id']}: {summary['evaluations']} evaluations, best "
                   f"{100 * (summary['best_speed_m_s'] or 0.0):.2f} cm/s ({db})")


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
    if as_json:
        emit_json(doc)
    else:
        typer.echo(f"run {target}: best {100 * best.fitness:.2f} cm/s (iteration {best.iteration}, "
                   f"particle {best.particle}) -> {out}")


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

    with ExperimentStore.open(db, create=False) as store:
        rows = export_evaluations(store, out, run_ids=run_id or None)
    if as_json:
        emit_json({"out": str(out), "rows": rows})
    else:
        typer.echo(f"wrote {rows} evaluations to {out}")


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
    from rich.progress import Progress

    from roombots.optimize.runs.store import ExperimentStore
    from roombots.paper.fig10 import Fig10Options, draw_fig10, fig10_document, run_fig10, write_summary

    options = Fig10Options(robots=_names(robots, "--robots"), modes=_names(modes, "--modes"), runs=runs,
                           particles=particles, iterations=iterations, duration_s=duration, seed=seed)
    with ExperimentStore.open(db) as store, Progress(*_progress_columns(), console=err_console,
                                                     transient=as_json) as progress:
        total = len(options.specs()) * iterations
        task = progress.add_task("fig10", total=total, info="")

        def update(label: str, done: int, report: IterationReport | None) -> None:
            progress.update(task, completed=done, description=f"fig10 {label}",
                            info=_info(report) if report is not None else "")

        new = run_fig10(store, options, on_progress=update, scheduler=scheduler or None, threads=threads or None)
        rows = fig10_document(store, options)
    try:
        draw_fig10(rows, out)
        paths = write_summary(rows, out, new_evaluations=new)
    except OSError as exc:
        raise RoombotsError(f"{out}: cannot write the figure or its summary: {exc.strerror}") from exc
    if as_json:
        emit_json(rows | {"out": str(out), "csv": str(paths[0]), "json": str(paths[1]), "new_evaluations": new})
    else:
        typer.echo(f"wrote {out}, {paths[0]}, {paths[1]} ({new} new evaluations)")


def _names(text: str, option: str) -> tuple[str, ...]:
    names = tuple(n.strip() for n in text.split(",") if n.strip())
    if not names:
        raise RoombotsError(f"{option}: give at least one name")
    return names
