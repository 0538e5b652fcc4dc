"""``roombots studio``: it serves on the loopback address it prints; bad options exit 2 with
one line."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import urllib.request
from pathlib import Path

from server_process import StudioServer


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=60)


def test_studio_serves_the_page_and_the_api(tmp_path: Path) -> None:
    server = StudioServer(tmp_path)
    try:
        assert server.url.startswith("http://127.0.0.1:")
        with urllib.request.urlopen(server.url + "api/info", timeout=10) as r:
            assert json.load(r)["types"] == ["PAR", "SRS", "PER", "SRZ"]
        with urllib.request.urlopen(server.url, timeout=10) as r:
            assert b"Roombots Studio" in r.read()
    finally:
        server.stop()
    assert server.proc.returncode == 0


def test_bad_options_exit_2_with_one_line() -> None:
    for args, words in ((["--port", "70000"], "--port"), (["--workers", "0"], "--workers")):
        r = _cli("studio", *args)
        assert r.returncode == 2 and r.stdout == ""
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and words in lines[0]


def test_a_port_in_use_is_one_line() -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        port = s.getsockname()[1]
        r = _cli("studio", "--port", str(port))
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [r.stderr.strip()] and "cannot listen" in r.stderr
