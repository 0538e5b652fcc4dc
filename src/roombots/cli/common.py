"""Shared CLI helpers: JSON on stdout, rich output and progress on stderr, gait files for a robot,
and the checks every command makes BEFORE its work (output paths, numeric flags, memory).

Every check raises :class:`~roombots.errors.RoombotsError` with one line naming the flag (the
CLI prints it as ``error: ...`` and exits with code 2). The ranges are documented in
docs/formats.md ("Command-line numbers").
"""

from __future__ import annotations

import json
import math
import os
import sys
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any

import typer

from roombots.errors import GaitError, RoombotsError

if TYPE_CHECKING:
    from rich.console import Console

    from roombots.robot.description import RobotDescription
    from roombots.sim.gait import GaitFile

    err_console: Console
    """Progress bars and human messages go to stderr, so ``--json`` stdout stays one document."""
    out_console: Console
    """Rich output on stdout (tables)."""

_CONSOLES: dict[str, Any] = {}


def __getattr__(name: str) -> Any:
    """``err_console`` and ``out_console``, made on first use: rich loads only where a command
    prints with it (a faster start for the commands that do not)."""
    if name not in ("err_console", "out_console"):
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    if name not in _CONSOLES:
        from rich.console import Console

        _CONSOLES[name] = Console(stderr=name == "err_console")
    return _CONSOLES[name]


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
        __getattr__("err_console").print(f"warning: gait evaluated with MuJoCo {gf.settings.mujoco_version}, "
                          f"this is {mujoco.__version__}")
    return desc, gf


# -- output paths ---------------------------------------------------------------------------

IMAGE_SUFFIXES = (".png",)
"""Images the project writes (rendered with MuJoCo or matplotlib, PNG only)."""


def check_output(path: Path, *, flag: str, suffixes: tuple[str, ...] | None = None) -> Path:
    """Refuse ``path`` as an output unless it has one of ``suffixes`` (case-insensitive; None:
    any) and can be written: not a folder, and its nearest existing parent a folder in which a
    file can be created (tried with a temporary file, removed at once; nothing else is made)."""
    if suffixes is not None and path.suffix.lower() not in suffixes:
        raise RoombotsError(f"{flag} {path}: expected a {' or '.join(suffixes)} file")
    if path.is_dir():
        raise RoombotsError(f"{flag} {path}: is a folder, expected a file")
    if path.exists() and not os.access(path, os.W_OK):
        raise RoombotsError(f"{flag} {path}: not writable")
    _check_writable_folder(path.parent, flag=flag, target=path)
    return path


def check_output_folder(path: Path, *, flag: str) -> Path:
    """Refuse ``path`` as an output folder unless it is one (or can be made) and is writable."""
    if path.exists() and not path.is_dir():
        raise RoombotsError(f"{flag} {path}: not a folder")
    _check_writable_folder(path, flag=flag, target=path)
    return path


def _check_writable_folder(folder: Path, *, flag: str, target: Path) -> None:
    existing = folder if str(folder) else Path(".")
    while not existing.exists():
        if existing.parent == existing:
            break
        existing = existing.parent
    if not existing.is_dir():
        raise RoombotsError(f"{flag} {target}: {existing} is not a folder")
    try:
        fd, probe = tempfile.mkstemp(prefix=".roombots-probe-", dir=existing)
    except OSError as exc:
        raise RoombotsError(f"{flag} {target}: cannot write in {existing} ({exc.strerror})") from None
    os.close(fd)
    os.unlink(probe)


# -- numeric flags --------------------------------------------------------------------------

SEED_LIMIT = 2**63
"""Seeds lie in 0 <= seed < 2**63 (stored as SQLite INTEGERs)."""
MAX_THREADS = 1024
"""Most threads or worker processes a command starts."""
MAX_COUNT = 1_000_000
"""Most items (gaits, frames, iterations, particles, repeats) a count flag may ask for."""


def check_seed(value: int, *, flag: str = "--seed") -> int:
    """A seed: an integer with 0 <= value < 2**63."""
    if not 0 <= value < SEED_LIMIT:
        raise RoombotsError(f"{flag}: expected an integer 0 <= seed < 2**63, got {_short(value)}")
    return value


def check_count(value: int, *, flag: str, minimum: int = 1, maximum: int = MAX_COUNT) -> int:
    """An integer count in ``minimum .. maximum``."""
    if not minimum <= value <= maximum:
        raise RoombotsError(f"{flag}: expected an integer {minimum} .. {maximum}, got {_short(value)}")
    return value


def check_threads(value: int, *, flag: str = "--threads", auto: bool = True) -> int:
    """Threads or processes: >= 1 and at most MAX_THREADS (0, where ``auto``: one per core)."""
    return check_count(value, flag=flag, minimum=0 if auto else 1, maximum=MAX_THREADS)


def check_positive(value: float, *, flag: str, unit: str, maximum: float = math.inf) -> float:
    """A positive, finite number (duration, timestep, rate, gain) at most ``maximum``."""
    if not (math.isfinite(value) and 0 < value <= maximum):
        bound = "" if math.isinf(maximum) else f" and <= {maximum:g}"
        raise RoombotsError(f"{flag}: expected a finite number > 0{bound} {unit}, got {value:g}".rstrip())
    return value


def check_duration(value: float, *, flag: str = "--duration") -> float:
    """Simulated seconds per gait evaluation: positive, finite, and within the evaluation
    settings' limits (at most 1800 s and 10**6 timesteps; settling min(2 s, duration / 2))."""
    from roombots.sim.settings import EvaluationSettings

    check_positive(value, flag=flag, unit="s")
    try:
        EvaluationSettings(duration_s=value, settle_s=min(2.0, value / 2))
    except RoombotsError as exc:
        raise RoombotsError(f"{flag} {value:g}: {exc}") from None
    return value


def check_range(value: float, *, flag: str, low: float, high: float, unit: str) -> float:
    """A finite number in [low, high] (angles, probabilities, friction)."""
    if not (math.isfinite(value) and low <= value <= high):
        raise RoombotsError(f"{flag}: expected a finite number in [{low:g}, {high:g}] {unit}, got {value:g}")
    return value


def check_fault_numbers(*, message_delay: float, fail_at: float | None) -> None:
    """The finite-number checks of the fault options (their ranges: ``reconfig.run.faults``):
    a delay of at most an hour, a failure time within 10**6 s."""
    check_range(message_delay, flag="--message-delay", low=0.0, high=3600.0, unit="s")
    if fail_at is not None:
        check_range(fail_at, flag="--fail-at", low=0.0, high=1e6, unit="s")


def _short(value: int) -> str:
    text = str(value)
    return text if len(text) <= 24 else f"{text[:12]}...({len(text)} digits)"


# -- resources ------------------------------------------------------------------------------

GIB = 2**30


def machine_memory_bytes() -> int:
    """Physical memory of this machine (bytes; 16 GiB where the platform does not say)."""
    try:
        return int(os.sysconf("SC_PHYS_PAGES")) * int(os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):
        return 16 * GIB


def check_memory(needed_bytes: float, *, what: str) -> None:
    """Refuse work that needs more than half this machine's memory, saying how much it needs."""
    limit = machine_memory_bytes() / 2
    if needed_bytes > limit:
        raise RoombotsError(f"{what} would need {needed_bytes / GIB:.3g} GiB of memory "
                            f"(limit: half of this machine's {machine_memory_bytes() / GIB:.0f} GiB)")


# -- progress -------------------------------------------------------------------------------

PLAIN_INTERVAL_S = 5.0
"""Seconds between the plain progress lines written when stderr is not a terminal."""


class ProgressLine:
    """Progress of one long command on stderr: a rich bar with counts and ETA on a terminal, else
    a plain line every :data:`PLAIN_INTERVAL_S` seconds (from a timer thread, so a blocking step
    still reports). Use through :func:`progress`."""

    def __init__(self, description: str, *, total: int | None, unit: str, interval_s: float) -> None:
        import threading
        import time

        self.description, self.total, self.unit = description, total, unit
        self.completed = 0
        self.info = ""
        self._clock = time.monotonic
        self._start = self._clock()
        self._interval_s = interval_s
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._bar: Any = None
        self._task: Any = None
        self._printed = 0

    def update(self, completed: int | None = None, *, total: int | None = None, advance: int = 0,
               info: str | None = None) -> None:
        """Set the count (or advance it), the total and a short note."""
        if total is not None:
            self.total = total
        if completed is not None:
            self.completed = completed
        self.completed += advance
        if info is not None:
            self.info = info
        if self._bar is not None:
            self._bar.update(self._task, completed=self.completed, total=self.total, info=self.info)

    def line(self) -> str:
        """The plain progress line: counts, percentage, elapsed time and ETA."""
        elapsed = self._clock() - self._start
        unit = f" {self.unit}" if self.unit else ""
        if self.total:
            share = self.completed / self.total
            eta = f", ETA {elapsed * (1 - share) / share:.0f} s" if share > 0 else ""
            counts = f"{self.completed}/{self.total}{unit} ({100 * share:.0f}%), "
        else:
            counts, eta = (f"{self.completed}{unit}, " if self.completed else ""), ""
        info = f"{self.info}, " if self.info else ""
        return f"{self.description}: {counts}{info}{elapsed:.0f} s elapsed{eta}"

    def _tick(self) -> None:
        while not self._stop.wait(self._interval_s):
            print(self.line(), file=sys.stderr, flush=True)
            self._printed += 1

    def __enter__(self) -> ProgressLine:
        import threading

        err_console = __getattr__("err_console")
        if err_console.is_terminal:
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            self._bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                                 TextColumn("{task.fields[info]}"), TimeElapsedColumn(), TimeRemainingColumn(),
                                 console=err_console, transient=True)
            self._bar.__enter__()
            self._task = self._bar.add_task(self.description, total=self.total, info=self.info)
        else:
            self._thread = threading.Thread(target=self._tick, daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.__exit__(None, None, None)
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
            if self._printed and exc[0] is None:
                print(self.line(), file=sys.stderr, flush=True)


def progress(description: str, *, total: int | None = None, unit: str = "",
             interval_s: float = PLAIN_INTERVAL_S) -> ProgressLine:
    """Progress of a long command on stderr (``with progress("gaits", total=n) as p: p.update(k)``)."""
    return ProgressLine(description, total=total, unit=unit, interval_s=interval_s)


# -- short evaluation windows ---------------------------------------------------------------

STEADY_PERIODS = 2.0
"""CPG periods a fitness window (after the settle time) needs before a gait counts as steady."""


def short_window(settings: Any) -> bool:
    """True when the fitness window ``duration_s - settle_s`` is shorter than two CPG periods
    (``2 / nu_hz``): the distance then measures the start of a gait, not its steady speed."""
    window = settings.duration_s - settings.settle_s
    return bool(window < STEADY_PERIODS / settings.nu_hz)


def flag_short_window(doc: dict[str, Any], settings: Any) -> dict[str, Any]:
    """Add ``short_window`` (bool) to ``doc``; when True, also one ``warning:`` line on stderr."""
    doc["short_window"] = short_window(settings)
    if doc["short_window"]:
        window = settings.duration_s - settings.settle_s
        print(f"warning: short window: fitness measured over {window:g} s after {settings.settle_s:g} s of "
              f"settling, under two CPG periods ({STEADY_PERIODS / settings.nu_hz:.2f} s at "
              f"{settings.nu_hz:g} Hz); the speed is not a steady gait's (not comparable with the paper's)",
              file=sys.stderr)
    return doc
