"""Timestep fidelity: a gait's speed at the default timestep against a quarter of it.

Usage: ``python benchmarks/bench_timestep.py [GAIT.json ...] [--robot PER] [-n 16] [--seed 1] [--best 3]``.
Without gait files, the best few of a small random search (``--robot``, ``-n``, ``--seed``) are
used. Each gait is re-simulated under its settings at ``timestep_s`` and at ``timestep_s / 4``;
the printed ratio fine/coarse should be near 1 (the timestep must not create the speed).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from roombots.robot.loader import load_robot
from roombots.sim.engine import GaitEngine
from roombots.sim.fidelity import timestep_check
from roombots.sim.gait import Gait, load_gait
from roombots.sim.random_gaits import random_gaits
from roombots.sim.settings import EvaluationSettings


def candidates(args: argparse.Namespace) -> list[tuple[str, Gait, EvaluationSettings]]:
    """(label, gait, settings) from the gait files, or the best of a random search."""
    if args.gaits:
        out = []
        for path in args.gaits:
            gf = load_gait(Path(path))
            out.append((path, gf.gait, gf.settings))
        return out
    settings = EvaluationSettings(duration_s=args.duration, settle_s=min(2.0, args.duration / 2))
    engine = GaitEngine.build(load_robot(args.robot), settings)
    gaits = random_gaits(engine.controller, args.n, args.seed)
    res = engine.evaluate(gaits)
    engine.close()
    order = sorted(range(len(gaits)), key=lambda i: -res[i].fitness)[:args.best]
    return [(f"{args.robot} random #{i} (seed {args.seed})", gaits[i], settings) for i in order]


def main() -> None:
    """Print coarse and fine speeds and their ratio per gait."""
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("gaits", nargs="*", help="gait files (default: best of a random search)")
    p.add_argument("--robot", default="PER")
    p.add_argument("-n", type=int, default=16)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--best", type=int, default=3)
    p.add_argument("--duration", type=float, default=12.0)
    a = p.parse_args()
    for label, gait, settings in candidates(a):
        c = timestep_check(gait, settings)
        print(f"{label}: dt {c.coarse_timestep_s} s {100 * c.coarse.fitness:.2f} cm/s ({c.coarse.status}), "
              f"dt {c.fine_timestep_s} s {100 * c.fine.fitness:.2f} cm/s ({c.fine.status}), fine/coarse {c.ratio:.3f}")

if __name__ == "__main__":
    main()
