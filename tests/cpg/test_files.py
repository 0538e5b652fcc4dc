"""Network files: what a valid file means, round trips, and one-line errors for bad files."""

from __future__ import annotations

import copy
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from roombots.cpg.files import load_network, save_network
from roombots.cpg.network import Mode
from roombots.errors import GaitError

GOOD: dict[str, Any] = {
    "format": "roombots-cpg-network/1",
    "description": "two joints",
    "oscillators": [
        {"name": "a", "mode": "oscillation", "nu_hz": 0.26, "R": 0.5, "X": 0.1, "a": 10},
        {"name": "b", "mode": "rotation", "nu_hz": 0.3, "R": 1, "X": 0, "a": 5, "phi0": 1.5,
         "r0": 0.2, "eps": 0.01},
    ],
    "couplings": [{"i": "a", "j": "b", "w": 2, "psi": 0.7}],
    "modulations": [{"t0": 1, "t1": 2, "oscillator": "b", "param": "nu_hz", "value": 0.6}],
}


def _write(tmp_path: Path, data: Any, name: str = "net.json") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else json.dumps(data))
    return path


def test_good_file(tmp_path: Path) -> None:
    net = load_network(_write(tmp_path, GOOD))
    assert net.names == ("a", "b") and net.batch == 1
    assert net.modes.tolist() == [[Mode.OSCILLATION, Mode.ROTATION]]
    np.testing.assert_allclose(net.R, [[0.5, 1.0]])
    np.testing.assert_allclose(net.phi0, [[0.0, 1.5]])  # defaults phi0 = r0 = eps = 0
    np.testing.assert_allclose(net.eps, [[0.0, 0.01]])
    # The coupling acts on i only: a is pulled by b, b is not pulled by a.
    assert net.w[0, 0, 1] == 2.0 and net.w[0, 1, 0] == 0.0 and net.psi[0, 0, 1] == 0.7
    assert net.modulations[0].param == "nu_hz" and net.modulations[0].oscillator == "b"


def test_round_trip(tmp_path: Path) -> None:
    net = load_network(_write(tmp_path, GOOD))
    out = tmp_path / "again.json"
    save_network(net, out)
    again = load_network(out)
    for name in ("modes", "nu_hz", "R", "X", "a", "w", "psi", "eps", "phi0", "r0"):
        np.testing.assert_array_equal(getattr(net, name), getattr(again, name))
    assert again.modulations == net.modulations


def _edit(change: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    data = copy.deepcopy(GOOD)
    change(data)
    return data


BAD: list[tuple[str, Callable[[dict[str, Any]], None], str]] = [
    ("unknown coupling name", lambda d: d["couplings"][0].update(j="zz"),
     "couplings[0].j: unknown oscillator 'zz' (oscillators: a, b)"),
    ("wrong mode", lambda d: d["oscillators"][1].update(mode="spin"),
     "oscillators[1].mode: must be 'oscillation', 'rotation' or 'locked', got \"spin\""),
    ("missing parameter", lambda d: d["oscillators"][0].pop("a"),
     "oscillators[0].a: missing"),
    ("non-numeric", lambda d: d["oscillators"][0].update(R="big"),
     "oscillators[0].R: must be a finite number, got \"big\""),
    ("boolean", lambda d: d["oscillators"][0].update(nu_hz=True),
     "oscillators[0].nu_hz: must be a finite number, got true"),
    ("null", lambda d: d["couplings"][0].update(psi=None), "couplings[0].psi: must be a finite number, got null"),
    ("typo key", lambda d: d["oscillators"][0].update(nu=0.3), "oscillators[0].nu: unknown key (allowed: name, "),
    ("duplicate name", lambda d: d["oscillators"][1].update(name="a"),
     "oscillators[1].name: duplicate name 'a'"),
    ("a not positive", lambda d: d["oscillators"][0].update(a=0), "oscillators[0].a: must be > 0, got 0"),
    ("negative R", lambda d: d["oscillators"][0].update(R=-1), "oscillators[0].R: must be >= 0, got -1"),
    ("stopped clock", lambda d: d["oscillators"][0].update(eps=-1), "oscillators[0].eps: must be > -1"),
    ("self coupling", lambda d: d["couplings"][0].update(j="a"), "the same oscillator"),
    ("twice", lambda d: d["couplings"].append(dict(d["couplings"][0])), "listed twice"),
    ("bad param", lambda d: d["modulations"][0].update(param="a"),
     "modulations[0].param: must be 'nu_hz', 'R' or 'X', got \"a\""),
    ("empty window", lambda d: d["modulations"][0].update(t1=1), "needs t1 > t0"),
    ("modulated unknown", lambda d: d["modulations"][0].update(oscillator="q"),
     "unknown oscillator 'q'"),
    ("no oscillators", lambda d: d.pop("oscillators"), "oscillators: missing"),
    ("empty oscillators", lambda d: d.update(oscillators=[]), "oscillators: must have at least 1 item"),
    ("couplings not a list", lambda d: d.update(couplings={}), "couplings: must be a list"),
    ("bad format", lambda d: d.update(format="v2"), "format: must be 'roombots-cpg-network/1', got \"v2\""),
    ("name with comma", lambda d: d["oscillators"][0].update(name="a,b"), "without spaces"),
]


@pytest.mark.parametrize(("case", "change", "message"), BAD, ids=[b[0] for b in BAD])
def test_bad_files(tmp_path: Path, case: str, change: Callable[[dict[str, Any]], None],
                   message: str) -> None:
    path = _write(tmp_path, _edit(change))
    with pytest.raises(GaitError) as info:
        load_network(path)
    text = str(info.value)
    assert text.startswith(f"{path}: ") and message in text and "\n" not in text


@pytest.mark.parametrize(("content", "message"), [
    ("{not json", "line 1: not valid JSON"), ("[1, 2]", "document: must be a mapping"),
    ('{"oscillators": [{"name": "a", "mode": "locked", "nu_hz": NaN, "R": 1, "X": 0, "a": 1}]}',
     r"oscillators\[0\].nu_hz: must be a finite number, got NaN"),
])
def test_bad_json(tmp_path: Path, content: str, message: str) -> None:
    with pytest.raises(GaitError, match=message):
        load_network(_write(tmp_path, content))


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(GaitError, match="nope.json: file: no such file"):
        load_network(tmp_path / "nope.json")
