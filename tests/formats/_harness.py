"""Run the ``roombots`` command in-process through its entry point and check the CLI contract."""

from __future__ import annotations

import io
import sys
from collections.abc import Iterator
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from dataclasses import dataclass
from unittest.mock import patch

from roombots.cli.main import main


@dataclass(frozen=True)
class Outcome:
    """Exit code and captured output of one command."""

    code: int
    stdout: str
    stderr: str


class ReachedWork(Exception):  # noqa: N818 (a signal, not an error)
    """Raised by a stub in place of the expensive work: the inputs passed every check before it."""


def run_cli(*args: object) -> Outcome:
    """``roombots ARGS`` through ``roombots.cli.main.main``; any exception but SystemExit propagates
    (a traceback is a failed test)."""
    out, err = io.StringIO(), io.StringIO()
    with patch.object(sys, "argv", ["roombots", *map(str, args)]), redirect_stdout(out), redirect_stderr(err):
        try:
            main()
            code = 0
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        except ReachedWork:
            code = 0
    return Outcome(code, out.getvalue(), err.getvalue())


def error_line(outcome: Outcome) -> str:
    """The one stderr line of a refused command (asserts exit 2, one line, no traceback)."""
    lines = [line for line in outcome.stderr.splitlines() if line.strip()]
    assert outcome.code == 2, outcome
    assert len(lines) == 1 and lines[0].startswith("error: "), outcome.stderr
    return lines[0][len("error: "):]


def assert_contract(outcome: Outcome, *, warnings: bool = False) -> None:
    """Success, or exit 2 with exactly one stderr line (``warning:`` lines ignored if ``warnings``)."""
    assert "Traceback" not in outcome.stderr
    assert outcome.code in (0, 2), outcome
    if outcome.code == 2:
        lines = [line for line in outcome.stderr.splitlines()
                 if line.strip() and not (warnings and line.startswith("warning: "))]
        assert len(lines) == 1 and lines[0].startswith("error: "), outcome.stderr


@contextmanager
def no_reconfiguration() -> Iterator[None]:
    """``reconfig run`` stops where the simulation would start (after every input check)."""

    def stop(*_: object, **__: object) -> None:
        raise ReachedWork

    with patch("roombots.reconfig.run.simulation.run", stop):
        yield
