"""Optimizer core: hybrid PSO (paper Section V.C, eq. 6, Fig. 9) and baselines.

Public API:

- spaces: :class:`SearchSpace` (abstract), :class:`GaitSearchSpace`, :class:`ParameterLayout`,
  :data:`MOVEMENT_TYPES`, :data:`OPTIMISATION_MODES`, :func:`restrict_space`
- data: :class:`Candidate`, :class:`EvalResult`, :data:`Evaluator`, :class:`Best`
- optimizers (ask/tell/state/restore): :class:`HybridPSO`, :class:`CatCMABaseline`,
  :class:`RandomSearch`, built by :func:`make_optimizer`, restored by :func:`restore_optimizer`
- driving: :func:`run`; checkpoints: :func:`save_checkpoint`, :func:`load_checkpoint`
"""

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
from roombots.optimize.runs.factory import ALGORITHMS, make_optimizer, restore_optimizer

__all__ = [
    "ALGORITHMS",
    "MOVEMENT_TYPES",
    "OPTIMISATION_MODES",
    "Best",
    "Candidate",
    "CatCMABaseline",
    "EvalResult",
    "Evaluator",
    "GaitSearchSpace",
    "HybridOptions",
    "HybridPSO",
    "Modes",
    "Optimizer",
    "PSOOptions",
    "ParameterLayout",
    "RandomSearch",
    "RunConfig",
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
