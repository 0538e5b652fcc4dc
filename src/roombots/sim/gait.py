"""Gaits: a robot, a mode per actuated joint and the open CPG parameters (JSON gait files).

File format ``roombots-gait/1`` (docs/gaits.md)::

    {"format": "roombots-gait/1", "robot": "PER",
     "modes": {"A/M0": "oscillation", ...},          # one per actuated joint
     "R":     {"A/M0": 0.8, ...},                    # rad, oscillating joints
     "X":     {"A/M0": -0.3, ...},                   # rad, oscillating and locked joints
     "psi":   {"A/M0|A/M1": 1.2, ...},               # rad, one per CPG edge "i|j" (psi_ij)
     "evaluation": {...EvaluationSettings...},
     "result": {"fitness": ..., "status": ..., "distance_m": ...}}   # optional, informative

Structure, types and ranges are the schema :class:`GaitDocument` (angles finite, |angle| <= 1000
rad, R >= 0; evaluation settings as :class:`~roombots.sim.settings.EvaluationFile`); the names
are checked against a robot by :func:`check_gait`.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final, Literal, get_args

from pydantic import Field, StrictStr

from roombots.errors import GaitError
from roombots.fileformat import Amplitude, Angle, Strict, fail, parse_json, read_text, validate
from roombots.sim.settings import EvaluationFile, EvaluationSettings

GaitFormatTag = Literal["roombots-gait/1"]
GAIT_FORMAT: Final[str] = get_args(GaitFormatTag)[0]
ModeName = Literal["oscillation", "rotation", "locked"]
MODES: tuple[str, ...] = get_args(ModeName)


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
    """Against the robot: every actuated joint has a mode and the parameters it needs; no unknown
    joint or edge. (Values are the schema's: a gait from a file is already in range.)"""
    for joint in gait.modes:
        if joint not in actuated:
            raise fail(GaitError, source, f"modes.{joint}", f"unknown joint (actuated: {', '.join(actuated)})")
    for joint in actuated:
        mode = gait.modes.get(joint)
        if mode is None:
            raise fail(GaitError, source, "modes", f"missing mode of actuated joint {joint}")
        if mode not in MODES:
            raise fail(GaitError, source, f"modes.{joint}", f"unknown mode {mode!r} (oscillation, rotation, locked)")
        if mode == "oscillation" and joint not in gait.R:
            raise fail(GaitError, source, f"R.{joint}", "missing amplitude of oscillating joint")
        if mode in ("oscillation", "locked") and joint not in gait.X:
            raise fail(GaitError, source, f"X.{joint}", f"missing offset of {mode} joint")
    for table, names in (("R", gait.R), ("X", gait.X)):
        for joint in names:
            if joint not in actuated:
                raise fail(GaitError, source, f"{table}.{joint}", "unknown joint")
    for edge in edges:
        if edge not in gait.psi:
            raise fail(GaitError, source, "psi", f"missing phase lag of CPG edge {edge}")
    for edge in gait.psi:
        if edge not in edges:
            raise fail(GaitError, source, f"psi.{edge}", f"unknown CPG edge (edges: {', '.join(edges)})")


class GaitDocument(Strict):
    """Schema of a gait file (radians; docs/gaits.md)."""

    format: GaitFormatTag
    robot: StrictStr
    modes: dict[StrictStr, ModeName] = Field(default_factory=dict)
    R: dict[StrictStr, Amplitude] = Field(default_factory=dict)
    X: dict[StrictStr, Angle] = Field(default_factory=dict)
    psi: dict[StrictStr, Angle] = Field(default_factory=dict)
    evaluation: EvaluationFile = Field(default_factory=EvaluationFile)
    result: dict[StrictStr, Any] | None = None
    """Informative: the fitness stored with the gait."""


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


def parse_gait(doc: Any, *, source: str = "<gait>") -> GaitFile:
    """Parse a gait document (structure, types, ranges; :func:`check_gait` checks it against a robot)."""
    d = validate(GaitDocument, doc, source=source, error=GaitError)
    gait = Gait(robot=d.robot, modes=dict(d.modes), R=dict(d.R), X=dict(d.X), psi=dict(d.psi))
    return GaitFile(gait=gait, settings=EvaluationSettings(**d.evaluation.model_dump()), result=d.result)


def load_gait(path: Path) -> GaitFile:
    """Read a gait file."""
    source = str(path)
    return parse_gait(parse_json(read_text(Path(path), error=GaitError), source=source, error=GaitError),
                      source=source)
