"""Shared fixtures: one cloud table for the session (the packaged table; nothing is written)."""

from __future__ import annotations

import pytest

from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.planning.planner import Tables


@pytest.fixture(scope="session")
def tables() -> Tables:
    """The look-up tables (leg graphs are built once per type, a few seconds each)."""
    return Tables(CloudTable())
