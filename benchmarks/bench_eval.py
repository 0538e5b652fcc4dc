"""Engine vs plain MuJoCo evaluations per second for quad6 and SRZ (``roombots bench eval``).

Usage: ``python benchmarks/bench_eval.py [--gaits 16] [--repeats 5] [--duration 4.0] [--threads 0]``.
Target: ratio >= 0.9 (see docs/gaits.md, "Bench").
"""

from __future__ import annotations

import argparse

from roombots.paper.bench_eval import measure_eval

ROBOTS = ("quad6", "SRZ")
TARGET = 0.9


def main() -> None:
    """Print the median engine/raw ratio of each robot."""
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--gaits", type=int, default=16)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--duration", type=float, default=4.0)
    p.add_argument("--threads", type=int, default=0)
    a = p.parse_args()
    for robot in ROBOTS:
        d = measure_eval(robot, gaits=a.gaits, repeats=a.repeats, duration_s=a.duration, threads=a.threads)
        flag = "ok" if d["ratio"] >= TARGET else f"below target {TARGET}"
        print(f"{robot:6s} engine {d['engine_evals_per_s']:7.2f}/s  raw {d['raw_evals_per_s']:7.2f}/s  "
              f"ratio {d['ratio']:.3f} ({flag}; CPU-time ratio {d['cpu_ratio']:.3f}; "
              f"pairs {', '.join(f'{r:.2f}' for r in d['ratios'])}; "
              f"{d['threads']} threads, {d['steps_per_eval']} steps)")


if __name__ == "__main__":
    main()
