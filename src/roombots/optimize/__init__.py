"""Gait optimisation: the hybrid PSO of the paper (Section V.C, eq. 6, Fig. 9), baselines, and
the experiment store (docs/optimize.md).

Sub-packages, bottom to top: :mod:`~roombots.optimize.core` (ask/tell plumbing, search spaces,
modes, seeding), :mod:`~roombots.optimize.hybrid` (PSO with constriction and the mode layer)
beside :mod:`~roombots.optimize.baselines` (CatCMA, random search), and
:mod:`~roombots.optimize.runs` (factory, checkpoints, experiments in SQLite, export). This
face re-exports their main names lazily: importing it loads neither scipy nor cmaes.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.optimize.baselines.catcma import CatCMABaseline
    from roombots.optimize.baselines.random_search import RandomSearch
    from roombots.optimize.core.base import Optimizer, RunConfig
    from roombots.optimize.core.candidates import Best, Candidate, EvalResult, Evaluator
    from roombots.optimize.core.driver import run
    from roombots.optimize.core.gait_space import GaitSearchSpace
    from roombots.optimize.core.modes import OPTIMISATION_MODES, restrict_space
    from roombots.optimize.core.space import MOVEMENT_TYPES, Modes, ParameterLayout, SearchSpace
    from roombots.optimize.hybrid.hybrid_pso import HybridOptions, HybridPSO
    from roombots.optimize.hybrid.pso import PSOOptions
    from roombots.optimize.hybrid.schedule import ScheduleOptions, probabilities
    from roombots.optimize.runs.checkpoint import dumps, load_checkpoint, loads, save_checkpoint
    from roombots.optimize.runs.experiment import Experiment, RunSpec
    from roombots.optimize.runs.factory import ALGORITHMS, make_optimizer, restore_optimizer
    from roombots.optimize.runs.store import ExperimentStore

__all__ = [
    "ALGORITHMS",
    "Best",
    "Candidate",
    "CatCMABaseline",
    "EvalResult",
    "Evaluator",
    "Experiment",
    "ExperimentStore",
    "GaitSearchSpace",
    "HybridOptions",
    "HybridPSO",
    "MOVEMENT_TYPES",
    "Modes",
    "OPTIMISATION_MODES",
    "Optimizer",
    "PSOOptions",
    "ParameterLayout",
    "RandomSearch",
    "RunConfig",
    "RunSpec",
    "ScheduleOptions",
    "SearchSpace",
    "dumps",
    "load_checkpoint",
    "loads",
    "make_optimizer",
    "probabilities",
    "restore_optimizer",
    "restrict_space",
    "run",
    "save_checkpoint",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "baselines.catcma": ("CatCMABaseline",),
    "baselines.random_search": ("RandomSearch",),
    "core.base": ("Optimizer", "RunConfig"),
    "core.candidates": ("Best", "Candidate", "EvalResult", "Evaluator"),
    "core.driver": ("run",),
    "core.gait_space": ("GaitSearchSpace",),
    "core.modes": ("OPTIMISATION_MODES", "restrict_space"),
    "core.space": ("MOVEMENT_TYPES", "Modes", "ParameterLayout", "SearchSpace"),
    "hybrid.hybrid_pso": ("HybridOptions", "HybridPSO"),
    "hybrid.pso": ("PSOOptions",),
    "hybrid.schedule": ("ScheduleOptions", "probabilities"),
    "runs.checkpoint": ("dumps", "load_checkpoint", "loads", "save_checkpoint"),
    "runs.experiment": ("Experiment", "RunSpec"),
    "runs.factory": ("ALGORITHMS", "make_optimizer", "restore_optimizer"),
    "runs.store": ("ExperimentStore",),
})
