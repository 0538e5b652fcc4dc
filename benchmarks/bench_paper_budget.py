"""The paper's budget (50 particles x 100 iterations, 12 s gaits) on PER and quad6.

Runs per robot: hybrid PSO in the fully hybrid mode with 3 seeds; with 1 seed each, CatCMAwM
and random search (fully hybrid) and hybrid PSO in the other three modes. Seeds are those of
``roombots reproduce fig10`` (run r: ``run_seed(root, r)``), so the hybrid runs are Fig. 10's
first runs. Everything is stored in one experiment database and resumed across sessions; stop
any time (Ctrl-C, --minutes). The report shows progress, an ETA and the best speeds beside the
paper's best-of-runs figures (PER 11 cm/s, quad6 33 cm/s; walking at most 21 cm/s).

    python benchmarks/bench_paper_budget.py [--db ~/.cache/roombots/paper_budget.db] [--minutes M]
                                            [--report] [--particles 50 --iterations 100]
"""

from __future__ import annotations

import argparse
import math
import os
import time
from pathlib import Path

from roombots.optimize.experiment import Experiment, RunSpec
from roombots.optimize.fig10 import PAPER_BEST_M_S, PAPER_WALKING_MAX_M_S, run_seed
from roombots.optimize.store import DONE, ExperimentStore

ROBOTS = ("PER", "quad6")


def default_db() -> Path:
    """``paper_budget.db`` in ``$ROOMBOTS_CACHE_DIR``, else ``~/.cache/roombots``: outside the
    work tree, so a fresh checkout of the project resumes the same run."""
    base = os.environ.get("ROOMBOTS_CACHE_DIR") or str(Path.home() / ".cache" / "roombots")
    return Path(base) / "paper_budget.db"


def plan(particles: int, iterations: int, duration_s: float, root: int) -> list[RunSpec]:
    """The benchmark's runs, in the order they are run."""
    specs = []
    for robot in ROBOTS:
        def run(mode: str, seed: int, optimizer: str = "hybrid-pso", robot: str = robot) -> RunSpec:
            return RunSpec(robot=robot, mode=mode, seed=seed, optimizer=optimizer, particles=particles,
                           iterations=iterations, duration_s=duration_s)

        specs += [run("hybrid", run_seed(root, r)) for r in range(3)]
        specs += [run("hybrid", run_seed(root, 0), o) for o in ("catcma", "random")]
        specs += [run(m, run_seed(root, 0)) for m in ("rotation", "hybrid-rotation", "oscillation")]
    return specs


def report(store: ExperimentStore, specs: list[RunSpec]) -> None:
    """Progress, ETA and best speeds per run."""
    total = sum(s.particles * s.iterations for s in specs)
    done_evals, seconds = 0, 0.0
    print(f"{'robot':6} {'mode':16} {'optimizer':10} {'seed':>10} {'evals':>11} {'best cm/s':>9} {'paper':>7}")
    for s in specs:
        run_id = store.find_run(s.to_json())
        n = 0 if run_id is None else store.count(run_id)
        best = None if run_id is None else store.best(run_id)
        done_evals += n
        seconds += 0.0 if run_id is None else store.seconds(run_id)
        paper = PAPER_BEST_M_S.get((s.robot, s.mode))
        status = "" if run_id is None else (" done" if store.run(run_id).status == DONE else "")
        print(f"{s.robot:6} {s.mode:16} {s.optimizer:10} {s.seed:>10} {n:>5}/{s.particles * s.iterations:<5} "
              f"{'-' if best is None else f'{100 * best.fitness:.2f}':>9} "
              f"{'' if paper is None else f'{100 * paper:.0f}':>7}{status}")
    rate = done_evals / seconds if seconds > 0 else math.nan
    eta = (total - done_evals) / rate if rate > 0 else math.inf
    print(f"{done_evals}/{total} evaluations, {rate:.1f} eval/s (simulation time), "
          f"ETA {eta / 3600:.2f} h; paper: walking at most {100 * PAPER_WALKING_MAX_M_S:.0f} cm/s (quad6)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--db", type=Path, default=default_db(),
                        help="experiment database (default $ROOMBOTS_CACHE_DIR or ~/.cache/roombots)")
    parser.add_argument("--minutes", type=float, default=math.inf, help="stop after this wall time")
    parser.add_argument("--report", action="store_true", help="only report what is stored")
    parser.add_argument("--particles", type=int, default=50)
    parser.add_argument("--iterations", type=int, default=100)
    parser.add_argument("--duration", type=float, default=12.0, help="simulated s per gait")
    parser.add_argument("--seed", type=int, default=0, help="root seed")
    args = parser.parse_args()
    specs = plan(args.particles, args.iterations, args.duration, args.seed)
    deadline = time.monotonic() + 60 * args.minutes
    with ExperimentStore.open(args.db) as store:
        try:
            for spec in [] if args.report else specs:
                if time.monotonic() >= deadline:
                    break
                with Experiment.open(store, spec) as exp:
                    if exp.done:
                        continue
                    print(f"{spec.robot} {spec.mode} {spec.optimizer} seed {spec.seed}: "
                          f"from iteration {exp.optimizer.iteration}", flush=True)
                    exp.run(should_stop=lambda: time.monotonic() >= deadline)
        except KeyboardInterrupt:
            print("interrupted; resume with the same command")
        report(store, specs)


if __name__ == "__main__":
    main()
