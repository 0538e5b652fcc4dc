"""The optimizers' common ground: the ask/tell interface with checkpoints, candidates and
results, search spaces (movement types per joint, continuous parameters), the paper's four
optimisation modes, seeding, and the angle arithmetic of wrapped parameters.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.optimize.core.angles import BoolArray, FloatArray, confine, difference, wrap, wrapped_difference
    from roombots.optimize.core.base import CHECKPOINT_FORMAT, Optimizer, RunConfig
    from roombots.optimize.core.candidates import Best, Candidate, EvalResult, Evaluator, fitness_value
    from roombots.optimize.core.codec import decode, encode
    from roombots.optimize.core.driver import run
    from roombots.optimize.core.gait_space import GaitSearchSpace
    from roombots.optimize.core.modes import OPTIMISATION_MODES, restrict_space
    from roombots.optimize.core.seeding import generator, generator_state, int_seed, restore_generator, seed_sequence
    from roombots.optimize.core.space import (
        LOCKED,
        MOVEMENT_TYPES,
        OSCILLATION,
        ROTATION,
        Modes,
        ParameterLayout,
        SearchSpace,
    )

__all__ = [
    "Best",
    "BoolArray",
    "CHECKPOINT_FORMAT",
    "Candidate",
    "EvalResult",
    "Evaluator",
    "FloatArray",
    "GaitSearchSpace",
    "LOCKED",
    "MOVEMENT_TYPES",
    "Modes",
    "OPTIMISATION_MODES",
    "OSCILLATION",
    "Optimizer",
    "ParameterLayout",
    "ROTATION",
    "RunConfig",
    "SearchSpace",
    "confine",
    "decode",
    "difference",
    "encode",
    "fitness_value",
    "generator",
    "generator_state",
    "int_seed",
    "restore_generator",
    "restrict_space",
    "run",
    "seed_sequence",
    "wrap",
    "wrapped_difference",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "angles": ("BoolArray", "FloatArray", "confine", "difference", "wrap", "wrapped_difference"),
    "base": ("CHECKPOINT_FORMAT", "Optimizer", "RunConfig"),
    "candidates": ("Best", "Candidate", "EvalResult", "Evaluator", "fitness_value"),
    "codec": ("decode", "encode"),
    "driver": ("run",),
    "gait_space": ("GaitSearchSpace",),
    "modes": ("OPTIMISATION_MODES", "restrict_space"),
    "seeding": ("generator", "generator_state", "int_seed", "restore_generator", "seed_sequence"),
    "space": ("LOCKED", "MOVEMENT_TYPES", "Modes", "OSCILLATION", "ParameterLayout", "ROTATION", "SearchSpace"),
})
