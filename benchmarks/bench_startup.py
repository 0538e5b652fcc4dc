"""Start-up cost of the ``roombots`` command: CPU seconds (user + system) of a fresh process.

Usage: ``python benchmarks/bench_startup.py [-n 9] [--json]``. Each command (``roombots --help``,
``roombots robots`` through the installed entry point, and ``python -c pass`` as the
interpreter's own floor) runs ``n`` times as a child process; the CPU time of each run is read
from ``resource.getrusage(RUSAGE_CHILDREN)`` (not wall time, which the load of a shared machine
inflates). Prints the median per command and
whether it is under the 0.5 s target (issue 11). Also lists which heavy libraries a plain
``import roombots.cli.main`` with every command registered loads (should be none of numpy,
scipy, cmaes, numba, dask, mujoco, matplotlib).
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
from pathlib import Path

TARGET_CPU_S = 0.5
_SCRIPT = Path(sys.executable).with_name("roombots")
ROOMBOTS = [str(_SCRIPT)] if _SCRIPT.exists() else [sys.executable, "-m", "roombots.cli.main"]
"""The installed entry point (what a user runs), else ``python -m roombots.cli.main``."""
COMMANDS: dict[str, list[str]] = {
    "python -c pass": [sys.executable, "-c", "pass"],
    "roombots --help": [*ROOMBOTS, "--help"],
    "roombots robots": [*ROOMBOTS, "robots"],
}
HEAVY = ("numpy", "scipy", "cmaes", "numba", "dask", "mujoco", "matplotlib")
PROBE = ("import sys, roombots.cli.main as m; m._register_commands(); "
         f"print(','.join(h for h in {HEAVY!r} if h in sys.modules))")


def cpu_seconds(argv: list[str]) -> float:
    """CPU time (user + system, s) of one run of ``argv`` (output discarded)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=9, help="runs per command (median)")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    args = parser.parse_args()
    if args.n < 1:
        parser.error("-n must be >= 1")
    rows = []
    for label, argv in COMMANDS.items():
        cpu_seconds(argv)  # warm the file cache
        runs = [cpu_seconds(argv) for _ in range(args.n)]
        rows.append({"command": label, "median_cpu_s": round(statistics.median(runs), 3),
                     "min_cpu_s": round(min(runs), 3), "max_cpu_s": round(max(runs), 3), "runs": args.n})
    heavy = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True).stdout.strip()
    doc = {"benchmark": "startup", "target_cpu_s": TARGET_CPU_S, "rows": rows,
           "heavy_modules_at_start": heavy.split(",") if heavy else []}
    if args.json:
        print(json.dumps(doc, indent=2))
        return
    for row in rows:
        verdict = "" if row["command"].startswith("python") else (
            "  under target" if row["median_cpu_s"] < TARGET_CPU_S else "  OVER TARGET")
        print(f"{row['command']:<18} median {row['median_cpu_s']:.3f} s CPU (min {row['min_cpu_s']:.3f}, "
              f"max {row['max_cpu_s']:.3f}, {row['runs']} runs){verdict}")
    print(f"heavy libraries loaded at start: {', '.join(doc['heavy_modules_at_start']) or 'none'}")


if __name__ == "__main__":
    main()
