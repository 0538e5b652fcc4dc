"""The paper wing checks every option before any work: one-line user errors, named after the option."""

from __future__ import annotations

from pathlib import Path

import pytest

from roombots.errors import RoombotsError
from roombots.paper.bench_reconfig import parse_counts
from roombots.paper.figure9 import figure9_curves
from roombots.paper.figure10 import Fig10Options
from roombots.paper.reconfig_run import ReconfigRunOptions, parse_kind, parse_steps, parse_strategy
from roombots.paper.table1 import INITIAL_SHIFTS, initial_shift
from roombots.reconfig.agent.forcefield import Strategy
from roombots.robot.metamodule import MetamoduleType, all_configurations
from roombots.viz.reconfig_animation import check_animation


def test_lattice_steps_parse_every_configuration_and_nothing_else() -> None:
    for config in list(all_configurations())[::97]:
        assert parse_steps(",".join(map(str, config.steps)), "--from") == config
    for text in ("0,0,0,0,4,0", "2,0,0,0,0,0", "0,0,0,0,0", "0,0,0,0,0,0,0", "a,b,c,d,e,f", ""):
        with pytest.raises(RoombotsError, match="^--to: ") as exc:
            parse_steps(text, "--to")
        assert "\n" not in str(exc.value)


def test_type_and_strategy_names() -> None:
    assert parse_kind("srz") is MetamoduleType.SRZ and parse_strategy("Slope") is Strategy.SLOPE
    with pytest.raises(RoombotsError, match="^--type: "):
        parse_kind("XYZ")
    with pytest.raises(RoombotsError, match="^--strategy: .*zigzag"):
        parse_strategy("zigzag")


def test_initial_conditions_are_table1s() -> None:
    assert [initial_shift(i) for i in range(1, 4)] == list(INITIAL_SHIFTS)
    for bad in (0, 4, -1):
        with pytest.raises(RoombotsError, match="^--initial: expected 1..3"):
            initial_shift(bad)
    with pytest.raises(RoombotsError, match="^--initial"):
        ReconfigRunOptions(recipe="cube", kind=MetamoduleType.SRZ, strategy=Strategy.SLOPE, initial=5)
    with pytest.raises(RoombotsError, match="^--metamodules"):
        ReconfigRunOptions(recipe="cube", kind=MetamoduleType.SRZ, strategy=Strategy.SLOPE, metamodules=0)


def test_bench_sizes() -> None:
    assert parse_counts("4, 16,64,") == [4, 16, 64]
    for bad in ("4,x", "0,4", ""):
        with pytest.raises(RoombotsError, match="^--sizes: "):
            parse_counts(bad)


def test_figure_inputs() -> None:
    with pytest.raises(RoombotsError, match="^--iterations: "):
        figure9_curves(1)
    curves = figure9_curves(2)
    assert len(curves["P_e"]) == len(curves["P_l"]) == len(curves["P_g"]) == 2
    with pytest.raises(RoombotsError, match="^--robots: "):
        Fig10Options(robots=())
    with pytest.raises(RoombotsError, match="^--modes: "):
        Fig10Options(modes=())


def test_animation_inputs(tmp_path: Path) -> None:
    trace = tmp_path / "t.jsonl"
    with pytest.raises(RoombotsError, match="no such file"):
        check_animation(trace, tmp_path / "a.gif", fps=12, frames=10)
    trace.write_text("")
    with pytest.raises(RoombotsError, match="^--out .*expected a .mp4 or .gif"):
        check_animation(trace, tmp_path / "a.png", fps=12, frames=10)
    with pytest.raises(RoombotsError, match="--fps/--frames"):
        check_animation(trace, tmp_path / "a.GIF", fps=12, frames=0)
    check_animation(trace, tmp_path / "a.MP4", fps=1, frames=1)
