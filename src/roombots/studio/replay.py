"""The replay document of a run: keyframed hemisphere poses recomputed from the trace.

For each metamodule, a keyframe holds the poses of its eight hemispheres (``A/outer0`` ..
``B/outer1``, see :func:`roombots.studio.meshes.pose`) at one time. A move contributes its
start pose and :data:`SAMPLES_PER_LEG` poses along each recorded leg, with the continuous
kinematics (joints turn one at a time along the legs, in proportion to the elapsed part of the
move; an aborted move goes half way and back), and its end pose; between keyframes the page
interpolates (position linearly, orientation by slerp). Poses are named from the latched foot,
as the trace's configurations are; after a step the foot changes ends, so a move's last
keyframe is followed, at the same instant, by the end state named from the new foot (the same
solids in the same places: the picture does not change). ``counters`` lists the events the page
counts live: ``move`` at every ``move_start`` (the run's ``moves``), ``collision`` at every
``abort`` (its ``collisions``), ``seed`` at every ``seed_filled``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from roombots.reconfig.grid.motion import LegPath, angles_at, transition_time_s
from roombots.reconfig.run.trace import frame_from_event
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType, continuous_poses
from roombots.studio.meshes import poses_of

SAMPLES_PER_LEG = 5
"""Keyframes along each leg of a move."""
HEMIS = tuple(f"{m}/{h}" for m in "AB" for h in ("outer0", "inner0", "inner1", "outer1"))
COUNTED = {"move_start": "move", "abort": "collision", "seed_filled": "seed"}


def _config(values: list[int]) -> LatticeConfiguration:
    return LatticeConfiguration(tuple(int(v) for v in values))  # type: ignore[arg-type]


def _frame_poses(kind: MetamoduleType, angles: tuple[float, ...] | list[float],
                 frame: np.ndarray) -> np.ndarray:
    """(8, 4, 4) hemisphere transforms in ``HEMIS`` order."""
    poses = continuous_poses(kind, angles, frame)
    return np.stack([poses[h] for h in HEMIS])


def _still(kind: MetamoduleType, event: dict[str, Any]) -> np.ndarray:
    """Poses of a metamodule standing in the state an event records."""
    return _frame_poses(kind, _config(event["config"]).angles, frame_from_event(event).matrix())


def _move_keys(kind: MetamoduleType, start: dict[str, Any], end: dict[str, Any],
               aborted: bool) -> list[tuple[float, np.ndarray]]:
    """Keyframes of one move from its ``move_start`` to its ``move_end`` / ``abort_end``."""
    config, to = _config(start["config"]), _config(start["to"])
    legs: LegPath = tuple((int(j), int(d)) for j, d in start["legs"])
    joint_s = transition_time_s(config, to, legs)
    frame = frame_from_event(start).matrix()
    t0, t1 = float(start["t"]), float(end["t"])
    n = max(1, len(legs)) * SAMPLES_PER_LEG
    keys = []
    for k in range(n + 1):
        f = k / n
        reach = min(f, 1.0 - f) if aborted else f
        keys.append((t0 + f * (t1 - t0), _frame_poses(kind, angles_at(config, to, legs, reach * joint_s), frame)))
    if not aborted:  # the end state as recorded: seen from the new foot after a step, so the
        keys.append((t1, _still(kind, end)))  # same solids at the same instant, relabelled
    return keys


def replay_document(events: list[dict[str, Any]]) -> dict[str, Any]:
    """The replay document of a trace's events (see the module docstring)."""
    start = next(e for e in events if e["event"] == "run_start")
    kind = MetamoduleType[start["type"]]
    tracks: dict[int, list[tuple[float, np.ndarray]]] = {}
    pending: dict[int, dict[str, Any]] = {}
    counters: list[list[Any]] = []
    cells: list[list[int]] = []
    for e in events:
        if e["event"] in COUNTED:
            counters.append([e["t"], COUNTED[e["event"]], e.get("id")])
        ident = e.get("id")
        if ident is None or "config" not in e:
            continue
        cells.extend(e["cells"])
        track = tracks.setdefault(ident, [])
        if e["event"] == "placed":
            track.append((float(e["t"]), _still(kind, e)))
        elif e["event"] == "move_start":
            pending[ident] = e
        elif e["event"] in ("move_end", "abort_end") and ident in pending:
            track.extend(_move_keys(kind, pending.pop(ident), e, e["event"] == "abort_end"))
    xy = np.array([c[:2] for c in cells] or [[0, 0]])
    end = next((e for e in events if e["event"] == "run_end"), {})
    return {
        "type": kind.name, "hemispheres": list(HEMIS), "end_t": max(float(e["t"]) for e in events),
        "tracks": {str(i): _as_json(keys) for i, keys in sorted(tracks.items())},
        "counters": counters, "seeds": start.get("seeds", []),
        "floor": {"min": [int(v) - 1 for v in xy.min(axis=0)], "max": [int(v) + 1 for v in xy.max(axis=0)]},
        "moves": end.get("moves"), "collisions": end.get("collisions"),
    }


def _as_json(keys: list[tuple[float, np.ndarray]]) -> list[list[Any]]:
    """``[[t, [pose of each hemisphere]], ...]`` of keyframes."""
    if not keys:
        return []
    flat = poses_of(np.concatenate([m for _, m in keys]))
    n = len(HEMIS)
    return [[round(t, 4), flat[k * n:(k + 1) * n]] for k, (t, _) in enumerate(keys)]
