"""CPG network files (JSON): read with full validation, write one batch member.

Format (see docs/cpg.md)::

    {"format": "roombots-cpg-network/1",            optional
     "description": "...",                          optional
     "oscillators": [{"name", "mode", "nu_hz", "R", "X", "a", ["phi0", "r0", "eps"]}, ...],
     "couplings":   [{"i", "j", "w", "psi"}, ...],  optional; adds w r_j sin(phi_j-phi_i-psi)
                                                    to oscillator i only
     "modulations": [{"t0", "t1", "oscillator", "param", "value"}, ...]}   optional

Angles in radians, times in seconds, frequencies in Hz. Structure, types and ranges are the
schema :class:`NetworkDocument` (docs/cpg.md); names (unique, known, no self coupling, one entry
per direction) are checked in code. Every problem raises :class:`~roombots.errors.GaitError`
with a one-line message naming the file and the entry.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any, Final, Literal, get_args

import numpy as np
from pydantic import AfterValidator, Field, StrictStr, ValidationInfo, field_validator

from roombots.cpg.network import Mode, Modulation, Network, make_network
from roombots.errors import GaitError
from roombots.fileformat import (
    ANGLE_LIMIT_RAD,
    Amplitude,
    Angle,
    Strict,
    Text,
    describe,
    fail,
    parse_json,
    read_text,
    validate,
)

NetworkFormatTag = Literal["roombots-cpg-network/1"]
NETWORK_FORMAT: Final[str] = get_args(NetworkFormatTag)[0]
BAD_NAME_CHARS = set(',"\'') | {" ", "\t", "\n", "\r"}
FREQUENCY_LIMIT_HZ = 100.0
"""Largest |nu| of a network file (Hz); the paper's CPG runs at 0.26 Hz."""
RATE_LIMIT = 1000.0
"""Largest gain a and |coupling weight w| of a network file (1/s, rad/s)."""
DRIFT_LIMIT = 10.0
"""Largest clock drift eps (dimensionless; eps > -1: a clock cannot stop)."""

Frequency = Annotated[float, Field(ge=0.0, le=FREQUENCY_LIMIT_HZ)]


def _name(name: str) -> str:
    if not name or BAD_NAME_CHARS & set(name) or not name.isprintable():
        raise ValueError(f"must be non-empty, without spaces, commas or quotes, got {describe(name)}")
    return name


class Oscillator(Strict):
    """One oscillator (eqs. 3-5): mode, nu (Hz), R, X (rad), a (1/s), initial state, drift."""

    name: Annotated[StrictStr, AfterValidator(_name)]
    mode: Literal["oscillation", "rotation", "locked"]
    nu_hz: Frequency
    R: Amplitude
    X: Angle
    a: Annotated[float, Field(gt=0.0, le=RATE_LIMIT)]
    phi0: Angle = 0.0
    r0: Amplitude = 0.0
    eps: Annotated[float, Field(gt=-1.0, le=DRIFT_LIMIT)] = 0.0


class Coupling(Strict):
    """``w r_j sin(phi_j - phi_i - psi)`` added to oscillator i (w in rad/s, psi in rad)."""

    i: StrictStr
    j: StrictStr
    w: Annotated[float, Field(ge=-RATE_LIMIT, le=RATE_LIMIT)]
    psi: Angle


class ModulationEntry(Strict):
    """Hold ``param`` of ``oscillator`` at ``value`` during [t0, t1) (s)."""

    t0: float
    t1: float
    oscillator: StrictStr
    param: Literal["nu_hz", "R", "X"]
    value: float

    @field_validator("t1")
    @classmethod
    def _window(cls, t1: float, info: ValidationInfo) -> float:
        t0 = info.data.get("t0")
        if t0 is not None and not t1 > t0:
            raise ValueError(f"needs t1 > t0, got t0={t0}, t1={t1}")
        return t1

    @field_validator("value")
    @classmethod
    def _in_range(cls, value: float, info: ValidationInfo) -> float:
        low, high = {"nu_hz": (0.0, FREQUENCY_LIMIT_HZ), "R": (0.0, ANGLE_LIMIT_RAD)}.get(
            info.data.get("param", ""), (-ANGLE_LIMIT_RAD, ANGLE_LIMIT_RAD))
        if not low <= value <= high:
            raise ValueError(f"{info.data.get('param')} must lie in [{low:g}, {high:g}], got {value}")
        return value


class NetworkDocument(Strict):
    """Schema of a network file (docs/cpg.md)."""

    format: NetworkFormatTag = "roombots-cpg-network/1"
    description: Text = ""
    oscillators: Annotated[list[Oscillator], Field(min_length=1)]
    couplings: list[Coupling] = Field(default_factory=list)
    modulations: list[ModulationEntry] = Field(default_factory=list)


def load_network(path: str | Path) -> Network:
    """Read and validate a network file (batch 1)."""
    source = str(path)
    return parse_network(parse_json(read_text(Path(path), error=GaitError), source=source, error=GaitError),
                         source=source)


def parse_network(data: object, *, source: str = "<network>") -> Network:
    """Validate the decoded JSON of a network file and build the network."""
    doc = validate(NetworkDocument, data, source=source, error=GaitError)
    names = [o.name for o in doc.oscillators]
    index: dict[str, int] = {}
    for k, name in enumerate(names):
        if name in index:
            raise fail(GaitError, source, f"oscillators[{k}].name", f"duplicate name {name!r}")
        index[name] = k
    known = f"(oscillators: {', '.join(names)})"
    n = len(names)
    w, psi = np.zeros((n, n)), np.zeros((n, n))
    seen: set[tuple[int, int]] = set()
    for k, c in enumerate(doc.couplings):
        for key in ("i", "j"):
            if getattr(c, key) not in index:
                raise fail(GaitError, source, f"couplings[{k}].{key}",
                           f"unknown oscillator {getattr(c, key)!r} {known}")
        i, j = index[c.i], index[c.j]
        if i == j:
            raise fail(GaitError, source, f"couplings[{k}]", f"i and j are the same oscillator {c.i!r}")
        if (i, j) in seen:
            raise fail(GaitError, source, f"couplings[{k}]", f"the direction {c.i} <- {c.j} is listed twice")
        seen.add((i, j))
        w[i, j], psi[i, j] = c.w, c.psi
    for k, m in enumerate(doc.modulations):
        if m.oscillator not in index:
            raise fail(GaitError, source, f"modulations[{k}].oscillator",
                       f"unknown oscillator {m.oscillator!r} {known}")
    osc = doc.oscillators
    try:
        return make_network(
            names=names, modes=[int(Mode.from_label(o.mode)) for o in osc],
            nu_hz=[o.nu_hz for o in osc], R=[o.R for o in osc], X=[o.X for o in osc], a=[o.a for o in osc],
            eps=[o.eps for o in osc], phi0=[o.phi0 for o in osc], r0=[o.r0 for o in osc], w=w, psi=psi,
            modulations=tuple(Modulation(t0=m.t0, t1=m.t1, oscillator=m.oscillator, param=m.param, value=m.value)
                              for m in doc.modulations),
        )
    except ValueError as exc:  # a constraint checked by Network itself
        raise fail(GaitError, source, "network", str(exc)) from exc


def network_to_json(
    network: Network, *, member: int = 0, description: str = ""
) -> dict[str, Any]:
    """The file content (a JSON-ready dict) of one batch member; pairs with w = 0 are left out."""
    b = member
    oscillators = [
        {
            "name": name,
            "mode": Mode(int(network.modes[b, i])).label,
            "nu_hz": float(network.nu_hz[b, i]),
            "R": float(network.R[b, i]),
            "X": float(network.X[b, i]),
            "a": float(network.a[b, i]),
            "phi0": float(network.phi0[b, i]),
            "r0": float(network.r0[b, i]),
            "eps": float(network.eps[b, i]),
        }
        for i, name in enumerate(network.names)
    ]
    couplings = [
        {"i": network.names[i], "j": network.names[j], "w": float(network.w[b, i, j]),
         "psi": float(network.psi[b, i, j])}
        for i, j in zip(*np.nonzero(network.w[b]), strict=True)
    ]
    modulations = [
        {"t0": m.t0, "t1": m.t1, "oscillator": m.oscillator, "param": m.param, "value": m.value}
        for m in network.modulations
    ]
    out: dict[str, Any] = {"format": NETWORK_FORMAT}
    if description:
        out["description"] = description
    out.update(oscillators=oscillators, couplings=couplings, modulations=modulations)
    return out


def save_network(
    network: Network, path: str | Path, *, member: int = 0, description: str = ""
) -> None:
    """Write one batch member as a network file (floats at full precision)."""
    content = network_to_json(network, member=member, description=description)
    Path(path).write_text(json.dumps(content, indent=2) + "\n", encoding="utf-8")
