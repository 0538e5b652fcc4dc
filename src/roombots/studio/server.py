"""Running the studio: bind the socket first (so the URL printed is the real one), then serve
the app with uvicorn until interrupted."""

from __future__ import annotations

import socket
from collections.abc import Callable

from roombots.studio.errors import StudioError
from roombots.studio.options import StudioOptions


def bind(host: str, port: int) -> socket.socket:
    """A listening TCP socket on ``host:port`` (port 0: a free one); one line when it cannot."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        raise StudioError(f"--host {host} --port {port}: cannot listen ({exc.strerror})") from None
    sock.listen(64)
    sock.set_inheritable(True)
    return sock


def url_of(sock: socket.socket) -> str:
    """The page's URL for a bound socket."""
    host, port = sock.getsockname()[:2]
    shown = f"[{host}]" if ":" in host else host
    return f"http://{shown}:{port}/"


def serve(options: StudioOptions, ready: Callable[[str], None]) -> None:
    """Serve the studio on ``options.host:options.port``; ``ready(url)`` once it listens.
    Ctrl-C (SIGINT) or SIGTERM stop it cleanly (running jobs are abandoned)."""
    import uvicorn

    from roombots.studio.app import create_app

    sock = bind(options.host, options.port)
    app = create_app(options)
    config = uvicorn.Config(app, log_level="warning", lifespan="on")
    server = uvicorn.Server(config)
    ready(url_of(sock))
    try:
        server.run(sockets=[sock])
    except KeyboardInterrupt:  # uvicorn re-raises the signal once it has shut down
        pass
    finally:
        sock.close()
