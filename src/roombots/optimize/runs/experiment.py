"""The experiment driver: an optimizer, a gait executor and the experiment store.

Each iteration asks the optimizer for its batch, evaluates the batch (fitness exactly as
``roombots gait eval`` computes it), tells the optimizer, and stores the evaluations and the
checkpoint taken after the tell in one transaction. A run resumed from the store (after a
crash or a kill -9) restores the last checkpoint, recomputes the iteration that was in flight
and ends with exactly the evaluations and the best of an uninterrupted run.
"""

from __future__ import annotations

import hashlib
import json
import math
import sqlite3
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from roombots.errors import RoombotsError
from roombots.optimize.core.base import Optimizer
from roombots.optimize.core.candidates import Candidate, EvalResult
from roombots.optimize.core.gait_space import GaitSearchSpace
from roombots.optimize.runs.factory import make_optimizer, restore_optimizer
from roombots.optimize.runs.store import DONE, LEGACY_FORMATS, EvaluationRow, ExperimentStore
from roombots.physics.options import PHYSICS_MODEL_VERSION
from roombots.robot.description import RobotDescription
from roombots.robot.loader import load_robot
from roombots.sim.controller import GaitController
from roombots.sim.executors import Executor, make_executor
from roombots.sim.gait import Gait, GaitFile
from roombots.sim.settings import EvaluationSettings

#: CLI names of the optimizers -> factory names
OPTIMIZER_NAMES: dict[str, str] = {"pso": "hybrid-pso", "hybrid-pso": "hybrid-pso", "catcma": "catcma",
                                   "random": "random"}


def evaluation_settings(duration_s: float) -> EvaluationSettings:
    """Settings of a run: ``duration_s`` simulated, settling min(2 s, duration / 2)."""
    if not (math.isfinite(duration_s) and duration_s > 0):
        raise RoombotsError(f"--duration: must be a positive number of seconds, got {duration_s}")
    return EvaluationSettings(duration_s=duration_s, settle_s=min(2.0, duration_s / 2))


@dataclass(frozen=True, kw_only=True)
class RunSpec:
    """Everything that defines a run; equal specs are the same run (and resume each other)."""

    robot: str
    """Built-in robot name or robot file."""
    mode: str
    """'rotation', 'hybrid-rotation', 'oscillation' or 'hybrid'."""
    seed: int
    """Root seed of all the run's randomness."""
    optimizer: str = "hybrid-pso"
    """'hybrid-pso' (CLI: pso), 'catcma' or 'random'."""
    particles: int = 50
    """Batch size P (evaluations per iteration)."""
    iterations: int = 100
    """Iterations N; the run makes exactly P x N evaluations."""
    fixed: tuple[tuple[str, str], ...] = ()
    """Pre-assigned types (joint, type), sorted."""
    duration_s: float = 12.0
    """Simulated seconds per evaluation, settling included (s)."""

    def __post_init__(self) -> None:
        if self.optimizer not in OPTIMIZER_NAMES:
            raise RoombotsError(f"--optimizer: {self.optimizer!r} is unknown (choose pso, catcma, random)")
        object.__setattr__(self, "optimizer", OPTIMIZER_NAMES[self.optimizer])
        object.__setattr__(self, "fixed", tuple(sorted(self.fixed)))

    @property
    def evaluation(self) -> EvaluationSettings:
        """The evaluation settings of every gait of the run."""
        return evaluation_settings(self.duration_s)

    def to_json(self) -> dict[str, Any]:
        """The ``runs.settings`` document: the run's identity. The robot enters by name and content
        hash (:func:`robot_sha256`), not by the path of its file; the physics-model version and
        the evaluation settings (MuJoCo version included) make a run of another model another run."""
        desc = load_robot(self.robot)
        return {"robot": desc.name, "robot_sha256": robot_sha256(desc),
                "physics_model_version": PHYSICS_MODEL_VERSION, "mode": self.mode, "optimizer": self.optimizer,
                "seed": self.seed, "particles": self.particles, "iterations": self.iterations,
                "fixed": [list(p) for p in self.fixed], "r_max": math.pi / 2,
                "evaluation": self.evaluation.to_json()}


def robot_document(description: RobotDescription) -> dict[str, Any]:
    """What defines a robot's simulation: name, modules, docks, initial angles (rad, full
    precision) and actuated joints (not its description text or where it was read from)."""
    return {"name": description.name, "modules": list(description.modules),
            "docks": [[str(d.a), str(d.b), d.rotation] for d in description.docks],
            "initial_angles": {j: float(a) for j, a in sorted(description.initial_angles.items())},
            "actuated": list(description.actuated)}


def robot_sha256(description: RobotDescription) -> str:
    """SHA-256 of :func:`robot_document` as canonical JSON (sorted keys, repr floats)."""
    text = json.dumps(robot_document(description), sort_keys=True, allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def identity_problem(stored: dict[str, Any], wanted: dict[str, Any]) -> str | None:
    """Why a stored run is not the run ``wanted`` describes (None when it is): a run of an old
    store (no content hash), another robot, another physics model, or other settings."""
    if "robot_sha256" not in stored:
        return (f"was stored in format {LEGACY_FORMATS[0]} (identified by the robot file's path, not its "
                "content) and cannot be resumed; its evaluations stay readable (gait best, gait export): "
                "start a new run")
    if stored.get("robot_sha256") != wanted.get("robot_sha256"):
        return (f"was made with another robot {stored.get('robot')!r} (content sha256 "
                f"{str(stored.get('robot_sha256'))[:12]}, now {str(wanted.get('robot_sha256'))[:12]}: the robot "
                "file changed?); start a new run")
    if stored.get("physics_model_version") != wanted.get("physics_model_version"):
        return (f"was made with physics model {stored.get('physics_model_version')}, this is "
                f"{wanted.get('physics_model_version')}; start a new run")
    diff = differences(stored, wanted)
    return f"has other settings ({'; '.join(diff)})" if diff else None


def differences(stored: dict[str, Any], wanted: dict[str, Any]) -> list[str]:
    """Keys whose values differ, as 'key stored -> wanted'."""
    keys = sorted(set(stored) | set(wanted))
    return [f"{k} {stored.get(k)!r} -> {wanted.get(k)!r}" for k in keys if stored.get(k) != wanted.get(k)]


@dataclass(frozen=True, kw_only=True)
class IterationReport:
    """Progress after one stored iteration."""

    run_id: int
    iteration: int
    """Iterations done."""
    iterations: int
    evaluations: int
    """Evaluations stored for the run."""
    new_evaluations: int
    """Evaluations made by this process."""
    best_fitness: float
    """Best speed so far (m/s)."""
    evals_per_s: float
    """Evaluations per wall-clock second in this process."""


def gait_space(description: RobotDescription, controller: GaitController) -> GaitSearchSpace:
    """The CPG search space of a robot: its actuated joints and CPG edges (names "a|b")."""
    return GaitSearchSpace(joint_names=tuple(description.actuated), edges=controller.topology.edge_names())


@dataclass(kw_only=True)
class Experiment:
    """One run being driven; build with :meth:`create`, :meth:`resume` or :meth:`open`."""

    store: ExperimentStore
    run_id: int
    spec: RunSpec
    description: RobotDescription
    space: GaitSearchSpace
    optimizer: Optimizer
    executor: Executor
    owns_executor: bool = True
    new_evaluations: int = 0
    resumed: bool = False
    _started: float = field(default_factory=time.perf_counter)

    # -- construction -------------------------------------------------------------------
    @classmethod
    def _parts(cls, spec: RunSpec) -> tuple[RobotDescription, GaitSearchSpace]:
        desc = load_robot(spec.robot)
        controller = GaitController.build(desc, spec.evaluation)
        return desc, gait_space(desc, controller)

    @classmethod
    def _fresh(cls, spec: RunSpec, space: GaitSearchSpace) -> Optimizer:
        return make_optimizer(spec.optimizer, space, mode=spec.mode, seed=spec.seed, particles=spec.particles,
                              iterations=spec.iterations, fixed=dict(spec.fixed))

    @classmethod
    def create(cls, store: ExperimentStore, spec: RunSpec, *, executor: Executor | None = None,
               scheduler: str | None = None, threads: int | None = None) -> Experiment:
        """A new run (all inputs are checked before anything is stored)."""
        desc, space = cls._parts(spec)
        optimizer = cls._fresh(spec, space)
        settings = spec.to_json()
        own = executor is None
        executor = executor or make_executor(desc, spec.evaluation, scheduler=scheduler, threads=threads)
        run_id = store.create_run(settings)
        store.claim(run_id)
        return cls(store=store, run_id=run_id, spec=spec, description=desc, space=space, optimizer=optimizer,
                   executor=executor, owns_executor=own)

    @classmethod
    def resume(cls, store: ExperimentStore, run_id: int, spec: RunSpec, *, executor: Executor | None = None,
               scheduler: str | None = None, threads: int | None = None) -> Experiment:
        """Continue run ``run_id``, whose settings must equal ``spec``'s."""
        row = store.run(run_id)
        problem = identity_problem(row.settings, spec.to_json())
        if problem is not None:
            raise RoombotsError(f"{store.path}: --resume: run {run_id} {problem}")
        desc, space = cls._parts(spec)
        store.claim(run_id)
        checkpoint = store.checkpoint(run_id)
        optimizer = cls._fresh(spec, space) if checkpoint is None else restore_optimizer(space, checkpoint[1])
        if optimizer.evaluations != store.count(run_id):
            raise RoombotsError(f"{store.path}: run {run_id}: checkpoint after {optimizer.evaluations} "
                                f"evaluations, but {store.count(run_id)} are stored")
        own = executor is None
        executor = executor or make_executor(desc, spec.evaluation, scheduler=scheduler, threads=threads)
        return cls(store=store, run_id=run_id, spec=spec, description=desc, space=space, optimizer=optimizer,
                   executor=executor, owns_executor=own, resumed=True)

    @classmethod
    def open(cls, store: ExperimentStore, spec: RunSpec, *, executor: Executor | None = None,
             scheduler: str | None = None, threads: int | None = None) -> Experiment:
        """Resume the newest run with exactly ``spec``'s settings, or create one."""
        run_id = store.find_run(spec.to_json())
        if run_id is None:
            return cls.create(store, spec, executor=executor, scheduler=scheduler, threads=threads)
        return cls.resume(store, run_id, spec, executor=executor, scheduler=scheduler, threads=threads)

    # -- driving ------------------------------------------------------------------------
    @property
    def done(self) -> bool:
        """True once the whole budget is stored."""
        return self.optimizer.done

    def gait(self, candidate: Candidate) -> Gait:
        """The gait of a candidate."""
        return Gait.from_params(robot=self.description.name, joints=self.space.joints, modes=candidate.modes,
                                params=candidate.params)

    def step(self) -> None:
        """Evaluate, tell and store one iteration."""
        candidates = self.optimizer.ask()
        results = self.executor.evaluate([self.gait(c) for c in candidates])
        if len(results) != len(candidates):
            raise RoombotsError(f"executor: {len(results)} results for {len(candidates)} gaits")
        self.optimizer.tell([EvalResult(fitness=r.fitness, status=r.status, seconds=r.seconds) for r in results])
        rows = [EvaluationRow(run_id=self.run_id, iteration=c.iteration, particle=c.index,
                              modes=dict(zip(self.space.joints, c.modes, strict=True)),
                              params={k: float(v) for k, v in c.params.items()}, fitness=r.fitness,
                              status=r.status, seconds=r.seconds, distance_m=r.distance_m)
                for c, r in zip(candidates, results, strict=True)]
        try:
            self.store.record_iteration(self.run_id, rows, state=self.optimizer.state(),
                                        iteration=self.optimizer.iteration, done=self.optimizer.done)
        except sqlite3.IntegrityError:  # a writer that did not claim the run (the claim prevents this)
            raise RoombotsError(f"{self.store.path}: run {self.run_id} in use: iteration {candidates[0].iteration} "
                                "was stored by another process (this one's was not stored)") from None
        self.new_evaluations += len(rows)

    def report(self) -> IterationReport:
        """Progress so far."""
        elapsed = time.perf_counter() - self._started
        best = self.optimizer.best
        return IterationReport(run_id=self.run_id, iteration=self.optimizer.iteration,
                               iterations=self.spec.iterations, evaluations=self.optimizer.evaluations,
                               new_evaluations=self.new_evaluations,
                               best_fitness=-math.inf if best is None else best.fitness,
                               evals_per_s=self.new_evaluations / elapsed if elapsed > 0 else 0.0)

    def run(self, *, on_iteration: Callable[[IterationReport], None] | None = None,
            should_stop: Callable[[], bool] | None = None) -> None:
        """Run the rest of the budget (or until ``should_stop()`` says so between iterations)."""
        if self.done and self.store.run(self.run_id).status != DONE:  # budget spent, status lagging
            self.store.db.execute("UPDATE runs SET status = ? WHERE id = ?", (DONE, self.run_id))
        while not self.done:
            if should_stop is not None and should_stop():
                return
            self.step()
            if on_iteration is not None:
                on_iteration(self.report())

    def close(self) -> None:
        """Release the run's lock, and the executor if this experiment made it."""
        self.store.release(self.run_id)
        if self.owns_executor:
            self.executor.close()

    def __enter__(self) -> Experiment:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def check_spec(spec: RunSpec) -> None:
    """Raise RoombotsError unless the spec can run (robot, mode, fixed types, budget)."""
    Experiment._fresh(spec, Experiment._parts(spec)[1])


def best_gait_file(store: ExperimentStore, run_id: int) -> tuple[GaitFile, EvaluationRow]:
    """The best gait of a run as a gait file (its settings reproduce the stored fitness)."""
    row = store.run(run_id)
    best = store.best(run_id)
    if best is None:
        raise RoombotsError(f"{store.path}: run {run_id} has no evaluations yet")
    name = row.robot if "robot_sha256" in row.settings else load_robot(row.robot).name  # /1: a path or name
    settings = EvaluationSettings.from_json(row.settings["evaluation"], source=f"{store.path}: run {run_id}")
    gait = Gait(robot=name, modes=dict(best.modes),
                R={k[2:]: v for k, v in best.params.items() if k.startswith("R:")},
                X={k[2:]: v for k, v in best.params.items() if k.startswith("X:")},
                psi={k[4:]: v for k, v in best.params.items() if k.startswith("psi:")})
    result = {"fitness": best.fitness, "status": best.status, "distance_m": best.distance_m,
              "physics_model_version": row.settings.get("physics_model_version")}  # None: not recorded
    return GaitFile(gait=gait, settings=settings, result=result), best


def run_summary(store: ExperimentStore, experiment: Experiment) -> dict[str, Any]:
    """The JSON summary of a run (``roombots gait optimize --json``)."""
    spec = experiment.spec
    doc: dict[str, Any] = {"run_id": experiment.run_id, "db": str(store.path), "robot": experiment.description.name,
                           "mode": spec.mode, "optimizer": spec.optimizer, "seed": spec.seed,
                           "particles": spec.particles, "iterations": spec.iterations,
                           "duration_s": spec.duration_s, "resumed": experiment.resumed,
                           "complete": experiment.done, "evaluations": store.count(experiment.run_id),
                           "new_evaluations": experiment.new_evaluations}
    if store.best(experiment.run_id) is None:
        return doc | {"best_speed_m_s": None, "best_modes": None, "best_gait": None}
    gait_file, best = best_gait_file(store, experiment.run_id)
    return doc | {"best_speed_m_s": best.fitness, "best_speed_cm_s": 100 * best.fitness,
                  "best_iteration": best.iteration, "best_particle": best.particle,
                  "best_status": best.status, "best_modes": dict(best.modes), "best_gait": gait_file.to_json()}
