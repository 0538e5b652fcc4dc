"""The committed results of the paper-budget benchmark (``benchmarks/results/paper_budget.json``).

Written by ``bench_paper_budget.py --report --json``. Per planned run: robot, mode, optimizer,
seed, evaluations done of planned (a run not finished says so), best speed and the best gait
itself as a gait file document (``roombots gait eval ROBOT --gait FILE`` re-evaluates it to
that speed); per robot the mean and best of each mode and baseline with the peak speed ratio
(servo honesty, physics/limits.py) and the robustness report (``gait eval --robustness``) of
each best gait; and the list ``claims``: the paper's "fully hybrid is at least as good as any
other mode on average", one entry per restricted mode and baseline.

Runs are found by what defines them in the plan (robot, mode, optimizer, seed, particles,
iterations, gait duration, no fixed types), the newest such run of the database, so a report
also reads runs stored before the store's run identity recorded the physics model version.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from roombots.optimize.runs.experiment import RunSpec, best_gait_file
from roombots.optimize.runs.store import DONE, ExperimentStore, RunRow
from roombots.physics.limits import measure_limits
from roombots.physics.model import RobotModel
from roombots.physics.options import PHYSICS_MODEL_VERSION
from roombots.robot.loader import load_robot
from roombots.sim.controller import GaitController
from roombots.sim.gait import GaitFile
from roombots.sim.robustness import robustness_report

RESULTS_FORMAT = "roombots-paper-budget/1"
HYBRID = "hybrid"
"""Label of the fully hybrid PSO (mode hybrid, optimizer hybrid-pso)."""


def label(mode: str, optimizer: str) -> str:
    """A run's group: its mode for the hybrid PSO, else the baseline's name (catcma, random)."""
    return mode if optimizer == "hybrid-pso" else optimizer


def _robot_name(row: RunRow) -> str:
    return row.robot if row.robot in ("PER", "quad6") else Path(row.robot).stem


def match_run(runs: list[RunRow], spec: RunSpec) -> RunRow | None:
    """The newest stored run of the plan entry ``spec`` (see the module docstring)."""
    found = [r for r in runs
             if _robot_name(r) == spec.robot and r.mode == spec.mode and r.optimizer == spec.optimizer
             and r.seed == spec.seed and r.particles == spec.particles and r.iterations == spec.iterations
             and not r.settings.get("fixed")
             and r.settings.get("evaluation", {}).get("duration_s") == spec.duration_s]
    return max(found, key=lambda r: r.id) if found else None


def best_gait_document(store: ExperimentStore, row: RunRow) -> tuple[GaitFile, dict[str, Any]]:
    """The run's best gait file and its document; ``result`` records the physics model version
    the run was made with (None: a run stored before the store recorded it)."""
    gf, _ = best_gait_file(store, row.id)
    doc = gf.to_json()
    doc["result"] = {**(gf.result or {}), "physics_model_version": row.settings.get("physics_model_version")}
    return gf, doc


def run_entry(store: ExperimentStore, spec: RunSpec, row: RunRow | None) -> dict[str, Any]:
    """One planned run: progress and, once it has evaluations, its best speed and gait."""
    planned = spec.particles * spec.iterations
    done = 0 if row is None else store.count(row.id)
    finished = row is not None and row.status == DONE and done == planned
    state = "finished" if finished else ("not started" if done == 0 else f"unfinished: {done} of {planned} "
                                                                        "evaluations")
    entry: dict[str, Any] = {"robot": spec.robot, "mode": spec.mode, "optimizer": spec.optimizer,
                             "label": label(spec.mode, spec.optimizer), "seed": spec.seed,
                             "run_id": None if row is None else row.id, "evaluations": done,
                             "planned_evaluations": planned, "finished": finished, "state": state,
                             "best_m_s": None, "best_cm_s": None, "best_gait": None,
                             "physics_model_version": None if row is None else
                             row.settings.get("physics_model_version")}
    if row is not None and done > 0:
        _, doc = best_gait_document(store, row)
        fitness = float(doc["result"]["fitness"])
        entry.update(best_m_s=fitness, best_cm_s=100 * fitness, best_gait=doc)
    return entry


def gait_checks(gf: GaitFile, *, threads: int | None = None) -> dict[str, Any]:
    """Peak speed ratio per joint (max |qdot| / speed limit over the gait's rollout) and the
    robustness report of one gait under its own settings."""
    desc = load_robot(gf.gait.robot)
    controls = GaitController.build(desc, gf.settings).controls([gf.gait])
    limits = measure_limits(RobotModel.build(desc, gf.settings.physics()), controls)
    report = robustness_report(desc, gf.gait, gf.settings, threads=threads)
    return {"peak_speed_ratio": max(j.peak_speed_ratio for j in limits),
            "joints": [j.to_json() for j in limits], "robustness": report.to_json()}


def _mean(values: list[float]) -> float | None:
    return sum(values) / len(values) if values else None


def robot_summary(store: ExperimentStore, entries: list[dict[str, Any]], robot: str, *,
                  checks: bool = True) -> dict[str, Any]:
    """Per mode and baseline of one robot: runs finished of planned, mean and best (cm/s) of the
    finished runs, and the checks of the best gait."""
    out: dict[str, Any] = {}
    mine = [e for e in entries if e["robot"] == robot]
    for group in dict.fromkeys(e["label"] for e in mine):
        runs = [e for e in mine if e["label"] == group]
        finished = [e for e in runs if e["finished"]]
        speeds = [float(e["best_cm_s"]) for e in finished]
        best = max(finished, key=lambda e: e["best_cm_s"], default=None)
        item: dict[str, Any] = {"runs": len(runs), "finished": len(finished), "mean_cm_s": _mean(speeds),
                                "std_cm_s": _std(speeds), "best_cm_s": None if best is None else best["best_cm_s"],
                                "best_seed": None if best is None else best["seed"],
                                "best_run_id": None if best is None else best["run_id"]}
        if checks and best is not None:
            gf, _ = best_gait_document(store, store.run(int(best["run_id"])))
            item["best_gait_checks"] = gait_checks(gf)
        out[group] = item
    return out


def _std(values: list[float]) -> float | None:
    if len(values) < 2:
        return None
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def claims(entries: list[dict[str, Any]], robots: tuple[str, ...]) -> list[dict[str, Any]]:
    """One claim per robot and restricted mode or baseline: the fully hybrid PSO's mean best
    speed (finished seeds) against that group's; ``holds`` is None until both have a finished run."""
    out = []
    for robot in robots:
        mine = [e for e in entries if e["robot"] == robot]
        hybrid = [float(e["best_cm_s"]) for e in mine if e["label"] == HYBRID and e["finished"]]
        for group in dict.fromkeys(e["label"] for e in mine if e["label"] != HYBRID):
            other = [float(e["best_cm_s"]) for e in mine if e["label"] == group and e["finished"]]
            h, o = _mean(hybrid), _mean(other)
            out.append({"robot": robot, "mode": group, "hybrid_mean_cm_s": h, "mode_mean_cm_s": o,
                        "hybrid_seeds": len(hybrid), "mode_seeds": len(other),
                        "holds": None if h is None or o is None else h >= o})
    return out


def results_document(store: ExperimentStore, specs: list[RunSpec], robots: tuple[str, ...], *,
                     checks: bool = True) -> dict[str, Any]:
    """The whole ``paper_budget.json`` document (speeds in cm/s, m/s where the key says so)."""
    stored = store.runs()
    entries = [run_entry(store, s, match_run(stored, s)) for s in specs]
    plan = {"particles": specs[0].particles, "iterations": specs[0].iterations,
            "duration_s": specs[0].duration_s} if specs else {}
    return {"format": RESULTS_FORMAT, "physics_model_version": PHYSICS_MODEL_VERSION, "plan": plan,
            "runs": entries, "claims": claims(entries, robots),
            "robots": {r: robot_summary(store, entries, r, checks=checks) for r in robots}}
