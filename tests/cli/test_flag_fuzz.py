"""Fuzz of every command's numeric flags, in-process through the CLI entry point.

Each case draws a command and values for some of its numeric flags (huge, negative, zero, NaN,
infinite, fractional, not a number at all) and runs it with its expensive work replaced by a
stub: the case ends in exit 0 (the inputs passed every check and reached the work) or exit 2
with one stderr line, never a traceback. And nothing absurd gets through: a case that reached
the work drew only finite numbers below 2**63 in magnitude. A few hundred cases in the default
run (seconds), thousands under ``-m slow``; ``--hypothesis-show-statistics`` prints the counts.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from unittest.mock import patch

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from ._files import Inputs, ReachedWork, assert_contract, run_cli, write_inputs


@dataclass(frozen=True)
class Command:
    """A command line (``{gait}``-style placeholders name files of :class:`Inputs`), its numeric
    flags and the functions its work starts with (replaced by a stub)."""

    args: tuple[str, ...]
    flags: tuple[str, ...]
    stubs: tuple[str, ...]


COMMANDS: dict[str, Command] = {
    "robot render": Command(("robot", "render", "PER", "-o", "{root}/x.png"),
                            ("--width", "--height", "--azimuth", "--elevation", "--angle A/M0="),
                            ("roombots.physics.model.RobotModel.build",)),
    "cpg run": Command(("cpg", "run", "{network}", "-o", "{root}/o.csv"), ("--duration", "--dt"),
                       ("roombots.cpg.integrate.simulate",)),
    "cpg figure7": Command(("cpg", "figure7", "-o", "{root}/f.png"), ("--seed",),
                           ("roombots.paper.figure7.reproduce_figure7",)),
    "gait eval": Command(("gait", "eval", "PER", "--gait", "{gait}"), ("--threads",),
                         ("roombots.sim.engine.GaitEngine.build",)),
    "gait random": Command(("gait", "random", "PER"), ("-n", "--seed", "--threads", "--duration"),
                           ("roombots.sim.random_gaits.random_gaits",)),
    "gait video": Command(("gait", "video", "PER", "--gait", "{gait}", "-o", "{root}/v.mp4"),
                          ("--fps", "--width", "--height"), ("roombots.sim.engine.GaitEngine.build",)),
    "gait optimize": Command(("gait", "optimize", "PER", "--mode", "hybrid", "--db", "{root}/o.db"),
                             ("--seed", "--particles", "--iterations", "--duration", "--threads"),
                             ("roombots.optimize.runs.store.ExperimentStore.open",)),
    "reproduce fig9": Command(("reproduce", "fig9", "-o", "{root}/f9.png"), ("--iterations",),
                              ("roombots.paper.figure9.reproduce_figure9",)),
    "reproduce fig10": Command(("reproduce", "fig10", "--db", "{root}/f.db", "-o", "{root}/f10.png"),
                               ("--runs", "--particles", "--iterations", "--duration", "--seed", "--threads"),
                               ("roombots.paper.figure10.reproduce_figure10",)),
    "bench eval": Command(("bench", "eval", "PER"), ("--gaits", "--repeats", "--duration", "--threads"),
                          ("roombots.paper.bench_eval.measure_eval",)),
    "reconfig run": Command(("reconfig", "run", "--recipe", "cube", "--type", "SRZ"),
                            ("--seed", "--metamodules", "--initial", "--message-loss", "--message-delay",
                             "--drift", "--fail-metamodule", "--fail-at"),
                            ("roombots.paper.reconfig_run.run_reconfiguration",)),
    "reconfig animate": Command(("reconfig", "animate", "{trace}", "-o", "{root}/a.gif"), ("--fps", "--frames"),
                                ("roombots.viz.reconfig_animation.animate",)),
    "reconfig clouds build": Command(("reconfig", "clouds", "build"), ("--workers",),
                                     ("roombots.reconfig.grid.cloud_cache.CloudTable",)),
    "reproduce table1": Command(("reproduce", "table1"), ("--workers", "--message-loss", "--message-delay",
                                                          "--drift"),
                                ("roombots.paper.table1.reproduce_table1",)),
    "furniture build": Command(("furniture", "build", "chair", "--type", "SRZ"), ("--seed", "--metamodules",
                                                                                   "--budget"),
                               ("roombots.furniture.library.load_goal",)),
    "studio": Command(("studio",), ("--port", "--workers"), ("roombots.studio.server.serve",)),
    "reproduce fig11": Command(("reproduce", "fig11", "-o", "{root}/f11.png"), ("--frames",),
                               ("roombots.paper.snapshots.reproduce_snapshots",)),
    "reconfig sweep": Command(("reconfig", "sweep", "--no-check"), ("--metamodules", "--workers", "--message-loss",
                                                                  "--message-delay", "--drift", "--fail-at"),
                              ("roombots.paper.reconfig_sweep.run_sweep",)),
}

SPECIAL = ("0", "1", "2", "-1", "-2", "3", "0.5", "-0.5", "1e-12", "1e7", "1e300", "-1e300", "nan", "inf",
           "-inf", "9223372036854775807", "9223372036854775808", "-9223372036854775809",
           "99999999999999999999999999", "abc", "", "1,5", "0x10")
VALUES = st.one_of(st.sampled_from(SPECIAL), st.integers(-10**6, 10**6).map(str),
                   st.floats(allow_nan=True, allow_infinity=True).map(repr), st.integers(-(10**30), 10**30).map(str))

FAST = settings(max_examples=300, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
SLOW = settings(FAST, max_examples=4000)


def _stop(*_: object, **__: object) -> None:
    raise ReachedWork


@contextmanager
def stubbed(targets: tuple[str, ...]) -> Iterator[None]:
    with ExitStack() as stack:
        for target in targets:
            stack.enter_context(patch(target, _stop))
        yield


def _number(text: str) -> int | float | None:
    """The number a flag's text spells (ints exact), None for text that is not one."""
    try:
        return int(text) if text.strip().lstrip("+-").isdigit() else float(text)
    except ValueError:
        return None


def _sane(x: int | float | None) -> bool:
    return x is not None and (abs(x) < 2**63 if isinstance(x, int) else math.isfinite(x) and abs(x) < 2.0**63)


def _argv(files: Inputs, command: Command, values: dict[str, str]) -> list[str]:
    places = {"root": files.root, "gait": files.gait, "network": files.network, "trace": files.root / "t.jsonl"}
    args = [a.format(**places) for a in command.args]
    for flag, value in values.items():
        if flag.endswith("="):  # a JOINT=VALUE option
            option, _, joint = flag.partition(" ")
            args += [option, f"{joint}{value}"]
        else:
            args += [flag, value]
    return args


def cases() -> st.SearchStrategy[tuple[str, dict[str, str]]]:
    def flags(name: str) -> st.SearchStrategy[tuple[str, dict[str, str]]]:
        chosen = st.lists(st.sampled_from(COMMANDS[name].flags), min_size=1, unique=True)
        return chosen.flatmap(lambda fs: st.fixed_dictionaries({f: VALUES for f in fs})).map(lambda v: (name, v))

    return st.sampled_from(sorted(COMMANDS)).flatmap(flags)


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> Inputs:
    f = write_inputs(tmp_path_factory.mktemp("flags"))
    (f.root / "t.jsonl").write_text('{"t": 0, "id": null, "event": "run_start"}\n', encoding="utf-8")
    return f


def check_case(files: Inputs, name: str, values: dict[str, str]) -> None:
    command = COMMANDS[name]
    with stubbed(command.stubs):
        outcome = run_cli(*_argv(files, command, values))
    assert_contract(outcome, warnings=True)
    if outcome.code == 0:
        numbers = [_number(v) for v in values.values()]
        assert all(_sane(x) for x in numbers), (name, values)
    event(f"{name}: {'reached the work' if outcome.code == 0 else 'exit 2'}")
    event("all: " + ("reached the work" if outcome.code == 0 else "exit 2"))


@FAST
@given(case=cases())
def test_numeric_flags_fuzz(files: Inputs, case: tuple[str, dict[str, str]]) -> None:
    check_case(files, *case)


@pytest.mark.slow
@SLOW
@given(case=cases())
def test_numeric_flags_fuzz_long(files: Inputs, case: tuple[str, dict[str, str]]) -> None:
    check_case(files, *case)


VALID: dict[str, dict[str, str]] = {
    "robot render": {"--width": "64", "--angle A/M0=": "45"}, "cpg run": {"--duration": "1", "--dt": "0.1"},
    "cpg figure7": {"--seed": "3"}, "gait eval": {"--threads": "1"},
    "gait random": {"-n": "4", "--seed": "1", "--duration": "0.5"}, "gait video": {"--fps": "10"},
    "gait optimize": {"--seed": "9223372036854775807", "--particles": "2"}, "reproduce fig9": {"--iterations": "5"},
    "reproduce fig10": {"--runs": "1"}, "bench eval": {"--gaits": "2"}, "reconfig run": {"--seed": "4"},
    "reconfig animate": {"--fps": "5"}, "reconfig clouds build": {"--workers": "1"},
    "reproduce table1": {"--workers": "1"}, "furniture build": {"--seed": "2"}, "studio": {"--port": "0"},
    "reproduce fig11": {"--frames": "3"}, "reconfig sweep": {"--workers": "1"},
}


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_valid_numbers_reach_the_work(files: Inputs, name: str) -> None:
    """The stubs are reached with good numbers (else every fuzz case would be a refusal)."""
    with stubbed(COMMANDS[name].stubs):
        outcome = run_cli(*_argv(files, COMMANDS[name], VALID[name]))
    assert outcome.code == 0, outcome


def test_every_command_with_numbers_is_fuzzed() -> None:
    assert sorted(VALID) == sorted(COMMANDS)


