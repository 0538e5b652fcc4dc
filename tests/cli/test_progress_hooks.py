"""Progress hooks of the long commands: they see the work as it happens and never change it."""

from __future__ import annotations

import json
from pathlib import Path

from roombots.cli.common import progress
from roombots.cli.reconfig_cmd import RunProgress
from roombots.paper.bench_eval import measure_eval
from roombots.reconfig.run.trace import TraceWriter


def test_trace_listener_sees_exactly_the_records_written(tmp_path: Path) -> None:
    seen: list[dict[str, object]] = []
    path = tmp_path / "t.jsonl"
    writer = TraceWriter(path, listener=seen.append)
    writer.write(0.0, None, "run_start", seeds=[{"cells": []}])
    writer.write(1.25, 3, "move_end", foot={"cell": [1, 2, 0]})
    writer.close()
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    assert seen == lines
    assert [r["event"] for r in seen] == ["run_start", "move_end"]


def test_run_progress_counts_settled_seeds_of_the_total_and_moves() -> None:
    with progress("run", interval_s=3600.0) as bar:
        listen = RunProgress(bar)
        listen({"t": 0.0, "id": None, "event": "run_start", "seeds": [{}, {}, {}]})
        for k in range(5):
            listen({"t": 2.0 * (k + 1), "id": k % 2, "event": "move_end" if k != 3 else "abort_end"})
        listen({"t": 10.0, "id": 0, "event": "settled"})
        listen({"t": 11.0, "id": 1, "event": "settled"})
        assert (bar.completed, bar.total) == (2, 3)
        assert "5 moves" in bar.line() and "10 s simulated" in bar.line()
        assert bar.line().startswith("run: 2/3")


def test_bench_eval_reports_every_batch_and_the_same_counts() -> None:
    calls: list[tuple[int, int]] = []
    doc = measure_eval("PER", gaits=1, repeats=2, duration_s=0.2, threads=1,
                       on_pass=lambda done, total: calls.append((done, total)))
    assert calls == [(k, 6) for k in range(1, 7)]  # 2 warm-ups + 2 x 2 timed batches
    assert doc["repeats"] == 2 and len(doc["ratios"]) == 2
