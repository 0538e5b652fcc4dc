"""CLI of the distributed reconfiguration: ``reconfig run|clouds|animate``, ``reproduce table1|fig6``,
``bench reconfig``."""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path
from typing import Annotated, Any

import typer

from roombots.cli.apps import bench_app, reconfig_app, reproduce_app
from roombots.cli.common import check_count, check_fault_numbers, check_output, check_seed, err_console, progress

clouds_app = typer.Typer(help="Collision-cloud look-up table (built once, cached on disk).",
                         no_args_is_help=True)
reconfig_app.add_typer(clouds_app, name="clouds")

err = err_console

CacheDir = Annotated[Path | None, typer.Option("--cache-dir", help="Cloud cache folder "
                                               "(default $ROOMBOTS_CACHE_DIR or ~/.cache/roombots).")]
CoordinationOpt = Annotated[str, typer.Option(help="none (the paper's controllers) or reserve (a move "
                                                "waits for the grants of every metamodule in range).")]
MessageLoss = Annotated[float, typer.Option(help="Probability that a message copy is lost.")]
MessageDelay = Annotated[float, typer.Option(help="Each message arrives up to this late, s.")]
Drift = Annotated[float, typer.Option(help="Clock rates drawn in 1 +- this.")]
FailMetamodule = Annotated[int | None, typer.Option(help="Id of a metamodule that stops for ever.")]
FailAt = Annotated[float | None, typer.Option(help="Simulated time of that failure, s.")]
Scheduler = Annotated[str, typer.Option("--scheduler", help="Dask scheduler address (default: run here).")]
SelfContact = Annotated[str | None, typer.Option(
    "--self-contact", help="check (no leg passing >2 mm into its own metamodule; default with "
    "reserve) or ignore (default with none).")]


def _warn(text: str) -> None:
    err.print(f"[yellow]{text}[/yellow]")


class RunProgress:
    """Trace listener of ``reconfig run``: seeds settled of the run's seeds, moves and simulated
    time on the progress line (reads the records only)."""

    def __init__(self, bar: Any) -> None:
        self.bar = bar
        self.moves = 0

    def __call__(self, record: dict[str, Any]) -> None:
        event = record["event"]
        if event == "run_start":
            self.bar.update(0, total=len(record.get("seeds", [])) or None)
        elif event == "settled":
            self.bar.update(advance=1)
        elif event in ("move_end", "abort_end"):
            self.moves += 1
            self.bar.update(info=f"{self.moves} moves, {record['t']:.0f} s simulated")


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
    message_delay: MessageDelay = 0.0,
    drift: Drift = 0.1,
    fail_metamodule: FailMetamodule = None,
    fail_at: FailAt = None,
    cache_dir: CacheDir = None,
    physics: Annotated[bool, typer.Option("--physics", help="Then execute the trace in MuJoCo.")] = False,
    video: Annotated[Path | None, typer.Option("--video", help="With --physics: render it to this .mp4.")] = None,
    self_contact: SelfContact = None,
) -> None:
    """Run one reconfiguration; exit 0 whatever the outcome, 2 on bad input."""
    from roombots.paper.reconfig_run import ReconfigRunOptions, parse_kind, parse_strategy, run_reconfiguration
    from roombots.reconfig.run.faults import parse_faults
    from roombots.reconfig.run.policy import parse_self_contact

    check_seed(seed)
    if metamodules is not None:
        check_count(metamodules, flag="--metamodules", maximum=10_000)
    check_fault_numbers(message_delay=message_delay, fail_at=fail_at)
    if trace is not None:
        check_output(trace, flag="--trace", suffixes=(".jsonl",))
    mode, faults = parse_faults(coordination=coordination, message_loss=message_loss, delay_s=message_delay,
                                drift=drift, fail_metamodule=fail_metamodule, fail_at_s=fail_at)
    options = ReconfigRunOptions(recipe=recipe, kind=parse_kind(kind), strategy=parse_strategy(strategy), seed=seed,
                                 metamodules=metamodules, initial=initial, check=check,
                                 coordination=mode, faults=faults, drift=drift,
                                 self_contact=parse_self_contact(self_contact, mode))
    if physics:  # the physical execution reads the trace: write one (cli/physics_cmd.py)
        from roombots.cli.physics_cmd import physics_trace_path

        trace = physics_trace_path(trace, video)
    bar = progress(f"reconfig run {recipe} {kind} seed {seed}", unit="seeds filled")
    with contextlib.ExitStack() as shown:  # shown once the recipe passed its checks (bad input: one line)
        doc, line = run_reconfiguration(options, cache_dir=cache_dir, trace=trace, log=_warn,
                                        on_event=RunProgress(bar), on_checked=lambda: shown.enter_context(bar))
    if physics and trace is not None:
        from roombots.cli.physics_cmd import run_with_physics

        doc, line = run_with_physics(doc, line, trace, video=video)
    print(json.dumps(doc) if as_json else line)


def _sweep_options(*, workers: int, out: Path | None, coordination: str, message_loss: float,
                   message_delay: float, drift: float, fail_metamodule: int | None,
                   fail_at: float | None, self_contact: str | None) -> Any:
    """The checks shared by the multi-run commands (workers, the Markdown output, the fault
    numbers), then their ``RunPolicy``: the coordination mode and faults
    (``reconfig.run.faults.parse_faults``) and the self-contact check."""
    from roombots.reconfig.run.faults import parse_faults
    from roombots.reconfig.run.policy import RunPolicy, parse_self_contact

    check_count(workers, flag="--workers", maximum=1024)
    if out is not None:
        check_output(out, flag="--out", suffixes=(".md",))
    check_fault_numbers(message_delay=message_delay, fail_at=fail_at)
    mode, faults = parse_faults(coordination=coordination, message_loss=message_loss, delay_s=message_delay,
                                drift=drift, fail_metamodule=fail_metamodule, fail_at_s=fail_at)
    return RunPolicy(coordination=mode, faults=faults, drift=drift,
                     self_contact=parse_self_contact(self_contact, mode))


@reconfig_app.command("sweep")
def sweep_cmd(
    recipe: Annotated[str, typer.Option(help="Shipped recipe name (cube, chair-8) or a YAML file.")] = "cube",
    kinds: Annotated[str, typer.Option("--types", help="Types, comma separated (default: the recipe's).")] = "",
    strategies: Annotated[str, typer.Option(help="Strategies, comma separated.")] = "greedy,slope,step",
    seeds: Annotated[str, typer.Option(help="Seeds: 0-19, 0,2,5 or a mix.")] = "0-3",
    initials: Annotated[str, typer.Option(help="Initial conditions 1..3, e.g. 1-3.")] = "1",
    layout: Annotated[str, typer.Option(help="product (every combination) or cycle (per type one run "
                                             "per seed, strategy and initial condition cycling with it).")]
    = "product",
    metamodules: Annotated[int | None, typer.Option(help="Number of metamodules.")] = None,
    out: Annotated[Path | None, typer.Option("-o", "--out", help="Write the Markdown tables here.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    check: Annotated[bool, typer.Option(help="Check that every seed is reachable first.")] = True,
    workers: Annotated[int, typer.Option(help="Processes.")] = max(1, min(2, os.cpu_count() or 1)),
    scheduler: Scheduler = "",
    coordination: CoordinationOpt = "reserve",
    message_loss: MessageLoss = 0.0,
    message_delay: MessageDelay = 0.0,
    drift: Drift = 0.1,
    fail_metamodule: FailMetamodule = None,
    fail_at: FailAt = None,
    self_contact: SelfContact = None,
    cache_dir: CacheDir = None,
) -> None:
    """Many runs (types x strategies x initial conditions x seeds), here or on a Dask cluster."""
    from roombots.paper.reconfig_run import parse_kind, parse_strategy
    from roombots.paper.reconfig_sweep import parse_ints, plan_sweep, run_sweep, summary, sweep_markdown
    from roombots.paper.sweeps import check_reachable
    from roombots.reconfig.planning.recipe import load_recipe

    if metamodules is not None:
        check_count(metamodules, flag="--metamodules", maximum=10_000)
    policy = _sweep_options(workers=workers, out=out, coordination=coordination, message_loss=message_loss,
                            message_delay=message_delay, drift=drift, fail_metamodule=fail_metamodule,
                            fail_at=fail_at, self_contact=self_contact)
    if scheduler:
        check_reachable(scheduler)
    goal = load_recipe(recipe)
    types = [parse_kind(k) for k in kinds.split(",") if k.strip()] if kinds else list(goal.types)
    runs = plan_sweep(goal, types, [parse_strategy(v) for v in strategies.split(",") if v.strip()],
                      parse_ints(seeds, "--seeds"), parse_ints(initials, "--initials"), layout=layout,
                      metamodules=metamodules, policy=policy, cache_dir=str(cache_dir) if cache_dir else None)
    if check:
        from roombots.paper.reconfig_run import cloud_tables
        from roombots.reconfig.planning.recipe_check import validate

        with cloud_tables(cache_dir, log=_warn) as tables:
            for k in dict.fromkeys(types):
                validate(goal, k, tables)
    with progress(f"reconfig sweep {goal.name}", total=len(runs), unit="runs") as bar:
        records = run_sweep(runs, workers=workers, scheduler=scheduler or None,
                            progress=lambda d, n: bar.update(d, total=n))
    md = sweep_markdown(records)
    if out:
        out.write_text(md)
    if as_json:
        print(json.dumps({"sweep": {"recipe": goal.name, "layout": layout, **policy.to_json()},
                          "runs": records, "summary": summary(records)}))
    else:
        print(md, end="")


@clouds_app.command("build")
def clouds_build(
    kinds: Annotated[list[str] | None, typer.Option("--type", help="Types (default all).")] = None,
    workers: Annotated[int, typer.Option(help="Processes.")] = max(1, min(2, os.cpu_count() or 1)),
    cache_dir: CacheDir = None,
) -> None:
    """Compute every local sweep of the chosen types and write the cache file."""
    from roombots.paper.reconfig_run import parse_kind
    from roombots.reconfig.grid.cloud_cache import CloudTable, build
    from roombots.robot.metamodule import MetamoduleType

    check_count(workers, flag="--workers", maximum=1024)
    types = [parse_kind(k) for k in kinds] if kinds else list(MetamoduleType)
    table = CloudTable(cache_dir=cache_dir)
    with progress("clouds build: sweeping", unit="local sweeps") as bar:
        n = build(table, types, workers=workers, progress=lambda done, total: bar.update(done, total=total))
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
    from roombots.errors import RoombotsError
    from roombots.fileformat import check_trace
    from roombots.viz.reconfig_animation import animate, check_animation

    check_count(fps, flag="--fps", maximum=240)
    check_count(frames, flag="--frames", maximum=100_000)
    check_output(out, flag="--out", suffixes=(".mp4", ".gif"))
    check_animation(trace, out, fps=fps, frames=frames)
    events = check_trace(trace, error=RoombotsError, source=f"trace {trace}")
    with progress(f"reconfig animate ({events} trace events)", total=frames, unit="frames") as bar:
        path = animate(trace, out, fps=fps, frames=frames, on_frame=lambda done, total: bar.update(done))
    err.print(f"wrote {path}")


@reproduce_app.command("table1")
def table1_cmd(
    out: Annotated[Path | None, typer.Option("-o", "--out", help="Write the Markdown table here.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    workers: Annotated[int, typer.Option(help="Processes.")] = max(1, min(2, os.cpu_count() or 1)),
    scheduler: Scheduler = "",
    coordination: CoordinationOpt = "reserve",
    message_loss: MessageLoss = 0.0,
    message_delay: MessageDelay = 0.0,
    drift: Drift = 0.1,
    fail_metamodule: FailMetamodule = None,
    fail_at: FailAt = None,
    self_contact: SelfContact = None,
    cache_dir: CacheDir = None,
    physics: Annotated[bool, typer.Option("--physics", help="Also execute every run in MuJoCo "
                                                            "(docs/reconfig.md, Table 1 in physics).")] = False,
    physics_dir: Annotated[Path | None, typer.Option("--physics-dir", help="Folder of the physical records "
                                                     "(resumable; default: the cache's table1-physics).")] = None,
) -> None:
    """Run the 36 cube experiments of Table 1 and print them beside the paper's."""
    from roombots.paper.table1 import reproduce_table1, table1_markdown, totals

    policy = _sweep_options(workers=workers, out=out, coordination=coordination, message_loss=message_loss,
                            message_delay=message_delay, drift=drift, fail_metamodule=fail_metamodule,
                            fail_at=fail_at, self_contact=self_contact)
    if scheduler:
        from roombots.paper.sweeps import check_reachable

        check_reachable(scheduler)
    if physics:
        from roombots.cli.physics_cmd import table1_physics

        table1_physics(out=out, as_json=as_json, workers=workers, cache_dir=cache_dir, policy=policy,
                           root=physics_dir, scheduler=scheduler)
        return
    with progress("reproduce table1", total=36, unit="runs") as bar:
        records = reproduce_table1(workers=workers, cache_dir=cache_dir,
                                   on_clouds=lambda d, n: bar.update(info=f"cloud table {d}/{n}"),
                                   on_experiments=lambda d, n: bar.update(d, total=n, info=""),
                                   policy=policy, scheduler=scheduler or None)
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

    check_output(out, flag="--out", suffixes=(".png",))
    with cloud_tables(cache_dir, log=_warn) as tables, progress("reproduce fig6 (4 metamodules each)", total=2,
                                                               unit="panels") as bar:
        path = reproduce_figure6(out, tables, on_panel=lambda done: bar.update(done))
    err.print(f"wrote {path}")


@bench_app.command("reconfig")
def bench_cmd(
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    sizes: Annotated[str, typer.Option(help="Metamodule counts, comma separated, multiples of 4 "
                                            "(one cube per 4).")] = "4,64,256,1000",
    coordination: CoordinationOpt = "reserve",
    sim_time: Annotated[float | None, typer.Option("--sim-time", help="Stop each run after this much "
                                                   "simulated time, s (default: until built).")] = None,
    self_contact: SelfContact = None,
    cache_dir: CacheDir = None,
) -> None:
    """Cost per move of a room full of cubes (N / 4 pieces built at once), one process per size:
    ms per move, peak memory, the ratio at 1000 to 64 (docs/reconfig.md, Scale)."""
    from roombots.paper.bench_reconfig import check_counts, check_sim_time, measure_in_child, parse_counts, summary
    from roombots.reconfig.agent.coordination import parse_coordination
    from roombots.reconfig.run.policy import RunPolicy, parse_self_contact

    counts = check_counts(parse_counts(sizes))
    mode = parse_coordination(coordination)
    policy = RunPolicy(coordination=mode, self_contact=parse_self_contact(self_contact, mode))
    check_sim_time(sim_time)
    rows: list[dict[str, Any]] = []
    with progress("bench reconfig", total=len(counts), unit="sizes") as bar:
        for count in counts:
            bar.update(len(rows), info=f"{count} metamodules running")
            rows.append(measure_in_child(count, policy=policy, cache_dir=cache_dir, sim_time_s=sim_time))
            bar.update(len(rows), info=f"{count} metamodules done")
    sm = summary(rows)
    doc = {"benchmark": "reconfig", "coordination": mode.value, "self_contact": policy.self_contact, "rows": rows,
           "summary": sm}
    if as_json:
        print(json.dumps(doc))
        return
    for row in rows:
        print(f"{row['metamodules']:>4} metamodules: {row['pieces_built']}/{row['pieces']} cubes built, "
              f"{row['collisions']} collisions, {row['moves']} moves (min {row['min_moves']} per metamodule), "
              f"{row['wall_ms_per_move']:.1f} ms per move wall, {row['cpu_ms_per_move']:.1f} ms CPU, "
              f"peak {row['peak_rss_mb']:.0f} MB")
    if "ratio_wall" in sm:
        big, ref = sm["ratio_sizes"]
        print(f"cost per move at {big} / at {ref}: {sm['ratio_wall']:.2f} wall, {sm['ratio_cpu']:.2f} CPU")
