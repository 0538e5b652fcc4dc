"""CLI of the distributed reconfiguration: ``reconfig run|clouds|animate``, ``reproduce table1|fig6``,
``bench reconfig``."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Annotated

import typer

from roombots.cli.apps import bench_app, reconfig_app, reproduce_app
from roombots.cli.common import err_console

clouds_app = typer.Typer(help="Collision-cloud look-up table (built once, cached on disk).",
                         no_args_is_help=True)
reconfig_app.add_typer(clouds_app, name="clouds")

err = err_console

CacheDir = Annotated[Path | None, typer.Option("--cache-dir", help="Cloud cache folder "
                                               "(default $ROOMBOTS_CACHE_DIR or ~/.cache/roombots).")]
CoordinationOpt = Annotated[str, typer.Option(help="none (the paper's controllers) or reserve (a move "
                                                "waits for the grants of every metamodule in range).")]
MessageLoss = Annotated[float, typer.Option(help="Probability that a message copy is lost.")]


def _warn(text: str) -> None:
    err.print(f"[yellow]{text}[/yellow]")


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
    coordination: CoordinationOpt = "reserve",
    message_loss: MessageLoss = 0.0,
    message_delay: Annotated[float, typer.Option(help="Each message arrives up to this late, s.")] = 0.0,
    drift: Annotated[float, typer.Option(help="Clock rates drawn in 1 +- this.")] = 0.1,
    fail_metamodule: Annotated[int | None, typer.Option(help="Id of a metamodule that stops for ever.")] = None,
    fail_at: Annotated[float | None, typer.Option(help="Simulated time of that failure, s.")] = None,
    cache_dir: CacheDir = None,
) -> None:
    """Run one reconfiguration; exit 0 whatever the outcome, 2 on bad input."""
    from roombots.paper.reconfig_run import ReconfigRunOptions, parse_kind, parse_strategy, run_reconfiguration
    from roombots.reconfig.run.faults import parse_faults

    mode, faults = parse_faults(coordination=coordination, message_loss=message_loss, delay_s=message_delay,
                                drift=drift, fail_metamodule=fail_metamodule, fail_at_s=fail_at)
    options = ReconfigRunOptions(recipe=recipe, kind=parse_kind(kind), strategy=parse_strategy(strategy), seed=seed,
                                 metamodules=metamodules, initial=initial, check=check,
                                 coordination=mode, faults=faults, drift=drift)
    doc, line = run_reconfiguration(options, cache_dir=cache_dir, trace=trace, log=_warn)
    print(json.dumps(doc) if as_json else line)


@clouds_app.command("build")
def clouds_build(
    kinds: Annotated[list[str] | None, typer.Option("--type", help="Types (default all).")] = None,
    workers: Annotated[int, typer.Option(help="Processes.")] = max(1, min(2, os.cpu_count() or 1)),
    cache_dir: CacheDir = None,
) -> None:
    """Compute every local sweep of the chosen types and write the cache file."""
    from rich.progress import Progress

    from roombots.paper.reconfig_run import parse_kind
    from roombots.reconfig.grid.cloud_cache import CloudTable, build
    from roombots.robot.metamodule import MetamoduleType

    types = [parse_kind(k) for k in kinds] if kinds else list(MetamoduleType)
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
    from roombots.paper.reconfig_run import cloud_report
    from roombots.reconfig.grid.cloud_cache import CloudTable

    doc = cloud_report(CloudTable(cache_dir=cache_dir), kind=kind, start=start, end=end, order=order)
    if as_json:
        print(json.dumps(doc))
        return
    for key, value in doc.items():
        print(f"{key}: {value}")


@reconfig_app.command("animate")
def animate_cmd(
    trace: Annotated[Path, typer.Argument(help="Trace written by `reconfig run --trace`.")],
    out: Annotated[Path, typer.Option("-o", "--out", help="Output .mp4 or .gif.")] = Path("run.mp4"),
    fps: Annotated[int, typer.Option(help="Frames per second.")] = 12,
    frames: Annotated[int, typer.Option(help="Number of frames.")] = 120,
) -> None:
    """Render a 3D animation of a run from its trace."""
    from roombots.viz.reconfig_animation import animate

    path = animate(trace, out, fps=fps, frames=frames)
    err.print(f"wrote {path}")


@reproduce_app.command("table1")
def table1_cmd(
    out: Annotated[Path | None, typer.Option("-o", "--out", help="Write the Markdown table here.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    workers: Annotated[int, typer.Option(help="Processes.")] = max(1, min(2, os.cpu_count() or 1)),
    coordination: CoordinationOpt = "reserve",
    message_loss: MessageLoss = 0.0,
    cache_dir: CacheDir = None,
) -> None:
    """Run the 36 cube experiments of Table 1 and print them beside the paper's."""
    from rich.progress import Progress

    from roombots.paper.table1 import reproduce_table1, table1_markdown, totals
    from roombots.reconfig.run.faults import parse_faults

    mode, faults = parse_faults(coordination=coordination, message_loss=message_loss, delay_s=0.0, drift=0.1,
                                fail_metamodule=None, fail_at_s=None)

    with Progress(console=err) as bar:
        clouds = bar.add_task("cloud table", total=None)
        runs = bar.add_task("experiments", total=36)
        records = reproduce_table1(workers=workers, cache_dir=cache_dir,
                                   on_clouds=lambda d, n: bar.update(clouds, completed=d, total=n),
                                   on_experiments=lambda d, n: bar.update(runs, completed=d, total=n),
                                   coordination=mode, faults=faults)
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
    from roombots.paper.figure6 import reproduce_figure6
    from roombots.paper.reconfig_run import cloud_tables

    with cloud_tables(cache_dir, log=_warn) as tables:
        path = reproduce_figure6(out, tables)
    err.print(f"wrote {path}")


@bench_app.command("reconfig")
def bench_cmd(
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    sizes: Annotated[str, typer.Option(help="Metamodule counts, comma separated.")] = "4,16,64",
    coordination: CoordinationOpt = "reserve",
    cache_dir: CacheDir = None,
) -> None:
    """Wall time per simulated move for 4, 16 and 64 metamodules."""
    from roombots.paper.bench_reconfig import bench, parse_counts
    from roombots.paper.reconfig_run import cloud_tables
    from roombots.reconfig.agent.coordination import parse_coordination

    counts = parse_counts(sizes)
    mode = parse_coordination(coordination)
    with cloud_tables(cache_dir, log=_warn) as tables:
        rows = bench(tables, counts, coordination=mode)
    if as_json:
        print(json.dumps({"benchmark": "reconfig", "rows": rows}))
        return
    for row in rows:
        print(f"{row['metamodules']:>3} metamodules: {row['moves']} moves in {row['wall_s']:.2f} s "
              f"-> {row['wall_ms_per_move']:.1f} ms per move")
