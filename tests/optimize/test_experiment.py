"""The experiment driver on a real robot: budget, exact re-evaluation, resume, CLI errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

import roombots.cli.gait_cmd  # noqa: F401  (registers gait eval)
import roombots.cli.optimize_cmd  # noqa: F401  (registers the commands)
from roombots.cli.apps import app
from roombots.errors import RoombotsError
from roombots.optimize.runs.experiment import Experiment, RunSpec, best_gait_file
from roombots.optimize.runs.store import DONE, ExperimentStore
from roombots.paper.demo.hybrid_per import demo_hybrid_per
from roombots.paper.demo.profiles import QUICK
from roombots.robot.loader import load_robot
from roombots.sim.engine import GaitEngine

SPEC = RunSpec(robot="PER", mode="hybrid", seed=11, particles=4, iterations=3, duration_s=0.6)


def _table(store: ExperimentStore, run_id: int) -> list[tuple[object, ...]]:
    return [(e.iteration, e.particle, json.dumps(e.modes), json.dumps(e.params), e.fitness)
            for e in store.evaluations(run_id)]


def test_budget_and_exact_best(tmp_path: Path) -> None:
    with ExperimentStore.open(tmp_path / "r.db") as store:
        with Experiment.create(store, SPEC) as exp:
            exp.run()
            run_id = exp.run_id
            assert exp.optimizer.best is not None
            opt_best = exp.optimizer.best.fitness
        assert store.count(run_id) == 4 * 3 and store.run(run_id).status == DONE
        gait_file, best = best_gait_file(store, run_id)
        assert best.fitness == opt_best
    # independent re-evaluation of the stored gait, alone in its batch
    engine = GaitEngine.build(load_robot("PER"), gait_file.settings, threads=1)
    assert engine.evaluate([gait_file.gait])[0].fitness == best.fitness
    engine.close()


def test_step_by_step_resume_matches(tmp_path: Path) -> None:
    with ExperimentStore.open(tmp_path / "a.db") as a:
        with Experiment.create(a, SPEC) as exp:
            exp.run()
        full = _table(a, exp.run_id)
    with ExperimentStore.open(tmp_path / "b.db") as b:
        with Experiment.create(b, SPEC) as exp:
            exp.step()
        run_id = exp.run_id
        with Experiment.open(b, SPEC) as again:  # a new process would do exactly this
            assert again.run_id == run_id and again.resumed and again.optimizer.iteration == 1
            again.run()
        assert _table(b, run_id) == full
        with Experiment.open(b, SPEC) as done:
            done.run()
            assert done.new_evaluations == 0
        with pytest.raises(RoombotsError, match="other settings"):
            Experiment.resume(b, run_id, RunSpec(robot="PER", mode="hybrid", seed=12, particles=4, iterations=3,
                                                 duration_s=0.6))


def test_cli_json_and_gait_eval_agree(tmp_path: Path) -> None:
    db = tmp_path / "runs.db"
    runner = CliRunner()
    res = runner.invoke(app, ["gait", "optimize", "PER", "--mode", "oscillation", "--particles", "3",
                              "--iterations", "2", "--seed", "2", "--db", str(db), "--duration", "0.6", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["evaluations"] == 6 and set(doc["best_modes"].values()) == {"oscillation"}
    gait = tmp_path / "g.json"
    gait.write_text(json.dumps(doc["best_gait"]))
    ev = runner.invoke(app, ["gait", "eval", "PER", "--gait", str(gait), "--json"])
    assert ev.exit_code == 0, ev.output
    assert json.loads(ev.stdout)["fitness"] == doc["best_speed_m_s"]
    best = tmp_path / "best.json"
    res = runner.invoke(app, ["gait", "best", "--db", str(db), "-o", str(best)])
    assert res.exit_code == 0, res.output
    assert json.loads(best.read_text())["result"]["fitness"] == doc["best_speed_m_s"]
    res = runner.invoke(app, ["gait", "export", "--db", str(db), "-o", str(tmp_path / "e.csv")])
    assert res.exit_code == 0 and len((tmp_path / "e.csv").read_text().splitlines()) == 7


@pytest.mark.parametrize("extra", [["--mode", "sprint"], ["--mode", "hybrid", "--fix", "Z/M9=locked"],
                                   ["--mode", "hybrid", "--particles", "1"], ["--mode", "hybrid", "--iterations", "0"],
                                   ["--mode", "oscillation", "--fix", "A/M0=rotation"],
                                   ["--mode", "hybrid", "--fix", "A/M0"], ["--mode", "hybrid", "--optimizer", "ga"],
                                   ["--mode", "hybrid", "--duration", "0"]])
def test_cli_bad_inputs_raise_user_errors(tmp_path: Path, extra: list[str]) -> None:
    res = CliRunner().invoke(app, ["gait", "optimize", "PER", "--seed", "1", "--db", str(tmp_path / "x.db"), *extra])
    assert res.exit_code != 0 and isinstance(res.exception, RoombotsError)
    assert "\n" not in str(res.exception)
    with ExperimentStore.open(tmp_path / "x.db") as store:
        assert store.runs() == []  # nothing stored for a rejected run


def test_demo_writes_best_gait(tmp_path: Path) -> None:
    doc = demo_hybrid_per(tmp_path, QUICK)
    gait = json.loads(Path(doc["gait_file"]).read_text())
    assert gait["robot"] == "PER" and gait["result"]["fitness"] == doc["best_speed_m_s"]
