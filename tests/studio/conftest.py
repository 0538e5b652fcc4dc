"""Shared fixtures of the studio tests: one app (and worker pool) per module, one finished
build of the cube (the stand-in library's smallest piece; the furniture library's stool when
the planner is installed)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from studio_helpers import wait

from roombots.studio.app import create_app
from roombots.studio.options import StudioOptions


def small_piece(client: TestClient) -> str:
    """The library piece the tests build: ``stool`` when there is one, else ``cube``."""
    names = [p["name"] for p in client.get("/api/furniture").json()["furniture"]]
    return "stool" if "stool" in names else "cube"


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    jobs = tmp_path_factory.mktemp("jobs")
    with TestClient(create_app(StudioOptions(jobs_dir=Path(jobs), max_body_bytes=1_000_000))) as c:
        yield c


@pytest.fixture(scope="module")
def built(client: TestClient) -> dict[str, Any]:
    """A finished build job of the small piece (SRZ, seed 0, slope)."""
    name = small_piece(client)
    goal = client.get(f"/api/furniture/{name}").json()
    r = client.post("/api/build", json={"goal": goal, "type": "SRZ", "seed": 0})
    assert r.status_code == 202, r.text
    doc = wait(client, r.json()["job"])
    assert doc["state"] == "done", doc["error"]
    return {"goal": goal, "job": doc}
