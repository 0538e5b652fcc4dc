"""``roombots reproduce fig11 / fig12``: snapshot strips of a gait, their speed equal to the
gait's evaluation, and bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from roombots.paper.snapshots import packaged_gait
from roombots.robot.loader import load_robot
from roombots.sim.engine import GaitEngine
from roombots.sim.gait import load_gait

ROOMBOTS = str(Path(sys.executable).parent / "roombots")


def cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([ROOMBOTS, *args], capture_output=True, text=True, timeout=600)


def short_copy(src: Path, dst: Path, duration_s: float = 3.0) -> Path:
    doc = json.loads(src.read_text())
    doc["evaluation"].update(duration_s=duration_s, settle_s=1.0)
    dst.write_text(json.dumps(doc))
    return dst


def test_fig11_strip_of_a_gait(tmp_path: Path) -> None:
    gait = short_copy(packaged_gait("fig11"), tmp_path / "short.json")
    out = tmp_path / "fig11.png"
    res = cli("reproduce", "fig11", "--gait", str(gait), "--frames", "3", "-o", str(out), "--json")
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert out.stat().st_size > 10_000 and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    gf = load_gait(gait)
    engine = GaitEngine.build(load_robot("PER"), gf.settings)
    try:  # the strip's run is the gait's evaluation
        assert doc["speed_m_s"] == engine.evaluate([gf.gait])[0].fitness
    finally:
        engine.close()
    assert len(doc["times_s"]) == 3 and doc["times_s"][0] >= 1.0 and doc["times_s"][-1] <= 3.0
    assert doc["com_displacement_m"][0] == [0.0, 0.0]


def test_packaged_gaits_are_gait_files() -> None:
    for figure, robot in (("fig11", "PER"), ("fig12", "quad6")):
        gf = load_gait(packaged_gait(figure))
        assert gf.gait.robot == robot and gf.result is not None and "physics_model_version" in gf.result


def test_fig12_bad_input(tmp_path: Path) -> None:
    res = cli("reproduce", "fig12", "--gait", str(tmp_path / "none.json"), "-o", str(tmp_path / "f.png"))
    assert res.returncode == 2 and "--gait" in res.stderr and len(res.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "f.png").exists()
    res = cli("reproduce", "fig12", "--frames", "0", "-o", str(tmp_path / "f.png"))
    assert res.returncode == 2 and "--frames" in res.stderr
