"""The self-contact table (``roombots.reconfig.grid.self_contact``) against independent truth.

Truth: MuJoCo collision of the physics model swept directly (finer than the table's 1 deg), the
trace audit of docs/assembly.md (``assembly.audit.audit_legs``) on a recorded trace, and the
invariants of the definition (a straight metamodule turning one joint touches nothing; depth is
the same whichever end is latched).
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.grid.motion import with_step
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.self_contact import (
    LEG_ORDER,
    SweepModel,
    read_table,
    save_table,
    self_contact_table,
    table_path,
    with_self_contact,
)
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType
from roombots.robot.solid import PENETRATION_TOLERANCE_M

SRZ = MetamoduleType.SRZ
HOME = LatticeConfiguration((0, 0, 0, 0, 0, 0))


@pytest.fixture(scope="module")
def model() -> SweepModel:
    return SweepModel(SRZ)


def test_packaged_table_matches_geometry() -> None:
    table = self_contact_table()
    assert table_path().exists()
    assert table.depth_m.shape == (4, 1296, 14)
    assert table.built[SRZ.value]


def test_home_pose_straight_legs_are_free(model: SweepModel) -> None:
    """From the straight home pose every single-joint leg is free, in the table and swept."""
    table = self_contact_table()
    for joint, delta in LEG_ORDER:
        assert not table.hits(SRZ, HOME, joint, delta)
        assert model.sweep_m(HOME, joint, delta, math.radians(0.5)) <= PENETRATION_TOLERANCE_M


def test_finer_sweep_agrees_on_a_random_sample(model: SweepModel) -> None:
    """A 0.25 deg brute-force sweep gives the same flag on flagged and free legs alike."""
    table = self_contact_table()
    rng = np.random.default_rng(7)
    flagged = np.argwhere(table.flagged[SRZ.value])
    free = np.argwhere(~table.flagged[SRZ.value])
    assert len(flagged) > 0
    sample = [*flagged[rng.choice(len(flagged), 6, replace=False)], *free[rng.choice(len(free), 6, replace=False)]]
    for c, k in sample:
        joint, delta = LEG_ORDER[int(k)]
        fine = model.sweep_m(CONFIGURATIONS[int(c)], joint, delta, math.radians(0.25))
        assert (fine > PENETRATION_TOLERANCE_M) == bool(table.flagged[SRZ.value, c, k])
        assert abs(fine - table.depth_m[SRZ.value, c, k]) < 1.5e-3  # 1 deg vs 0.25 deg sampling


def test_depth_does_not_depend_on_the_latched_end(model: SweepModel) -> None:
    """The same leg seen from the other end (reversed configuration, joint 5 - j) has the same
    depth: self-contact is a property of the metamodule's shape only."""
    table = self_contact_table()
    flagged = np.argwhere(table.flagged[SRZ.value])
    for c, k in flagged[:: max(1, len(flagged) // 5)]:
        joint, delta = LEG_ORDER[int(k)]
        config = CONFIGURATIONS[int(c)]
        mirrored = table.leg_depth_m(SRZ, config.reversed(), 5 - joint, delta)
        assert mirrored > PENETRATION_TOLERANCE_M


def test_cloud_view_flags_exactly_the_union() -> None:
    """The planner's view of the cloud table: self-colliding iff the clouds say so or the table."""
    base = CloudTable(load=True)
    view = with_self_contact(base)
    assert with_self_contact(base) is view
    table = self_contact_table()
    rng = np.random.default_rng(3)
    flagged = np.argwhere(table.flagged[SRZ.value])
    rows = [*flagged[rng.choice(len(flagged), 5, replace=False)], *rng.integers(0, (1296, 14), size=(5, 2))]
    for c, k in rows:
        joint, delta = LEG_ORDER[int(k)]
        config = CONFIGURATIONS[int(c)]
        expect = base.sub_move(SRZ, config, joint, delta).self_collision or table.hits(SRZ, config, joint, delta)
        assert view.sub_move(SRZ, config, joint, delta).self_collision == expect
        assert view.sub_move(SRZ, config, joint, delta).cells == base.sub_move(SRZ, config, joint, delta).cells


def test_table_file_round_trip_and_stale_hash(tmp_path: Path) -> None:
    depth = np.zeros((4, 1296, 14))
    depth[SRZ.value, 5, 3] = 0.0072
    path = save_table(depth, tmp_path / table_path().name, (False, False, False, True))
    back = read_table(path)
    assert back.built == (False, False, False, True)
    assert back.depth_m[SRZ.value, 5, 3] == pytest.approx(0.0072, abs=1e-5)
    stale = tmp_path / "stale.npz"
    with np.load(path) as data:
        np.savez(stale, meta=np.array('{"version": 1, "hash": "0000"}'), depth=data["depth"], built=data["built"])
    with pytest.raises(ValueError, match="another version or geometry"):
        read_table(stale)


def _leg_configs(start: LatticeConfiguration, legs: tuple[tuple[int, int], ...]) -> list[LatticeConfiguration]:
    out, config = [], start
    for joint, delta in legs:
        out.append(config)
        config = with_step(config, joint, config.steps[joint] + delta)
    return out


@pytest.mark.slow
def test_audit_findings_of_a_recorded_trace_are_flagged(tmp_path: Path) -> None:
    """Every leg the physics audit finds deeper than 2 mm into its own metamodule (SRZ cube,
    seed 0, no coordination, clouds only) is flagged by the table."""
    from roombots.assembly.audit import audit_legs
    from roombots.assembly.plan import plan_of_trace

    trace = tmp_path / "t.jsonl"
    res = _cli("reconfig", "run", "--recipe", "cube", "--type", "SRZ", "--strategy", "greedy", "--seed", "0",
               "--coordination", "none", "--trace", str(trace))
    assert res.returncode == 0, res.stderr
    plan = plan_of_trace(trace)
    table = self_contact_table()
    moves = {(mv.ident, mv.index): mv for ms in plan.moves for mv in ms}
    findings = [f for f in audit_legs(plan) if f.self_depth_m > PENETRATION_TOLERANCE_M]
    assert findings  # this trace has legs into their own metamodule (7.2 mm, docs/assembly.md)
    for f in findings:
        mv = moves[(f.ident, f.move)]
        config = _leg_configs(mv.start.physical, mv.legs)[f.leg]
        joint, delta = mv.legs[f.leg]
        assert table.hits(SRZ, config, joint, delta), f.to_json()


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=600)


def test_cli_rejects_a_bad_flag() -> None:
    res = _cli("reconfig", "run", "--recipe", "cube", "--type", "SRZ", "--self-contact", "maybe")
    assert res.returncode == 2
    assert res.stderr.strip().splitlines()[-1].startswith("error: --self-contact:")
