"""Reading and validating robot files (YAML, format ``roombots-robot/1``; docs/robots.md).

Structure, types and ranges are the pydantic schema :class:`RobotFile`; what needs the whole
structure (socket and joint names, sockets used once, connectivity, loops, cells) is checked
in code. Every problem raises :class:`DescriptionError` with one line: ``FILE: ENTRY: PROBLEM``.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Annotated, Any

from pydantic import AfterValidator, Discriminator, Field, StrictInt, StrictStr, Tag

from roombots.errors import DescriptionError
from roombots.fileformat import Angle, Strict, Text, describe, fail, one_line, parse_yaml, read_text
from roombots.fileformat import validate as validate_schema
from roombots.lattice.faces import FACE_NAMES
from roombots.robot.assembly import Assembly, assemble, check_cells, check_loops
from roombots.robot.description import Dock, FormatTag, RobotDescription, Socket
from roombots.robot.module import (
    ACTIVE_CONNECTORS,
    HEMISPHERES,
    JOINT_NAMES,
    SOCKET_FACES,
    is_active,
    socket_owner,
)

BUILTIN_ROBOTS: tuple[str, ...] = ("module", "PAR", "PER", "SRS", "SRZ", "quad6", "quad6-7dof")
MAX_MODULES = 1000
"""Most modules a robot file may list (the pairwise cell check and MuJoCo grow with it)."""


def _module_name(name: str) -> str:
    if not name or "/" in name or not name.isprintable():
        raise ValueError(f"bad module name {describe(name)} (a non-empty printable string without '/')")
    return name


ModuleName = Annotated[StrictStr, AfterValidator(_module_name)]


class NamedModule(Strict):
    """A module written as a mapping, ``{name: A}``."""

    name: ModuleName


def _module_form(value: Any) -> str:
    return "@mapping" if isinstance(value, dict) else "@name"


ModuleEntry = Annotated[Annotated[ModuleName, Tag("@name")] | Annotated[NamedModule, Tag("@mapping")],
                        Discriminator(_module_form)]


class DockEntry(Strict):
    """A dock as written: two socket names and the connector rotation."""

    a: StrictStr
    b: StrictStr
    rotation: Annotated[StrictInt, Field(ge=0, le=3)] = 0
    """Quarter turns, 0..3 (docs/geometry.md)."""


class RobotFile(Strict):
    """Schema of a robot file: structure, types and ranges (docs/robots.md)."""

    format: FormatTag
    name: Annotated[StrictStr, Field(min_length=1)]
    description: Text = ""
    modules: Annotated[list[ModuleEntry], Field(min_length=1, max_length=MAX_MODULES)]
    docks: list[DockEntry] | None = None
    initial_angles: dict[StrictStr, Angle] | None = None
    """Joint -> angle (rad), |angle| <= ANGLE_LIMIT_RAD."""
    actuated: Annotated[list[StrictStr], Field(min_length=1)] | None = None
    """Driven joints; absent: all joints."""


def builtin_names() -> tuple[str, ...]:
    """Names of the robots shipped with the package."""
    return BUILTIN_ROBOTS


def load_robot(name_or_file: str | Path) -> RobotDescription:
    """A built-in robot by name (case-insensitive) or a robot YAML file, fully validated."""
    text_name = str(name_or_file)
    for name in BUILTIN_ROBOTS:
        if text_name.lower() == name.lower():
            res = resources.files("roombots.robot").joinpath(f"builtins/{name}.yaml")
            return parse_robot(res.read_text(encoding="utf-8"), source=f"builtin:{name}")
    path = Path(name_or_file)
    if not path.exists():
        raise fail(DescriptionError, str(path), "file", "no such robot file and no built-in robot of that "
                   f"name (built-ins: {', '.join(BUILTIN_ROBOTS)})")
    return parse_robot(read_text(path, error=DescriptionError), source=str(path))


def parse_robot(text: str, *, source: str = "<string>") -> RobotDescription:
    """Parse and validate a robot YAML document."""
    data = parse_yaml(text, source=source, error=DescriptionError)
    desc = _description(validate_schema(RobotFile, data, source=source, error=DescriptionError), source)
    validate(desc)
    return desc


def validate(desc: RobotDescription) -> Assembly:
    """Check connectivity, cells and loop docks; return the assembly at the initial pose."""
    try:
        assembly = assemble(desc)
        check_loops(desc, assembly)
        check_cells(desc, assembly)
    except DescriptionError as exc:
        raise DescriptionError(one_line(str(exc))) from None
    return assembly


def _fail(source: str, entry: str, problem: str) -> DescriptionError:
    return fail(DescriptionError, source, entry, problem)


def _description(doc: RobotFile, source: str) -> RobotDescription:
    modules = tuple(m if isinstance(m, str) else m.name for m in doc.modules)
    seen: set[str] = set()
    for i, name in enumerate(modules):
        if name in seen:
            raise _fail(source, f"modules[{i}]", f"module {name!r} is listed twice")
        seen.add(name)
    docks = tuple(_dock(entry, i, modules, source) for i, entry in enumerate(doc.docks or ()))
    _check_sockets_once(docks, source)
    joints = tuple(f"{m}/{j}" for m in modules for j in JOINT_NAMES)
    angles = dict(doc.initial_angles or {})
    for joint in angles:
        if joint not in joints:
            raise _fail(source, f"initial_angles.{joint}", "unknown joint (expected MODULE/M0|M1|M2)")
    return RobotDescription(name=doc.name, modules=modules, docks=docks, initial_angles=angles,
                            actuated=_actuated(doc.actuated, joints, source), source=source,
                            description=doc.description)


def _socket(text: str, modules: tuple[str, ...], source: str, entry: str) -> Socket:
    """``MOD/X0``, ``MOD/X1``, ``MOD/HEMISPHERE/FACE`` or ``MOD/CUBE/FACE`` (cube A or B)."""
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


def _dock(raw: DockEntry, index: int, modules: tuple[str, ...], source: str) -> Dock:
    entry = f"docks[{index}]"
    a = _socket(raw.a, modules, source, f"{entry}.a")
    b = _socket(raw.b, modules, source, f"{entry}.b")
    if a.module == b.module:
        raise _fail(source, entry, f"module {a.module} is docked to itself")
    if not (is_active(a.hemisphere, a.face) or is_active(b.hemisphere, b.face)):
        raise _fail(source, entry, f"neither {a} nor {b} is an active connector (X0 or X1)")
    return Dock(a=a, b=b, rotation=raw.rotation, index=index)


def _check_sockets_once(docks: tuple[Dock, ...], source: str) -> None:
    seen: dict[str, int] = {}
    for dock in docks:
        for s in (dock.a, dock.b):
            key = str(s)
            if key in seen:
                raise _fail(source, f"docks[{dock.index}]",
                            f"socket {key} is used twice (also in docks[{seen[key]}])")
            seen[key] = dock.index


def _actuated(raw: list[str] | None, joints: tuple[str, ...], source: str) -> tuple[str, ...]:
    if raw is None:
        return joints
    known = set(joints)
    for i, joint in enumerate(raw):
        if joint not in known:
            raise _fail(source, f"actuated[{i}]", f"unknown joint {joint!r} (expected MODULE/M0|M1|M2)")
        if joint in raw[:i]:
            raise _fail(source, f"actuated[{i}]", f"joint {joint} is listed twice")
    return tuple(raw)
