"""Command-line options shared by the commands that serve Meshcat (light: no Drake import).

Meshcat listens on localhost unless ``--host`` says otherwise; ``--port``
picks its port (default: the first free one from 7000).
"""

from __future__ import annotations

import argparse

DEFAULT_HOST = "localhost"


def add_server_arguments(parser: argparse.ArgumentParser) -> None:
    """``--host`` and ``--port`` for Meshcat's server."""
    parser.add_argument(
        "--host",
        default=DEFAULT_HOST,
        help=f"interface Meshcat listens on (default {DEFAULT_HOST}; 0.0.0.0 for every one)",
    )
    parser.add_argument("--port", type=int, default=None, help="Meshcat's port (default: the first free from 7000)")


def add_view_arguments(parser: argparse.ArgumentParser) -> None:
    """``--view``, ``--host``, ``--port`` for a command that can show the car live in Meshcat."""
    parser.add_argument("--view", action="store_true", help="show the car live in Meshcat (prints its URL)")
    add_server_arguments(parser)
