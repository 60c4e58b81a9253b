"""Command-line interface: each command loads, calls one library function, renders.

Exit codes: 0 success; 2 bad input (files, fields, values, options);
3 the plan is infeasible, singular, or fails its independent check, a
simulation diverged or lost rank, no grid point was feasible, or a batch
task failed; 1 a regression in ``batch --expect``; 70 an unexpected internal
error (sysexits' EX_SOFTWARE; run with --debug for the traceback); 130 and
143 interrupted (Ctrl-C, SIGTERM).

One module per command; :mod:`redopt.cli.common` holds what they share.
"""

from __future__ import annotations

import functools
import importlib
import json
import os
import sys
import warnings
from collections.abc import Iterable
from typing import Annotated

import typer
from typer.core import TyperCommand, TyperGroup

from redopt.cli.common import Settings, fail, say
from redopt.cli.completion import COMPLETE_VAR, enable_if_asked
from redopt.version import __version__


class _Command(TyperCommand):
    """A command with a plain usage line and a help option without a value type.

    typer shows ``{TASK}`` for a required argument and ``<bool>`` for -h/--help.
    """

    def get_help_option(self, ctx):
        return _without_metavar(super().get_help_option(ctx))

    def collect_usage_pieces(self, ctx):
        # "TASK", not typer's "{TASK}": the usual convention for a required argument.
        return [
            piece.replace("{", "").replace("}", "") for piece in super().collect_usage_pieces(ctx)
        ]


class _Group(TyperGroup):
    """The command group, with the same help option."""

    def get_help_option(self, ctx):
        return _without_metavar(super().get_help_option(ctx))


def _without_metavar(option):
    if option is not None:
        option.metavar = ""
    return option


def _version(value: bool) -> None:
    if value:
        say(f"redopt {__version__}")
        raise typer.Exit()


def _main(
    context: typer.Context,
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_version, is_eager=True, metavar="", help="Print version."
        ),
    ] = False,
    debug: Annotated[
        bool, typer.Option("--debug", metavar="", help="Show tracebacks of errors.")
    ] = False,
) -> None:
    context.obj = Settings(debug=debug)


#: The commands, in the order of ``redopt --help``: each is the function of
#: the same name in ``redopt/cli/<name>.py``.
COMMANDS = (
    "plan",
    "compare",
    "simulate",
    "tune",
    "batch",
    "export",
    "track",
    "plot",
    "validate",
    "inspect",
    "schema",
    "completion",
)


def build_app(commands: Iterable[str] = COMMANDS) -> typer.Typer:
    """The command line with ``commands`` (all by default: ``redopt.cli.app``)."""
    built = typer.Typer(
        name="redopt",
        cls=_Group,
        help="Optimal redundancy control of robot manipulators: minimum-time planning "
        "along Cartesian paths (PGV, WPV, ACC + TOPP-RA), global point-to-point minimum "
        "time (collocation), and torque-control simulation (MTN, MTND, MBP, MBPD).",
        add_completion=False,
        no_args_is_help=True,
        # -h as well as --help, on every command (subcommands inherit it).
        context_settings={"help_option_names": ["-h", "--help"]},
        pretty_exceptions_enable=False,
    )
    for name in commands:
        built.command(cls=_Command)(getattr(importlib.import_module(f"redopt.cli.{name}"), name))
    built.callback()(_main)
    return built


def commands_run(arguments: list[str]) -> tuple[str, ...]:
    """The commands a command line needs: the one it names, or all of them.

    Typer builds every registered command's options before running one, and
    each command module imports what it renders with; ``redopt validate``
    should not pay for ``tune``. The group's own options take no values, so
    the first word that is not an option is the command. Help, a typo (whose
    message lists the commands) and shell completion get them all;
    ``--version`` alone, which answers before any command, gets none.
    """
    words = [argument for argument in arguments if not argument.startswith("-")]
    if os.environ.get(COMPLETE_VAR):
        return COMMANDS
    if words and words[0] in COMMANDS:
        return (words[0],)
    if not words and "--version" in arguments and not {"--help", "-h"} & set(arguments):
        return ()
    return COMMANDS


#: Click's base of usage errors (typer ships its own click: found through a public class).
_CLICK_ERROR = next(c for c in typer.BadParameter.__mro__ if c.__name__ == "ClickException")


def _run_for_json(app: typer.Typer) -> None:
    """Run the app; a usage error becomes a JSON error document on stdout (exit 2).

    Click prints usage errors (a missing argument, an unknown option, a value
    of the wrong type) itself and exits, before any command runs; under
    ``--json`` a caller reads stdout, so the error goes there too.
    """
    try:
        code = app(prog_name="redopt", standalone_mode=False)
    except _CLICK_ERROR as exc:
        exc.show()
        message = exc.format_message()
        context = getattr(exc, "ctx", None)
        if context is not None:
            message = f"{message} (usage: {context.get_usage().strip().removeprefix('Usage: ')})"
        if type(exc).__name__ != "NoArgsIsHelpError":  # `redopt --json` alone: the help
            sys.stdout.write(json.dumps({"error": message, "exit_code": exc.exit_code}, indent=2))
            sys.stdout.write("\n")
        code = exc.exit_code
    except typer.Abort:
        raise KeyboardInterrupt from None
    sys.exit(code if isinstance(code, int) else 0)


def main() -> None:
    """Console-script entry point."""
    enable_if_asked()
    arguments = sys.argv[1:]
    if "--debug" not in arguments:
        # Library warnings (numpy's overflow, matplotlib's) are not the user's to read;
        # redopt's errors say what went wrong. Worker processes inherit the setting.
        warnings.simplefilter("ignore")
        os.environ["PYTHONWARNINGS"] = "ignore"
    try:
        app = build_app(commands_run(arguments))
        if "--json" in arguments:
            _run_for_json(app)
        else:
            app(prog_name="redopt")
    except BrokenPipeError:
        raise
    except Exception as exc:  # noqa: BLE001 - e.g. a broken install failing at import
        try:
            # Under --debug a command's error comes here to show its traceback.
            fail(exc, debug="--debug" in sys.argv[1:])
        except typer.Exit as exit_:
            sys.exit(exit_.exit_code)


def __getattr__(name: str) -> typer.Typer:
    # ``redopt.cli.app``, every command (tests, typer's docs): built on first use.
    if name == "app":
        return _full_app()
    raise AttributeError(f"module 'redopt.cli' has no attribute {name!r}")


@functools.cache
def _full_app() -> typer.Typer:
    return build_app()
