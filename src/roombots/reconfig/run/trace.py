"""JSON-lines trace of a run, and an independent replay check through the kinematics.

Every line is one event: ``{"t": s, "id": metamodule or null, "event": name, ...}``. Events of a
metamodule carry its state: ``foot_end`` ("A": module A's X0 is the foot, "B": module B's X1),
``foot`` {cell, normal, rotation} (the latched end's site and connector rotation), ``config``
(the six lattice steps seen from the foot), ``angles`` (the six physical joint angles A/M0 ..
B/M2, rad) and ``cells`` (the four cells from the foot). ``move_start`` adds ``to`` (the end
configuration), ``legs`` (the transition's path: [joint 0..5 seen from the foot, signed lattice
steps] per leg, in order; a direct transition turns each changed joint once), ``order`` (the
joints of the legs), ``latch`` (site or null), ``duration_s``, ``field`` (V_f) and ``cloud``
(world cells of the swept cloud). Other events: ``run_start`` (parameters and the
recipe's seeds), ``status``, ``pause``, ``wait``, ``abort`` (a collision: ``with``),
``move_end``, ``seed_taken``, ``seed_filled``, ``deadlock``, ``run_end``. With
``--coordination reserve`` (or faults): ``run_start`` adds ``coordination``, ``message_loss``,
``delay_s``, ``clock_spread``, ``fail_metamodule``, ``fail_at_s``; ``request`` (``attempt``,
``priority`` [Lamport time, id], ``present``: the ids in range), and an attempt given up:
``refused`` (``by``), ``timeout`` (``missing``), ``yield`` (``to``: an older wish),
``unusable`` (its lease too short, or its own grant binds it); ``failed``; ``run_end`` adds
``protocol`` (the costs). Traces of ``none`` without faults have none of these.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO, Any

from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.ports import Site, frame_of, rotation_of_frame
from roombots.reconfig.planning.planner import State
from roombots.robot.metamodule import (
    LatticeConfiguration,
    MetamoduleType,
    cells,
    head_frame,
    lattice_poses,
)
from roombots.robot.module import JOINTS


def state_fields(kind: MetamoduleType, state: State, foot_end: str) -> dict[str, Any]:
    """The state part of a metamodule event."""
    physical = state.config if foot_end == "A" else state.config.reversed()
    site = state.site
    return {
        "foot_end": foot_end,
        "foot": {"cell": list(site.cell), "normal": list(site.normal),
                 "rotation": rotation_of_frame(state.foot)},
        "config": list(state.config.steps),
        "angles": [round(a, 12) for a in physical.angles],
        "cells": [list(c) for c in cells(kind, state.config, state.foot)],
    }


class TraceWriter:
    """Writes events as JSON lines (or nowhere, when no path is given); also keeps them, and
    hands each record to ``listener`` when one is given (progress: it must not change it)."""

    def __init__(self, path: Path | None = None, keep: bool = False, *,
                 listener: Callable[[dict[str, Any]], None] | None = None) -> None:
        self._file: IO[str] | None = path.open("w") if path is not None else None
        self.events: list[dict[str, Any]] = []
        self.keep = keep
        self.listener = listener

    def write(self, time_s: float, ident: int | None, event: str, **fields: Any) -> None:
        """Record one event."""
        record = {"t": round(time_s, 6), "id": ident, "event": event, **fields}
        if self.keep:
            self.events.append(record)
        if self._file is not None:
            self._file.write(json.dumps(record, separators=(",", ":")) + "\n")
        if self.listener is not None:
            self.listener(record)

    def close(self) -> None:
        """Close the file."""
        if self._file is not None:
            self._file.close()
            self._file = None


def read_trace(path: Path) -> Iterator[dict[str, Any]]:
    """Events of a trace file."""
    with path.open() as f:
        for line in f:
            if line.strip():
                yield json.loads(line)


def frame_from_event(event: dict[str, Any]) -> LatticeTransform:
    """The foot frame recorded in an event."""
    foot = event["foot"]
    site = Site(tuple(foot["cell"]), tuple(foot["normal"]))  # type: ignore[arg-type]
    return frame_of(site, int(foot["rotation"]))


def _leg_end(config: LatticeConfiguration, joint: int, delta: int) -> LatticeConfiguration | None:
    """The lattice configuration after one leg, or None when it is not one lattice step of one
    joint the shortest way (outer -1, +1 of 3 steps; center -1, +1, +2 of 4 steps)."""
    if not 0 <= joint < 6:
        return None
    n = JOINTS[joint % 3].lattice_steps
    if delta not in ((-1, 1) if n == 3 else (-1, 1, 2)):
        return None
    steps = list(config.steps)
    value = (steps[joint] + delta) % n
    steps[joint] = value - 3 if n == 3 and value == 2 else value
    return LatticeConfiguration(tuple(steps))  # type: ignore[arg-type]


def _legs_problems(kind: MetamoduleType, e: dict[str, Any], line: int) -> list[str]:
    """Checks of a ``move_start``'s legs: each a single-joint lattice step the shortest way,
    together leading from ``config`` to ``to``, with every waypoint's cells (recomputed from the
    kinematics at the recorded foot) inside the recorded cloud."""
    config = LatticeConfiguration(tuple(e["config"]))  # type: ignore[arg-type]
    legs = e.get("legs")
    if legs is None:
        return [f"line {line}: move_start has no legs"]
    if [int(j) for j, _ in legs] != list(e.get("order", [])):
        return [f"line {line}: order {e.get('order')} is not the joints of the legs {legs}"]
    frame = frame_from_event(e)
    cloud = {tuple(c) for c in e.get("cloud", [])}
    for k, (joint, delta) in enumerate(legs):
        nxt = _leg_end(config, int(joint), int(delta))
        if nxt is None:
            return [f"line {line}: leg {k} {[joint, delta]} is not one joint turning one lattice "
                    "step the shortest way"]
        config = nxt
        if cloud and not set(cells(kind, config, frame)) <= cloud:
            return [f"line {line}: waypoint {k} {list(config.steps)} lies outside the cloud"]
    if list(config.steps) != list(e["to"]):
        return [f"line {line}: legs lead to {list(config.steps)}, not to {e['to']}"]
    return []


def replay_problems(events: list[dict[str, Any]]) -> list[str]:
    """Recompute every recorded position from the kinematics; list the disagreements.

    Checks that the cells follow from the foot frame and configuration, that the physical
    angles are the configuration seen from the recorded foot end (module A's outer0 frame
    recomputed from the other end when the foot is B), that each ``move_start``'s legs are
    single-joint lattice steps leading to its ``to`` through waypoints inside its cloud, and
    that each ``move_end`` is the head frame of the ``move_start`` it ends (a step) or the same
    foot (a fold).
    """
    problems: list[str] = []
    start = next((e for e in events if e["event"] == "run_start"), None)
    if start is None:
        return ["no run_start event"]
    kind = MetamoduleType[start["type"]]
    pending: dict[int, dict[str, Any]] = {}
    for i, e in enumerate(events):
        if "config" not in e:
            continue
        config = LatticeConfiguration(tuple(e["config"]))  # type: ignore[arg-type]
        frame = frame_from_event(e)
        got = [list(c) for c in cells(kind, config, frame)]
        if got != e["cells"]:
            problems.append(f"line {i + 1}: cells {e['cells']} != kinematics {got}")
        physical = config if e["foot_end"] == "A" else config.reversed()
        if [round(a, 9) for a in physical.angles] != [round(a, 9) for a in e["angles"]]:
            problems.append(f"line {i + 1}: angles do not match the configuration")
        if e["foot_end"] == "B":
            module_a = head_frame(kind, config, frame)  # module A's X0 frame, from the B end
            poses = lattice_poses(kind, physical, module_a)
            if head_frame(kind, physical, module_a) != frame:
                problems.append(f"line {i + 1}: module B's X1 is not at the recorded foot")
            if [list(c) for c in cells(kind, physical, module_a)][::-1] != e["cells"]:
                problems.append(f"line {i + 1}: cells seen from module A disagree")
            del poses
        if e["event"] == "move_start":
            pending[e["id"]] = e
            problems.extend(_legs_problems(kind, e, i + 1))
        elif e["event"] == "move_end" and e["id"] in pending:
            s = pending.pop(e["id"])
            to = LatticeConfiguration(tuple(s["to"]))  # type: ignore[arg-type]
            sframe = frame_from_event(s)
            if s["latch"] is None:
                want_frame, want_config = sframe, to
            else:
                want_frame, want_config = head_frame(kind, to, sframe), to.reversed()
            if want_frame != frame or want_config != config:
                problems.append(f"line {i + 1}: move_end is not the end of its move_start")
            elif rotation_of_frame(frame) != e["foot"]["rotation"]:
                problems.append(f"line {i + 1}: rotation mismatch")
    return problems
