"""DaskExecutor against a real local cluster: same fitness as the local engine, whatever the
number of workers and the chunking; a worker killed mid-batch loses no result."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor

import pytest
from distributed import LocalCluster

from roombots.errors import RoombotsError
from roombots.robot.description import RobotDescription
from roombots.robot.loader import load_robot
from roombots.sim.controller import GaitController
from roombots.sim.dask_executor import DaskExecutor, cached_engines, engine_key
from roombots.sim.engine import GaitEngine
from roombots.sim.executors import make_executor
from roombots.sim.gait import Gait
from roombots.sim.random_gaits import random_gaits
from roombots.sim.settings import EvaluationSettings

SHORT = EvaluationSettings(duration_s=1.0, settle_s=0.2)
LONGER = EvaluationSettings(duration_s=3.0, settle_s=0.5)


@pytest.fixture(scope="module")
def per() -> RobotDescription:
    return load_robot("PER")


@pytest.fixture(scope="module")
def cluster() -> Iterator[LocalCluster]:
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=":0") as c:
        yield c


def local_fitness(desc: RobotDescription, settings: EvaluationSettings, gaits: list[Gait],
                  threads: int) -> list[float]:
    engine = GaitEngine.build(desc, settings, threads=threads)
    try:
        return [r.fitness for r in engine.evaluate(gaits)]
    finally:
        engine.close()


def test_cluster_matches_local_threads(per: RobotDescription, cluster: LocalCluster) -> None:
    gaits = random_gaits(GaitController.build(per, SHORT), 20, 0)
    one = local_fitness(per, SHORT, gaits, threads=1)
    assert local_fitness(per, SHORT, gaits, threads=2) == one
    nonzero = [f for f in one if f != 0.0]
    assert len(nonzero) >= 18 and len(set(nonzero)) == len(nonzero)  # a test that can fail
    for chunk in (8, 3):
        ex = DaskExecutor(cluster.scheduler_address, per, SHORT, chunk=chunk)
        try:
            res = ex.evaluate(gaits)
            assert [r.fitness for r in res] == one
            assert len(res) == len(gaits)
            counts = ex.client.run(cached_engines)
        finally:
            ex.close()
        assert len(counts) == 2 and all(n == 1 for n in counts.values())  # compiled once per worker


def test_threaded_worker_matches_local(per: RobotDescription) -> None:
    gaits = random_gaits(GaitController.build(per, SHORT), 12, 4)
    expected = local_fitness(per, SHORT, gaits, threads=1)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=True, host="127.0.0.1",
                      dashboard_address=":0") as one:
        ex = DaskExecutor(one.scheduler_address, per, SHORT, chunk=2)
        try:
            assert [r.fitness for r in ex.evaluate(gaits)] == expected
            assert list(ex.client.run(cached_engines).values()) == [1]  # model shared by threads
        finally:
            ex.close()


def test_make_executor_and_status(per: RobotDescription, cluster: LocalCluster) -> None:
    gaits = random_gaits(GaitController.build(per, SHORT), 5, 7)
    engine = GaitEngine.build(per, SHORT, threads=1)
    expected = [(r.fitness, r.status, r.distance_m) for r in engine.evaluate(gaits)]
    engine.close()
    ex = make_executor(per, SHORT, scheduler=cluster.scheduler_address)
    try:
        assert [(r.fitness, r.status, r.distance_m) for r in ex.evaluate(gaits)] == expected
        assert ex.evaluate([]) == []
    finally:
        ex.close()


def test_engine_key_separates_settings(per: RobotDescription) -> None:
    assert engine_key(per, SHORT) == engine_key(per, EvaluationSettings(duration_s=1.0, settle_s=0.2))
    assert engine_key(per, SHORT) != engine_key(per, LONGER)


def kill_worker_mid_batch(desc: RobotDescription, cluster: LocalCluster,
                          gaits: list[Gait], kills: int) -> list[float]:
    """Evaluate with chunk=1 and SIGKILL a busy worker process ``kills`` times meanwhile."""
    ex = DaskExecutor(cluster.scheduler_address, desc, LONGER, chunk=1)
    killed: set[int] = set()
    try:
        with ThreadPoolExecutor(1) as pool:
            job = pool.submit(ex.evaluate, gaits)
            for _ in range(kills):
                while not job.done():  # a live worker with tasks; both up again after a kill
                    pids = {w: p for w, p in ex.client.run(os.getpid, on_error="ignore").items()
                            if isinstance(p, int) and p not in killed}
                    busy = [w for w, keys in ex.client.processing().items() if keys and w in pids]
                    if busy and len(pids) == 2:
                        break
                    time.sleep(0.05)
                assert not job.done(), "batch finished before a worker could be killed"
                time.sleep(0.2)  # let the first chunks start simulating
                os.kill(pids[busy[0]], signal.SIGKILL)
                killed.add(pids[busy[0]])
            res = job.result(timeout=300)
    finally:
        ex.close()
    assert len(res) == len(gaits)
    return [r.fitness for r in res]


def test_killed_worker_loses_no_result(per: RobotDescription, cluster: LocalCluster) -> None:
    gaits = random_gaits(GaitController.build(per, LONGER), 24, 1)
    expected = local_fitness(per, LONGER, gaits, threads=2)
    assert kill_worker_mid_batch(per, cluster, gaits, kills=1) == expected


@pytest.mark.slow
def test_killed_workers_long_batch(per: RobotDescription, cluster: LocalCluster) -> None:
    gaits = random_gaits(GaitController.build(per, LONGER), 120, 2)
    expected = local_fitness(per, LONGER, gaits, threads=2)
    assert kill_worker_mid_batch(per, cluster, gaits, kills=2) == expected


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_unreachable_scheduler_is_one_line_error(per: RobotDescription) -> None:
    address = f"tcp://127.0.0.1:{free_port()}"
    with pytest.raises(RoombotsError) as info:
        DaskExecutor(address, per, SHORT, timeout_s=1.0)
    message = str(info.value)
    assert address in message and "\n" not in message


@pytest.mark.parametrize("address", ["garbage", "nonsense://x:1", "tcp://127.0.0.1"])
def test_malformed_address_is_one_line_error(per: RobotDescription, address: str) -> None:
    with pytest.raises(RoombotsError) as info:
        DaskExecutor(address, per, SHORT)
    assert address in str(info.value) and "\n" not in str(info.value)


def test_bad_chunk(per: RobotDescription) -> None:
    with pytest.raises(RoombotsError, match="chunk"):
        DaskExecutor("tcp://127.0.0.1:1", per, SHORT, chunk=0)


def test_cli_random_on_cluster_matches_local(cluster: LocalCluster) -> None:
    main = [sys.executable, "-c", "from roombots.cli.main import main; main()"]
    args = ["gait", "random", "PER", "-n", "10", "--seed", "3", "--duration", "1", "--json"]
    docs = []
    for extra in ([], ["--scheduler", cluster.scheduler_address]):
        run = subprocess.run([*main, *args, *extra], capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stderr
        docs.append(json.loads(run.stdout))
    assert docs[0] == docs[1]
    assert len(set(docs[0]["fitness"])) >= 8
