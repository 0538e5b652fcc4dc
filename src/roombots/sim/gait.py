"""Gaits: a robot, a mode per actuated joint and the open CPG parameters (JSON gait files).

File format ``roombots-gait/1`` (docs/gaits.md)::

    {"format": "roombots-gait/1", "robot": "PER",
     "modes": {"A/M0": "oscillation", ...},          # one per actuated joint
     "R":     {"A/M0": 0.8, ...},                    # rad, oscillating joints
     "X":     {"A/M0": -0.3, ...},                   # rad, oscillating and locked joints
     "psi":   {"A/M0|A/M1": 1.2, ...},               # rad, one per CPG edge "i|j" (psi_ij)
     "evaluation": {...EvaluationSettings...},
     "result": {"fitness": ..., "status": ..., "distance_m": ...}}   # optional, informative
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from roombots.errors import GaitError
from roombots.sim.settings import EvaluationSettings

GAIT_FORMAT = "roombots-gait/1"
MODES = ("oscillation", "rotation", "locked")


def edge_key(a: str, b: str) -> str:
    """Name of the CPG edge between oscillators a and b (psi_ab), ``"a|b"``."""
    return f"{a}|{b}"


@dataclass(frozen=True, kw_only=True)
class Gait:
    """One gait (radians everywhere). Parameters a mode does not use may be absent."""

    robot: str
    modes: dict[str, str]
    R: dict[str, float] = field(default_factory=dict)
    X: dict[str, float] = field(default_factory=dict)
    psi: dict[str, float] = field(default_factory=dict)

    def amplitude(self, joint: str) -> float:
        """R of an oscillating joint (1 elsewhere: the CPG convention)."""
        return self.R[joint] if self.modes[joint] == "oscillation" else 1.0

    def offset(self, joint: str) -> float:
        """X of an oscillating or locked joint (0 for rotation, where it is unused)."""
        return self.X.get(joint, 0.0) if self.modes[joint] != "rotation" else 0.0

    def to_json(self) -> dict[str, Any]:
        """The parameter part of a gait file."""
        return {"format": GAIT_FORMAT, "robot": self.robot, "modes": dict(self.modes),
                "R": dict(self.R), "X": dict(self.X), "psi": dict(self.psi)}

    @classmethod
    def from_params(cls, *, robot: str, joints: tuple[str, ...], modes: tuple[str, ...],
                    params: Mapping[str, float]) -> Gait:
        """From an optimizer candidate: parameter names ``R:j``, ``X:j``, ``psi:a|b``."""
        gait = cls(robot=robot, modes=dict(zip(joints, modes, strict=True)),
                   R={k[2:]: float(v) for k, v in params.items() if k.startswith("R:")},
                   X={k[2:]: float(v) for k, v in params.items() if k.startswith("X:")},
                   psi={k[4:]: float(v) for k, v in params.items() if k.startswith("psi:")})
        return gait


def check_gait(gait: Gait, *, actuated: tuple[str, ...], edges: tuple[str, ...], source: str) -> None:
    """Every actuated joint has a valid mode and the parameters it needs; no unknown names."""
    for joint in gait.modes:
        if joint not in actuated:
            raise GaitError(f"{source}: modes.{joint}: unknown joint (actuated: {', '.join(actuated)})")
    for joint in actuated:
        mode = gait.modes.get(joint)
        if mode is None:
            raise GaitError(f"{source}: modes: missing mode of actuated joint {joint}")
        if mode not in MODES:
            raise GaitError(f"{source}: modes.{joint}: unknown mode {mode!r} (oscillation, rotation, locked)")
        if mode == "oscillation" and joint not in gait.R:
            raise GaitError(f"{source}: R.{joint}: missing amplitude of oscillating joint")
        if mode in ("oscillation", "locked") and joint not in gait.X:
            raise GaitError(f"{source}: X.{joint}: missing offset of {mode} joint")
    for table, names in (("R", gait.R), ("X", gait.X)):
        for joint, value in names.items():
            if joint not in actuated:
                raise GaitError(f"{source}: {table}.{joint}: unknown joint")
            _finite(value, f"{source}: {table}.{joint}")
    for edge in edges:
        if edge not in gait.psi:
            raise GaitError(f"{source}: psi: missing phase lag of CPG edge {edge}")
    for edge, value in gait.psi.items():
        if edge not in edges:
            raise GaitError(f"{source}: psi.{edge}: unknown CPG edge (edges: {', '.join(edges)})")
        _finite(value, f"{source}: psi.{edge}")
    for joint, value in gait.R.items():
        if value < 0:
            raise GaitError(f"{source}: R.{joint}: amplitude must be >= 0, got {value}")


def _finite(value: object, where: str) -> None:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise GaitError(f"{where}: must be a finite number (rad), got {value!r}")


@dataclass(frozen=True, kw_only=True)
class GaitFile:
    """A gait with the evaluation settings that reproduce its fitness, and the stored result."""

    gait: Gait
    settings: EvaluationSettings
    result: dict[str, Any] | None = None

    def to_json(self) -> dict[str, Any]:
        """The whole gait file document."""
        doc = self.gait.to_json()
        doc["evaluation"] = self.settings.to_json()
        if self.result is not None:
            doc["result"] = self.result
        return doc

    def save(self, path: Path) -> None:
        """Write the file (floats at full precision: repr round-trips exactly)."""
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_json(), indent=2) + "\n")


def _table(doc: dict[str, Any], key: str, source: str) -> dict[str, Any]:
    value = doc.get(key, {})
    if not isinstance(value, dict):
        raise GaitError(f"{source}: {key}: must be an object")
    return value


def parse_gait(doc: Any, *, source: str = "<gait>") -> GaitFile:
    """Parse a gait document (structure only; :func:`check_gait` checks it against a robot)."""
    if not isinstance(doc, dict):
        raise GaitError(f"{source}: document: must be a JSON object")
    if doc.get("format") != GAIT_FORMAT:
        raise GaitError(f"{source}: format: must be {GAIT_FORMAT!r}, got {doc.get('format')!r}")
    known = {"format", "robot", "modes", "R", "X", "psi", "evaluation", "result"}
    for key in doc:
        if key not in known:
            raise GaitError(f"{source}: {key}: unknown key")
    robot = doc.get("robot")
    if not isinstance(robot, str):
        raise GaitError(f"{source}: robot: missing or not a string")
    modes = _table(doc, "modes", source)
    for joint, mode in modes.items():
        if mode not in MODES:
            raise GaitError(f"{source}: modes.{joint}: unknown mode {mode!r} (oscillation, rotation, locked)")
    tables = {}
    for key in ("R", "X", "psi"):
        t = _table(doc, key, source)
        for name, value in t.items():
            _finite(value, f"{source}: {key}.{name}")
        tables[key] = {k: float(v) for k, v in t.items()}
    settings = EvaluationSettings.from_json(doc.get("evaluation", {}), source=source)
    gait = Gait(robot=robot, modes={str(k): str(v) for k, v in modes.items()}, **tables)
    result = doc.get("result")
    return GaitFile(gait=gait, settings=settings, result=result if isinstance(result, dict) else None)


def load_gait(path: Path) -> GaitFile:
    """Read a gait file."""
    try:
        doc = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise GaitError(f"{path}: no such gait file") from None
    except json.JSONDecodeError as exc:
        raise GaitError(f"{path}: line {exc.lineno}: not valid JSON") from None
    return parse_gait(doc, source=str(path))
