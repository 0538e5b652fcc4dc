"""Paper Fig. 10: best speed per robot and optimisation mode over repeated runs.

Robots x modes x runs, each run a hybrid PSO of its own seed, all stored in one experiment
database. Run r of every robot and mode has the seed ``run_seed(root, r)``, so it can be
repeated alone with ``roombots gait optimize ROBOT --mode MODE --seed <that seed>``. A second
invocation skips the completed runs and resumes the interrupted ones.

Summary per robot and mode: mean and sample standard deviation (ddof = 1; 0 for one run) of
the runs' best speeds, and the best over runs (the paper reports best-of-runs figures).
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from roombots.errors import RoombotsError
from roombots.optimize.core.modes import OPTIMISATION_MODES
from roombots.optimize.runs.experiment import Experiment, IterationReport, RunSpec, check_spec, evaluation_settings
from roombots.optimize.runs.store import DONE, ExperimentStore
from roombots.robot.loader import load_robot
from roombots.sim.executors import Executor, make_executor

FIG10_ROBOTS = ("PAR", "PER", "SRS", "SRZ", "quad6")
FIG10_MODES = ("rotation", "hybrid-rotation", "oscillation", "hybrid")

#: the paper's reported best-of-runs speeds (m/s), by (robot, mode)
PAPER_BEST_M_S: dict[tuple[str, str], float] = {("PER", "oscillation"): 0.11, ("quad6", "hybrid"): 0.33}
#: the paper: "a walking gait reaches at most 21 cm/s" (quad6)
PAPER_WALKING_MAX_M_S = 0.21

ProgressCallback = Callable[[str, int, IterationReport | None], None]
"""(label of the current run, iterations done in the whole sweep, last report)."""


def run_seed(root: int, run: int) -> int:
    """Seed of run ``run``: a 32-bit integer from ``SeedSequence(root, spawn_key=(run,))``."""
    return int(np.random.SeedSequence(root, spawn_key=(run,)).generate_state(1, dtype=np.uint32)[0])


@dataclass(frozen=True, kw_only=True)
class Fig10Options:
    """The sweep (paper: 5 robots x 4 modes x 10 runs of 50 particles x 100 iterations)."""

    robots: tuple[str, ...] = FIG10_ROBOTS
    modes: tuple[str, ...] = FIG10_MODES
    runs: int = 10
    """Runs per robot and mode."""
    particles: int = 50
    iterations: int = 100
    duration_s: float = 12.0
    """Simulated seconds per gait (s)."""
    seed: int = 0
    """Root seed."""
    optimizer: str = "hybrid-pso"

    def __post_init__(self) -> None:
        if not self.robots:
            raise RoombotsError("--robots: give at least one name")
        if not self.modes:
            raise RoombotsError("--modes: give at least one name")
        if self.runs < 1:
            raise RoombotsError(f"--runs: need at least 1 run, got {self.runs}")
        for mode in self.modes:
            if mode not in OPTIMISATION_MODES:
                raise RoombotsError(f"--modes: mode {mode!r} is unknown (choose {', '.join(OPTIMISATION_MODES)})")
        for robot in self.robots:
            load_robot(robot)
        evaluation_settings(self.duration_s)

    def spec(self, robot: str, mode: str, run: int) -> RunSpec:
        """The run ``run`` of a robot and mode."""
        return RunSpec(robot=robot, mode=mode, seed=run_seed(self.seed, run), optimizer=self.optimizer,
                       particles=self.particles, iterations=self.iterations, duration_s=self.duration_s)

    def specs(self) -> list[RunSpec]:
        """Every run, robot-major."""
        return [self.spec(r, m, k) for r in self.robots for m in self.modes for k in range(self.runs)]

    @property
    def total_iterations(self) -> int:
        """Iterations of the whole sweep (what a progress bar counts)."""
        return len(self.robots) * len(self.modes) * self.runs * self.iterations


def run_fig10(store: ExperimentStore, options: Fig10Options, *, on_progress: ProgressCallback | None = None,
              scheduler: str | None = None, threads: int | None = None) -> int:
    """Run (or resume) every run of the sweep; returns the number of new evaluations."""
    specs = options.specs()
    for spec in specs:  # every input checked before anything runs
        check_spec(spec)
    executors: dict[str, Executor] = {}
    new = 0
    done_iterations = 0
    try:
        for spec in specs:
            label = f"{spec.robot} {spec.mode} seed {spec.seed}"
            run_id = store.find_run(spec.to_json())
            if run_id is not None and store.run(run_id).status == DONE:
                done_iterations += spec.iterations
                if on_progress is not None:
                    on_progress(label, done_iterations, None)
                continue
            if spec.robot not in executors:
                executors[spec.robot] = make_executor(load_robot(spec.robot), spec.evaluation,
                                                      scheduler=scheduler, threads=threads)
            experiment = Experiment.open(store, spec, executor=executors[spec.robot])
            base = done_iterations

            def report(r: IterationReport, label: str = label, base: int = base) -> None:
                if on_progress is not None:
                    on_progress(label, base + r.iteration, r)

            experiment.run(on_iteration=report)
            new += experiment.new_evaluations
            done_iterations += spec.iterations
    finally:
        for executor in executors.values():
            executor.close()
    return new


def fig10_document(store: ExperimentStore, options: Fig10Options) -> dict[str, Any]:
    """Summary rows (robot, mode, runs, mean, std, best in m/s) and the paper's figures."""
    rows = []
    for robot in options.robots:
        for mode in options.modes:
            bests: list[tuple[float, int]] = []
            for k in range(options.runs):
                spec = options.spec(robot, mode, k)
                run_id = store.find_run(spec.to_json())
                if run_id is None or store.run(run_id).status != DONE:
                    continue
                best = store.best(run_id)
                if best is not None:
                    bests.append((best.fitness, run_id))
            values = np.array([b[0] for b in bests], dtype=float)
            top = max(bests, default=None, key=lambda b: b[0])
            rows.append({"robot": robot, "mode": mode, "runs": len(bests),
                         "mean_m_s": float(values.mean()) if len(values) else None,
                         "std_m_s": float(values.std(ddof=1)) if len(values) > 1 else (0.0 if len(values) else None),
                         "best_m_s": None if top is None else top[0], "best_run_id": None if top is None else top[1],
                         "paper_best_m_s": PAPER_BEST_M_S.get((robot, mode))})
    paper = {"best_of_runs_m_s": [{"robot": r, "mode": m, "best_m_s": v} for (r, m), v in PAPER_BEST_M_S.items()],
             "walking_max_m_s": PAPER_WALKING_MAX_M_S,
             "note": "best-of-runs figures: PER oscillation 11 cm/s, quad6 hybrid 33 cm/s; walking at most 21 cm/s"}
    settings = {"runs": options.runs, "particles": options.particles, "iterations": options.iterations,
                "duration_s": options.duration_s, "seed": options.seed, "optimizer": options.optimizer}
    return {"rows": rows, "paper": paper, "settings": settings}


def write_summary(doc: dict[str, Any], out: Path, *, new_evaluations: int) -> tuple[Path, Path]:
    """``<out>.csv`` and ``<out>.json`` beside the figure."""
    csv_path, json_path = out.with_suffix(".csv"), out.with_suffix(".json")
    columns = ("robot", "mode", "runs", "mean_m_s", "std_m_s", "best_m_s", "best_run_id", "paper_best_m_s")
    with csv_path.open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(columns)
        for row in doc["rows"]:
            writer.writerow(["" if row[c] is None else row[c] for c in columns])
    json_path.write_text(json.dumps(doc | {"new_evaluations": new_evaluations}, indent=2) + "\n")
    return csv_path, json_path


def draw_fig10(doc: dict[str, Any], out: Path) -> None:
    """Grouped bars per robot: mean best speed per mode with its standard deviation, the best
    over runs (diamond) and the paper's best-of-runs figures (star; walking maximum dashed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = doc["rows"]
    robots = list(dict.fromkeys(r["robot"] for r in rows))
    modes = list(dict.fromkeys(r["mode"] for r in rows))
    width = 0.8 / len(modes)
    fig, ax = plt.subplots(figsize=(max(6.0, 1.6 * len(robots) + 2), 4.5))
    for j, mode in enumerate(modes):
        xs = [i + (j - (len(modes) - 1) / 2) * width for i in range(len(robots))]
        cells = [next(r for r in rows if r["robot"] == robot and r["mode"] == mode) for robot in robots]
        mean = [100 * (c["mean_m_s"] or 0.0) for c in cells]
        std = [100 * (c["std_m_s"] or 0.0) for c in cells]
        ax.bar(xs, mean, width * 0.92, yerr=std, capsize=3, color=f"C{j}", label=f"{mode} (mean +- std)")
        best = [100 * c["best_m_s"] if c["best_m_s"] is not None else math.nan for c in cells]
        ax.scatter(xs, best, marker="D", s=22, color="k", zorder=3, label="best of runs" if j == 0 else None)
        paper = [100 * c["paper_best_m_s"] if c["paper_best_m_s"] is not None else math.nan for c in cells]
        if any(not math.isnan(p) for p in paper):
            ax.scatter(xs, paper, marker="*", s=110, color="gold", edgecolor="k", zorder=4,
                       label="paper best of runs" if not ax.get_legend_handles_labels()[1].count(
                           "paper best of runs") else None)
    if "quad6" in robots:
        i = robots.index("quad6")
        ax.hlines(100 * PAPER_WALKING_MAX_M_S, i - 0.45, i + 0.45, colors="0.3", linestyles="--",
                  label="paper: walking max (quad6)")
    ax.set_xticks(range(len(robots)), robots)
    ax.set_ylabel("best speed of a run (cm/s)")
    ax.set_ylim(bottom=0)
    s = doc["settings"]
    ax.set_title(f"Gait speed per robot and mode (paper Fig. 10): {s['runs']} runs, "
                 f"{s['particles']} x {s['iterations']}, {s['duration_s']:g} s gaits", fontsize=10)
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def reproduce_figure10(db: Path, out: Path, options: Fig10Options, *, on_progress: ProgressCallback | None = None,
                    scheduler: str | None = None, threads: int | None = None) -> dict[str, Any]:
    """Run (or resume) the sweep in the database ``db``, draw the figure into ``out`` and write its
    ``.csv`` and ``.json`` beside it; returns the summary with the paths and the new evaluations."""
    with ExperimentStore.open(db) as store:
        new = run_fig10(store, options, on_progress=on_progress, scheduler=scheduler, threads=threads)
        doc = fig10_document(store, options)
    try:
        draw_fig10(doc, out)
        paths = write_summary(doc, out, new_evaluations=new)
    except OSError as exc:
        raise RoombotsError(f"{out}: cannot write the figure or its summary: {exc.strerror}") from exc
    return doc | {"out": str(out), "csv": str(paths[0]), "json": str(paths[1]), "new_evaluations": new}
