"""Benchmark of the distributed reconfiguration: wall time per simulated move (4, 16, 64).

Same as ``roombots bench reconfig``; run ``python benchmarks/bench_reconfig.py [--json]``.
"""

from __future__ import annotations

import json
import sys

from roombots.paper.bench_reconfig import bench
from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.planning.planner import Tables


def main() -> None:
    rows = bench(Tables(CloudTable()), [4, 16, 64])
    if "--json" in sys.argv:
        print(json.dumps({"benchmark": "reconfig", "rows": rows}))
    else:
        for row in rows:
            print(f"{row['metamodules']:>3} metamodules: {row['wall_ms_per_move']:.1f} ms per move "
                  f"({row['moves']} moves, {row['wall_s']:.1f} s)")


if __name__ == "__main__":
    main()
