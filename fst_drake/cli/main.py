"""Entry point of the ``fst-drake`` command.

Each sub-command lives in its own module in this package and exposes
``register(subparsers)``, which adds its parser and sets ``func`` to a callable
taking the parsed ``args`` and returning an exit status. Input errors become one
line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import time

# The command's clock starts here, unless the process can say when it started
# (process_started_at): the interpreter's start-up and the package import count too.
_IMPORTED_AT = time.perf_counter()

# Sub-command modules, in the order ``--help`` lists them (imported when the
# parser is built; each imports Drake only when its command runs).
_COMMANDS = [
    "fst_drake.cli.run_cmd",
    "fst_drake.cli.tire_cmd",
    "fst_drake.cli.view_cmd",
    "fst_drake.cli.loads_cmd",
    "fst_drake.cli.kc_cmd",
    "fst_drake.cli.sweep_cmd",
    "fst_drake.cli.lapsim_cmd",
    "fst_drake.cli.measure_limit_cmd",
    "fst_drake.cli.check_cmd",
    "fst_drake.cli.new_car_cmd",
    "fst_drake.cli.import_hardpoints_cmd",
]


def process_started_at() -> float:
    """The ``time.perf_counter()`` reading at which this process started (Linux: from
    /proc, to the clock tick), or at which this module was imported elsewhere."""
    try:
        with open("/proc/self/stat") as f:
            ticks = int(f.read().rsplit(")", 1)[1].split()[19])  # field 22: start time since boot
        with open("/proc/uptime") as f:
            uptime = float(f.read().split()[0])
        age = uptime - ticks / os.sysconf("SC_CLK_TCK")
        if 0.0 <= age < time.perf_counter() - _IMPORTED_AT + 60.0:  # a sane reading only
            return time.perf_counter() - age
    except (OSError, ValueError, IndexError):
        pass
    return _IMPORTED_AT


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="fst-drake",
        description="Formula Student vehicle dynamics on Drake.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in _COMMANDS:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    from fst_drake.errors import InputError

    # The command's clock: from the process's start when this is the command
    # line itself, from here when called from Python with arguments (tests).
    started_at = process_started_at() if argv is None else time.perf_counter()
    parser = build_parser()
    args = parser.parse_args(argv)
    args.started_at = started_at
    try:
        status = args.func(args)
    except InputError as exc:
        print(f"fst-drake: {exc.line()}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("fst-drake: interrupted", file=sys.stderr)
        return 130
    return int(status or 0)


if __name__ == "__main__":
    sys.exit(main())
