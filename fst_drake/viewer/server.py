"""Start Drake's Meshcat server on a chosen interface, and keep it serving.

Meshcat listens on localhost unless asked otherwise: a replay of a team's car
is not something to publish on every interface by accident (Drake's own
default host is "*"). ``--host 0.0.0.0`` (or a given address) and ``--port``
change that on purpose.
"""

from __future__ import annotations

import logging
import sys
import time

from pydrake.geometry import Meshcat, MeshcatParams

from fst_drake.errors import InputError
from fst_drake.viewer.options import DEFAULT_HOST


def start_meshcat(host: str = DEFAULT_HOST, port: int | None = None, quiet: bool = False) -> Meshcat:
    """A running Meshcat on ``host``:``port`` (``port`` None: the first free one from 7000).

    ``quiet`` keeps Drake from logging the URL (a Meshcat used only to record an
    HTML page has no URL worth telling).
    """
    params = MeshcatParams()
    params.host = host
    if port is not None:
        params.port = int(port)
    try:
        if not quiet:
            return Meshcat(params)
        # pydrake forwards Drake's C++ log to Python's "drake" logger.
        logger = logging.getLogger("drake")
        previous = logger.level
        logger.setLevel(logging.WARNING)
        try:
            return Meshcat(params)
        finally:
            logger.setLevel(previous)
    except RuntimeError as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        where = f"{host}:{port}" if port is not None else host
        raise InputError(
            "--port" if port is not None else "--host", where, f"Meshcat could not listen there ({first})"
        ) from None


def web_url(meshcat: Meshcat, host: str = DEFAULT_HOST) -> str:
    """The URL to open; Drake reports a wildcard host as is, so name the machine instead."""
    url = meshcat.web_url()
    if host in ("*", "0.0.0.0", ""):
        import socket

        url = url.replace("://*:", f"://{socket.gethostname()}:").replace("://0.0.0.0:", f"://{socket.gethostname()}:")
    return url


def wait_for_browser(meshcat: Meshcat, timeout_s: float) -> bool:
    """Wait until a browser has the page open, at most ``timeout_s``; True if one did."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if meshcat.GetNumActiveConnections() > 0:
            return True
        time.sleep(0.1)
    return meshcat.GetNumActiveConnections() > 0


def serve_until_interrupted(meshcat: Meshcat, poll_s: float = 0.25) -> None:
    """Keep the server (a thread of ``meshcat``) alive until Ctrl-C."""
    print("serving; press Ctrl-C to stop", file=sys.stderr, flush=True)
    try:
        while True:
            time.sleep(poll_s)
    except KeyboardInterrupt:
        print("", file=sys.stderr)
