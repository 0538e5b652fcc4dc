"""Determinism and resumability: a run resumed from a checkpoint after iteration k asks for
exactly the candidates of an uninterrupted run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from roombots.errors import RoombotsError
from roombots.optimize import (
    ALGORITHMS,
    Candidate,
    dumps,
    load_checkpoint,
    loads,
    make_optimizer,
    restore_optimizer,
    save_checkpoint,
)

from .problems import MixedProblem, chain_space

PROBLEM = MixedProblem(chain_space(4), ("oscillation", "rotation", "locked", "oscillation"))
ITERATIONS = 12


def _uninterrupted(algorithm: str) -> list[list[Candidate]]:
    opt = make_optimizer(algorithm, PROBLEM.space, seed=11, particles=8, iterations=ITERATIONS)
    batches = []
    for _ in range(ITERATIONS):
        batch = opt.ask()
        batches.append(batch)
        opt.tell(PROBLEM(batch))
    return batches


@pytest.mark.parametrize("algorithm", list(ALGORITHMS))
@pytest.mark.parametrize("k", [1, 5])
def test_resume_after_iteration_k(algorithm: str, k: int) -> None:
    reference = _uninterrupted(algorithm)
    opt = make_optimizer(algorithm, PROBLEM.space, seed=11, particles=8, iterations=ITERATIONS)
    for t in range(k):
        assert opt.ask() == reference[t]
        opt.tell(PROBLEM(reference[t]))
    text = dumps(opt)  # strict JSON (no NaN literals)
    del opt
    resumed = loads(PROBLEM.space, text)
    for t in range(k, ITERATIONS):
        batch = resumed.ask()
        assert batch == reference[t], f"iteration {t} differs"
        resumed.tell(PROBLEM(batch))
    assert resumed.done and resumed.evaluations == 8 * ITERATIONS


@pytest.mark.parametrize("algorithm", list(ALGORITHMS))
def test_checkpoint_between_ask_and_tell(algorithm: str) -> None:
    reference = _uninterrupted(algorithm)
    opt = make_optimizer(algorithm, PROBLEM.space, seed=11, particles=8, iterations=ITERATIONS)
    for _ in range(3):
        opt.tell(PROBLEM(opt.ask()))
    pending = opt.ask()
    state = json.loads(json.dumps(opt.state()))
    resumed = restore_optimizer(PROBLEM.space, state)
    assert resumed.ask() == pending == reference[3]
    resumed.tell(PROBLEM(pending))
    assert resumed.ask() == reference[4]


@pytest.mark.parametrize("algorithm", list(ALGORITHMS))
def test_same_seed_same_run_other_seed_other_run(algorithm: str) -> None:
    a = make_optimizer(algorithm, PROBLEM.space, seed=4, particles=6, iterations=3)
    b = make_optimizer(algorithm, PROBLEM.space, seed=4, particles=6, iterations=3)
    c = make_optimizer(algorithm, PROBLEM.space, seed=5, particles=6, iterations=3)
    assert a.ask() == b.ask() != c.ask()


def test_checkpoint_file_and_space_check(tmp_path: Path) -> None:
    opt = make_optimizer("hybrid-pso", PROBLEM.space, seed=2, particles=5, iterations=4)
    opt.tell(PROBLEM(opt.ask()))
    path = tmp_path / "opt.json"
    save_checkpoint(path, opt)
    again = load_checkpoint(path, PROBLEM.space)
    assert again.ask() == opt.ask()
    assert again.best == opt.best and again.history == opt.history
    with pytest.raises(RoombotsError):
        load_checkpoint(path, chain_space(3))
    with pytest.raises(RoombotsError):
        load_checkpoint(tmp_path / "missing.json", PROBLEM.space)


def test_budget_is_enforced() -> None:
    opt = make_optimizer("random", PROBLEM.space, seed=0, particles=4, iterations=2)
    for _ in range(2):
        opt.tell(PROBLEM(opt.ask()))
    with pytest.raises(RoombotsError):
        opt.ask()
    with pytest.raises(RoombotsError):
        make_optimizer("genetic", PROBLEM.space)
