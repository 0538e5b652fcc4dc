"""The hybrid PSO of the paper (Section V.C): particle swarm with constriction (eq. 6) for the
continuous parameters and the mutation layer for the movement types, with the probabilities
P_e, P_l, P_g of Fig. 9, kept diverse by seeded combinations, a niche bound and remembered
parameters (niche.py).
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.optimize.hybrid.constriction import constricted_velocity, constriction_factor
    from roombots.optimize.hybrid.hybrid_pso import HybridOptions, HybridPSO
    from roombots.optimize.hybrid.mutation import mutate_modes
    from roombots.optimize.hybrid.niche import OuterOptions, enforce_niche, niche_capacity
    from roombots.optimize.hybrid.pso import PSOOptions, swarm_step
    from roombots.optimize.hybrid.schedule import Probabilities, ScheduleOptions, probabilities, schedule_curves

__all__ = [
    "HybridOptions",
    "HybridPSO",
    "OuterOptions",
    "PSOOptions",
    "Probabilities",
    "ScheduleOptions",
    "constricted_velocity",
    "constriction_factor",
    "enforce_niche",
    "mutate_modes",
    "niche_capacity",
    "probabilities",
    "schedule_curves",
    "swarm_step",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "constriction": ("constricted_velocity", "constriction_factor"),
    "hybrid_pso": ("HybridOptions", "HybridPSO"),
    "mutation": ("mutate_modes",),
    "niche": ("OuterOptions", "enforce_niche", "niche_capacity"),
    "pso": ("PSOOptions", "swarm_step"),
    "schedule": ("Probabilities", "ScheduleOptions", "probabilities", "schedule_curves"),
})
