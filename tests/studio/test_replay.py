"""The replay document against the trace it comes from: the page draws what the run did."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from roombots.robot.module import CUBE_CENTRE, CUBE_OF
from roombots.studio.replay import SAMPLES_PER_LEG, replay_document

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def events() -> list[dict]:
    return [json.loads(s) for s in (DATA / "cube-srz-trace.jsonl").read_text().splitlines() if s.strip()]


@pytest.fixture(scope="module")
def doc(events: list[dict]) -> dict:
    return replay_document(events)


def _cube_centres(poses: list[list[float]], names: list[str]) -> set[tuple[int, ...]]:
    out = set()
    for name, p in zip(names, poses, strict=True):
        hemi = name.split("/")[1]
        c = Rotation.from_quat(p[3:]).apply(CUBE_CENTRE[CUBE_OF[hemi]]) + np.array(p[:3])
        assert np.allclose(c, np.round(c), atol=2e-3), (name, c)
        out.add(tuple(int(v) for v in np.round(c)))
    return out


def test_counters_are_the_runs_moves_and_collisions(events: list[dict], doc: dict) -> None:
    end = events[-1]
    assert sum(c[1] == "move" for c in doc["counters"]) == end["moves"]
    assert sum(c[1] == "collision" for c in doc["counters"]) == end["collisions"]
    assert sum(c[1] == "seed" for c in doc["counters"]) == end["seeds_filled"]
    assert doc["end_t"] == end["t"]


def test_keyframes_stand_on_the_traced_cells(events: list[dict], doc: dict) -> None:
    """At every recorded state (placed, move end, settled), the hemisphere poses put the
    metamodule's four cubes exactly on the cells the trace records."""
    names = doc["hemispheres"]
    tracks = {int(k): v for k, v in doc["tracks"].items()}
    checked = 0
    for e in events:
        if e["event"] not in ("placed", "move_end") or e.get("id") is None:
            continue
        keys = [p for t, p in tracks[e["id"]] if abs(t - round(e["t"], 4)) < 1e-9]
        assert keys, e
        assert _cube_centres(keys[-1], names) == {tuple(c) for c in e["cells"]}
        checked += 1
    assert checked > 20


def test_keyframes_are_in_time_order_and_moves_are_continuous(doc: dict) -> None:
    """Between keyframes at different times the latched foot hemisphere stays put and the others
    move at most one sample's arc (a joint turns at most 180 / SAMPLES_PER_LEG degrees per sample,
    and no hemisphere is more than 3.5 cells from the joint); keyframes at the same instant (the
    foot changing ends) draw the same cubes."""
    names = doc["hemispheres"]
    relabelled = 0
    for keys in doc["tracks"].values():
        times = [t for t, _ in keys]
        assert times == sorted(times)
        for (t0, a), (t1, b) in zip(keys, keys[1:], strict=False):
            if t1 == t0:
                assert _cube_centres(a, names) == _cube_centres(b, names)
                relabelled += a != b
                continue
            assert a[0] == b[0]  # A/outer0, seen from the foot: the latched hemisphere
            step = max(np.linalg.norm(np.array(p[:3]) - np.array(q[:3])) for p, q in zip(a, b, strict=True))
            assert step <= 2 * 3.5 * np.sin(np.pi / SAMPLES_PER_LEG / 2) + 1e-3
    assert relabelled > 0
