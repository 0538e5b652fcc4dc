"""CLI of the furniture planner: ``furniture list|plan|build|reshape|render``, ``bench furniture``.

Every input (type, strategy, goal file, options) is checked, and the refusals that need no
search are raised, before the cloud table is loaded; with ``--json`` stdout is one JSON document
(nothing at all when the command fails: the one-line reason goes to stderr, exit code 2).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from roombots.cli.apps import bench_app, furniture_app
from roombots.cli.common import check_count, check_output, check_seed, emit, emit_json, err_console
from roombots.errors import RoombotsError

Kind = Annotated[str, typer.Option("--type", help="Metamodule type: PAR, SRS, PER, SRZ.")]
Json = Annotated[bool, typer.Option("--json", help="Print one JSON document.")]
CacheDir = Annotated[Path | None, typer.Option("--cache-dir", help="Cloud cache folder "
                                               "(default $ROOMBOTS_CACHE_DIR or ~/.cache/roombots).")]
Budget = Annotated[int | None, typer.Option("--budget", help="Search budget: structures expanded "
                                            "(default 4000; reachability tests: 5 x this).")]
SelfContact = Annotated[str | None, typer.Option(
    "--self-contact", help="check (no leg passing >2 mm into its own metamodule, in the plan and the "
    "run; default with reserve) or ignore (default with none), as for reconfig run.")]
GoalArg = Annotated[str, typer.Argument(help="Library piece (see `furniture list`) or goal file.")]


def _kind(name: str) -> Any:
    from roombots.robot.metamodule import MetamoduleType

    try:
        return MetamoduleType.parse(name)
    except ValueError as exc:
        raise RoombotsError(f"--type: {exc}") from None


def _strategy(name: str) -> Any:
    from roombots.reconfig.agent.forcefield import Strategy

    try:
        return Strategy(name.lower())
    except ValueError:
        raise RoombotsError(f"--strategy: unknown strategy {name!r} (greedy, slope, step)") from None


def _coordination(name: str) -> Any:
    from roombots.reconfig.agent.coordination import parse_coordination

    return parse_coordination(name)


def _self_contact(flag: str | None) -> bool | None:
    """``--self-contact``: check -> True, ignore -> False, unset -> None (on with reserve)."""
    if flag is None:
        return None
    if flag not in ("check", "ignore"):
        raise RoombotsError(f"--self-contact: expected check or ignore, got {flag!r}")
    return flag == "check"


def _plan_options(budget: int | None, metamodules: int | None = None) -> Any:
    from roombots.furniture.plan import PlanOptions
    from roombots.furniture.search import SearchOptions

    if budget is not None and budget < 1:
        raise RoombotsError(f"--budget: expected a positive number, got {budget}")
    if metamodules is not None and metamodules < 1:
        raise RoombotsError(f"--metamodules: expected a positive number, got {metamodules}")
    if budget is not None:
        check_count(budget, flag="--budget", maximum=10_000_000)
    if metamodules is not None:
        check_count(metamodules, flag="--metamodules", maximum=10_000)
    search = SearchOptions() if budget is None else SearchOptions(max_states=budget, max_checks=5 * budget)
    return PlanOptions(search=search, metamodules=metamodules)


def _tables(cache_dir: Path | None) -> Any:
    from roombots.reconfig.grid.cloud_cache import CloudTable
    from roombots.reconfig.planning.planner import Tables

    return Tables(CloudTable(cache_dir=cache_dir))


@furniture_app.command("list")
def list_cmd(as_json: Json = False) -> None:
    """The furniture library: name, metamodules, description."""
    from roombots.furniture.library import library_json

    doc = library_json()
    lines = [f"{p['name']:<12} {p['metamodules']:>3} metamodules  {p['description']}" for p in doc["furniture"]]
    emit(doc, "\n".join(lines), as_json=as_json)


@furniture_app.command("plan")
def plan_cmd(goal: GoalArg, kind: Kind,
             out: Annotated[Path | None, typer.Option("-o", "--out", help="Write the recipe YAML here.")] = None,
             budget: Budget = None, self_contact: SelfContact = None, as_json: Json = False,
             cache_dir: CacheDir = None) -> None:
    """Plan a goal for a type: a seeding recipe, or one line saying why not."""
    from dataclasses import replace

    from roombots.furniture.library import load_goal
    from roombots.furniture.plan import plan, precheck

    check = _self_contact(self_contact)  # unset: check, as `reconfig run` (reserve) runs the recipe
    t, opts = _kind(kind), replace(_plan_options(budget), self_contact=check is not False)
    if out is not None:
        check_output(out, flag="--out", suffixes=(".yaml", ".yml"))
    g = load_goal(goal)
    precheck(g, t, opts)
    planned = plan(g, t, _tables(cache_dir), opts)
    if out is not None:
        try:
            out.write_text(planned.text, encoding="utf-8")
        except OSError as exc:
            raise RoombotsError(f"--out {out}: cannot write ({exc.strerror})") from None
    doc = planned.to_json(str(out) if out is not None else None)
    shapes = " ".join(s.shape.value for s in planned.seeds)
    emit(doc, f"{g.name} {t.name}: {len(planned.seeds)} metamodules ({shapes}), planned in "
              f"{planned.planning_s:.1f} s" + (f"; recipe {out}" if out else ""), as_json=as_json)


@furniture_app.command("build")
def build_cmd(goal: GoalArg, kind: Kind,
              seed: Annotated[int, typer.Option(help="Random seed of the run (clocks, jitter).")] = 0,
              strategy: Annotated[str, typer.Option(help="Force-field strategy: greedy, slope, step.")] = "slope",
              metamodules: Annotated[int | None, typer.Option(help="Start metamodules (spares allowed).")] = None,
              coordination: Annotated[str, typer.Option(help="reserve (default: a move waits for the grants "
                                                          "of every metamodule in range) or none (the "
                                                          "paper's free-running controllers).")] = "reserve",
              trace: Annotated[Path | None, typer.Option(help="Write the JSON-lines trace here.")] = None,
              self_contact: SelfContact = None,
              budget: Budget = None, as_json: Json = False, cache_dir: CacheDir = None) -> None:
    """Plan a goal, lay the metamodules out on the floor and assemble it."""
    from roombots.furniture.build import BuildOptions, build
    from roombots.furniture.library import load_goal
    from roombots.furniture.plan import precheck

    t, strat, mode = _kind(kind), _strategy(strategy), _coordination(coordination)
    check = _self_contact(self_contact)
    check_seed(seed)
    if trace is not None:
        check_output(trace, flag="--trace", suffixes=(".jsonl",))
    opts = _plan_options(budget, metamodules)
    g = load_goal(goal)
    precheck(g, t, opts)
    result = build(g, t, _tables(cache_dir), BuildOptions(seed=seed, strategy=strat, metamodules=metamodules,
                                                          trace=trace, coordination=mode,
                                                          self_contact=check), opts)
    doc = result.to_json()
    emit(doc, f"{g.name} {t.name} {strat.value} seed {seed}: {result.outcome}; {doc['moves']} moves, "
              f"{doc['collisions']} collisions, {doc['simulated_s']:.0f} s simulated", as_json=as_json)


@furniture_app.command("reshape")
def reshape_cmd(source: Annotated[str, typer.Argument(metavar="FROM", help="The standing piece.")],
                target: Annotated[str, typer.Argument(metavar="TO", help="The piece it becomes.")],
                kind: Kind, seed: Annotated[int, typer.Option(help="Random seed of the runs.")] = 0,
                strategy: Annotated[str, typer.Option(help="Force-field strategy: greedy, slope, step.")] = "slope",
                scratch: Annotated[bool, typer.Option(help="Also build TO from scratch, to compare.")] = True,
                coordination: Annotated[str, typer.Option(help="reserve or none (as for build).")] = "reserve",
                self_contact: SelfContact = None, budget: Budget = None, as_json: Json = False,
                cache_dir: CacheDir = None) -> None:
    """Turn a standing FROM into TO: which metamodules stay, which leave, which come."""
    from roombots.furniture.library import load_goal
    from roombots.furniture.plan import precheck
    from roombots.furniture.reshape import ReshapeOptions, reshape

    t, strat, opts, mode = _kind(kind), _strategy(strategy), _plan_options(budget), _coordination(coordination)
    check = _self_contact(self_contact)
    check_seed(seed)
    a, b = load_goal(source), load_goal(target)
    precheck(a, t, opts)
    precheck(b, t, opts)
    result = reshape(a, b, t, _tables(cache_dir), ReshapeOptions(seed=seed, strategy=strat, scratch=scratch,
                                                                 coordination=mode, self_contact=check,
                                                                 plan=opts))
    doc = result.to_json()
    emit(doc, result.summary(), as_json=as_json)


@furniture_app.command("render")
def render_cmd(goal: GoalArg, kind: Kind,
               out: Annotated[Path, typer.Option("-o", "--out", help="Output PNG.")] = Path("piece.png"),
               budget: Budget = None, cache_dir: CacheDir = None) -> None:
    """Render a planned piece assembled, metamodules coloured in seeding order."""
    from roombots.furniture.library import load_goal
    from roombots.furniture.pictures import render_plan
    from roombots.furniture.plan import plan, precheck

    t, opts = _kind(kind), _plan_options(budget)
    check_output(out, flag="--out", suffixes=(".png",))
    g = load_goal(goal)
    precheck(g, t, opts)
    path = render_plan(plan(g, t, _tables(cache_dir), opts), out)
    err_console.print(f"wrote {path}")


@bench_app.command("furniture")
def bench_cmd(sizes: Annotated[str, typer.Option(help="Goal sizes in metamodules, comma separated.")] = "4,8,16,32,64",
              kind: Kind = "SRZ", as_json: Json = False, cache_dir: CacheDir = None) -> None:
    """Planning time against goal size (benches of 4 to 64 metamodules)."""
    from roombots.paper.bench_furniture import bench, bench_sizes

    counts = bench_sizes(sizes)
    rows = bench(_tables(cache_dir), _kind(kind), counts, progress=lambda text: err_console.print(text))
    if as_json:
        emit_json({"benchmark": "furniture", "type": kind.upper(), "rows": rows})
        return
    for row in rows:
        typer.echo(f"{row['metamodules']:>3} metamodules ({row['cells']} cells): planned in {row['planning_s']:.2f} s "
                   f"({row['planning_cpu_s']:.2f} s CPU, {row['search_s']:.2f} s search, {row['states']} structures, "
                   f"{row['checks']} tests)")
