"""Robot descriptions: any structure of Roombots modules (the data behind a robot YAML file)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Final, Literal, get_args

FormatTag = Literal["roombots-robot/1"]
"""The ``format:`` value of robot files (the schema's type); bump on incompatible changes."""
FORMAT: Final[str] = get_args(FormatTag)[0]
"""Format tag of robot files, as a string."""


@dataclass(frozen=True, kw_only=True)
class Socket:
    """One socket: a face of a hemisphere of a module (names as at home pose)."""

    module: str
    hemisphere: str
    """``outer0``, ``inner0``, ``inner1`` or ``outer1``."""
    face: str
    """Face in the module frame at home: ``+x`` ... ``-z``."""

    def __str__(self) -> str:
        return f"{self.module}/{self.hemisphere}/{self.face}"


@dataclass(frozen=True, kw_only=True)
class Dock:
    """Two sockets latched face to face; at least one is an active connector (X0 or X1).

    ``rotation`` (quarter turns, 0..3) turns module ``b`` right-handed about the outward normal
    of ``a``'s face, starting from the pose where the two faces' reference tangents agree
    (``lattice.faces.face_tangent``). For A/X1 -> B/X0 this is the metamodule dock rotation k.
    """

    a: Socket
    b: Socket
    rotation: int = 0
    index: int = 0
    """Position of the dock in the file (for error messages)."""


@dataclass(frozen=True, kw_only=True)
class RobotDescription:
    """A robot: modules, docks, initial joint angles (rad) and actuated joints."""

    name: str
    modules: tuple[str, ...]
    docks: tuple[Dock, ...]
    initial_angles: dict[str, float] = field(default_factory=dict)
    """Joint name (``<module>/M0``) -> angle in radians; unlisted joints start at 0."""
    actuated: tuple[str, ...] = ()
    """Joints driven by the controller (one oscillator each); others hold their initial angle."""
    source: str = "<memory>"
    """Where the description came from (file path or ``builtin:NAME``)."""
    description: str = ""

    @property
    def joints(self) -> tuple[str, ...]:
        """All joint names, module by module: ``<module>/M0``, ``/M1``, ``/M2``."""
        return tuple(f"{m}/{j}" for m in self.modules for j in ("M0", "M1", "M2"))

    def initial_angle(self, joint: str) -> float:
        """Initial angle of a joint in radians."""
        return self.initial_angles.get(joint, 0.0)
