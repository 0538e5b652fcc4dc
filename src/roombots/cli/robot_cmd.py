"""``roombots robots``, ``roombots robot show|export|render``, ``roombots metamodule shapes``."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import typer
from rich.table import Table

from roombots.cli.apps import app, metamodule_app, robot_app
from roombots.cli.common import emit_json, out_console
from roombots.errors import RoombotsError
from roombots.robot.loader import builtin_names, load_robot
from roombots.robot.module import JOINT_BY_NAME


@app.command("robots")
def robots(json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """List the built-in robots."""
    rows = []
    for name in builtin_names():
        d = load_robot(name)
        rows.append({"name": name, "modules": len(d.modules), "actuated": len(d.actuated),
                     "description": d.description})
    if json_out:
        emit_json({"robots": rows})
        return
    table = Table(title="built-in robots")
    for col in ("name", "modules", "actuated", "description"):
        table.add_column(col)
    for r in rows:
        table.add_row(str(r["name"]), str(r["modules"]), str(r["actuated"]), str(r["description"]))
    out_console.print(table)


def robot_summary(name_or_file: str) -> dict[str, object]:
    """The facts ``robot show`` prints (SI units)."""
    d = load_robot(name_or_file)
    limits = {j: JOINT_BY_NAME[j.split("/")[1]] for j in d.joints}
    return {
        "name": d.name,
        "source": d.source,
        "modules": len(d.modules),
        "joints": len(d.joints),
        "module_names": list(d.modules),
        "joint_names": list(d.joints),
        "actuated": list(d.actuated),
        "mass_kg": 1.4 * len(d.modules),
        "torque_limits_nm": {j: s.torque_limit_nm for j, s in limits.items()},
        "speed_limits_rad_s": {j: s.speed_limit_rad_s for j, s in limits.items()},
        "initial_angles_rad": {j: d.initial_angle(j) for j in d.joints},
        "docks": [{"a": str(k.a), "b": str(k.b), "rotation": k.rotation} for k in d.docks],
    }


@robot_app.command("show")
def show(name_or_file: str = typer.Argument(..., metavar="NAME_OR_FILE"),
         json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """Modules, joints, actuated joints, mass, torque and speed limits."""
    s = robot_summary(name_or_file)
    if json_out:
        emit_json(s)
        return
    out_console.print(f"[bold]{s['name']}[/bold]  ({s['source']})")
    out_console.print(f"modules {s['modules']}, joints {s['joints']}, mass {s['mass_kg']:.1f} kg")
    table = Table()
    for col in ("joint", "actuated", "torque limit (Nm)", "speed limit (rad/s)", "initial (rad)"):
        table.add_column(col)
    torque = s["torque_limits_nm"]
    speed = s["speed_limits_rad_s"]
    init = s["initial_angles_rad"]
    assert isinstance(torque, dict) and isinstance(speed, dict) and isinstance(init, dict)
    for j in s["joint_names"]:  # type: ignore[attr-defined]
        table.add_row(j, "yes" if j in s["actuated"] else "", f"{torque[j]:.1f}",  # type: ignore[operator]
                      f"{speed[j]:.3f}", f"{init[j]:.4f}")
    out_console.print(table)


@robot_app.command("export")
def export(name_or_file: str = typer.Argument(..., metavar="NAME_OR_FILE"),
           output: Path = typer.Option(..., "-o", "--output", help="MJCF file to write.")) -> None:
    """Write the MJCF that the gait evaluation simulates (loads in plain mujoco)."""
    from roombots.physics.model import RobotModel

    rm = RobotModel.build(load_robot(name_or_file))
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(rm.xml)
    out_console.print(f"wrote {output} (sha256 {rm.sha256[:12]})", highlight=False)


@robot_app.command("render")
def render(name_or_file: str = typer.Argument(..., metavar="NAME_OR_FILE"),
           output: Path = typer.Option(..., "-o", "--output", help="PNG file to write."),
           width: int = typer.Option(640, help="Image width (px)."),
           height: int = typer.Option(480, help="Image height (px)."),
           azimuth: float = typer.Option(135.0, help="Camera azimuth (deg)."),
           elevation: float = typer.Option(-25.0, help="Camera elevation (deg)."),
           angle: list[str] = typer.Option([], "--angle", help="Pose override JOINT=DEG (repeatable).")) -> None:
    """Offscreen rendering of the robot, standing on the floor (initial pose, or --angle)."""
    import mujoco

    from roombots.physics.model import RobotModel
    from roombots.physics.render import CameraView, render_png

    if width <= 0 or height <= 0:
        raise RoombotsError(f"--width/--height must be positive, got {width}x{height}")
    desc = load_robot(name_or_file)
    overrides = dict(desc.initial_angles)
    for item in angle:
        joint, _, deg = item.partition("=")
        if joint not in desc.joints:
            raise RoombotsError(f"--angle {item}: unknown joint {joint!r} (joints: {', '.join(desc.joints)})")
        try:
            overrides[joint] = math.radians(float(deg))
        except ValueError:
            raise RoombotsError(f"--angle {item}: angle must be a number of degrees") from None
    desc = dataclasses.replace(desc, initial_angles=overrides)
    rm = RobotModel.build(desc)
    data = mujoco.MjData(rm.model)
    mujoco.mj_forward(rm.model, data)
    render_png(rm.model, data, output, CameraView(azimuth_deg=azimuth, elevation_deg=elevation,
                                                  width=width, height=height))
    out_console.print(f"wrote {output}", highlight=False)


@metamodule_app.command("shapes")
def shapes(type_name: str = typer.Argument(..., metavar="TYPE", help="PAR, SRS, PER or SRZ."),
           json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """Number of lattice configurations of each shape (I, L, S, U, 3D-S)."""
    from roombots.robot.metamodule import MetamoduleType
    from roombots.robot.shapes import shape_counts

    try:
        kind = MetamoduleType.parse(type_name)
    except ValueError as exc:
        raise RoombotsError(str(exc)) from None
    counts = shape_counts(kind)
    doc = {"type": kind.name, "configurations": sum(counts.values()), "shapes": counts}
    if json_out:
        emit_json(doc)
        return
    table = Table(title=f"{kind.name}: {doc['configurations']} lattice configurations")
    table.add_column("shape")
    table.add_column("configurations", justify="right")
    for k, v in counts.items():
        table.add_row(k, str(v))
    out_console.print(table)
