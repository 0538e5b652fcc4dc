"""``roombots demo``: the main job on embedded defaults."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from roombots.cli.apps import app
from roombots.cli.common import err_console, out_console
from roombots.paper.demo.cube import demo_cube


def check_and_render_builtins(out_dir: Path) -> list[dict[str, object]]:
    """Build every built-in robot in MuJoCo, let it stand 2 s, check it, render a picture."""
    import mujoco
    import numpy as np

    from roombots.physics.model import RobotModel, has_collision
    from roombots.physics.render import render_png
    from roombots.robot.loader import builtin_names, load_robot

    rows = []
    for name in builtin_names():
        rm = RobotModel.build(load_robot(name))
        m, d = rm.model, mujoco.MjData(rm.model)
        d.ctrl[:] = rm.initial_ctrl()
        mujoco.mj_forward(m, d)
        start = d.site_xpos.copy()
        for _ in range(int(2.0 / m.opt.timestep)):
            mujoco.mj_step(m, d)
        drift = float(np.abs(d.site_xpos - start).max())
        ok = bool(np.all(np.isfinite(d.qpos))) and drift < 1e-3 and not has_collision(m, d)
        picture = render_png(m, d, out_dir / f"{name}.png")
        rows.append({"robot": name, "stable": ok, "drift_m": drift, "picture": str(picture)})
        err_console.print(f"{name:>11}: {'ok' if ok else 'UNSTABLE'}  drift {drift * 1e3:.3f} mm  -> {picture}")
    return rows


def random_search_per(out_dir: Path, *, quick: bool) -> dict[str, object]:
    """A short random search for a PER gait, its best gait file, video and snapshot strip."""
    from roombots.robot.loader import load_robot
    from roombots.sim.engine import GaitEngine
    from roombots.sim.gait import GaitFile
    from roombots.sim.random_gaits import random_gaits
    from roombots.sim.settings import EvaluationSettings

    settings = EvaluationSettings(duration_s=4.0 if quick else 12.0, settle_s=1.0 if quick else 2.0)
    engine = GaitEngine.build(load_robot("PER"), settings)
    gaits = random_gaits(engine.controller, 8 if quick else 64, seed=2010)
    results = engine.evaluate(gaits)
    k = max(range(len(gaits)), key=lambda i: results[i].fitness)
    gait_path = out_dir / "PER_random_best.json"
    GaitFile(gait=gaits[k], settings=settings, result=results[k].to_json()).save(gait_path)
    video = gait_video(engine, gaits[k], out_dir / "PER_random_best", quick=quick)
    engine.close()
    return {"robot": "PER", "gaits": len(gaits), "best_speed_m_s": results[k].fitness,
            "gait_file": str(gait_path), **video}


def gait_video(engine: object, gait: object, stem: Path, *, quick: bool) -> dict[str, str]:
    """mp4 and snapshot strip of one gait."""
    from roombots.viz.video import VideoOptions, record_gait, strip, write_mp4, write_png

    options = VideoOptions(fps=10.0 if quick else 25.0, width=320 if quick else 640, height=240 if quick else 480)
    video = record_gait(engine, gait, options)  # type: ignore[arg-type]
    mp4 = write_mp4(video.frames, stem.with_suffix(".mp4"), video.fps)
    png = write_png(strip(video, 6), stem.with_name(stem.name + "_frames.png"))
    return {"video": str(mp4), "frames": str(png)}


def hybrid_per(out_dir: Path, *, quick: bool) -> dict[str, object]:
    """A short fully hybrid optimisation of PER and its best gait's video."""
    from roombots.paper.demo.hybrid_per import demo_hybrid_per
    from roombots.robot.loader import load_robot
    from roombots.sim.engine import GaitEngine
    from roombots.sim.gait import load_gait

    summary = demo_hybrid_per(out_dir, quick=quick)
    gf = load_gait(Path(str(summary["gait_file"])))
    engine = GaitEngine.build(load_robot("PER"), gf.settings)
    summary.update(gait_video(engine, gf.gait, out_dir / "PER_hybrid_best", quick=quick))
    engine.close()
    return summary


@app.command("demo")
def demo(out: Path = typer.Option(Path("roombots-demo"), "-o", "--out", help="Output folder."),
         quick: bool = typer.Option(False, help="Smallest budgets (for tests).")) -> None:
    """Build, check and render every built-in robot (and run the other demos as they land)."""
    out.mkdir(parents=True, exist_ok=True)
    err_console.print("[bold]robots[/bold]: build, stand 2 s on the floor, render")
    report: dict[str, object] = {"robots": check_and_render_builtins(out / "robots")}
    err_console.print("[bold]gait[/bold]: random search for a PER gait, video")
    report["random_search"] = random_search_per(out / "gaits", quick=quick)
    err_console.print(f"  best {100 * float(report['random_search']['best_speed_m_s']):.1f} cm/s")  # type: ignore[index]
    err_console.print("[bold]gait[/bold]: hybrid PSO of PER, video")
    report["hybrid"] = hybrid_per(out / "gaits", quick=quick)
    err_console.print(f"  best {100 * float(report['hybrid']['best_speed_m_s']):.1f} cm/s")  # type: ignore[index]
    err_console.print("[bold]reconfig[/bold]: 4 SRZ metamodules assemble the cube")
    report["reconfig"] = demo_cube(out / "reconfig")
    (out / "report.json").write_text(json.dumps(report, indent=2))
    out_console.print(f"demo written to {out}/ (report.json)", highlight=False)
