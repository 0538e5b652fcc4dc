"""A handful of the in-process cases as real processes: the installed entry point, exit code 2 and
one stderr line for unreadable input to every command that reads the four formats."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

COMMANDS = {
    "robot": ("robot", "show", "{}"),
    "gait": ("gait", "eval", "PER", "--gait", "{}"),
    "network": ("cpg", "run", "{}", "--duration", "1", "--dt", "0.1", "-o", "{out}"),
    "recipe": ("reconfig", "run", "--recipe", "{}", "--type", "SRZ"),
}


@pytest.mark.parametrize("fmt", sorted(COMMANDS))
def test_binary_file_is_one_line_and_exit_2(tmp_path: Path, fmt: str) -> None:
    path = tmp_path / "b.yaml"
    path.write_bytes(bytes(range(256)) * 2)
    args = [a.format(path, out=tmp_path / "o.csv") for a in COMMANDS[fmt]]
    done = subprocess.run([sys.executable, "-m", "roombots.cli.main", *args], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 2 and done.stdout == "" and "Traceback" not in done.stderr
    assert done.stderr.splitlines() == [f"error: {'recipe ' if fmt == 'recipe' else ''}{path}: file: "
                                        "not a UTF-8 text file (byte 128)"]
