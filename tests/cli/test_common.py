"""The shared CLI helpers: output-path checks, number checks, progress lines, short windows, the
fast ``robots`` listing and the lazy registration of command modules."""

from __future__ import annotations

import io
import json
import subprocess
import sys
import time
from contextlib import redirect_stderr
from pathlib import Path
from types import SimpleNamespace

import pytest

from roombots.cli import common
from roombots.cli.common import (
    check_count,
    check_output,
    check_output_folder,
    check_seed,
    progress,
    short_window,
)
from roombots.errors import RoombotsError

from ._files import GAIT, error_line, run_cli


def test_output_checks(tmp_path: Path) -> None:
    assert check_output(tmp_path / "new" / "deeper" / "x.png", flag="-o", suffixes=(".png",))
    assert not (tmp_path / "new").exists()  # checked, not made
    for path, suffixes, words in ((Path("/proc/x.png"), (".png",), "cannot write in /proc"),
                                  (tmp_path / "x.txt", (".png",), "expected a .png file"),
                                  (tmp_path, None, "is a folder"),
                                  (tmp_path / "file.txt" / "x.png", (".png",), "is not a folder")):
        (tmp_path / "file.txt").write_text("x")
        with pytest.raises(RoombotsError, match=words):
            check_output(path, flag="-o", suffixes=suffixes)
    with pytest.raises(RoombotsError, match="not a folder"):
        check_output_folder(tmp_path / "file.txt", flag="--out")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt"]  # the probes are gone


def test_number_checks() -> None:
    assert check_seed(0) == 0 and check_seed(2**63 - 1) == 2**63 - 1
    for bad in (-1, 2**63, 10**400):
        with pytest.raises(RoombotsError, match="--seed"):
            check_seed(bad)
    with pytest.raises(RoombotsError, match=r"\.\.\.\(401 digits\)"):
        check_count(10**400, flag="-n")
    for value in (float("nan"), float("inf"), 0.0, -1.0):
        with pytest.raises(RoombotsError, match="--dt"):
            common.check_positive(value, flag="--dt", unit="s")


def test_memory_check_names_the_figure() -> None:
    with pytest.raises(RoombotsError, match=r"would need 745 GiB"):
        common.check_memory(1e11 * 8, what="x")
    common.check_memory(1e6, what="x")


def test_plain_progress_lines_when_not_a_terminal() -> None:
    err = io.StringIO()
    with redirect_stderr(err), progress("job", total=4, unit="items", interval_s=0.05) as bar:
        bar.update(1)
        time.sleep(0.3)
        bar.update(advance=1, info="half")
        time.sleep(0.3)
    lines = err.getvalue().splitlines()
    assert len(lines) >= 4 and all(line.startswith("job: ") for line in lines)
    assert "1/4 items (25%)" in lines[0] and "ETA" in lines[0]
    assert "2/4 items (50%), half" in lines[-1]


def test_quiet_when_short() -> None:
    err = io.StringIO()
    with redirect_stderr(err), progress("job", total=2) as bar:
        bar.update(2)
    assert err.getvalue() == ""


def test_short_window_is_two_cpg_periods() -> None:
    def s(duration: float, settle: float, nu: float = 0.26) -> SimpleNamespace:
        return SimpleNamespace(duration_s=duration, settle_s=settle, nu_hz=nu)

    assert not short_window(s(12.0, 2.0))  # the paper's budget: 10 s >= 2 / 0.26 = 7.69 s
    assert short_window(s(1.0, 0.5)) and short_window(s(9.0, 2.0))
    assert not short_window(s(2.0, 0.0, nu=1.0))  # exactly two periods


def test_gait_eval_flags_a_short_window(tmp_path: Path) -> None:
    gait = tmp_path / "g.json"  # 0.1 s with 0.02 s of settling: far under two periods
    gait.write_text(json.dumps(GAIT), encoding="utf-8")
    out = run_cli("gait", "eval", "PER", "--gait", gait, "--json", "--threads", "1")
    assert out.code == 0, out
    assert json.loads(out.stdout)["short_window"] is True
    assert [line for line in out.stderr.splitlines() if line.startswith("warning: short window")]


def test_fig10_of_one_second_is_flagged(tmp_path: Path) -> None:
    out = run_cli("reproduce", "fig10", "--db", tmp_path / "f.db", "-o", tmp_path / "f.png", "--robots", "PER",
                  "--modes", "hybrid", "--runs", "1", "--particles", "2", "--iterations", "1", "--duration", "1",
                  "--threads", "1", "--json")
    assert out.code == 0, out
    assert json.loads(out.stdout)["short_window"] is True
    assert "under two CPG periods (7.69 s at 0.26 Hz)" in out.stderr


def test_robots_listing_agrees_with_the_loader() -> None:
    from roombots.cli.robot_cmd import BUILTINS, builtin_listing
    from roombots.robot.loader import BUILTIN_ROBOTS, load_robot

    assert BUILTINS == BUILTIN_ROBOTS
    for row in builtin_listing():
        d = load_robot(str(row["name"]))
        assert row == {"name": d.name if d.name == row["name"] else row["name"], "modules": len(d.modules),
                       "actuated": len(d.actuated), "description": d.description}


def _tree(argv: list[str]) -> dict[str, list[str]]:
    code = ("import json, sys, typer.main, roombots.cli.main as m; m._register_commands(sys.argv[1:]); "
            "g = typer.main.get_command(m.app); "
            "print(json.dumps({n: sorted(getattr(c, 'commands', {})) for n, c in g.commands.items()}))")
    done = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True, check=True)
    tree: dict[str, list[str]] = json.loads(done.stdout)
    return tree


def test_lazy_registration_gives_each_command_its_whole_group() -> None:
    from roombots.cli.main import MODULES_OF

    full = _tree([])
    assert set(MODULES_OF) == set(full)  # every top-level command has its modules named
    for name in MODULES_OF:
        assert _tree([name])[name] == full[name], name


def test_usage_errors_are_one_line() -> None:
    line = error_line(run_cli("gait", "random", "PER", "-n", "abc", "--seed", "1"))
    assert line.startswith("roombots gait random: ") and "'-n'" in line
    assert "No such option" in error_line(run_cli("robots", "--bogus"))


def test_gait_random_batches_do_not_change_results() -> None:
    """The progress batches of ``gait random``: one batch, or one gait per batch, same results."""
    from unittest.mock import patch

    args = ("gait", "random", "PER", "-n", "5", "--seed", "3", "--duration", "0.2", "--threads", "1", "--json")
    with patch("roombots.cli.gait_cmd.RANDOM_BATCHES", 1):
        whole = run_cli(*args)
    with patch("roombots.cli.gait_cmd.RANDOM_BATCHES", 10**6):
        single = run_cli(*args)
    assert whole.code == single.code == 0, (whole, single)
    assert json.loads(whole.stdout)["fitness"] == json.loads(single.stdout)["fitness"]
