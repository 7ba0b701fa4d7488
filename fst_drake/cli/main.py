"""Entry point of the ``fst-drake`` command.

Each sub-command lives in its own module in this package and exposes
``register(subparsers)``, which adds its parser and sets ``func`` to a callable
taking the parsed ``args`` and returning an exit status. Input errors become one
line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# Sub-command modules, in the order ``--help`` lists them (imported when the
# parser is built; each imports Drake only when its command runs).
_COMMANDS = [
    "fst_drake.cli.run_cmd",
    "fst_drake.cli.tire_cmd",
    "fst_drake.cli.view_cmd",
    "fst_drake.cli.loads_cmd",
    "fst_drake.cli.kc_cmd",
    "fst_drake.cli.sweep_cmd",
    "fst_drake.cli.check_cmd",
    "fst_drake.cli.new_car_cmd",
    "fst_drake.cli.import_hardpoints_cmd",
]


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

    parser = build_parser()
    args = parser.parse_args(argv)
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
