"""The hybrid optimizer's outer layer, redesigned against the old one (docs/optimize.md, "Diversity
of the outer layer"), beside the purely oscillatory PSO, at the same reduced budget and seeds.

Per seed (Fig. 10's: run r uses ``run_seed(root, r)``) and variant: the best speed, the joint
types of the best gait, the evaluations spent in the all-oscillation combination and the largest
number of particles sharing one combination at the last iteration. Variants: ``new`` (the
default ``HybridOptions``), ``legacy`` (``HybridOptions.legacy()``, the outer layer before the
redesign), ``oscillation`` (mode oscillation: the restricted mode to beat). No database; CPU
seconds per run are printed (load-independent), progress goes to stderr.

    nice -n 5 python benchmarks/bench_outer_layer.py [--robot PER] [--particles 20] [--iterations 24]
        [--duration 6] [--seeds 3] [--variants new,legacy,oscillation] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from typing import Any

from roombots.optimize.core.candidates import EvalResult
from roombots.optimize.hybrid.hybrid_pso import HybridOptions, HybridPSO
from roombots.optimize.runs.experiment import RunSpec, gait_space
from roombots.optimize.runs.factory import make_optimizer
from roombots.paper.figure10 import run_seed
from roombots.robot.loader import load_robot
from roombots.sim.controller import GaitController
from roombots.sim.executors import make_executor
from roombots.sim.gait import Gait

VARIANTS = {"new": ("hybrid", HybridOptions()), "legacy": ("hybrid", HybridOptions.legacy()),
            "oscillation": ("oscillation", HybridOptions())}


def one_run(robot: str, variant: str, seed: int, particles: int, iterations: int, duration_s: float) -> dict[str, Any]:
    """One optimisation, in process; speeds in cm/s."""
    mode, options = VARIANTS[variant]
    spec = RunSpec(robot=robot, mode=mode, seed=seed, particles=particles, iterations=iterations,
                   duration_s=duration_s)
    desc = load_robot(robot)
    space = gait_space(desc, GaitController.build(desc, spec.evaluation))
    opt = make_optimizer("hybrid-pso", space, mode=mode, seed=seed, particles=particles, iterations=iterations,
                         hybrid_options=options)
    executor = make_executor(desc, spec.evaluation, threads=1)
    start, all_osc = time.process_time(), 0
    try:
        while not opt.done:
            cands = opt.ask()
            all_osc += sum(all(m == "oscillation" for m in c.modes) for c in cands)
            res = executor.evaluate([Gait.from_params(robot=desc.name, joints=space.joints, modes=c.modes,
                                                      params=c.params) for c in cands])
            opt.tell([EvalResult(fitness=r.fitness, status=r.status, seconds=r.seconds) for r in res])
            print(f"{robot} {variant} seed {seed}: iteration {opt.iteration}/{iterations}, best "
                  f"{100 * (opt.best.fitness if opt.best else 0.0):.2f} cm/s", file=sys.stderr, flush=True)
    finally:
        executor.close()
    assert isinstance(opt, HybridPSO) and opt.best is not None
    shares = Counter("|".join(opt.modes_of(row)) for row in opt.modes)
    return {"robot": robot, "variant": variant, "seed": seed, "best_cm_s": 100 * opt.best.fitness,
            "best_types": dict(sorted(Counter(opt.best.candidate.modes).items())), "all_oscillation_evaluations":
            all_osc, "largest_combination_at_end": max(shares.values()), "cpu_s": time.process_time() - start}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="PER")
    parser.add_argument("--particles", type=int, default=20)
    parser.add_argument("--iterations", type=int, default=24)
    parser.add_argument("--duration", type=float, default=6.0, help="simulated s per gait")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--root", type=int, default=0, help="root seed (Fig. 10's run seeds)")
    parser.add_argument("--variants", default="new,legacy,oscillation")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    args = parser.parse_args()
    variants = args.variants.split(",")
    bad = [v for v in variants if v not in VARIANTS]
    if bad:
        print(f"--variants: unknown {', '.join(bad)} (choose from {', '.join(VARIANTS)})", file=sys.stderr)
        raise SystemExit(2)
    rows = [one_run(args.robot, v, run_seed(args.root, r), args.particles, args.iterations, args.duration)
            for r in range(args.seeds) for v in variants]
    means = {v: sum(r["best_cm_s"] for r in rows if r["variant"] == v) / args.seeds for v in variants}
    if args.json:
        print(json.dumps({"rows": rows, "mean_cm_s": means}))
        return
    for r in rows:
        print(f"{r['variant']:12s} seed {r['seed']:>10d}: {r['best_cm_s']:6.2f} cm/s  types {r['best_types']}  "
              f"all-osc evals {r['all_oscillation_evaluations']}  largest {r['largest_combination_at_end']}  "
              f"cpu {r['cpu_s']:.0f} s")
    print("means (cm/s): " + ", ".join(f"{v} {m:.2f}" for v, m in means.items()))


if __name__ == "__main__":
    main()
