"""Gaits and their evaluation: gait files, fitness, the batch evaluation engine (local threads or
a Dask cluster), stepwise evaluation with sensory feedback, timestep fidelity (docs/gaits.md).

A gait is a mode per actuated joint and the open CPG parameters; its fitness is the speed of the
robot's centre of mass in MuJoCo under :class:`EvaluationSettings`. ``random_gaits`` is public
through its module, :mod:`roombots.sim.random_gaits` (a face cannot lazily export a name that
equals one of its sub-modules).
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.sim.controller import GaitController, slew_limit
    from roombots.sim.engine import STATE_SPEC, GaitEngine
    from roombots.sim.executors import Executor, LocalExecutor, make_executor
    from roombots.sim.fidelity import TimestepCheck, timestep_check
    from roombots.sim.fitness import GaitResult
    from roombots.sim.gait import Gait, GaitFile, load_gait, parse_gait
    from roombots.sim.robustness import RobustnessReport, robustness_report
    from roombots.sim.settings import EvaluationSettings
    from roombots.sim.stepwise import evaluate_stepwise

__all__ = [
    "EvaluationSettings",
    "Executor",
    "Gait",
    "GaitController",
    "GaitEngine",
    "GaitFile",
    "GaitResult",
    "LocalExecutor",
    "RobustnessReport",
    "STATE_SPEC",
    "TimestepCheck",
    "evaluate_stepwise",
    "load_gait",
    "make_executor",
    "parse_gait",
    "robustness_report",
    "slew_limit",
    "timestep_check",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "controller": ("GaitController", "slew_limit"),
    "engine": ("GaitEngine", "STATE_SPEC"),
    "executors": ("Executor", "LocalExecutor", "make_executor"),
    "fidelity": ("TimestepCheck", "timestep_check"),
    "fitness": ("GaitResult",),
    "gait": ("Gait", "GaitFile", "load_gait", "parse_gait"),
    "robustness": ("RobustnessReport", "robustness_report"),
    "settings": ("EvaluationSettings",),
    "stepwise": ("evaluate_stepwise",),
})
