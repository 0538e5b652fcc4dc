"""Benchmark of the distributed reconfiguration at scale: a room full of cubes (4, 64, 256 and
1000 metamodules, one fresh process per size): ms per move, peak memory, the ratio at 1000 to 64.

Same as ``roombots bench reconfig``; run ``python benchmarks/bench_reconfig.py [--sizes 4,64] [--json]``.
"""

from __future__ import annotations

import argparse
import json

from roombots.paper.bench_reconfig import DEFAULT_SIZES, check_counts, measure_in_child, parse_counts, summary
from roombots.reconfig.run.policy import RunPolicy


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sizes", default=",".join(str(n) for n in DEFAULT_SIZES))
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rows = [measure_in_child(n, policy=RunPolicy(), cache_dir=None)
            for n in check_counts(parse_counts(args.sizes))]
    doc = {"benchmark": "reconfig", "rows": rows, "summary": summary(rows)}
    if args.json:
        print(json.dumps(doc))
        return
    for row in rows:
        print(f"{row['metamodules']:>4} metamodules: {row['wall_ms_per_move']:.1f} ms per move wall, "
              f"{row['cpu_ms_per_move']:.1f} ms CPU ({row['moves']} moves, {row['pieces_built']}/"
              f"{row['pieces']} cubes), peak {row['peak_rss_mb']:.0f} MB")
    print(json.dumps(doc["summary"]))


if __name__ == "__main__":
    main()
