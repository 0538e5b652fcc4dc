"""Speed of reconfiguration in physics: the 4-metamodule cube executed in MuJoCo, no rendering.

Usage: ``python benchmarks/bench_assembly.py [--trace T.jsonl] [--type SRZ] [--strategy greedy]``.
Without ``--trace`` it first runs the lattice reconfiguration (cube, seed 0) to get one. Prints
simulated seconds per CPU second of the physical execution (CPU time: the machine is shared) and
per wall second. Target: >= 20 x real time (issue 14; docs/assembly.md, "Speed").
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from roombots.assembly.execute import Executor
from roombots.assembly.plan import plan_of_trace

TARGET = 20.0


def _lattice_trace(kind: str, strategy: str, folder: Path) -> Path:
    from roombots.paper.reconfig_run import ReconfigRunOptions, parse_kind, parse_strategy, run_reconfiguration
    from roombots.reconfig.run.faults import parse_faults

    mode, faults = parse_faults(coordination="reserve", message_loss=0.0, delay_s=0.0, drift=0.1,
                                fail_metamodule=None, fail_at_s=None)
    trace = folder / "cube.jsonl"
    run_reconfiguration(ReconfigRunOptions(recipe="cube", kind=parse_kind(kind), strategy=parse_strategy(strategy),
                                           seed=0, metamodules=None, initial=1, check=True, coordination=mode,
                                           faults=faults, drift=0.1, self_contact=True),
                        cache_dir=None, trace=trace, log=print)  # as `reconfig run` (reserve: check on)
    return trace


def main() -> None:
    """Print the real-time factors."""
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--trace", type=Path, default=None)
    p.add_argument("--type", default="SRZ")
    p.add_argument("--strategy", default="greedy")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        trace = a.trace or _lattice_trace(a.type, a.strategy, Path(tmp))
        plan = plan_of_trace(trace)
        executor = Executor(plan)
        cpu0, wall0 = time.process_time(), time.perf_counter()
        result = executor.run()
        cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    factor = result.simulated_s / cpu
    flag = "ok" if factor >= TARGET else f"below target {TARGET:.0f}"
    print(f"cube {plan.kind.name}: {len(result.moves)} moves, {result.simulated_s:.1f} s simulated in "
          f"{cpu:.1f} s CPU ({factor:.1f} x real time, {flag}) / {wall:.1f} s wall "
          f"({result.simulated_s / wall:.1f} x); {plan.count} metamodules, "
          f"{executor.am.model.nbody} bodies, {executor.am.model.neq} latch welds")


if __name__ == "__main__":
    main()
