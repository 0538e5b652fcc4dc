"""The timestep check: coarse is the gait's own evaluation, fine runs at a quarter timestep."""

from __future__ import annotations

import dataclasses

from roombots.robot.loader import load_robot
from roombots.sim.engine import GaitEngine
from roombots.sim.fidelity import FINE_FACTOR, timestep_check
from roombots.sim.random_gaits import random_gaits
from roombots.sim.settings import EvaluationSettings


def test_coarse_equals_the_engine_and_fine_uses_a_quarter_timestep() -> None:
    settings = EvaluationSettings(duration_s=1.0, settle_s=0.5)
    engine = GaitEngine.build(load_robot("PER"), settings, threads=1)
    gait = random_gaits(engine.controller, 1, 3)[0]
    direct = engine.evaluate([gait])[0]
    engine.close()
    check = timestep_check(gait, settings)
    assert check.coarse.fitness == direct.fitness and check.coarse.status == direct.status
    assert check.fine_timestep_s == settings.timestep_s / FINE_FACTOR
    fine_engine = GaitEngine.build(load_robot("PER"), dataclasses.replace(settings, timestep_s=check.fine_timestep_s))
    assert check.fine.fitness == fine_engine.evaluate([gait])[0].fitness
    fine_engine.close()
