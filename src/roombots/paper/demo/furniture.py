"""Demo stage 5 (HOOK): one furniture piece assembled by the furniture planner.

``roombots.furniture`` (the furniture planner) is not part of the demo yet. When it lands, its
engineer fills in :func:`furniture_piece` (and only it): plan one piece, run the assembly into
``out_dir`` and return a JSON summary with an ``outcome`` line such as ``"chair assembled: 96
moves, 0 collisions"``. Until then it returns ``None`` and the demo reports the stage as skipped.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from roombots.paper.demo.profiles import DemoProfile


def furniture_piece(out_dir: Path, profile: DemoProfile) -> dict[str, Any] | None:
    """HOOK for the furniture planner: assemble one piece into ``out_dir`` within the budgets of
    ``profile``; ``None`` while no planner is wired in (the demo then skips the stage)."""
    return None
