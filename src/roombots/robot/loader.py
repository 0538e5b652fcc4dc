"""Reading and validating robot files (YAML, format ``roombots-robot/1``; docs/robots.md).

Every problem raises :class:`DescriptionError` with one line: ``FILE: ENTRY: PROBLEM``.
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from roombots.errors import DescriptionError
from roombots.lattice.faces import FACE_NAMES
from roombots.robot.assembly import Assembly, assemble, check_cells, check_loops
from roombots.robot.description import FORMAT, Dock, RobotDescription, Socket
from roombots.robot.module import (
    ACTIVE_CONNECTORS,
    HEMISPHERES,
    JOINT_NAMES,
    SOCKET_FACES,
    is_active,
    socket_owner,
)

BUILTIN_ROBOTS: tuple[str, ...] = ("module", "PAR", "PER", "SRS", "SRZ", "quad6", "quad6-7dof")


def builtin_names() -> tuple[str, ...]:
    """Names of the robots shipped with the package."""
    return BUILTIN_ROBOTS


def load_robot(name_or_file: str | Path) -> RobotDescription:
    """A built-in robot by name (case-insensitive) or a robot YAML file, fully validated."""
    text_name = str(name_or_file)
    for name in BUILTIN_ROBOTS:
        if text_name.lower() == name.lower():
            res = resources.files("roombots.robot").joinpath(f"builtins/{name}.yaml")
            return parse_robot(res.read_text(), source=f"builtin:{name}")
    path = Path(name_or_file)
    if not path.exists():
        raise DescriptionError(
            f"{path}: no such robot file and no built-in robot of that name "
            f"(built-ins: {', '.join(BUILTIN_ROBOTS)})")
    return parse_robot(path.read_text(), source=str(path))


def parse_robot(text: str, *, source: str = "<string>") -> RobotDescription:
    """Parse and validate a robot YAML document."""
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "yaml"
        raise DescriptionError(f"{source}: {where}: not valid YAML") from None
    desc = _description(data, source)
    validate(desc)
    return desc


def validate(desc: RobotDescription) -> Assembly:
    """Check connectivity, cells and loop docks; return the assembly at the initial pose."""
    assembly = assemble(desc)
    check_loops(desc, assembly)
    check_cells(desc, assembly)
    return assembly


def _fail(source: str, entry: str, problem: str) -> DescriptionError:
    return DescriptionError(f"{source}: {entry}: {problem}")


def _description(data: Any, source: str) -> RobotDescription:
    if not isinstance(data, dict):
        raise _fail(source, "document", "must be a mapping with keys format, name, modules, docks")
    known = {"format", "name", "description", "modules", "docks", "initial_angles", "actuated"}
    for key in data:
        if key not in known:
            raise _fail(source, str(key), f"unknown key (expected one of {', '.join(sorted(known))})")
    if data.get("format") != FORMAT:
        raise _fail(source, "format", f"must be {FORMAT!r}, got {data.get('format')!r}")
    name = data.get("name")
    if not isinstance(name, str) or not name:
        raise _fail(source, "name", "missing or not a string")
    modules = _modules(data.get("modules"), source)
    docks = tuple(_dock(entry, i, modules, source) for i, entry in enumerate(data.get("docks") or []))
    _check_sockets_once(docks, source)
    joints = {f"{m}/{j}" for m in modules for j in JOINT_NAMES}
    angles = _angles(data.get("initial_angles") or {}, joints, source)
    actuated = _actuated(data.get("actuated"), modules, joints, source)
    return RobotDescription(name=name, modules=modules, docks=docks, initial_angles=angles,
                            actuated=actuated, source=source,
                            description=str(data.get("description", "")))


def _modules(raw: Any, source: str) -> tuple[str, ...]:
    if not isinstance(raw, list) or not raw:
        raise _fail(source, "modules", "must be a non-empty list of module names")
    names: list[str] = []
    for i, item in enumerate(raw):
        name = item.get("name") if isinstance(item, dict) else item
        if not isinstance(name, str) or not name or "/" in name:
            raise _fail(source, f"modules[{i}]", f"bad module name {name!r} (a string without '/')")
        if name in names:
            raise _fail(source, f"modules[{i}]", f"module {name!r} is listed twice")
        names.append(name)
    return tuple(names)


def _socket(text: Any, modules: tuple[str, ...], source: str, entry: str) -> Socket:
    """``MOD/X0``, ``MOD/X1``, ``MOD/HEMISPHERE/FACE`` or ``MOD/CUBE/FACE`` (cube A or B)."""
    if not isinstance(text, str):
        raise _fail(source, entry, f"socket must be a string like 'A/X1' or 'A/outer1/+x', got {text!r}")
    parts = text.split("/")
    if parts[0] not in modules:
        raise _fail(source, entry, f"unknown module {parts[0]!r} in socket {text!r}")
    if len(parts) == 2 and parts[1] in ACTIVE_CONNECTORS:
        hemi, face = ACTIVE_CONNECTORS[parts[1]]
        return Socket(module=parts[0], hemisphere=hemi, face=face)
    if len(parts) != 3:
        raise _fail(source, entry, f"bad socket {text!r} (MOD/X0, MOD/X1, MOD/HEMISPHERE/FACE or MOD/A|B/FACE)")
    _, where, face = parts
    if face not in FACE_NAMES:
        raise _fail(source, entry, f"unknown face {face!r} in socket {text!r} (one of {', '.join(FACE_NAMES)})")
    if where in ("A", "B"):
        try:
            where = socket_owner(face, where)
        except KeyError:
            raise _fail(source, entry, f"face {face} of cube {parts[1]} is internal, not a socket") from None
    if where not in HEMISPHERES:
        raise _fail(source, entry, f"unknown hemisphere {where!r} in socket {text!r}")
    if face not in SOCKET_FACES[where]:
        raise _fail(source, entry, f"hemisphere {where} has no socket {face} "
                    f"(its sockets: {', '.join(SOCKET_FACES[where])})")
    return Socket(module=parts[0], hemisphere=where, face=face)


def _dock(raw: Any, index: int, modules: tuple[str, ...], source: str) -> Dock:
    entry = f"docks[{index}]"
    if not isinstance(raw, dict) or "a" not in raw or "b" not in raw:
        raise _fail(source, entry, "a dock needs keys a and b (sockets) and optionally rotation")
    extra = set(raw) - {"a", "b", "rotation"}
    if extra:
        raise _fail(source, entry, f"unknown key {sorted(extra)[0]!r}")
    a = _socket(raw["a"], modules, source, entry)
    b = _socket(raw["b"], modules, source, entry)
    if a.module == b.module:
        raise _fail(source, entry, f"module {a.module} is docked to itself")
    rotation = raw.get("rotation", 0)
    if not isinstance(rotation, int) or isinstance(rotation, bool) or not 0 <= rotation <= 3:
        raise _fail(source, entry, f"rotation must be an integer 0..3 (quarter turns), got {rotation!r}")
    if not (is_active(a.hemisphere, a.face) or is_active(b.hemisphere, b.face)):
        raise _fail(source, entry, f"neither {a} nor {b} is an active connector (X0 or X1)")
    return Dock(a=a, b=b, rotation=rotation, index=index)


def _check_sockets_once(docks: tuple[Dock, ...], source: str) -> None:
    seen: dict[str, int] = {}
    for dock in docks:
        for s in (dock.a, dock.b):
            key = str(s)
            if key in seen:
                raise _fail(source, f"docks[{dock.index}]",
                            f"socket {key} is used twice (also in docks[{seen[key]}])")
            seen[key] = dock.index


def _angles(raw: Any, joints: set[str], source: str) -> dict[str, float]:
    if not isinstance(raw, dict):
        raise _fail(source, "initial_angles", "must be a mapping joint -> angle in radians")
    out: dict[str, float] = {}
    for joint, value in raw.items():
        if joint not in joints:
            raise _fail(source, f"initial_angles.{joint}", "unknown joint (expected MODULE/M0|M1|M2)")
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise _fail(source, f"initial_angles.{joint}", f"angle must be a finite number (rad), got {value!r}")
        out[joint] = float(value)
    return out


def _actuated(raw: Any, modules: tuple[str, ...], joints: set[str], source: str) -> tuple[str, ...]:
    if raw is None:
        return tuple(f"{m}/{j}" for m in modules for j in JOINT_NAMES)
    if not isinstance(raw, list):
        raise _fail(source, "actuated", "must be a list of joint names")
    out: list[str] = []
    for i, joint in enumerate(raw):
        if joint not in joints:
            raise _fail(source, f"actuated[{i}]", f"unknown joint {joint!r} (expected MODULE/M0|M1|M2)")
        if joint in out:
            raise _fail(source, f"actuated[{i}]", f"joint {joint} is listed twice")
        out.append(joint)
    return tuple(out)
