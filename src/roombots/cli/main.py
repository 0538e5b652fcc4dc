"""Entry point: imports every command module (so they register) and maps user errors to exit 2."""

from __future__ import annotations

import importlib
import sys

from roombots.cli.apps import app
from roombots.errors import RoombotsError

# Command modules register their commands on the apps of ``roombots.cli.apps``.
COMMAND_MODULES = (
    "roombots.cli.robot_cmd",
    "roombots.cli.cpg_cmd",
    "roombots.cli.gait_cmd",
    "roombots.cli.video_cmd",
    "roombots.cli.bench_cmd",
    "roombots.cli.optimize_cmd",
    "roombots.cli.reconfig_cmd",
    "roombots.cli.furniture_cmd",
    "roombots.cli.demo_cmd",
    "roombots.cli.studio_cmd",
)


def _register_commands() -> None:
    for name in COMMAND_MODULES:
        try:
            importlib.import_module(name)
        except ModuleNotFoundError as exc:  # a command group not built yet
            if exc.name != name:
                raise


def main() -> None:
    """Run the CLI; a :class:`RoombotsError` becomes one line on stderr and exit code 2.

    Usage errors (unknown option, missing argument) are reported by click, also with code 2.
    """
    _register_commands()
    try:
        app()
    except RoombotsError as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
