"""CPG network files (JSON): read with full validation, write one batch member.

Format (see docs/cpg.md)::

    {"format": "roombots-cpg-network/1",            optional
     "description": "...",                          optional
     "oscillators": [{"name", "mode", "nu_hz", "R", "X", "a", ["phi0", "r0", "eps"]}, ...],
     "couplings":   [{"i", "j", "w", "psi"}, ...],  optional; adds w r_j sin(phi_j-phi_i-psi)
                                                    to oscillator i only
     "modulations": [{"t0", "t1", "oscillator", "param", "value"}, ...]}   optional

Angles in radians, times in seconds, frequencies in Hz. Every problem raises
:class:`~roombots.errors.GaitError` with a one-line message naming the file and the entry.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from roombots.cpg.network import MODULATED_PARAMS, Mode, Modulation, Network, make_network
from roombots.errors import GaitError

NETWORK_FORMAT = "roombots-cpg-network/1"
TOP_KEYS = {"format", "description", "oscillators", "couplings", "modulations"}
OSC_REQUIRED = ("name", "mode", "nu_hz", "R", "X", "a")
OSC_OPTIONAL = {"phi0": 0.0, "r0": 0.0, "eps": 0.0}
COUPLING_KEYS = ("i", "j", "w", "psi")
MODULATION_KEYS = ("t0", "t1", "oscillator", "param", "value")
BAD_NAME_CHARS = set(',"\'') | {" ", "\t", "\n", "\r"}


class _Where:
    """Builds the one-line error messages: ``FILE: ENTRY: PROBLEM``."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, entry: str, problem: str) -> GaitError:
        return GaitError(f"{self.source}: {entry}: {problem}")


def load_network(path: str | Path) -> Network:
    """Read and validate a network file (batch 1)."""
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise GaitError(f"{source}: cannot read the file: {exc.strerror}") from exc
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise GaitError(f"{source}: not valid JSON: {exc.msg} (line {exc.lineno})") from exc
    return parse_network(data, source=source)


def parse_network(data: object, *, source: str = "<network>") -> Network:
    """Validate the decoded JSON of a network file and build the network."""
    where = _Where(source)
    if not isinstance(data, Mapping):
        raise where.fail("top level", "expected a JSON object")
    _no_unknown_keys(data, TOP_KEYS, where, "top level")
    if "format" in data and data["format"] != NETWORK_FORMAT:
        raise where.fail("format", f"expected {NETWORK_FORMAT!r}, got {data['format']!r}")
    oscillators = _entries(data, "oscillators", where, required=True)
    if not oscillators:
        raise where.fail("oscillators", "the list is empty")
    rows = [_oscillator(entry, k, where) for k, entry in enumerate(oscillators)]
    names = [row["name"] for row in rows]
    for k, name in enumerate(names):
        if name in names[:k]:
            raise where.fail(f"oscillators[{k}] {name!r}", "duplicate name")
    index = {name: k for k, name in enumerate(names)}
    n = len(names)
    w, psi = np.zeros((n, n)), np.zeros((n, n))
    seen: set[tuple[int, int]] = set()
    for k, entry in enumerate(_entries(data, "couplings", where)):
        i, j, weight, lag = _coupling(entry, k, index, where)
        if (i, j) in seen:
            raise where.fail(_coupling_label(entry, k), "this direction i -> j is listed twice")
        seen.add((i, j))
        w[i, j], psi[i, j] = weight, lag
    modulations = tuple(
        _modulation(entry, k, index, where)
        for k, entry in enumerate(_entries(data, "modulations", where))
    )
    try:
        return make_network(
            names=names,
            modes=[int(Mode.from_label(row["mode"])) for row in rows],
            nu_hz=[row["nu_hz"] for row in rows],
            R=[row["R"] for row in rows],
            X=[row["X"] for row in rows],
            a=[row["a"] for row in rows],
            eps=[row["eps"] for row in rows],
            phi0=[row["phi0"] for row in rows],
            r0=[row["r0"] for row in rows],
            w=w,
            psi=psi,
            modulations=modulations,
        )
    except ValueError as exc:  # a constraint checked by Network itself
        raise where.fail("network", str(exc)) from exc


def _no_unknown_keys(
    entry: Mapping[str, Any], allowed: set[str], where: _Where, label: str
) -> None:
    unknown = sorted(set(entry) - allowed)
    if unknown:
        known = ", ".join(sorted(allowed))
        raise where.fail(label, f"unknown key {unknown[0]!r} (allowed: {known})")


def _entries(
    data: Mapping[str, Any], key: str, where: _Where, *, required: bool = False
) -> list[Any]:
    if key not in data:
        if required:
            raise where.fail(key, "missing (a list is required)")
        return []
    value = data[key]
    if not isinstance(value, list):
        raise where.fail(key, f"expected a list, got {type(value).__name__}")
    return value


def _object(entry: object, label: str, where: _Where) -> Mapping[str, Any]:
    if not isinstance(entry, Mapping):
        raise where.fail(label, f"expected an object, got {type(entry).__name__}")
    return entry


def _number(entry: Mapping[str, Any], key: str, label: str, where: _Where) -> float:
    if key not in entry:
        raise where.fail(label, f"missing parameter {key!r}")
    value = entry[key]
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise where.fail(label, f"{key} must be a number, got {json.dumps(value)}")
    number = float(value)
    if not math.isfinite(number):
        raise where.fail(label, f"{key} must be finite, got {value}")
    return number


def _text(entry: Mapping[str, Any], key: str, label: str, where: _Where) -> str:
    if key not in entry:
        raise where.fail(label, f"missing parameter {key!r}")
    value = entry[key]
    if not isinstance(value, str):
        raise where.fail(label, f"{key} must be a string, got {json.dumps(value)}")
    return value


def _oscillator(entry: object, k: int, where: _Where) -> dict[str, Any]:
    label = f"oscillators[{k}]"
    obj = _object(entry, label, where)
    if isinstance(obj.get("name"), str):
        label = f"oscillators[{k}] {obj['name']!r}"
    _no_unknown_keys(obj, set(OSC_REQUIRED) | set(OSC_OPTIONAL), where, label)
    name = _text(obj, "name", label, where)
    if not name or BAD_NAME_CHARS & set(name):
        raise where.fail(label, "name must be non-empty, without spaces, commas or quotes")
    mode = _text(obj, "mode", label, where)
    if mode not in {m.label for m in Mode}:
        raise where.fail(label, f"mode must be oscillation, rotation or locked, got {mode!r}")
    row: dict[str, Any] = {"name": name, "mode": mode}
    for key in OSC_REQUIRED[2:]:
        row[key] = _number(obj, key, label, where)
    for key, default in OSC_OPTIONAL.items():
        row[key] = _number(obj, key, label, where) if key in obj else default
    if row["a"] <= 0:
        raise where.fail(label, f"a must be > 0, got {row['a']}")
    for key in ("R", "r0"):
        if row[key] < 0:
            raise where.fail(label, f"{key} must be >= 0, got {row[key]}")
    if row["eps"] <= -1:
        raise where.fail(label, f"eps must be > -1, got {row['eps']}")
    return row


def _coupling_label(entry: object, k: int) -> str:
    if isinstance(entry, Mapping) and isinstance(entry.get("i"), str):
        return f"couplings[{k}] ({entry.get('i')} <- {entry.get('j')})"
    return f"couplings[{k}]"


def _coupling(
    entry: object, k: int, index: Mapping[str, int], where: _Where
) -> tuple[int, int, float, float]:
    label = _coupling_label(entry, k)
    obj = _object(entry, label, where)
    _no_unknown_keys(obj, set(COUPLING_KEYS), where, label)
    ends = []
    for key in ("i", "j"):
        name = _text(obj, key, label, where)
        if name not in index:
            raise where.fail(label, f"{key} names an unknown oscillator {name!r}")
        ends.append(index[name])
    if ends[0] == ends[1]:
        raise where.fail(label, "i and j are the same oscillator")
    return ends[0], ends[1], _number(obj, "w", label, where), _number(obj, "psi", label, where)


def _modulation(entry: object, k: int, index: Mapping[str, int], where: _Where) -> Modulation:
    label = f"modulations[{k}]"
    obj = _object(entry, label, where)
    _no_unknown_keys(obj, set(MODULATION_KEYS), where, label)
    name = _text(obj, "oscillator", label, where)
    if name not in index:
        raise where.fail(label, f"oscillator names an unknown oscillator {name!r}")
    param = _text(obj, "param", label, where)
    if param not in MODULATED_PARAMS:
        known = ", ".join(MODULATED_PARAMS)
        raise where.fail(label, f"param must be one of {known}, got {param!r}")
    t0, t1 = _number(obj, "t0", label, where), _number(obj, "t1", label, where)
    if not t1 > t0:
        raise where.fail(label, f"needs t1 > t0, got t0={t0}, t1={t1}")
    value = _number(obj, "value", label, where)
    if param == "R" and value < 0:
        raise where.fail(label, f"an R value must be >= 0, got {value}")
    return Modulation(t0=t0, t1=t1, oscillator=name, param=param, value=value)  # type: ignore[arg-type]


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
