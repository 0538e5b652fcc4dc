"""A controller's behaviour parameters and the decisions it makes (``roombots.reconfig.agent.agents``)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.motion import Move


@dataclass(frozen=True, kw_only=True)
class AgentOptions:
    """Behaviour parameters of a controller."""

    strategy: Strategy
    plan_depth: int = 3
    """Approach layers used (steps before the arrival on the seed's site)."""
    pause_s: float = 1.0
    """Greedy pause: time before checking again, s (own clock)."""
    wait_s: float = 2.0
    """Time before trying again when no move is free, s (own clock)."""
    lookahead: float = 1.0
    """Weight of the next floor step's projection on V_f in a step's score."""
    revisit_penalty: float = 0.75
    """Score penalty (cells) per time a step's new foot cell is among its last foot cells."""
    memory: int = 12
    """Number of its last foot cells it remembers (against walking in circles)."""
    max_candidates: int = 60
    """Candidate steps tried per decision (best first); every one once it is stuck (``patience``
    waits with nothing free)."""
    staging_cells: tuple[float, float] = (5.0, 7.0)
    """A metamodule whose target is not active yet backs off when closer to it than the first
    distance and waits when within the second, cells."""
    patience: int = 3
    """Waits of a claimed metamodule whose plan only neighbours block, before it walks on."""
    message_ttl_s: float = 15.0
    """A status message is forgotten this long after it was heard, even by a metamodule that has
    not moved since (its sender may have walked out of range), s; longer than a transition,
    so a neighbour in range is always known."""
    detours: bool = True
    """Waypoint transitions allowed, after direct ones (False: direct paths only, the controller
    as it was before waypoint transitions)."""
    fill_exits: bool = False
    """A step into an approach layer must leave a free step out of its end state (given what it
    knows), as a walking step must: a claimant then does not step into a pocket that a waiting
    neighbour closes (on with the reserve protocol; off: the paper's runs as before)."""
    retarget_moves: int | None = None
    """A claimant that made this many moves since its claim (or its last change of aim) without
    filling its seed gives up the approach foot it walks to (D_seed of eq. 1, the nearest foot of
    the seed's approach layers) and heads for the nearest one it has not given up (all again once
    every one was given up): a walk that circles near an approach state it cannot enter ends.
    None: never (the paper's runs as before; with the reserve protocol: 12)."""
    make_way_through_claims: bool = False
    """A metamodule asked to make way may step through the cells of a seed that another
    metamodule claimed and has not filled yet: a claim reserves a destination, not a corridor,
    and the reserve protocol's grants keep moves apart (on with the reserve protocol; off: a
    claimed seed's cells are obstacles to everyone else, as before)."""
    future_exits: bool = False
    """A metamodule whose target is not active yet (seeds before it still to fill) neither steps
    into, nor stages in, a state that would have no free step out once those seeds are filled
    (``beliefs.with_future_structure``): it does not wait beside the growing structure where
    the structure closes it in (on with the reserve protocol; off: the paper's runs as before)."""
    layer_descent: bool = False
    """A claimant's fill plan only descends: from a state of approach layer k it steps into layers
    0 to k - 1 only (never back out to k or beyond), its candidate steps are not thinned by the
    walking filter (an approach state is no dead end: it has its step inward), and a detour
    inward is tried before a direct step of the walk (on with the reserve protocol; off: the
    paper's runs as before)."""


@dataclass(frozen=True, kw_only=True)
class Decision:
    """What a controller does next."""

    action: Literal["move", "wait", "pause", "settle", "idle"]
    move: Move | None = None
    wait_s: float = 0.0
    claim: int | None = None
    """Seed claimed by this decision (broadcast "taken")."""
    target: int | None = None
    field: tuple[float, float, float] | None = None
    """V_f at the decision (eq. 1)."""
