"""Work that runs in the studio's worker processes (never on a request thread).

Each function writes its files into the job's folder and returns a small JSON document; the
server reads progress from the files as they grow (:mod:`roombots.studio.jobmanager`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

TRACE = "trace.jsonl"
RESULT = "result.json"
RECIPE = "recipe.yaml"
REPLAY = "replay.json"
VIDEO_FRAMES = 90
"""Frames of a downloaded video by default (``reconfig animate``)."""
VIDEO_FPS = 12
"""Frames per second of a downloaded video."""


def run_build(request: dict[str, Any], recipe: str, folder: str) -> dict[str, Any]:
    """Assemble ``request`` (a ``POST /api/build`` document) from its planned ``recipe`` (YAML);
    writes the recipe, the trace, the result and the replay into ``folder``; returns the build
    document."""
    from roombots.reconfig.run.trace import read_trace
    from roombots.studio import backend
    from roombots.studio.replay import replay_document
    from roombots.studio.schemas import BuildRequest

    req = BuildRequest.model_validate(request)
    out = Path(folder)
    kind = backend.parse_type(req.type)
    (out / RECIPE).write_text(recipe)
    result = backend.build(req.goal.document(), kind.name, req.seed, req.strategy, out / TRACE, recipe)
    (out / RESULT).write_text(json.dumps(result))
    (out / REPLAY).write_text(json.dumps(replay_document(list(read_trace(out / TRACE))),
                                         separators=(",", ":")))
    return result


def run_video(trace: str, fmt: str, frames: int, folder: str) -> dict[str, Any]:
    """Render a trace to ``video.<fmt>`` (mp4 or gif) of ``frames`` frames in ``folder``
    (``reconfig animate``); returns ``{"file": name}``."""
    from roombots.viz.reconfig_animation import animate

    path = animate(Path(trace), Path(folder) / f"video.{fmt}", fps=VIDEO_FPS, frames=frames)
    return {"file": path.name}
