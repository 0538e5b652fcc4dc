"""Force-field guidance (paper eqs. 1-2, with the project's sign convention, ROOMBOTS.md).

    V_f = sum_i unit(D_seed_i - D_foot) + sum_j alpha(d_j) unit(D_foot - D_meta_j)

Seeds attract ("sinks"), neighbouring metamodules repel ("sources"); d_j = |D_foot - D_meta_j|
is the Euclidean distance in cells and only neighbours within the message range (8 cells)
count. Positions are foot cells.
"""

from __future__ import annotations

from collections.abc import Iterable
from enum import Enum

import numpy as np

MESSAGE_RANGE_CELLS = 8.0
"""Range of status messages and of the repulsion, cells."""
PAUSE_RANGE_CELLS = 4.0
"""Greedy strategy: pause while a higher-priority metamodule is this close, cells."""


class Strategy(Enum):
    """The three alpha functions of eq. 2."""

    GREEDY = "greedy"
    SLOPE = "slope"
    STEP = "step"


def unit(v: np.ndarray) -> np.ndarray:
    """v / |v| (the zero vector stays zero)."""
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else np.zeros_like(v, dtype=float)


def attraction(foot: np.ndarray, seed: np.ndarray) -> np.ndarray:
    """Sink term of eq. 1: unit(D_seed - D_foot) (points from the foot to the seed)."""
    return unit(np.asarray(seed, float) - np.asarray(foot, float))


def alpha_greedy(distance: float) -> float:
    """Eq. 2a (alpha-greedy): alpha = 0, neighbours do not repel."""
    return 0.0


def alpha_slope(distance: float) -> float:
    """Eq. 2b (alpha-slope): alpha = (d - 4) / 4, as printed, clamped to [0, 1]."""
    return float(min(1.0, max(0.0, (distance - 4.0) / 4.0)))


def alpha_step(distance: float) -> float:
    """Eq. 2c (alpha-step): alpha = 1 for every neighbour in range."""
    return 1.0


ALPHA = {Strategy.GREEDY: alpha_greedy, Strategy.SLOPE: alpha_slope, Strategy.STEP: alpha_step}


def repulsion(foot: np.ndarray, meta: np.ndarray, strategy: Strategy) -> np.ndarray:
    """Source term of eq. 1: alpha(d) unit(D_foot - D_meta), zero beyond the message range."""
    diff = np.asarray(foot, float) - np.asarray(meta, float)
    d = float(np.linalg.norm(diff))
    if d > MESSAGE_RANGE_CELLS:
        return np.zeros(3)
    return ALPHA[strategy](d) * unit(diff)


def force_vector(foot: Iterable[float], seeds: Iterable[Iterable[float]],
                 neighbours: Iterable[Iterable[float]], strategy: Strategy) -> np.ndarray:
    """V_f of eq. 1: the sum of the sink terms of the k active seeds and the source terms."""
    f = np.asarray(list(foot), float)
    v = np.zeros(3)
    for s in seeds:
        v = v + attraction(f, np.asarray(list(s), float))
    for m in neighbours:
        v = v + repulsion(f, np.asarray(list(m), float), strategy)
    return v


def greedy_pause(own_id: int, foot: Iterable[float],
                 neighbours: dict[int, tuple[float, float, float]]) -> bool:
    """Greedy's pause rule: True while a lower id (higher priority) is within 4 cells."""
    f = np.asarray(list(foot), float)
    return any(
        other < own_id and float(np.linalg.norm(f - np.asarray(pos, float))) <= PAUSE_RANGE_CELLS
        for other, pos in neighbours.items()
    )


def away_from(foot: Iterable[float], blocked: Iterable[Iterable[float]]) -> np.ndarray:
    """Our make-way field (not in the paper): sum_j unit(D_foot - D_blocked_j), pointing away
    from the feet of the metamodules it blocks."""
    f = np.asarray(list(foot), float)
    v = np.zeros(3)
    for b in blocked:
        v = v + unit(f - np.asarray(list(b), float))
    return v
