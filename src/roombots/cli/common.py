"""Shared CLI helpers: JSON on stdout, rich output and progress on stderr, gait files for a robot."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import typer
from rich.console import Console

from roombots.errors import GaitError

if TYPE_CHECKING:
    from roombots.robot.description import RobotDescription
    from roombots.sim.gait import GaitFile

err_console = Console(stderr=True)
"""Progress bars and human messages go to stderr, so ``--json`` stdout stays one document."""
out_console = Console()


def emit_json(document: Any) -> None:
    """Write exactly one JSON document to stdout."""
    sys.stdout.write(json.dumps(document, indent=2, sort_keys=False) + "\n")
    sys.stdout.flush()


def emit(document: Any, text: str, *, as_json: bool) -> None:
    """The tail of a command: with ``--json`` the document alone on stdout, else one line of text."""
    if as_json:
        emit_json(document)
    else:
        typer.echo(text)


def gait_for_robot(robot: str, gait: Path) -> tuple[RobotDescription, GaitFile]:
    """The robot (built-in name or file) and a gait file written for it; a gait for another robot is
    a user error, a gait evaluated under another MuJoCo version a warning on stderr."""
    import mujoco

    from roombots.robot.loader import load_robot
    from roombots.sim.controller import GaitController
    from roombots.sim.gait import load_gait

    desc = load_robot(robot)
    gf = load_gait(gait)
    if gf.gait.robot != desc.name:
        raise GaitError(f"{gait}: robot: the gait is for {gf.gait.robot!r}, not {desc.name!r}")
    GaitController.build(desc, gf.settings).check(gf.gait, source=str(gait))  # refuse before any warning
    if gf.settings.mujoco_version != mujoco.__version__:
        err_console.print(f"warning: gait evaluated with MuJoCo {gf.settings.mujoco_version}, "
                          f"this is {mujoco.__version__}")
    return desc, gf
