"""Read-only commands create no file: not in the working folder, not in the cloud cache, not
beside their inputs (the store's read-only commands: tests/cli/test_store_identity.py)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ._files import GAIT, run_cli

COMMANDS = (
    ("robots",), ("robots", "--json"), ("robot", "show", "PER", "--json"), ("metamodule", "shapes", "SRZ"),
    ("gait", "eval", "PER", "--gait", "{gait}", "--threads", "1"), ("reconfig", "clouds", "show"),
    ("furniture", "list"), ("gait", "best", "--db", "{root}/missing.db", "-o", "{root}/b.json"),
    ("gait", "export", "--db", "{root}/missing.db", "-o", "{root}/e.csv"),
)


@pytest.mark.parametrize("args", COMMANDS, ids=" ".join)
def test_read_only_command_writes_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                          args: tuple[str, ...]) -> None:
    inputs, cache, work = tmp_path / "in", tmp_path / "cache", tmp_path / "work"
    for folder in (inputs, cache, work):
        folder.mkdir()
    (inputs / "g.json").write_text(json.dumps(GAIT), encoding="utf-8")
    monkeypatch.setenv("ROOMBOTS_CACHE_DIR", str(cache))
    monkeypatch.chdir(work)
    before = sorted(tmp_path.rglob("*"))
    outcome = run_cli(*(a.format(gait=inputs / "g.json", root=inputs) for a in args))
    assert outcome.code in (0, 2) and "Traceback" not in outcome.stderr, outcome
    assert sorted(tmp_path.rglob("*")) == before
