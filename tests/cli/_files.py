"""Valid input files for the CLI tests (written fresh into a test's folder) and the in-process
runner shared with tests/formats."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import yaml
from formats._harness import Outcome, ReachedWork, assert_contract, error_line, run_cli

__all__ = ["Outcome", "ReachedWork", "assert_contract", "error_line", "run_cli", "Inputs", "write_inputs"]

ROBOT: dict[str, Any] = {
    "format": "roombots-robot/1", "name": "pair", "description": "two modules",
    "modules": ["A", "B"], "docks": [{"a": "A/X1", "b": "B/X0", "rotation": 1}],
    "initial_angles": {"A/M0": 0.5}, "actuated": ["A/M0", "B/M2"],
}
EDGES = ("A/M0|A/M1", "A/M1|A/M2", "A/M2|B/M0", "B/M0|B/M1", "B/M1|B/M2")
GAIT: dict[str, Any] = {
    "format": "roombots-gait/1", "robot": "PER",
    "modes": {"A/M0": "oscillation", "A/M1": "rotation", "A/M2": "locked",
              "B/M0": "oscillation", "B/M1": "locked", "B/M2": "rotation"},
    "R": {"A/M0": 0.8, "B/M0": 0.4},
    "X": {"A/M0": -0.3, "A/M2": 1.1, "B/M0": 0.0, "B/M1": 2.0},
    "psi": {edge: 0.5 * k - 1.0 for k, edge in enumerate(EDGES)},
    "evaluation": {"duration_s": 0.1, "settle_s": 0.02, "timestep_s": 0.002},
}
NETWORK: dict[str, Any] = {
    "format": "roombots-cpg-network/1", "description": "two joints",
    "oscillators": [{"name": "a", "mode": "oscillation", "nu_hz": 0.26, "R": 0.5, "X": 0.1, "a": 10},
                    {"name": "b", "mode": "rotation", "nu_hz": 0.3, "R": 1, "X": 0, "a": 5}],
    "couplings": [{"i": "a", "j": "b", "w": 2, "psi": 0.7}, {"i": "b", "j": "a", "w": 2, "psi": -0.7}],
}
RECIPE = Path(__file__).parents[1] / "reconfig" / "small.yaml"


class Inputs:
    """Paths of one valid file of each format, an empty, a binary and a non-trace file, and a folder."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.robot = root / "pair.yaml"
        self.gait = root / "gait.json"
        self.network = root / "net.json"
        self.recipe = root / "recipe.yaml"
        self.empty = root / "empty.jsonl"
        self.binary = root / "binary.yaml"
        self.not_trace = root / "notes.jsonl"
        self.folder = root / "folder"

    def edited(self, name: str, doc: dict[str, Any], fmt: str = "yaml") -> Path:
        """A copy of a document written as ``name``."""
        path = self.root / name
        text = yaml.safe_dump(doc, sort_keys=False) if fmt == "yaml" else json.dumps(doc)
        path.write_text(text, encoding="utf-8")
        return path


def write_inputs(root: Path) -> Inputs:
    """Write the files of :class:`Inputs` under ``root``."""
    files = Inputs(root)
    files.robot.write_text(yaml.safe_dump(ROBOT, sort_keys=False), encoding="utf-8")
    files.gait.write_text(json.dumps(GAIT), encoding="utf-8")
    files.network.write_text(json.dumps(NETWORK), encoding="utf-8")
    files.recipe.write_text(RECIPE.read_text(encoding="utf-8"), encoding="utf-8")
    files.empty.write_bytes(b"")
    files.binary.write_bytes(bytes(range(256)) * 2)
    files.not_trace.write_text("# notes\nthis is not a trace\n", encoding="utf-8")
    files.folder.mkdir()
    return files


def copy_doc(doc: dict[str, Any]) -> dict[str, Any]:
    """A deep copy (tests edit their own)."""
    return copy.deepcopy(doc)
