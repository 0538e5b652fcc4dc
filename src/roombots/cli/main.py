"""Entry point: imports every command module (so they register) and maps user errors to exit 2."""

from __future__ import annotations

import importlib
import sys
from typing import Any

import typer.main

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
    "roombots.cli.physics_cmd",
    "roombots.cli.furniture_cmd",
    "roombots.cli.demo_cmd",
    "roombots.cli.studio_cmd",
)


#: The command modules a top-level command needs (tests/cli/test_startup.py checks that they give
#: it the same sub-commands as all modules do); anything else (``--help``, a typo) loads them all.
MODULES_OF: dict[str, tuple[str, ...]] = {
    "robots": ("robot",), "robot": ("robot",), "metamodule": ("robot",), "cpg": ("cpg",),
    "gait": ("gait", "video", "optimize"), "bench": ("bench", "reconfig", "furniture"),
    "reproduce": ("optimize", "reconfig"), "reconfig": ("reconfig", "physics"), "furniture": ("furniture",),
    "demo": ("demo",), "studio": ("studio",),
}


def _register_commands(argv: list[str] | None = None) -> None:
    """Import the command modules (they register on import): those ``argv`` (the arguments after
    ``roombots``) needs, or all of them. Fewer modules, less for typer to build: a faster start."""
    needed = MODULES_OF.get(argv[0]) if argv else None
    names = COMMAND_MODULES if needed is None else tuple(f"roombots.cli.{m}_cmd" for m in needed)
    for name in names:
        try:
            importlib.import_module(name)
        except ModuleNotFoundError as exc:  # a command group not built yet
            if exc.name != name:
                raise


_BUILT: dict[tuple[str, ...], Any] = {}
"""The click command tree, per set of registered command modules (built once per process: the
in-process tests run the entry point thousands of times)."""


def _command() -> Any:
    key = tuple(sorted(m for m in COMMAND_MODULES if m in sys.modules))
    if key not in _BUILT:
        _BUILT[key] = typer.main.get_command(app)
    return _BUILT[key]


def main() -> None:
    """Run the CLI; a :class:`RoombotsError` becomes one line on stderr and exit code 2.

    Usage errors (unknown option, missing argument, a flag that is not a number) are one line
    too, with click's exit code (2); a group called without a command prints its help.
    """
    from typer import Abort
    from typer._click.exceptions import ClickException, NoArgsIsHelpError

    _register_commands(sys.argv[1:])
    try:
        code = _command()(standalone_mode=False, prog_name="roombots")
    except RoombotsError as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
    except NoArgsIsHelpError as exc:
        exc.show()
        sys.exit(exc.exit_code)
    except ClickException as exc:
        where = f"{exc.ctx.command_path}: " if getattr(exc, "ctx", None) is not None else ""  # type: ignore[attr-defined]
        message = " ".join(exc.format_message().split())
        print(f"error: {where}{message}", file=sys.stderr)
        sys.exit(exc.exit_code)
    except Abort:
        print("error: aborted", file=sys.stderr)
        sys.exit(1)
    sys.exit(code if isinstance(code, int) else 0)


if __name__ == "__main__":
    main()
