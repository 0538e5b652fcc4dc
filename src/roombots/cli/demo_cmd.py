"""``roombots demo``: the main job on embedded defaults."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from roombots.cli.apps import app
from roombots.cli.common import err_console, out_console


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


@app.command("demo")
def demo(out: Path = typer.Option(Path("roombots-demo"), "-o", "--out", help="Output folder."),
         quick: bool = typer.Option(False, help="Smallest budgets (for tests).")) -> None:
    """Build, check and render every built-in robot (and run the other demos as they land)."""
    out.mkdir(parents=True, exist_ok=True)
    err_console.print("[bold]robots[/bold]: build, stand 2 s on the floor, render")
    report: dict[str, object] = {"robots": check_and_render_builtins(out / "robots")}
    (out / "report.json").write_text(json.dumps(report, indent=2))
    out_console.print(f"demo written to {out}/ (report.json)", highlight=False)
