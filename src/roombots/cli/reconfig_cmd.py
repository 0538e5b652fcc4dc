"""CLI of the distributed reconfiguration: ``reconfig run|clouds|animate``, ``reproduce table1|fig6``,
``bench reconfig``."""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console

from roombots.cli.apps import bench_app, reconfig_app, reproduce_app
from roombots.errors import RoombotsError

clouds_app = typer.Typer(help="Collision-cloud look-up table (built once, cached on disk).",
                         no_args_is_help=True)
reconfig_app.add_typer(clouds_app, name="clouds")

err = Console(stderr=True)

CacheDir = Annotated[Path | None, typer.Option("--cache-dir", help="Cloud cache folder "
                                               "(default $ROOMBOTS_CACHE_DIR or ~/.cache/roombots).")]


def _kind(name: str) -> Any:
    from roombots.robot.metamodule import MetamoduleType

    try:
        return MetamoduleType.parse(name)
    except ValueError as exc:
        raise RoombotsError(f"--type: {exc}") from None


def _tables(cache_dir: Path | None) -> Any:
    from roombots.reconfig.grid.cloud_cache import CloudTable
    from roombots.reconfig.planning.planner import Tables

    return Tables(CloudTable(cache_dir=cache_dir))


def _save(tables: Any) -> None:
    if tables.clouds.dirty:
        try:
            tables.clouds.save()
        except OSError as exc:  # a read-only cache is not an error of the run
            err.print(f"[yellow]cloud cache not saved: {exc}[/yellow]")


@reconfig_app.command("run")
def run_cmd(
    recipe: Annotated[str, typer.Option(help="Shipped recipe name (cube, chair-8) or a YAML file.")],
    kind: Annotated[str, typer.Option("--type", help="Metamodule type: PAR, SRS, PER, SRZ.")],
    strategy: Annotated[str, typer.Option(help="Force-field strategy: greedy, slope, step.")] = "greedy",
    seed: Annotated[int, typer.Option(help="Random seed (clocks, jitter).")] = 0,
    metamodules: Annotated[int | None, typer.Option(help="Number of metamodules.")] = None,
    initial: Annotated[int, typer.Option(help="Initial condition 1..3 (start shift of Table 1).")] = 1,
    trace: Annotated[Path | None, typer.Option(help="Write the JSON-lines trace here.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    check: Annotated[bool, typer.Option(help="Check that every seed is reachable first.")] = True,
    cache_dir: CacheDir = None,
) -> None:
    """Run one reconfiguration; exit 0 whatever the outcome, 2 on bad input."""
    from roombots.paper.table1 import INITIAL_SHIFTS
    from roombots.reconfig.agent.forcefield import Strategy
    from roombots.reconfig.planning.recipe import load_recipe
    from roombots.reconfig.planning.recipe_check import validate
    from roombots.reconfig.run.simulation import RunConfig, run
    from roombots.reconfig.run.trace import TraceWriter

    t = _kind(kind)
    try:
        strat = Strategy(strategy.lower())
    except ValueError:
        raise RoombotsError(f"--strategy: unknown strategy {strategy!r} (greedy, slope, step)") from None
    if not 1 <= initial <= len(INITIAL_SHIFTS):
        raise RoombotsError(f"--initial: expected 1..{len(INITIAL_SHIFTS)}, got {initial}")
    if metamodules is not None and metamodules < 1:
        raise RoombotsError(f"--metamodules: expected a positive number, got {metamodules}")
    r = load_recipe(recipe)
    tables = _tables(cache_dir)
    validate(r, t, tables if check else None)
    writer = TraceWriter(trace) if trace else None
    result = run(RunConfig(recipe=r, kind=t, strategy=strat, seed=seed, metamodules=metamodules,
                           shift=INITIAL_SHIFTS[initial - 1]), tables, writer)
    _save(tables)
    doc = {"recipe": r.name, "type": t.name, "strategy": strat.value, "seed": seed, **result.to_json()}
    if as_json:
        print(json.dumps(doc))
        return
    outcome = "assembled" if result.success else f"dead-lock ({result.reason})"
    print(f"{r.name} {t.name} {strat.value} seed {seed}: {outcome}; {result.moves} moves "
          f"({result.average_moves:.1f} per metamodule), {result.collisions} collisions, "
          f"{result.sim_time_s:.0f} s simulated")


@clouds_app.command("build")
def clouds_build(
    kinds: Annotated[list[str] | None, typer.Option("--type", help="Types (default all).")] = None,
    workers: Annotated[int, typer.Option(help="Processes.")] = max(1, min(2, os.cpu_count() or 1)),
    cache_dir: CacheDir = None,
) -> None:
    """Compute every local sweep of the chosen types and write the cache file."""
    from rich.progress import Progress

    from roombots.reconfig.grid.cloud_cache import CloudTable, build
    from roombots.robot.metamodule import MetamoduleType

    types = [_kind(k) for k in kinds] if kinds else list(MetamoduleType)
    table = CloudTable(cache_dir=cache_dir)
    with Progress(console=err) as bar:
        task = bar.add_task("sweeping clouds", total=None)
        n = build(table, types, workers=workers,
                  progress=lambda done, total: bar.update(task, completed=done, total=total))
    path = table.save()
    err.print(f"{n} local sweeps computed, {len(table)} in {path}")


@clouds_app.command("show")
def clouds_show(
    kind: Annotated[str | None, typer.Option("--type", help="Type of the transition to show.")] = None,
    start: Annotated[str | None, typer.Option("--from", help="Start steps a0,a1,a2,b0,b1,b2.")] = None,
    end: Annotated[str | None, typer.Option("--to", help="End steps a0,a1,a2,b0,b1,b2.")] = None,
    order: Annotated[str | None, typer.Option(help="Joint order, e.g. 0,2,5 (default: first free "
                                                   "order above the floor).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    cache_dir: CacheDir = None,
) -> None:
    """Show the cache (file, version, hash, entries) or one transition's cloud."""
    from roombots.reconfig.grid.cloud_cache import FORMAT_VERSION, CloudTable

    table = CloudTable(cache_dir=cache_dir)
    doc: dict[str, Any] = {"file": str(table.path), "exists": table.path.exists(),
                           "format_version": FORMAT_VERSION, "geometry_hash": table.hash,
                           "entries": len(table), "complete_per_type": 1295}
    if kind or start or end:
        if not (kind and start and end):
            raise RoombotsError("clouds show: --type, --from and --to go together")
        doc["transition"] = _transition(table, _kind(kind), start, end, order)
        _save_quietly(table)
    if as_json:
        print(json.dumps(doc))
        return
    for key, value in doc.items():
        print(f"{key}: {value}")


def _steps(text: str, option: str) -> Any:
    from roombots.robot.metamodule import LatticeConfiguration

    try:
        steps = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise RoombotsError(f"{option}: expected six integers a0,a1,a2,b0,b1,b2, got {text!r}") from None
    ok = len(steps) == 6 and all(steps[j] in ((-1, 0, 1) if j % 3 != 1 else (0, 1, 2, 3))
                                 for j in range(len(steps)))
    if not ok:
        raise RoombotsError(f"{option}: outer joints take -1, 0, 1 and center joints 0..3, got {text!r}")
    return LatticeConfiguration(steps)  # type: ignore[arg-type]


def _transition(table: Any, kind: Any, start: str, end: str, order: str | None) -> dict[str, Any]:
    from roombots.reconfig.grid.motion import moving_joints
    from roombots.reconfig.grid.orders import find_order

    a, b = _steps(start, "--from"), _steps(end, "--to")
    if order:
        chosen = tuple(int(v) for v in order.split(","))
        if sorted(chosen) != sorted(moving_joints(a, b)):
            raise RoombotsError(f"--order: must list the joints that turn: {list(moving_joints(a, b))}")
    else:
        found = find_order(table, kind, a, b, lambda sub: any(c[0] < 0 for c in sub.cells))
        chosen = found[0] if found else tuple(moving_joints(a, b))
    cloud = table.transition(kind, a, b, chosen)
    return {"type": kind.name, "from": list(a.steps), "to": list(b.steps), "order": list(chosen),
            "self_collision": cloud.self_collision, "cells": sorted(list(c) for c in cloud.cells)}


def _save_quietly(table: Any) -> None:
    if table.dirty:
        with contextlib.suppress(OSError):
            table.save()


@reconfig_app.command("animate")
def animate_cmd(
    trace: Annotated[Path, typer.Argument(help="Trace written by `reconfig run --trace`.")],
    out: Annotated[Path, typer.Option("-o", "--out", help="Output .mp4 or .gif.")] = Path("run.mp4"),
    fps: Annotated[int, typer.Option(help="Frames per second.")] = 12,
    frames: Annotated[int, typer.Option(help="Number of frames.")] = 120,
) -> None:
    """Render a 3D animation of a run from its trace."""
    from roombots.viz.reconfig_animation import animate

    if not trace.exists():
        raise RoombotsError(f"trace {trace}: file: no such file")
    if out.suffix.lower() not in (".mp4", ".gif"):
        raise RoombotsError(f"--out {out}: expected a .mp4 or .gif file")
    path = animate(trace, out, fps=fps, frames=frames)
    err.print(f"wrote {path}")


@reproduce_app.command("table1")
def table1_cmd(
    out: Annotated[Path | None, typer.Option("-o", "--out", help="Write the Markdown table here.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    workers: Annotated[int, typer.Option(help="Processes.")] = max(1, min(2, os.cpu_count() or 1)),
    cache_dir: CacheDir = None,
) -> None:
    """Run the 36 cube experiments of Table 1 and print them beside the paper's."""
    from rich.progress import Progress

    from roombots.paper.table1 import run_table1, table1_markdown, totals
    from roombots.reconfig.grid.cloud_cache import CloudTable, build
    from roombots.robot.metamodule import MetamoduleType

    table = CloudTable(cache_dir=cache_dir)
    with Progress(console=err) as bar:
        task = bar.add_task("cloud table", total=None)
        build(table, list(MetamoduleType), workers=workers,
              progress=lambda d, n: bar.update(task, completed=d, total=n))
        if table.dirty:
            table.save()
        task2 = bar.add_task("experiments", total=36)
        records = run_table1(workers=workers, cache_dir=str(table.cache_dir),
                             progress=lambda d, n: bar.update(task2, completed=d, total=n))
    md = table1_markdown(records)
    if out:
        out.write_text(md)
    if as_json:
        print(json.dumps({"experiments": records, "totals": totals(records)}))
    else:
        print(md, end="")


@reproduce_app.command("fig6")
def fig6_cmd(
    out: Annotated[Path, typer.Option("-o", "--out", help="Output PNG.")] = Path("fig6.png"),
    cache_dir: CacheDir = None,
) -> None:
    """Foot traces and V_f quivers of 4 metamodules: greedy SRS beside slope SRZ."""
    from roombots.paper.figure6 import figure6

    tables = _tables(cache_dir)
    path = figure6(out, tables)
    _save(tables)
    err.print(f"wrote {path}")


@bench_app.command("reconfig")
def bench_cmd(
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    sizes: Annotated[str, typer.Option(help="Metamodule counts, comma separated.")] = "4,16,64",
    cache_dir: CacheDir = None,
) -> None:
    """Wall time per simulated move for 4, 16 and 64 metamodules."""
    from roombots.paper.bench_reconfig import bench

    counts = [int(v) for v in sizes.split(",") if v.strip()]
    tables = _tables(cache_dir)
    rows = bench(tables, counts)
    _save(tables)
    if as_json:
        print(json.dumps({"benchmark": "reconfig", "rows": rows}))
        return
    for row in rows:
        print(f"{row['metamodules']:>3} metamodules: {row['moves']} moves in {row['wall_s']:.2f} s "
              f"-> {row['wall_ms_per_move']:.1f} ms per move")
