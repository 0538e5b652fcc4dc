"""The real studio server in a subprocess (``roombots studio --port 0``), for the CLI and
browser tests."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
from pathlib import Path

URL = re.compile(r"(http://127\.0\.0\.1:\d+/)")


class StudioServer:
    """Starts ``python -m roombots.cli.main studio`` on a free loopback port; stop() ends it."""

    def __init__(self, jobs_dir: Path) -> None:
        self.proc = subprocess.Popen(
            [sys.executable, "-c", "from roombots.cli.main import main; main()", "studio", "--port", "0",
             "--jobs-dir", str(jobs_dir)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        assert self.proc.stdout is not None
        line = self.proc.stdout.readline()
        found = URL.search(line)
        if not found:
            self.stop()
            raise AssertionError(f"no URL printed: {line!r} {self.proc.stderr.read() if self.proc.stderr else ''}")
        self.url = found.group(1)
        self.first_line = line

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
