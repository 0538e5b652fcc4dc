"""Options of the studio server."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

MAX_BODY_BYTES = 2_000_000
"""Largest request body the API reads, bytes (a 256-metamodule goal is about 15 kB)."""


@dataclass(frozen=True, kw_only=True)
class StudioOptions:
    """How the studio server runs."""

    host: str = "127.0.0.1"
    """Address to bind (loopback by default: the studio is a local app)."""
    port: int = 8765
    """TCP port (0: any free port)."""
    workers: int = 1
    """Worker processes for builds and videos."""
    jobs_dir: Path | None = None
    """Folder of the jobs' files (default: a new temporary folder)."""
    max_body_bytes: int = MAX_BODY_BYTES
    """Largest request body, bytes; larger ones get HTTP 413."""
