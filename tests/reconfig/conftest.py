"""Shared fixtures: one cloud table for the session (reads the user cache if built, never writes)."""

from __future__ import annotations

import pytest

from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.planning.planner import Tables


@pytest.fixture(scope="session")
def tables() -> Tables:
    """The look-up tables; missing cloud entries are computed on demand."""
    return Tables(CloudTable())
