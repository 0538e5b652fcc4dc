"""Build any of the three optimizers from a name, a mode and a seed; restore any checkpoint."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from roombots.errors import RoombotsError
from roombots.optimize.baselines.catcma import CatCMABaseline
from roombots.optimize.baselines.random_search import RandomSearch
from roombots.optimize.core.base import Optimizer, RunConfig
from roombots.optimize.core.space import SearchSpace
from roombots.optimize.hybrid.hybrid_pso import HybridOptions, HybridPSO

#: algorithm name -> optimizer class
ALGORITHMS: dict[str, type[Optimizer]] = {
    HybridPSO.kind: HybridPSO,
    CatCMABaseline.kind: CatCMABaseline,
    RandomSearch.kind: RandomSearch,
}


def make_optimizer(
    algorithm: str,
    space: SearchSpace,
    *,
    mode: str = "hybrid",
    seed: int = 0,
    particles: int = 50,
    iterations: int = 100,
    fixed: Mapping[str, str] | None = None,
    hybrid_options: HybridOptions | None = None,
) -> Optimizer:
    """An optimizer ('hybrid-pso', 'catcma' or 'random') over ``space`` restricted to ``mode``.

    The budget is ``particles`` x ``iterations`` evaluations; ``fixed`` pre-assigns types
    (joint -> type); ``hybrid_options`` applies to 'hybrid-pso' only.
    """
    config = RunConfig(
        particles=particles,
        iterations=iterations,
        seed=seed,
        mode=mode,
        fixed=tuple(sorted((fixed or {}).items())),
    )
    if algorithm == HybridPSO.kind:
        return HybridPSO(space, config=config, options=hybrid_options)
    if algorithm in ALGORITHMS:
        return ALGORITHMS[algorithm](space, config=config)
    known = ", ".join(ALGORITHMS)
    raise RoombotsError(f"optimizer: algorithm {algorithm!r} is unknown (choose {known})")


def restore_optimizer(space: SearchSpace, state: Mapping[str, Any]) -> Optimizer:
    """Rebuild whichever optimizer wrote ``state`` (see :meth:`Optimizer.state`)."""
    kind = state.get("kind")
    if kind not in ALGORITHMS:
        raise RoombotsError(f"checkpoint: unknown optimizer kind {kind!r}")
    return ALGORITHMS[str(kind)].restore(space, state)
