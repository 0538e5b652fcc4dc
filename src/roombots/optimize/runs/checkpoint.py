"""Checkpoint files: an optimizer's :meth:`~roombots.optimize.core.base.Optimizer.state` as JSON.

The document holds everything needed to continue bit for bit: configuration, options, a
fingerprint of the search space, positions, velocities, bests, iteration, the pending batch
and the state of every random generator. Arrays are base64 of their bytes (exact, NaN kept).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError
from roombots.optimize.core.base import Optimizer
from roombots.optimize.core.space import SearchSpace
from roombots.optimize.runs.factory import restore_optimizer


def dumps(optimizer: Optimizer) -> str:
    """The checkpoint as a JSON string."""
    return json.dumps(optimizer.state(), allow_nan=False)


def loads(space: SearchSpace, text: str) -> Optimizer:
    """Restore an optimizer from :func:`dumps` output."""
    state: dict[str, Any] = json.loads(text)
    return restore_optimizer(space, state)


def save_checkpoint(path: str | Path, optimizer: Optimizer) -> None:
    """Write the checkpoint atomically (temporary file, then rename)."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(dumps(optimizer), encoding="utf-8")
    os.replace(tmp, path)


def load_checkpoint(path: str | Path, space: SearchSpace) -> Optimizer:
    """Read a checkpoint written by :func:`save_checkpoint`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise RoombotsError(f"{path}: cannot read checkpoint ({exc.strerror})") from exc
    try:
        return loads(space, text)
    except (json.JSONDecodeError, KeyError, ValueError) as exc:
        raise RoombotsError(f"{path}: not a valid optimizer checkpoint ({exc})") from exc
