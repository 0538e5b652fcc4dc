"""``roombots robots``, ``roombots robot show|export|render``, ``roombots metamodule shapes``."""

from __future__ import annotations

import dataclasses
import math
from importlib import resources
from pathlib import Path
from typing import Any

import typer

from roombots.cli import common
from roombots.cli.apps import app, metamodule_app, robot_app
from roombots.cli.common import IMAGE_SUFFIXES, check_count, check_output, check_range, emit_json
from roombots.errors import RoombotsError

MAX_PIXELS = 8192
"""Largest rendered image side (pixels)."""
MAX_ANGLE_DEG = 3600.0
"""Pose overrides lie within +-10 turns (deg)."""


BUILTINS = ("module", "PAR", "PER", "SRS", "SRZ", "quad6", "quad6-7dof")
"""The built-in robots, in listing order (``roombots.robot.loader.BUILTIN_ROBOTS``; a test keeps
them equal: ``robots`` reads the shipped files without the loader, to start fast)."""


def builtin_listing() -> list[dict[str, Any]]:
    """Name, module count, actuated-joint count and description of each built-in robot, read
    straight from the shipped YAML files (validated by the loader's tests; all joints are
    actuated where a file lists none)."""
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    rows = []
    for name in BUILTINS:
        text = resources.files("roombots.robot").joinpath(f"builtins/{name}.yaml").read_text(encoding="utf-8")
        doc = yaml.load(text, Loader=loader)  # noqa: S506 (a safe loader)
        modules = len(doc["modules"])
        rows.append({"name": name, "modules": modules, "actuated": len(doc.get("actuated") or ()) or 3 * modules,
                     "description": str(doc.get("description", ""))})
    return rows


@app.command("robots")
def robots(json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """List the built-in robots."""
    rows = builtin_listing()
    if json_out:
        emit_json({"robots": rows})
        return
    width = max(len(str(r["name"])) for r in rows)
    typer.echo(f"{'name':<{width}}  modules  actuated  description")  # plain text: no rich to load
    for r in rows:
        typer.echo(f"{r['name']:<{width}}  {r['modules']:>7}  {r['actuated']:>8}  {r['description']}")


def robot_summary(name_or_file: str) -> dict[str, object]:
    """The facts ``robot show`` prints (SI units)."""
    from roombots.robot.loader import load_robot
    from roombots.robot.module import JOINT_BY_NAME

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
    from rich.table import Table

    s = robot_summary(name_or_file)
    if json_out:
        emit_json(s)
        return
    common.out_console.print(f"[bold]{s['name']}[/bold]  ({s['source']})")
    common.out_console.print(f"modules {s['modules']}, joints {s['joints']}, mass {s['mass_kg']:.1f} kg")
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
    common.out_console.print(table)


@robot_app.command("export")
def export(name_or_file: str = typer.Argument(..., metavar="NAME_OR_FILE"),
           output: Path = typer.Option(..., "-o", "--output", help="MJCF file to write.")) -> None:
    """Write the MJCF that the gait evaluation simulates (loads in plain mujoco)."""
    from roombots.physics.model import RobotModel
    from roombots.robot.loader import load_robot

    check_output(output, flag="-o", suffixes=(".xml",))
    rm = RobotModel.build(load_robot(name_or_file))
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(rm.xml)
    common.out_console.print(f"wrote {output} (sha256 {rm.sha256[:12]})", highlight=False)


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
    from roombots.robot.loader import load_robot

    check_output(output, flag="-o", suffixes=IMAGE_SUFFIXES)
    check_count(width, flag="--width", maximum=MAX_PIXELS)
    check_count(height, flag="--height", maximum=MAX_PIXELS)
    check_range(azimuth, flag="--azimuth", low=-360.0, high=360.0, unit="deg")
    check_range(elevation, flag="--elevation", low=-90.0, high=90.0, unit="deg")
    desc = load_robot(name_or_file)
    overrides = dict(desc.initial_angles)
    for item in angle:
        joint, _, deg = item.partition("=")
        if joint not in desc.joints:
            raise RoombotsError(f"--angle {item}: unknown joint {joint!r} (joints: {', '.join(desc.joints)})")
        try:
            value = float(deg)
        except ValueError:
            raise RoombotsError(f"--angle {item}: angle must be a number of degrees") from None
        check_range(value, flag=f"--angle {joint}", low=-MAX_ANGLE_DEG, high=MAX_ANGLE_DEG, unit="deg")
        overrides[joint] = math.radians(value)
    desc = dataclasses.replace(desc, initial_angles=overrides)
    rm = RobotModel.build(desc)
    data = mujoco.MjData(rm.model)
    mujoco.mj_forward(rm.model, data)
    render_png(rm.model, data, output, CameraView(azimuth_deg=azimuth, elevation_deg=elevation,
                                                  width=width, height=height))
    common.out_console.print(f"wrote {output}", highlight=False)


@metamodule_app.command("shapes")
def shapes(type_name: str = typer.Argument(..., metavar="TYPE", help="PAR, SRS, PER or SRZ."),
           json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """Number of lattice configurations of each shape (I, L, S, U, 3D-S)."""
    from rich.table import Table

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
    common.out_console.print(table)
