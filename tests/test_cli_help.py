"""``--help`` says what every argument is (issue 13 item 15)."""

from __future__ import annotations

import argparse

from fst_drake.cli.main import build_parser


def _subparsers(parser: argparse.ArgumentParser, prefix: str = ""):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield f"{prefix}{name}", sub
                yield from _subparsers(sub, f"{prefix}{name} ")


def test_every_argument_of_every_command_has_a_help_text():
    missing = []
    for name, sub in _subparsers(build_parser()):
        for action in sub._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            if not (action.help or "").strip():
                missing.append(f"{name} {action.option_strings[0] if action.option_strings else action.dest}")
    assert not missing, missing


def test_the_texts_a_new_user_looked_for():
    subs = dict(_subparsers(build_parser()))
    run_help = subs["run"].format_help()
    assert "vehicle.PART.KEY" in run_help
    compare_help = subs["compare"].format_help()
    assert "RUN_A" in compare_help and "reference run folder" in compare_help
    assert "examples:" in subs["loadcase"].format_help()
