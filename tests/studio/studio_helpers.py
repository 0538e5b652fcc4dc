"""Helpers of the studio tests."""

from __future__ import annotations

import time
from typing import Any

from fastapi.testclient import TestClient

JOB_TIMEOUT_S = 300.0


def one_line(response: Any) -> str:
    """The error line of a 4xx answer, checked to be ``{"error": ONE LINE}``."""
    assert 400 <= response.status_code < 500, response.text
    doc = response.json()
    assert set(doc) == {"error"}, doc
    assert isinstance(doc["error"], str) and doc["error"] and "\n" not in doc["error"], doc
    return str(doc["error"])


def wait(client: TestClient, ident: str, timeout_s: float = JOB_TIMEOUT_S) -> dict[str, Any]:
    """Poll a job until it is done or failed; its document."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        doc: dict[str, Any] = client.get(f"/api/jobs/{ident}").json()
        if doc["state"] in ("done", "failed"):
            return doc
        time.sleep(0.5)
    raise AssertionError(f"job {ident} still running after {timeout_s} s")
