"""The piece under a seat load: which cells are the seat, the load's resultant and moment, and a
loaded metamodule lying on the floor (its weight and the load go into the floor, not the servos)."""

from __future__ import annotations

import numpy as np

from roombots.assembly.execute import ExecutionOptions, Executor
from roombots.assembly.frames import point_m
from roombots.assembly.load import apply_load, load_points, seat_cells
from roombots.assembly.plan import plan_of_events
from roombots.lattice.cells import CELL_EDGE_M
from roombots.robot.metamodule import MetamoduleType

from .conftest import single_step_events


def _layers(layers: list[list[str]]) -> set[tuple[int, int, int]]:
    return {(x, y, z) for z, rows in enumerate(layers) for y, row in enumerate(rows)
            for x, ch in enumerate(row) if ch == "#"}


def test_seat_cells_of_chair_and_stool() -> None:
    chair = _layers([["#..#", "....", "....", "#..#"], ["####"] * 4, ["....", "....", "....", "####"],
                     ["....", "....", "....", "####"], ["....", "....", "....", "####"]])
    seat = seat_cells(chair)
    assert len(seat) == 12 and {c[2] for c in seat} == {1} and all(c[1] < 3 for c in seat)  # not under the back
    stool = _layers([["#..#", "#..#"], ["#..#", "#..#"], ["####", "####"]])
    assert seat_cells(stool) == tuple(sorted(c for c in stool if c[2] == 2))
    assert seat_cells({(0, 0, 0), (0, 0, 1), (1, 0, 0), (1, 0, 1)}) == ((0, 0, 1), (1, 0, 1))  # tie: higher


def test_load_resultant_and_moment_are_the_face_centre_forces() -> None:
    ex = Executor(plan_of_events(single_step_events(MetamoduleType.SRZ)), ExecutionOptions())
    state = ex.plan.placed[0]
    cells = seat_cells(state.cube_cells())
    assert len(cells) == 4  # lying: every cube's top face
    points = load_points(ex.am, ex.data, [state], cells, 700.0)
    apply_load(ex.data, points, 0.5)
    f = ex.data.xfrc_applied
    assert np.allclose(f[:, :3].sum(axis=0), [0.0, 0.0, -350.0])
    moment = sum(np.cross(ex.data.xipos[b], f[b, :3]) + f[b, 3:] for b in range(ex.am.model.nbody))
    want = sum(np.cross(point_m(c) + [0, 0, CELL_EDGE_M / 2], [0.0, 0.0, -350.0 / 4]) for c in cells)
    assert np.allclose(moment, want, atol=1e-9)


def test_a_loaded_lying_metamodule_stands_on_the_floor() -> None:
    result = Executor(plan_of_events(single_step_events(MetamoduleType.SRZ)),
                      ExecutionOptions(hold_s=1.0, load_n=700.0, load_s=1.0)).run()
    assert result.success and result.load is not None
    load = result.load
    assert len(load.seat_cells) == 4 and load.total_n == 700.0
    assert load.max_deflection_m < 0.001  # the floor carries it (contact compliance only)
    assert load.max_latch_force_n < 700.0 + 30.0  # no latch can carry more than the load and the weight
    assert not load.joints_at_limit
    doc = result.to_json()["load"]
    assert set(doc) >= {"total_n", "seat_cells", "max_deflection_m", "max_latch_force_n", "max_latch_moment_nm",
                        "max_torque_nm", "torque_limit_nm", "joints_at_limit"}
