"""Table 1 in physics (``reproduce table1 --physics``): the disagreement it reports, its resumable
folder, its table; one whole experiment (lattice and MuJoCo) in the slow run."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from roombots.paper.table1 import experiments
from roombots.paper.table1_physics import (
    PhysicsTask,
    disagreement,
    experiment_name,
    physics_markdown,
    physics_record,
    physics_totals,
    run_physics_task,
    sweep_folder,
)
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.run.policy import PAPER, RunPolicy


def _physics(**over: Any) -> dict[str, Any]:
    doc: dict[str, Any] = {"success": True, "moves": 3, "moves_failed": 0, "latch_failures": 0,
                           "physical_collisions": 0, "self_collisions": 0, "max_cell_error_m": 0.001,
                           "max_move_cell_error_m": 0.001, "max_torque_nm": {"outer": 6.0, "centre": 4.0},
                           "simulated_s": 10.0, "wall_s": 1.0, "failures": [], "cell_errors_m": [0.001, 0.0005],
                           "latched": [True, True], "move_records": []}
    return {**doc, **over}


def _lattice(exp_index: int, success: bool = True) -> dict[str, Any]:
    e = experiments()[exp_index]
    return {"type": e.kind.name, "strategy": e.strategy.value, "initial": e.initial + 1, "success": success,
            "deadlock": not success, "collisions": 0, "average_moves": 1.5, "moves_per_metamodule": [2, 1]}


def test_disagreement_names_the_first_failed_move() -> None:
    records = [{"id": 1, "move": 4, "start_s": 50.0}, {"id": 0, "move": 2, "start_s": 20.0}]
    failures = [{"id": 1, "move": 4, "trace_line": 90, "reason": "latch X0 -> world refused: 6.8 mm, 1.0 deg"},
                {"id": 0, "move": 2, "trace_line": 40, "reason": "leg 0 (B/M1 -90 deg): torque limit"}]
    why = disagreement(_lattice(0), _physics(success=False, failures=failures, move_records=records))
    assert why.startswith("metamodule 0 move 2 (trace line 40)") and "torque limit" in why


def test_disagreement_cell_error_and_agreement() -> None:
    far = _physics(success=False, cell_errors_m=[0.001, 0.0061], max_cell_error_m=0.0061)
    assert disagreement(_lattice(0), far) == "metamodule 1 ends 6.1 mm from its cells (limit 5 mm)"
    assert disagreement(_lattice(0), _physics()) == ""
    row = physics_record(_lattice(0), _physics())
    assert row["assembled_in_physics"] and row["physics"]["moves"] == 3
    assert not physics_record(_lattice(0, success=False), _physics())["assembled_in_physics"]


def test_folder_per_policy() -> None:
    root = Path("/r")
    assert sweep_folder(root, RunPolicy()) == sweep_folder(root, RunPolicy())
    others = {sweep_folder(root, p) for p in (RunPolicy(), PAPER, RunPolicy(drift=0.2),
                                               RunPolicy(coordination=Coordination.RESERVE, self_contact=False))}
    assert len(others) == 4


def test_finished_record_is_read_back_not_rerun(tmp_path: Path) -> None:
    idx = 5
    row = physics_record(_lattice(idx), _physics())
    (tmp_path / f"{experiment_name(experiments()[idx])}.json").write_text(json.dumps(row))
    assert run_physics_task(PhysicsTask(index=idx, folder=str(tmp_path))) == row  # no lattice run, no MuJoCo
    assert not list(tmp_path.glob("*.jsonl"))


def test_markdown_rows_in_paper_order() -> None:
    rows = [physics_record(_lattice(i), _physics()) for i in (35, 0, 9)]
    md = physics_markdown(rows).splitlines()
    assert len(md) == 2 + 3
    assert [line.split(" | ")[0].strip("| ") for line in md[2:]] == ["PAR", "PER", "SRZ"]
    t = physics_totals(rows)
    assert t["experiments"] == 3 and t["assembled_in_physics"] == 3


@pytest.mark.slow
def test_one_experiment_on_the_lattice_and_in_physics(tmp_path: Path) -> None:
    idx = next(i for i, e in enumerate(experiments())
               if (e.kind.name, e.strategy.value, e.initial) == ("SRZ", "slope", 0))
    row = run_physics_task(PhysicsTask(index=idx, folder=str(tmp_path)))
    p = row["physics"]
    trace = tmp_path / "SRZ-slope-1.jsonl"
    assert trace.exists()
    starts = sum('"event":"move_start"' in line for line in trace.read_text().splitlines())
    # every recorded move is executed unless a metamodule stopped on a failure
    assert p["moves"] == starts or p["moves_failed"] > 0
    assert p["max_torque_nm"]["outer"] <= 7.0 + 1e-9 and p["max_torque_nm"]["centre"] <= 5.0 + 1e-9
    assert (row["disagreement"] == "") == p["success"]
    assert run_physics_task(PhysicsTask(index=idx, folder=str(tmp_path))) == row


def test_cli_reads_a_finished_sweep(tmp_path: Path) -> None:
    import subprocess
    import sys

    folder = sweep_folder(tmp_path, RunPolicy())
    folder.mkdir(parents=True)
    for i, e in enumerate(experiments()):
        (folder / f"{experiment_name(e)}.json").write_text(json.dumps(physics_record(_lattice(i), _physics())))
    main = [sys.executable, "-c", "from roombots.cli.main import main; main()", "reproduce", "table1", "--physics",
            "--physics-dir", str(tmp_path), "--workers", "1"]
    out = subprocess.run([*main, "--json"], capture_output=True, text=True, check=True)
    doc = json.loads(out.stdout)  # exactly one JSON document
    assert len(doc["experiments"]) == 36 and doc["totals"]["assembled_in_physics"] == 36
    assert doc["folder"] == str(folder)
    bad = subprocess.run([*main, "--scheduler", "tcp://127.0.0.1:1"], capture_output=True, text=True)
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "--scheduler" in bad.stderr
