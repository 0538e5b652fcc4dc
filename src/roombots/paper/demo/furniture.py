"""Demo stage 5: one library piece planned by the furniture planner and assembled.

:func:`furniture_piece` plans the side table for SRZ metamodules
(:func:`roombots.furniture.demo_piece`), lays the metamodules out on the floor, assembles it and
returns the summary of ``furniture build --json`` with the files written and an ``outcome`` line
such as ``"side-table assembled: 45 moves, 0 collisions"``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from roombots.paper.demo.profiles import DemoProfile


def furniture_piece(out_dir: Path, profile: DemoProfile) -> dict[str, Any] | None:
    """Assemble one library piece into ``out_dir`` (the same small piece in every profile)."""
    from roombots.furniture import demo_piece

    return demo_piece(out_dir)
