"""Where batches of gaits are evaluated: local threads, or a Dask distributed cluster.

Every executor returns the results in the order of the gaits, and the same numbers whatever
the number of workers and threads (each gait is simulated independently, deterministically).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from roombots.robot.description import RobotDescription
from roombots.sim.engine import GaitEngine
from roombots.sim.fitness import GaitResult
from roombots.sim.gait import Gait
from roombots.sim.settings import EvaluationSettings


class Executor(Protocol):
    """Evaluates batches of gaits of one robot."""

    def evaluate(self, gaits: Sequence[Gait]) -> list[GaitResult]:
        """Results in the order of ``gaits``."""
        ...

    def close(self) -> None:
        """Release threads, processes or the cluster connection."""
        ...


class LocalExecutor:
    """MuJoCo's thread pool on this machine."""

    def __init__(self, engine: GaitEngine) -> None:
        self.engine = engine

    def evaluate(self, gaits: Sequence[Gait]) -> list[GaitResult]:
        """Evaluate on local threads."""
        return self.engine.evaluate(gaits)

    def close(self) -> None:
        """Stop the thread pool."""
        self.engine.close()


def make_executor(description: RobotDescription, settings: EvaluationSettings, *,
                  scheduler: str | None = None, threads: int | None = None) -> Executor:
    """A local executor, or a Dask one when a scheduler address is given."""
    if scheduler:
        from roombots.sim.dask_executor import DaskExecutor

        return DaskExecutor(scheduler, description, settings)
    return LocalExecutor(GaitEngine.build(description, settings, threads=threads))
