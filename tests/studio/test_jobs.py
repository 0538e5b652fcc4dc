"""The job manager: work runs in worker processes, a worker that dies fails only its own job
(after being tried again), and the other jobs still finish."""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

import pytest

from roombots.studio.jobmanager import ATTEMPTS, JobManager


def double(x: int, folder: str) -> dict[str, Any]:
    (Path(folder) / "result.json").write_text(str(2 * x))
    return {"value": 2 * x, "pid": os.getpid()}


def die(folder: str) -> dict[str, Any]:
    os._exit(3)


def refuse(folder: str) -> dict[str, Any]:
    from roombots.errors import RecipeError

    raise RecipeError("goal: cells: 6 cells: each metamodule fills 4")


def _settle(manager: JobManager, idents: list[str], timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if all(manager.get(i).state in ("done", "failed") for i in idents):
            return
        time.sleep(0.2)
    raise AssertionError("jobs did not finish")


@pytest.fixture()
def manager(tmp_path: Path):
    m = JobManager(tmp_path, workers=1)
    yield m
    m.close()


def test_jobs_run_in_another_process(manager: JobManager) -> None:
    job = manager.submit("test", double, 21)
    _settle(manager, [job.id])
    assert job.state == "done" and job.result is not None
    assert job.result["value"] == 42 and job.result["pid"] != os.getpid()
    assert manager.file(job.id, "result").read_text() == "42"


def test_a_dying_worker_fails_its_job_alone(manager: JobManager) -> None:
    bad = manager.submit("test", die)
    good = [manager.submit("test", double, k) for k in range(3)]
    _settle(manager, [bad.id] + [j.id for j in good])
    assert bad.state == "failed" and "died" in (bad.error or "") and bad.attempts == ATTEMPTS
    assert [j.state for j in good] == ["done"] * 3
    assert [j.result["value"] for j in good if j.result] == [0, 2, 4]
    after = manager.submit("test", double, 5)  # the manager keeps serving
    _settle(manager, [after.id])
    assert after.result == {"value": 10, "pid": after.result["pid"]}


def test_a_user_error_in_a_job_is_its_one_line(manager: JobManager) -> None:
    job = manager.submit("test", refuse)
    _settle(manager, [job.id])
    assert job.state == "failed" and job.error == "goal: cells: 6 cells: each metamodule fills 4"
    assert job.document()["error"] == job.error


def wait_then_double(x: int, folder: str) -> dict[str, Any]:
    time.sleep(1.0)
    return double(x, folder)


def test_a_job_behind_another_is_queued_until_a_worker_takes_it(manager: JobManager) -> None:
    first = manager.submit("test", wait_then_double, 1)
    second = manager.submit("test", double, 2)
    deadline = time.monotonic() + 60
    while not (manager.root / first.id / ".started").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert second.document()["state"] == "queued"  # one worker, busy with the first
    _settle(manager, [first.id, second.id])
    assert [first.document()["state"], second.document()["state"]] == ["done", "done"]
