"""The paper's four optimisation modes (Section V.D) and pre-assigned joint types."""

from __future__ import annotations

from collections.abc import Mapping

from roombots.errors import RoombotsError
from roombots.optimize.core.space import LOCKED, MOVEMENT_TYPES, OSCILLATION, ROTATION, SearchSpace

#: mode name -> the movement types every joint may take in that mode.
OPTIMISATION_MODES: dict[str, tuple[str, ...]] = {
    "rotation": (ROTATION,),  # (1) pure rotation
    "hybrid-rotation": (ROTATION, LOCKED),  # (2) rotation or locked
    "oscillation": (OSCILLATION,),  # (3) pure oscillation
    "hybrid": MOVEMENT_TYPES,  # (4) fully hybrid
}


def restrict_space(
    space: SearchSpace, mode: str, fixed: Mapping[str, str] | None = None
) -> SearchSpace:
    """The space an optimizer searches: types allowed by ``mode``, and by the space itself,
    with the joints in ``fixed`` (joint -> type) pre-assigned to one type.

    Raises RoombotsError on an unknown mode, joint or type, or when a joint is left with no
    type (a fixed type the mode does not allow, for instance).
    """
    if mode not in OPTIMISATION_MODES:
        known = ", ".join(OPTIMISATION_MODES)
        raise RoombotsError(f"optimizer: mode {mode!r} is unknown (choose {known})")
    fixed = dict(fixed or {})
    for joint, t in fixed.items():
        if joint not in space.joints:
            raise RoombotsError(f"optimizer: fixed type for unknown joint {joint!r}")
        if t not in MOVEMENT_TYPES:
            raise RoombotsError(f"optimizer: fixed type {t!r} of joint {joint} is unknown")
    allowed: list[tuple[str, ...]] = []
    for joint, own in zip(space.joints, space.allowed, strict=True):
        wanted = (fixed[joint],) if joint in fixed else OPTIMISATION_MODES[mode]
        types = tuple(t for t in own if t in wanted and t in OPTIMISATION_MODES[mode])
        if not types:
            raise RoombotsError(
                f"optimizer: joint {joint} has no movement type left in mode {mode!r}"
            )
        allowed.append(types)
    return space.with_allowed(allowed)
