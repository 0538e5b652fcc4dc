"""Timestep fidelity: a gait re-simulated at its own timestep and at a finer one.

The speed must not come from the integration step: the fine/coarse speed ratio of a gait
should be near 1 (``benchmarks/bench_timestep.py``, ``benchmarks/bench_paper_budget.py --fine``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from roombots.robot.loader import load_robot
from roombots.sim.engine import GaitEngine
from roombots.sim.fitness import GaitResult
from roombots.sim.gait import Gait
from roombots.sim.settings import EvaluationSettings

FINE_FACTOR = 4
"""The fine run divides the timestep by this."""


@dataclass(frozen=True, kw_only=True)
class TimestepCheck:
    """One gait at its timestep (coarse) and at ``timestep_s / FINE_FACTOR`` (fine)."""

    coarse: GaitResult
    fine: GaitResult
    coarse_timestep_s: float
    fine_timestep_s: float

    @property
    def ratio(self) -> float:
        """Fine over coarse speed (NaN when the coarse speed is not positive)."""
        return self.fine.fitness / self.coarse.fitness if self.coarse.fitness > 0 else math.nan


def evaluate_one(gait: Gait, settings: EvaluationSettings) -> GaitResult:
    """One gait under these settings, on an engine built for it."""
    engine = GaitEngine.build(load_robot(gait.robot), settings)
    try:
        return engine.evaluate([gait])[0]
    finally:
        engine.close()


def timestep_check(gait: Gait, settings: EvaluationSettings) -> TimestepCheck:
    """The gait at its settings' timestep and at a quarter of it."""
    fine = dataclasses.replace(settings, timestep_s=settings.timestep_s / FINE_FACTOR)
    return TimestepCheck(coarse=evaluate_one(gait, settings), fine=evaluate_one(gait, fine),
                         coarse_timestep_s=settings.timestep_s, fine_timestep_s=fine.timestep_s)
