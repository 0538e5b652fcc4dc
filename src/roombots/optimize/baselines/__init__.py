"""Baselines beside the hybrid PSO, on the same ask/tell interface: CatCMA (mixed categorical and
continuous CMA-ES, through ``cmaes``, imported only when a baseline is built) and random search.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.optimize.baselines.catcma import CatCMABaseline
    from roombots.optimize.baselines.random_search import RandomSearch

__all__ = [
    "CatCMABaseline",
    "RandomSearch",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "catcma": ("CatCMABaseline",),
    "random_search": ("RandomSearch",),
})
