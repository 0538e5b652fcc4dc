"""The simplest driver: ask, evaluate the whole batch, tell, repeat."""

from __future__ import annotations

from collections.abc import Callable

from roombots.errors import RoombotsError
from roombots.optimize.core.base import Optimizer
from roombots.optimize.core.candidates import Best, Evaluator


def run(
    optimizer: Optimizer,
    evaluator: Evaluator,
    iterations: int | None = None,
    *,
    on_iteration: Callable[[Optimizer], None] | None = None,
) -> Best | None:
    """Run ``iterations`` more iterations (default: the rest of the budget, never past it).

    Each iteration evaluates the whole batch at once (synchronous), so results never depend
    on completion order. ``on_iteration`` is called after each tell (e.g. to checkpoint).
    Returns the best evaluation so far.
    """
    n = optimizer.remaining if iterations is None else min(iterations, optimizer.remaining)
    for _ in range(n):
        candidates = optimizer.ask()
        results = evaluator(candidates)
        if len(results) != len(candidates):
            raise RoombotsError(
                f"evaluator: {len(results)} results for {len(candidates)} candidates"
            )
        optimizer.tell(results)
        if on_iteration is not None:
            on_iteration(optimizer)
    return optimizer.best
