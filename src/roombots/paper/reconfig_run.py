"""One reconfiguration run as ``roombots reconfig run`` makes it, and the cloud-table report of
``roombots reconfig clouds show``: every option checked before any work starts.

A run takes a recipe (shipped name or YAML file), a metamodule type, a force-field strategy, a
seed and one of Table 1's initial conditions (the start layout shifted by
:data:`roombots.paper.table1.INITIAL_SHIFTS`).
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError
from roombots.paper.table1 import initial_shift
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.cloud_cache import FORMAT_VERSION, CloudTable
from roombots.reconfig.grid.motion import moving_joints
from roombots.reconfig.grid.orders import find_order
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.run.faults import Faults
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType

COMPLETE_PER_TYPE = 1295
"""Local sweeps in a complete cloud table, per metamodule type (``clouds show``)."""


def parse_kind(name: str) -> MetamoduleType:
    """``--type``: PAR, SRS, PER or SRZ (any case)."""
    try:
        return MetamoduleType.parse(name)
    except ValueError as exc:
        raise RoombotsError(f"--type: {exc}") from None


def parse_strategy(name: str) -> Strategy:
    """``--strategy``: greedy, slope or step (any case)."""
    try:
        return Strategy(name.lower())
    except ValueError:
        raise RoombotsError(f"--strategy: unknown strategy {name!r} (greedy, slope, step)") from None


def parse_steps(text: str, option: str) -> LatticeConfiguration:
    """Six lattice steps ``a0,a1,a2,b0,b1,b2``: outer joints -1, 0, 1 (x 120 deg), center joints
    0..3 (x 90 deg)."""
    try:
        steps = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise RoombotsError(f"{option}: expected six integers a0,a1,a2,b0,b1,b2, got {text!r}") from None
    ok = len(steps) == 6 and all(steps[j] in ((-1, 0, 1) if j % 3 != 1 else (0, 1, 2, 3))
                                 for j in range(len(steps)))
    if not ok:
        raise RoombotsError(f"{option}: outer joints take -1, 0, 1 and center joints 0..3, got {text!r}")
    return LatticeConfiguration(steps)  # type: ignore[arg-type]


@dataclass(frozen=True, kw_only=True)
class ReconfigRunOptions:
    """One run of ``roombots reconfig run``; checked on construction."""

    recipe: str
    """Shipped recipe name (cube, chair-8) or a recipe YAML file."""
    kind: MetamoduleType
    strategy: Strategy
    seed: int = 0
    """Seed of the run's random generator (clocks, jitter)."""
    metamodules: int | None = None
    """Number of metamodules (default: the recipe's start layout)."""
    initial: int = 1
    """Initial condition 1..3 of Table 1 (the start-layout shift)."""
    check: bool = True
    """Check that every seed is reachable before the run (slower)."""
    coordination: Coordination = Coordination.NONE
    """The paper's free-running controllers, or the reserve protocol."""
    faults: Faults = Faults()
    """Lost and late messages, a failing metamodule (``roombots.reconfig.run.faults``)."""
    drift: float = 0.1
    """Clock rates are drawn uniformly in 1 +- this."""
    self_contact: bool = False
    """No leg passing more than 2 mm into its own metamodule (``reconfig.grid.self_contact``)."""

    def __post_init__(self) -> None:
        initial_shift(self.initial)
        if self.metamodules is not None and self.metamodules < 1:
            raise RoombotsError(f"--metamodules: expected a positive number, got {self.metamodules}")


def run_reconfiguration(options: ReconfigRunOptions, *, cache_dir: Path | None = None,
                        trace: Path | None = None,
                        log: Callable[[str], None] | None = None,
                        on_event: Callable[[dict[str, Any]], None] | None = None,
                        on_checked: Callable[[], object] | None = None) -> tuple[dict[str, Any], str]:
    """Load and check the recipe (then ``on_checked()``: the work starts, e.g. the progress
    display), run it (writing the JSON-lines ``trace`` when given, and handing every trace record
    to ``on_event``: progress); returns the JSON document of ``reconfig run --json`` and its
    one-line outcome. A grown cloud table is saved to the cache (see :func:`save_table`)."""
    from roombots.reconfig.planning.recipe import load_recipe
    from roombots.reconfig.planning.recipe_check import validate
    from roombots.reconfig.run.simulation import RunConfig, run
    from roombots.reconfig.run.trace import TraceWriter

    recipe = load_recipe(options.recipe)
    with cloud_tables(cache_dir, log=log) as tables:
        validate(recipe, options.kind, tables if options.check else None)
        if on_checked is not None:
            on_checked()
        writer = TraceWriter(trace, listener=on_event) if trace or on_event else None
        result = run(RunConfig(recipe=recipe, kind=options.kind, strategy=options.strategy, seed=options.seed,
                               metamodules=options.metamodules, shift=initial_shift(options.initial),
                               coordination=options.coordination, faults=options.faults,
                               clock_spread=options.drift, self_contact=options.self_contact),
                     tables, writer)
    doc = {"recipe": recipe.name, "type": options.kind.name, "strategy": options.strategy.value,
           "seed": options.seed, **result.to_json()}
    outcome = "assembled" if result.success else f"dead-lock ({result.reason})"
    line = (f"{recipe.name} {options.kind.name} {options.strategy.value} seed {options.seed}: {outcome}; "
            f"{result.moves} moves ({result.average_moves:.1f} per metamodule), {result.collisions} collisions, "
            f"{result.sim_time_s:.0f} s simulated")
    return doc, line


@contextlib.contextmanager
def cloud_tables(cache_dir: Path | None = None, *,
                 log: Callable[[str], None] | None = None) -> Iterator[Tables]:
    """The planner's tables over the cloud cache in ``cache_dir``; saved when the block ends
    normally and the table grew (:func:`save_table`)."""
    tables = Tables(CloudTable(cache_dir=cache_dir))
    yield tables
    save_table(tables.clouds, log=log)


def save_table(table: CloudTable, *, log: Callable[[str], None] | None = None) -> None:
    """Save a grown cloud table; a read-only cache is reported through ``log(text)``, not raised."""
    if table.dirty:
        try:
            table.save()
        except OSError as exc:
            if log is not None:
                log(f"cloud cache not saved: {exc}")


def cloud_report(table: CloudTable, *, kind: str | None = None, start: str | None = None,
                 end: str | None = None, order: str | None = None) -> dict[str, Any]:
    """The cache (file, format, geometry hash, entries) and, given a type and two lattice
    configurations, the swept cloud of that transition (``order``: the joints in turn, e.g.
    ``0,2,5``; by default the first order that stays above the floor)."""
    doc: dict[str, Any] = {"file": str(table.path), "exists": table.path.exists(),
                           "format_version": FORMAT_VERSION, "geometry_hash": table.hash,
                           "entries": len(table), "complete_per_type": COMPLETE_PER_TYPE}
    if kind or start or end:
        if not (kind and start and end):
            raise RoombotsError("clouds show: --type, --from and --to go together")
        metamodule = parse_kind(kind)
        a, b = parse_steps(start, "--from"), parse_steps(end, "--to")
        if order:
            try:
                chosen = tuple(int(v) for v in order.split(","))
            except ValueError:
                raise RoombotsError(f"--order: expected joint indices such as 0,2,5, got {order!r}") from None
            if sorted(chosen) != sorted(moving_joints(a, b)):
                raise RoombotsError(f"--order: must list the joints that turn: {list(moving_joints(a, b))}")
        else:
            found = find_order(table, metamodule, a, b, lambda sub: any(c[0] < 0 for c in sub.cells))
            chosen = found[0] if found else tuple(moving_joints(a, b))
        cloud = table.transition(metamodule, a, b, chosen)
        doc["transition"] = {"type": metamodule.name, "from": list(a.steps), "to": list(b.steps),
                             "order": list(chosen), "self_collision": cloud.self_collision,
                             "cells": sorted(list(c) for c in cloud.cells)}
        with contextlib.suppress(OSError):
            if table.dirty:
                table.save()
    return doc
