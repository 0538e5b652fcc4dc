"""Optimizer core: hybrid PSO (paper Section V.C, eq. 6, Fig. 9) and baselines.

Public API:

- spaces: :class:`SearchSpace` (abstract), :class:`GaitSearchSpace`, :class:`ParameterLayout`,
  :data:`MOVEMENT_TYPES`, :data:`OPTIMISATION_MODES`, :func:`restrict_space`
- data: :class:`Candidate`, :class:`EvalResult`, :data:`Evaluator`, :class:`Best`
- optimizers (ask/tell/state/restore): :class:`HybridPSO`, :class:`CatCMABaseline`,
  :class:`RandomSearch`, built by :func:`make_optimizer`, restored by :func:`restore_optimizer`
- driving: :func:`run`; checkpoints: :func:`save_checkpoint`, :func:`load_checkpoint`
"""

from roombots.optimize.base import Optimizer, RunConfig
from roombots.optimize.candidates import Best, Candidate, EvalResult, Evaluator
from roombots.optimize.catcma import CatCMABaseline
from roombots.optimize.checkpoint import dumps, load_checkpoint, loads, save_checkpoint
from roombots.optimize.driver import run
from roombots.optimize.factory import ALGORITHMS, make_optimizer, restore_optimizer
from roombots.optimize.gait_space import GaitSearchSpace
from roombots.optimize.hybrid import HybridOptions, HybridPSO
from roombots.optimize.modes import OPTIMISATION_MODES, restrict_space
from roombots.optimize.pso import PSOOptions
from roombots.optimize.random_search import RandomSearch
from roombots.optimize.schedule import ScheduleOptions, probabilities
from roombots.optimize.space import MOVEMENT_TYPES, Modes, ParameterLayout, SearchSpace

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
