"""The paper's budget (50 particles x 100 iterations, 12 s gaits) on PER and quad6.

Runs per robot: 3 seeds of every mode and baseline (issue plan: pure oscillation, pure rotation,
CatCMAwM, random search first, as they do not use the hybrid outer layer; then hybrid-rotation and
the fully hybrid PSO). Seeds are those of
``roombots reproduce fig10`` (run r: ``run_seed(root, r)``), so the hybrid runs are Fig. 10's
first runs. Everything is stored in one experiment database and resumed across sessions; stop
any time (SIGTERM or Ctrl-C in a terminal, --minutes: a run loses at most its current
iteration). The report shows progress, an ETA per robot and the best speeds beside the paper's
best-of-runs figures (PER 11 cm/s, quad6 33 cm/s; walking at most 21 cm/s). ``--fine`` also
re-simulates each run's best gait at its own timestep (it must reproduce the stored speed
exactly) and at a quarter of it, and prints the fine/coarse speed ratio; ``--json`` prints the
whole report as one JSON document on stdout. ``--report --json`` also writes the committed
results, ``benchmarks/results/paper_budget.json`` (``--results PATH``; see paper_budget_report.py):
per run the best gait as a gait file, per robot mean and best of each mode and baseline with the
peak speed ratio and robustness of each best gait, and the hybrid claims. ``--report`` never
creates a database: a missing one is a one-line refusal (exit 2).

    python benchmarks/bench_paper_budget.py [--db ~/.cache/roombots/paper_budget.db] [--minutes M]
                                            [--report] [--fine] [--json] [--results PATH]
                                            [--particles 50 --iterations 100]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import signal
import sys
import time
from pathlib import Path
from typing import Any

from paper_budget_report import match_run, results_document
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

from roombots.errors import RoombotsError
from roombots.optimize.runs.experiment import Experiment, RunSpec, best_gait_file
from roombots.optimize.runs.store import DONE, ExperimentStore
from roombots.paper.figure10 import PAPER_BEST_M_S, PAPER_WALKING_MAX_M_S, run_seed
from roombots.sim.fidelity import timestep_check

ROBOTS = ("PER", "quad6")
RESULTS = Path(__file__).resolve().parent / "results" / "paper_budget.json"


def default_db() -> Path:
    """``paper_budget.db`` in ``$ROOMBOTS_CACHE_DIR``, else ``~/.cache/roombots``: outside the
    work tree, so a fresh checkout of the project resumes the same run."""
    base = os.environ.get("ROOMBOTS_CACHE_DIR") or str(Path.home() / ".cache" / "roombots")
    return Path(base) / "paper_budget.db"


def plan(particles: int, iterations: int, duration_s: float, root: int) -> list[RunSpec]:
    """The benchmark's runs, in the order they are run: 3 seeds of every mode and baseline per
    robot. The runs that do not use the hybrid outer layer come first (pure oscillation, pure
    rotation, CatCMAwM, random search), so a change of the outer layer leaves them valid; then
    hybrid-rotation and the fully hybrid PSO."""
    specs = []
    for robot in ROBOTS:
        def run(mode: str, seed: int, optimizer: str = "hybrid-pso", robot: str = robot) -> RunSpec:
            return RunSpec(robot=robot, mode=mode, seed=seed, optimizer=optimizer, particles=particles,
                           iterations=iterations, duration_s=duration_s)

        seeds = [run_seed(root, r) for r in range(3)]
        specs += [run(m, s) for m in ("oscillation", "rotation") for s in seeds]
        specs += [run("hybrid", s, o) for o in ("catcma", "random") for s in seeds]
        specs += [run(m, s) for m in ("hybrid-rotation", "hybrid") for s in seeds]
    return specs


def timestep_row(store: ExperimentStore, run_id: int) -> dict[str, Any]:
    """The run's best gait re-simulated at its timestep and at a quarter of it."""
    gf, best = best_gait_file(store, run_id)
    c = timestep_check(gf.gait, gf.settings)
    return {"stored_m_s": best.fitness, "resimulated_m_s": c.coarse.fitness,
            "reproduces": c.coarse.fitness == best.fitness, "fine_m_s": c.fine.fitness,
            "fine_status": c.fine.status, "coarse_status": c.coarse.status,
            "fine_over_coarse": c.ratio, "timestep_s": c.coarse_timestep_s}


def type_counts(modes: dict[str, str]) -> dict[str, int]:
    """How many joints of a gait take each movement type."""
    counts: dict[str, int] = {}
    for t in modes.values():
        counts[t] = counts.get(t, 0) + 1
    return dict(sorted(counts.items()))


def collect(store: ExperimentStore, specs: list[RunSpec], *, fine: bool) -> list[dict[str, Any]]:
    """One row per planned run: progress, best speed, the paper's figure, the timestep check."""
    rows = []
    stored = store.runs()
    for s in specs:
        matched = match_run(stored, s)
        run_id = None if matched is None else matched.id
        best = None if run_id is None else store.best(run_id)
        row: dict[str, Any] = {
            "robot": s.robot, "mode": s.mode, "optimizer": s.optimizer, "seed": s.seed, "run_id": run_id,
            "evaluations": 0 if run_id is None else store.count(run_id), "budget": s.particles * s.iterations,
            "seconds": 0.0 if run_id is None else store.seconds(run_id),
            "done": run_id is not None and store.run(run_id).status == DONE,
            "best_m_s": None if best is None else best.fitness,
            "best_types": None if best is None else type_counts(best.modes),
            "paper_best_m_s": PAPER_BEST_M_S.get((s.robot, s.mode)) if s.optimizer == "hybrid-pso" else None}
        if fine and run_id is not None and best is not None:
            row["timestep"] = timestep_row(store, run_id)
        rows.append(row)
    return rows


def progress_by_robot(rows: list[dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Per robot: evaluations done and planned, evaluations per second of stored wall time, ETA."""
    out = {}
    for robot in ROBOTS:
        mine = [r for r in rows if r["robot"] == robot]
        done = sum(r["evaluations"] for r in mine)
        seconds = sum(r["seconds"] for r in mine)
        rate = done / seconds if seconds > 0 else math.nan
        left = sum(r["budget"] for r in mine) - done
        out[robot] = {"evaluations": done, "budget": done + left, "evals_per_s": rate,
                      "eta_h": 0.0 if left == 0 else (left / rate / 3600 if rate > 0 else math.inf)}
    return out


def hybrid_claim(rows: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """The paper's claim, "fully hybrid is never worse than the other modes on average", per
    robot and restricted mode or baseline (finished runs only): the mean best speed of the fully
    hybrid PSO's seeds against the mean best speed of that mode's or baseline's seeds."""
    out: dict[str, dict[str, Any]] = {}
    for robot in ROBOTS:
        done = [r for r in rows if r["robot"] == robot and r["done"]]
        hybrid = [r["best_m_s"] for r in done if r["mode"] == "hybrid" and r["optimizer"] == "hybrid-pso"]
        if not hybrid:
            continue
        groups: dict[str, list[float]] = {}
        for r in done:
            if r["mode"] == "hybrid" and r["optimizer"] == "hybrid-pso":
                continue
            label = r["mode"] if r["optimizer"] == "hybrid-pso" else r["optimizer"]
            groups.setdefault(label, []).append(r["best_m_s"])
        mean = sum(hybrid) / len(hybrid)
        for label, speeds in groups.items():
            other = sum(speeds) / len(speeds)
            out[f"{robot} {label}"] = {"hybrid_mean_m_s": mean, "hybrid_seeds": len(hybrid),
                                       "mode_mean_m_s": other, "mode_seeds": len(speeds),
                                       "hybrid_not_worse": mean >= other}
    return out


def cm(v: float | None) -> str:
    """A speed in cm/s for the table, '-' when missing."""
    return "-" if v is None else f"{100 * v:.2f}"


def strict_json(value: Any) -> Any:
    """``value`` with NaN and infinities (an unknown rate or ETA) as null: strict JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: strict_json(v) for k, v in value.items()}
    if isinstance(value, list):
        return [strict_json(v) for v in value]
    return value


def print_report(doc: dict[str, Any]) -> None:
    """The report as a table on stdout."""
    print(f"{'robot':6} {'mode':16} {'optimizer':10} {'seed':>10} {'evals':>11} {'best cm/s':>9} {'paper':>6}"
          f" {'dt/4 cm/s':>9} {'ratio':>6}  types")
    for r in doc["runs"]:
        t = r.get("timestep")
        paper = "" if r["paper_best_m_s"] is None else f"{100 * r['paper_best_m_s']:.0f}"
        fine = f"{cm(t['fine_m_s']):>9} {t['fine_over_coarse']:>6.3f}" if t else f"{'':>9} {'':>6}"
        flag = "" if not t or t["reproduces"] else " (re-simulation differs)"
        types = "" if r["best_types"] is None else " ".join(f"{k}:{v}" for k, v in r["best_types"].items())
        print(f"{r['robot']:6} {r['mode']:16} {r['optimizer']:10} {r['seed']:>10} "
              f"{r['evaluations']:>5}/{r['budget']:<5} {cm(r['best_m_s']):>9} {paper:>6} {fine}  "
              f"{types}{' done' if r['done'] else ''}{flag}")
    for robot, p in doc["progress"].items():
        print(f"{robot}: {p['evaluations']}/{p['budget']} evaluations, {p['evals_per_s']:.1f} eval/s "
              f"(stored wall time), ETA {p['eta_h']:.2f} h")
    for key, c in doc["hybrid_claim"].items():
        verdict = "holds" if c["hybrid_not_worse"] else "FAILS"
        print(f"fully hybrid never worse than {key}: hybrid mean of {c['hybrid_seeds']} seeds "
              f"{cm(c['hybrid_mean_m_s'])} vs mean of {c['mode_seeds']} seeds {cm(c['mode_mean_m_s'])} cm/s, "
              f"{verdict}")
    print(f"paper: PER oscillation 11 cm/s, quad6 hybrid 33 cm/s; walking at most "
          f"{100 * PAPER_WALKING_MAX_M_S:.0f} cm/s (quad6)")


def print_markdown(doc: dict[str, Any]) -> None:
    """The report as the Markdown table of docs/optimize.md."""
    print("| robot | mode | optimizer | seed | evaluations | best speed (cm/s) | joint types of the best | "
          "speed at dt/4 (cm/s) | dt/4 over dt | paper (best of runs) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in doc["runs"]:
        t = r.get("timestep")
        types = "" if r["best_types"] is None else ", ".join(f"{v} {k}" for k, v in r["best_types"].items())
        evals = f"{r['evaluations']}" + ("" if r["done"] else f" of {r['budget']}")
        paper = "" if r["paper_best_m_s"] is None else f"{100 * r['paper_best_m_s']:.0f} cm/s"
        fine = "" if not t else cm(t["fine_m_s"])
        ratio = "" if not t else f"{t['fine_over_coarse']:.3f}"
        print(f"| {r['robot']} | {r['mode']} | {r['optimizer']} | {r['seed']} | {evals} | {cm(r['best_m_s'])} | "
              f"{types} | {fine} | {ratio} | {paper} |")
    print()
    for key, c in doc["hybrid_claim"].items():
        verdict = "holds" if c["hybrid_not_worse"] else "does not hold"
        print(f"- fully hybrid vs {key}: mean of {c['hybrid_seeds']} hybrid seeds {cm(c['hybrid_mean_m_s'])} cm/s "
              f"vs mean of {c['mode_seeds']} seeds {cm(c['mode_mean_m_s'])} cm/s: {verdict}")


def run_all(store: ExperimentStore, specs: list[RunSpec], minutes: float) -> None:
    """Run (or resume) every planned run until done or the wall-time limit, with a progress bar
    on stderr; SIGTERM stops between iterations."""
    deadline = time.monotonic() + 60 * minutes
    stop = {"requested": False}
    signal.signal(signal.SIGTERM, lambda *_: stop.update(requested=True))

    def should_stop() -> bool:
        return stop["requested"] or time.monotonic() >= deadline

    total = sum(s.particles * s.iterations for s in specs)
    done = sum(store.count(i) for s in specs if (i := store.find_run(s.to_json())) is not None)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
    with Progress(*columns, console=None, transient=False) as bar:
        task = bar.add_task("paper budget", total=total, completed=done)
        for spec in specs:
            if should_stop():
                break
            with Experiment.open(store, spec) as exp:
                if exp.done:
                    continue
                label = f"{spec.robot} {spec.mode} {spec.optimizer} {spec.seed}"
                start = exp.optimizer.evaluations

                def advance(rep: Any, label: str = label, base: int = done - start) -> None:
                    bar.update(task, completed=base + rep.evaluations,
                               description=f"{label}: best {100 * rep.best_fitness:.2f} cm/s, "
                                           f"{rep.evals_per_s:.1f} eval/s")

                exp.run(on_iteration=advance, should_stop=should_stop)
                done += exp.optimizer.evaluations - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--db", type=Path, default=default_db(),
                        help="experiment database (default $ROOMBOTS_CACHE_DIR or ~/.cache/roombots)")
    parser.add_argument("--minutes", type=float, default=math.inf, help="stop after this wall time")
    parser.add_argument("--report", action="store_true", help="only report what is stored")
    parser.add_argument("--fine", action="store_true",
                        help="re-simulate each best gait at its timestep and a quarter of it")
    parser.add_argument("--json", action="store_true", help="the report as one JSON document on stdout")
    parser.add_argument("--markdown", action="store_true", help="the report as the Markdown table of the docs")
    parser.add_argument("--particles", type=int, default=50)
    parser.add_argument("--iterations", type=int, default=100)
    parser.add_argument("--duration", type=float, default=12.0, help="simulated s per gait")
    parser.add_argument("--seed", type=int, default=0, help="root seed")
    parser.add_argument("--results", type=Path, default=RESULTS,
                        help="where --report --json writes the results document (default benchmarks/results/)")
    args = parser.parse_args()
    specs = plan(args.particles, args.iterations, args.duration, args.seed)
    try:
        store = ExperimentStore.open(args.db, create=not args.report)
    except RoombotsError as exc:
        print(f"--db: {exc}", file=sys.stderr)
        raise SystemExit(2) from None
    with store:
        if not args.report:
            try:
                run_all(store, specs, args.minutes)
            except KeyboardInterrupt:
                print("interrupted; resume with the same command", file=sys.stderr)
        rows = collect(store, specs, fine=args.fine)
        if args.report and args.json:
            results = results_document(store, specs, ROBOTS)
            args.results.parent.mkdir(parents=True, exist_ok=True)
            args.results.write_text(json.dumps(strict_json(results), indent=1, allow_nan=False) + "\n")
    doc = {"db": str(args.db), "runs": rows, "progress": progress_by_robot(rows),
           "hybrid_claim": hybrid_claim(rows),
           "paper": {"best_of_runs_m_s": {f"{r} {m}": v for (r, m), v in PAPER_BEST_M_S.items()},
                     "walking_max_m_s": PAPER_WALKING_MAX_M_S}}
    if args.json:
        print(json.dumps(strict_json(doc), allow_nan=False))
    elif args.markdown:
        print_markdown(doc)
    else:
        print_report(doc)


if __name__ == "__main__":
    main()
