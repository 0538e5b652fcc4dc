"""Success sweep of the furniture library (issue 12): every piece x type x seed, built as
``roombots furniture build NAME --type T --seed S --json`` builds it.

    python benchmarks/sweep_furniture.py [--pieces cube,chair] [--types SRZ,PAR] [--seeds 0,1,2]
        [--strategy slope] [--coordination reserve] [--self-contact check|ignore] [--cache DIR]
        [--recipes] [--json]

A plan is deterministic for its goal and type, so each (piece, type) is planned once and
assembled for every seed (``furniture.build.assemble``, the run of ``furniture build``). Every
result is cached as one JSON file in ``--cache`` (default ``out/furniture-sweep``, git-ignored) the
moment it is known, keyed by piece, type, seed, strategy, coordination and self-contact (``check``
by default with ``reserve``, as ``furniture build``: in the plan and the run), with a fingerprint of
the plan's recipe (seeding order, shapes, foot sites, world, start row) and of the controllers'
source: a rerun reuses a result only while the planner gives the same plan and the controllers
are the same code, so a stopped sweep loses nothing and a changed planner or controller is
re-measured.
A refused plan (``RoombotsError``: the one-line refusal) is recorded as the row's outcome.

``--reshapes``: instead of builds, ``furniture reshape chair table`` and ``stool bench`` for
every type and seed (without the build from scratch: that is the sweep's build of TO with the
same seed, strategy and coordination, which is deterministic, read from or added to the cache).

``--recipes``: also run the hand-written recipes of the paper (``reconfig run --recipe cube``
and ``chair-8``) with the same seeds, strategy and coordination, beside the library's ``cube``
and ``chair`` given only as goal files (their cells).

``--report``: print the tables from the cache alone (rows not run yet, or run with other
controllers, are left out: "not run").

Prints the Markdown tables (success, moves and collisions per piece and type), or with
``--json`` one JSON document ``{"builds": [...], "recipes": [...]}``; progress on stderr.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import sys
import time
from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError

RESHAPES = (("chair", "table"), ("stool", "bench"))
"""The reshapes of ``--reshapes`` (FROM, TO)."""
RECIPES = {"cube": "cube", "chair": "chair-8"}
"""Library piece -> the paper's hand-written recipe of the same cells."""
TYPES = ("SRZ", "SRS", "PER", "PAR")


def mode_stem(args: argparse.Namespace) -> str:
    """The cache-name part of the run options: strategy, coordination, self-contact."""
    return f"{args.strategy}-{args.coordination}" + ("-sc" if args.check else "")


def log(text: str) -> None:
    """One progress line on stderr."""
    print(f"[{time.strftime('%H:%M:%S')}] {text}", file=sys.stderr, flush=True)


@functools.cache
def controllers() -> str:
    """Hash of the controllers' source (``reconfig/agent``, ``reconfig/planning``, ``reconfig/run``),
    read once: the code this process runs; a result measured with other controllers is never
    reused."""
    import roombots.reconfig as package

    root = Path(package.__file__).parent
    digest = hashlib.sha1()
    for folder in ("agent", "planning", "run"):
        for source in sorted((root / folder).glob("*.py")):
            digest.update(source.name.encode() + source.read_bytes())
    return digest.hexdigest()[:12]


def fingerprint(planned: Any) -> str:
    """Hash of a plan's recipe (the seeding order: shape, foot site, cells of each seed; the
    world and the start row) and of the controllers that run it (:func:`controllers`)."""
    return hashlib.sha1(planned.text.encode()).hexdigest()[:12] + "-" + controllers()


def cached(path: Path, key: str | None, field: str = "plan") -> dict[str, Any] | None:
    """The cached row at ``path`` if its ``field`` (the plan's fingerprint, or the controllers')
    is ``key`` (None: any)."""
    if not path.exists():
        return None
    row: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return row if key is None or row.get(field) == key else None


def current(row: dict[str, Any]) -> bool:
    """True when a cached build row was measured with these controllers (a refusal: always, it
    is the planner's answer and involves no run)."""
    return row.get("plan") is None or str(row["plan"]).endswith("-" + controllers())


def store(path: Path, row: dict[str, Any]) -> None:
    """Write one row atomically."""
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(row), encoding="utf-8")
    tmp.replace(path)


def sweep_piece(name: str, type_name: str, seeds: list[int], args: argparse.Namespace,
                tables: Any) -> list[dict[str, Any]]:
    """Plan one piece for one type, assemble it for every seed (cached rows reused)."""
    from roombots.furniture.build import BuildOptions, assemble
    from roombots.furniture.library import load_goal
    from roombots.furniture.plan import PlanOptions, plan, precheck
    from roombots.reconfig.agent.coordination import parse_coordination
    from roombots.reconfig.agent.forcefield import Strategy
    from roombots.robot.metamodule import MetamoduleType

    kind, mode = MetamoduleType.parse(type_name), parse_coordination(args.coordination)
    stem = f"{name}-{type_name}-{mode_stem(args)}"
    paths = {s: args.cache / f"{stem}-s{s}.json" for s in seeds}
    if args.report:
        return [r for s in seeds if (r := cached(paths[s], None)) is not None and current(r)]
    goal, opts = load_goal(name), PlanOptions(self_contact=args.check)
    t0 = time.process_time()
    try:
        precheck(goal, kind, opts)
        planned = plan(goal, kind, tables, opts)
    except RoombotsError as exc:
        log(f"{name} {type_name}: refused: {exc}")
        rows = [{"goal": name, "type": type_name, "seed": s, "strategy": args.strategy,
                 "coordination": args.coordination, "self_contact": args.check, "success": False,
                 "refused": str(exc), "plan": None}
                for s in seeds]
        for s, refused in zip(seeds, rows, strict=True):
            store(paths[s], refused)
        return rows
    key = fingerprint(planned)
    log(f"{name} {type_name}: planned in {time.process_time() - t0:.1f} s CPU (plan {key})")
    rows = []
    for s in seeds:
        row = cached(paths[s], key)
        if row is None:
            t1 = time.process_time()
            result = assemble(planned, tables, BuildOptions(seed=s, strategy=Strategy(args.strategy),
                                                            coordination=mode, self_contact=args.check))
            row = {**result.to_json(), "coordination": args.coordination, "plan": key, "refused": None,
                   "cpu_s": round(time.process_time() - t1, 1)}
            store(paths[s], row)
        log(f"{name} {type_name} seed {s}: {row['outcome']}, {row['moves']} moves, "
            f"{row['collisions']} collisions")
        rows.append(row)
    return rows


def sweep_recipe(name: str, type_name: str, seeds: list[int], args: argparse.Namespace,
                 tables: Any) -> list[dict[str, Any]]:
    """Run the paper's hand-written recipe for one type and every seed (cached rows reused)."""
    from roombots.reconfig.agent.coordination import parse_coordination
    from roombots.reconfig.agent.forcefield import Strategy
    from roombots.reconfig.planning.recipe import load_recipe
    from roombots.reconfig.run.simulation import RunConfig, run
    from roombots.robot.metamodule import MetamoduleType

    kind, mode = MetamoduleType.parse(type_name), parse_coordination(args.coordination)
    recipe = load_recipe(RECIPES[name])
    rows = []
    for s in seeds:
        path = args.cache / f"recipe-{RECIPES[name]}-{type_name}-{mode_stem(args)}-s{s}.json"
        row = cached(path, controllers(), "controllers")
        if row is None and args.report:
            continue
        if row is None:
            t1 = time.process_time()
            result = run(RunConfig(recipe=recipe, kind=kind, strategy=Strategy(args.strategy), seed=s,
                                   coordination=mode, self_contact=args.check), tables)
            row = {"recipe": RECIPES[name], "goal": name, "type": type_name, "seed": s, "strategy": args.strategy,
                   "controllers": controllers(),
                   "coordination": args.coordination, "self_contact": args.check, **result.to_json(),
                   "cpu_s": round(time.process_time() - t1, 1)}
            store(path, row)
        log(f"recipe {RECIPES[name]} {type_name} seed {s}: success {row['success']}, {row['moves']} moves")
        rows.append(row)
    return rows


def sweep_reshape(source: str, target: str, type_name: str, seeds: list[int], args: argparse.Namespace,
                  tables: Any) -> list[dict[str, Any]]:
    """Reshape FROM -> TO for one type and every seed, each beside TO's build from scratch."""
    from roombots.furniture.library import load_goal
    from roombots.furniture.reshape import ReshapeOptions, reshape
    from roombots.reconfig.agent.coordination import parse_coordination
    from roombots.reconfig.agent.forcefield import Strategy
    from roombots.robot.metamodule import MetamoduleType

    kind, mode = MetamoduleType.parse(type_name), parse_coordination(args.coordination)
    scratch = {r["seed"]: r for r in sweep_piece(target, type_name, seeds, args, tables)}
    rows = []
    for s in seeds:
        path = args.cache / f"reshape-{source}-{target}-{type_name}-{mode_stem(args)}-s{s}.json"
        row = cached(path, controllers(), "controllers")
        if row is None and args.report:
            continue
        if row is None:
            t1 = time.process_time()
            try:
                result = reshape(load_goal(source), load_goal(target), kind, tables,
                                 ReshapeOptions(seed=s, strategy=Strategy(args.strategy), scratch=False,
                                                coordination=mode, self_contact=args.check))
                row = {**result.to_json(), "self_contact": args.check, "refused": None}
            except RoombotsError as exc:
                row = {"from": source, "to": target, "type": type_name, "seed": s, "success": False,
                       "refused": str(exc)}
            row["cpu_s"], row["controllers"] = round(time.process_time() - t1, 1), controllers()
            store(path, row)
        b = scratch.get(s, {"refused": "not run", "moves": None})
        row["scratch"] = None if b.get("refused") else {k: b[k] for k in ("success", "outcome", "metamodules",
                                                                            "moves", "collisions", "simulated_s")}
        log(f"reshape {source} -> {target} {type_name} seed {s}: {row.get('outcome', row.get('refused'))}, "
            f"{row.get('moves')} moves (scratch {b.get('moves')})")
        rows.append(row)
    return rows


def reshape_table(rows: list[dict[str, Any]]) -> str:
    """One row per reshape, type and seed: stay/leave/come, outcome, moves beside scratch."""
    lines = ["| reshape | type | seed | stay / leave / from floor | outcome | moves (leaving + assembly) | "
             "collisions | from scratch: outcome, moves |", "|" + " --- |" * 8]
    for r in rows:
        name = f"{r['from']} -> {r['to']}"
        if r.get("refused"):
            lines.append(f"| {name} | {r['type']} | {r['seed']} | - | refused: {r['refused']} | - | - | - |")
            continue
        b = r["scratch"]
        lines.append(f"| {name} | {r['type']} | {r['seed']} | {len(r['stay'])} / {len(r['leave'])} / "
                     f"{r['come']['floor']} | {r['outcome']} | {r['moves']} ({r['leave_moves']} + "
                     f"{r['assembly_moves']}) | {r['collisions']} | "
                     + ("-" if b is None else f"{b['outcome']}, {b['moves']}") + " |")
    return "\n".join(lines)


def summary(rows: list[dict[str, Any]]) -> tuple[str, str, str]:
    """Success count, moves and collisions of one (piece, type) cell of the table."""
    if not rows:
        return "not run", "-", "-"
    if rows[0].get("refused"):
        return "refused", "-", "-"
    ok = [r for r in rows if r["success"]]
    moves = "/".join(str(r["moves"]) if r["success"] else f"({r['moves']})" for r in rows)
    return f"{len(ok)}/{len(rows)}", moves, "/".join(str(r["collisions"]) for r in rows)


def markdown(builds: dict[tuple[str, str], list[dict[str, Any]]], types: list[str]) -> str:
    """The success table: one row per piece, per type success k/n, moves and collisions per seed."""
    head = "| piece | " + " | ".join(f"{t} ok | {t} moves | {t} coll." for t in types) + " |"
    lines = [head, "|" + " --- |" * (1 + 3 * len(types))]
    for name in dict.fromkeys(n for n, _ in builds):
        cells = [x for t in types for x in summary(builds.get((name, t), []))]
        lines.append(f"| `{name}` | " + " | ".join(cells) + " |")
    refusals = [(n, t, rows[0]["refused"]) for (n, t), rows in builds.items() if rows and rows[0].get("refused")]
    for n, t, why in refusals:
        lines.append(f"\n{n} {t} refused: {why}")
    return "\n".join(lines)


def recipe_table(builds: dict[tuple[str, str], list[dict[str, Any]]],
                 recipes: dict[tuple[str, str], list[dict[str, Any]]], types: list[str]) -> str:
    """Goal file against hand-written recipe: assembled k/n per type."""
    lines = ["| piece | " + " | ".join(f"{t} goal file | {t} recipe" for t in types) + " |",
             "|" + " --- |" * (1 + 2 * len(types))]
    for name in RECIPES:
        cells = []
        for t in types:
            for rows in (builds.get((name, t), []), recipes.get((name, t), [])):
                if not rows:
                    cells.append("not run")
                    continue
                ok = sum(1 for r in rows if r["success"])
                mean = [r["moves"] for r in rows if r["success"]]
                cells.append(f"{ok}/{len(rows)}" + (f" ({sum(mean) / len(mean):.0f} moves)" if mean else ""))
        lines.append(f"| `{name}` / `{RECIPES[name]}` | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Run the sweep; print the tables or one JSON document."""
    from roombots.furniture.library import library_names
    from roombots.paper.reconfig_run import save_table
    from roombots.reconfig.grid.cloud_cache import CloudTable
    from roombots.reconfig.planning.planner import Tables

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--pieces", default=",".join(library_names()))
    p.add_argument("--types", default=",".join(TYPES))
    p.add_argument("--seeds", default="0,1,2")
    p.add_argument("--strategy", default="slope", choices=["greedy", "slope", "step"])
    p.add_argument("--coordination", default="reserve", choices=["none", "reserve"])
    p.add_argument("--self-contact", default=None, choices=["check", "ignore"],
                   help="Legs passing >2 mm into their own metamodule: check (default with reserve) or ignore.")
    p.add_argument("--cache", type=Path, default=Path("out/furniture-sweep"))
    p.add_argument("--recipes", action="store_true", help="Also run the hand-written cube and chair-8.")
    p.add_argument("--reshapes", action="store_true", help="Reshape chair -> table, stool -> bench instead.")
    p.add_argument("--report", action="store_true", help="Only print what the cache holds (no planning, no runs).")
    p.add_argument("--json", action="store_true", help="Print one JSON document.")
    args = p.parse_args(argv)
    args.check = args.coordination == "reserve" if args.self_contact is None else args.self_contact == "check"
    pieces = [v for v in args.pieces.split(",") if v]
    types = [v.upper() for v in args.types.split(",") if v]
    bad = [v for v in pieces if v not in library_names()] + [v for v in types if v not in TYPES]
    if bad:
        print(f"sweep_furniture: unknown piece or type {bad[0]!r}", file=sys.stderr)
        return 2
    try:
        seeds = [int(v) for v in args.seeds.split(",") if v]
    except ValueError:
        print(f"sweep_furniture: --seeds: expected comma-separated integers, got {args.seeds!r}", file=sys.stderr)
        return 2
    args.cache.mkdir(parents=True, exist_ok=True)
    tables = Tables(CloudTable())
    if args.reshapes:
        done = [r for t in types for a, b in RESHAPES for r in sweep_reshape(a, b, t, seeds, args, tables)]
        if tables is not None:
            save_table(tables.clouds)
        print(json.dumps({"reshapes": done}) if args.json else reshape_table(done))
        return 0
    builds: dict[tuple[str, str], list[dict[str, Any]]] = {}
    recipes: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for t in types:  # one type's look-up tables at a time
        for name in pieces:
            builds[(name, t)] = sweep_piece(name, t, seeds, args, tables)
            if args.recipes and name in RECIPES:
                recipes[(name, t)] = sweep_recipe(name, t, seeds, args, tables)
            if tables is not None:
                save_table(tables.clouds)  # clouds computed on demand serve the next process too
    if args.json:
        print(json.dumps({"builds": [r for rows in builds.values() for r in rows],
                          "recipes": [r for rows in recipes.values() for r in rows]}))
    else:
        print(markdown(builds, types))
        if recipes:
            print()
            print(recipe_table(builds, recipes, types))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
