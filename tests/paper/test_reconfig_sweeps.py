"""Reconfiguration sweeps on a real local Dask cluster: the same records as a run here (less the
wall time), a killed worker loses no run, and the sweep's layouts and options are checked."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import pytest
from distributed import LocalCluster

from roombots.errors import RoombotsError
from roombots.paper.reconfig_sweep import (
    SweepRun,
    parse_ints,
    plan_sweep,
    run_one,
    run_sweep,
    summary,
    without_timing,
)
from roombots.paper.sweeps import connect
from roombots.paper.table1 import Table1Task, experiments, run_task
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.faults import Faults
from roombots.reconfig.run.policy import RunPolicy
from roombots.robot.metamodule import MetamoduleType

SMALL_FILE = Path(__file__).parents[1] / "reconfig" / "small.yaml"
SMALL = load_recipe(str(SMALL_FILE))
SRZ, PER = MetamoduleType.SRZ, MetamoduleType.PER


@pytest.fixture(scope="module")
def cluster() -> Iterator[LocalCluster]:
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=":0") as c:
        yield c


def small_runs(**kw: Any) -> list[SweepRun]:
    return plan_sweep(SMALL, [SRZ], [Strategy.SLOPE, Strategy.GREEDY], [0, 1], **kw)


def test_cluster_matches_local(cluster: LocalCluster) -> None:
    runs = small_runs(policy=RunPolicy(faults=Faults(message_loss=0.1)))
    here = run_sweep(runs)
    there = run_sweep(runs, scheduler=cluster.scheduler_address)
    assert without_timing(there) == without_timing(here)
    assert [(r["strategy"], r["seed"]) for r in here] == [("slope", 0), ("slope", 1), ("greedy", 0), ("greedy", 1)]
    assert len({json.dumps(r, sort_keys=True) for r in without_timing(here)}) == 4  # runs differ: can fail
    assert all("protocol" in r and r["protocol"]["lost"] > 0 for r in here)  # the loss reached the runs


def test_table1_task_on_cluster_matches_local(cluster: LocalCluster) -> None:
    from roombots.paper.sweeps import map_runs

    index = next(i for i, e in enumerate(experiments()) if e.kind is SRZ and e.strategy is Strategy.GREEDY)
    task = Table1Task(index=index, policy=RunPolicy())
    here = without_timing([run_task(task)])
    assert without_timing(map_runs(run_task, [task], scheduler=cluster.scheduler_address)) == here
    assert here[0]["type"] == "SRZ" and here[0]["initial"] == 1


def test_killed_worker_loses_no_run(cluster: LocalCluster) -> None:
    runs = plan_sweep(SMALL, [SRZ], [Strategy.SLOPE], [2, 3, 4])
    expected = without_timing([run_one(r) for r in runs])
    client = connect(cluster.scheduler_address)
    try:
        with ThreadPoolExecutor(1) as pool:
            job = pool.submit(run_sweep, runs, scheduler=cluster.scheduler_address)
            while True:  # a worker busy with a run, both workers up
                pids = {w: p for w, p in client.run(os.getpid, on_error="ignore").items() if isinstance(p, int)}
                busy = [w for w, keys in client.processing().items() if keys and w in pids]
                if (busy and len(pids) == 2) or job.done():
                    break
                time.sleep(0.05)
            assert not job.done(), "sweep finished before a worker could be killed"
            time.sleep(0.5)
            os.kill(pids[busy[0]], signal.SIGKILL)
            got = job.result(timeout=600)
    finally:
        client.close()
    assert without_timing(got) == expected


def test_sweep_with_a_failed_metamodule_names_it() -> None:
    """Each run of the sweep stops metamodule 1 at 5 s; its neighbour never gets its grant, and
    the run ends as a dead-lock whose reason names it (what the others saw, and the truth)."""
    failing = RunPolicy(faults=Faults(fail_metamodule=1, fail_at_s=5.0))
    runs = plan_sweep(SMALL, [SRZ], [Strategy.SLOPE], [2], policy=failing)
    (record,) = run_sweep(runs)
    assert not record["success"] and record["collisions"] == 0
    assert "no answer from metamodule 1" in record["reason"] and "metamodule 1 failed" in record["reason"]
    assert record["moves_per_metamodule"][1] <= 2  # it stopped within its first 5 s


def test_cycle_layout_follows_the_seed() -> None:
    runs = plan_sweep(SMALL, [SRZ, PER], list(Strategy), range(5), [1, 2, 3], layout="cycle")
    assert len(runs) == 10
    for r in runs:
        assert r.strategy is list(Strategy)[r.seed % 3] and r.initial == 1 + r.seed % 3
    product = plan_sweep(SMALL, [SRZ], list(Strategy), [0, 1], [1, 3])
    assert len(product) == 3 * 2 * 2 and len({(r.strategy, r.initial, r.seed) for r in product}) == 12


def test_plan_refuses_bad_options() -> None:
    with pytest.raises(RoombotsError, match="--types"):
        plan_sweep(SMALL, [MetamoduleType.PAR], [Strategy.SLOPE], [0])  # small.yaml has no PAR
    with pytest.raises(RoombotsError, match="--fail-metamodule"):
        plan_sweep(SMALL, [SRZ], [Strategy.SLOPE], [0], policy=RunPolicy(faults=Faults(fail_metamodule=2)))
    with pytest.raises(RoombotsError, match="--initial"):
        plan_sweep(SMALL, [SRZ], [Strategy.SLOPE], [0], [4])
    with pytest.raises(RoombotsError, match="--layout"):
        plan_sweep(SMALL, [SRZ], [Strategy.SLOPE], [0], layout="zip")
    assert parse_ints("0-3,8", "--seeds") == [0, 1, 2, 3, 8]
    for bad in ("3-1", "x", "", "-2"):
        with pytest.raises(RoombotsError, match="--seeds"):
            parse_ints(bad, "--seeds")


def test_summary_counts_per_type() -> None:
    rec = {"success": True, "collisions": 0, "seeds_filled": 2, "average_moves": 4.0, "sim_time_s": 10.0}
    rows = summary([{**rec, "type": "SRZ"}, {**rec, "type": "SRZ", "success": False, "sim_time_s": 30.0,
                                           "average_moves": 6.0}, {**rec, "type": "PER"}])
    assert [r["type"] for r in rows] == ["SRZ", "PER"]
    assert rows[0]["runs"] == 2 and rows[0]["assembled"] == 1 and rows[0]["mean_moves_per_metamodule"] == 5.0
    assert rows[0]["mean_sim_time_s"] == 20.0 and rows[0]["mean_sim_time_assembled_s"] == 10.0


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=1800)


def test_cli_sweep_on_cluster_matches_local(cluster: LocalCluster) -> None:
    args = ["reconfig", "sweep", "--recipe", str(SMALL_FILE), "--types", "SRZ", "--strategies", "greedy",
            "--seeds", "1", "--no-check", "--workers", "1", "--json"]
    docs = []
    for extra in ([], ["--scheduler", cluster.scheduler_address]):
        done = _cli(*args, *extra)
        assert done.returncode == 0, done.stderr
        docs.append(json.loads(done.stdout))
    assert without_timing(docs[0]["runs"]) == without_timing(docs[1]["runs"])
    assert docs[0]["summary"] == docs[1]["summary"] and docs[0]["summary"][0]["runs"] == 1
    assert docs[0]["runs"][0]["seed"] == 1 and docs[0]["runs"][0]["strategy"] == "greedy"


@pytest.mark.parametrize("args", [
    ["reproduce", "table1", "--scheduler", "garbage"],
    ["reproduce", "table1", "--fail-metamodule", "4", "--fail-at", "10"],
    ["reproduce", "table1", "--fail-metamodule", "1"],
    ["reproduce", "table1", "--drift", "0.3"],
    ["reconfig", "sweep", "--scheduler", "nonsense://x:1"],
    ["reproduce", "table1", "--scheduler", "tcp://127.0.0.1:9"],  # nothing listens: one line, no progress
    ["reconfig", "sweep", "--scheduler", "tcp://127.0.0.1:9"],
    ["reproduce", "table1", "--physics", "--physics-dir", "/proc/x"],
    ["reproduce", "table1", "--self-contact", "maybe"],
    ["reconfig", "sweep", "--seeds", "5-2"],
    ["reconfig", "sweep", "--types", "XYZ"],
    ["reconfig", "sweep", "--recipe", "cube", "--fail-metamodule", "7", "--fail-at", "3"],
])
def test_cli_bad_options_one_line_exit_2(args: list[str]) -> None:
    done = _cli(*args)
    assert done.returncode == 2 and done.stdout == ""
    assert len(done.stderr.strip().splitlines()) == 1 and done.stderr.startswith("error: ")
