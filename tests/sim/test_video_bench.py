"""`roombots gait video`, `roombots bench eval` and gait-file errors, end to end (tiny runs)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import pytest

from roombots.cli.main import main
from roombots.robot.loader import load_robot
from roombots.sim.controller import GaitController
from roombots.sim.engine import GaitEngine
from roombots.sim.gait import GaitFile
from roombots.sim.random_gaits import random_gaits
from roombots.sim.settings import EvaluationSettings

SHORT = EvaluationSettings(duration_s=1.0, settle_s=0.2)


def _run(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
         *args: str | Path) -> tuple[int, str, str]:
    monkeypatch.setattr(sys, "argv", ["roombots", *map(str, args)])
    with pytest.raises(SystemExit) as exc:
        main()
    out, err = capsys.readouterr()
    code = exc.value.code
    return (code if isinstance(code, int) else 0 if code is None else 1), out, err


@pytest.fixture(scope="module")
def gait_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    gait = random_gaits(GaitController.build(load_robot("PER"), SHORT), 1, seed=5)[0]
    path = tmp_path_factory.mktemp("gait") / "per.json"
    GaitFile(gait=gait, settings=SHORT).save(path)
    return path


def test_video_writes_mp4_and_strip_and_resimulates_the_engine_fitness(gait_file: Path, tmp_path: Path) -> None:
    mp4, png = tmp_path / "g.mp4", tmp_path / "strip.png"
    # A fresh process: MUJOCO_GL must be chosen before mujoco is first imported, which other
    # test modules of this session may already have done.
    args = ["gait", "video", "PER", "--gait", gait_file, "-o", mp4, "--frames", png, "--fps", "5",
            "--width", "96", "--height", "64", "--json"]
    proc = subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *map(str, args)],
                          capture_output=True, text=True, timeout=120, env={**os.environ, "MUJOCO_GL": "egl"})
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    assert mp4.stat().st_size > 0 and mp4.read_bytes()[4:8] == b"ftyp"  # an ISO/mp4 container
    assert doc["frames"] == 6  # t = 0, 0.2, ..., 1.0 s
    strip = iio.imread(png)
    assert strip.shape == (2 * 64, 3 * 96, 3) and strip.std() > 0
    engine = GaitEngine.build(load_robot("PER"), SHORT, threads=1)
    from roombots.sim.gait import load_gait

    expected = engine.evaluate([load_gait(gait_file).gait])[0]
    engine.close()
    assert doc["fitness"] == expected.fitness and doc["status"] == expected.status


def test_bench_eval_json_keys(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(monkeypatch, capsys, "bench", "eval", "SRZ", "--json", "--gaits", "2",
                          "--repeats", "1", "--duration", "0.2", "--threads", "1")
    assert code == 0, err
    doc = json.loads(out)
    for key in ("engine_evals_per_s", "raw_evals_per_s", "ratio", "threads", "steps_per_eval", "timestep",
                "model_sha256"):
        assert key in doc
    assert doc["threads"] == 1 and doc["steps_per_eval"] == 100 and doc["timestep"] == 0.002
    assert len(doc["model_sha256"]) == 64 and doc["ratio"] > 0


def _broken(gait_file: Path, tmp_path: Path, how: str) -> Path:
    doc = json.loads(gait_file.read_text())
    joint = next(iter(doc["modes"]))
    if how == "unknown joint":
        doc["modes"]["Z/M9"] = "locked"
    elif how == "wrong mode":
        doc["modes"][joint] = "wiggle"
    else:  # missing parameter: an oscillating joint without its amplitude
        doc["modes"][joint] = "oscillation"
        doc["X"][joint] = 0.0
        doc["R"].pop(joint, None)
    path = tmp_path / f"{how.replace(' ', '_')}.json"
    path.write_text(json.dumps(doc))
    return path


@pytest.mark.parametrize("how", ["unknown joint", "wrong mode", "missing parameter"])
@pytest.mark.parametrize("command", ["eval", "video"])
def test_bad_gait_file_is_one_line_exit_2(how: str, command: str, gait_file: Path, tmp_path: Path,
                                          monkeypatch: pytest.MonkeyPatch,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    bad = _broken(gait_file, tmp_path, how)
    extra = ["-o", str(tmp_path / "x.mp4")] if command == "video" else []
    code, out, err = _run(monkeypatch, capsys, "gait", command, "PER", "--gait", bad, *extra)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and str(bad) in lines[0]
    assert not (tmp_path / "x.mp4").exists()
