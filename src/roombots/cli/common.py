"""Shared CLI helpers: JSON on stdout, rich output and progress on stderr."""

from __future__ import annotations

import json
import sys
from typing import Any

from rich.console import Console

err_console = Console(stderr=True)
"""Progress bars and human messages go to stderr, so ``--json`` stdout stays one document."""
out_console = Console()


def emit_json(document: Any) -> None:
    """Write exactly one JSON document to stdout."""
    sys.stdout.write(json.dumps(document, indent=2, sort_keys=False) + "\n")
    sys.stdout.flush()
