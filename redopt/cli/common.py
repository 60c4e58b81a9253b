"""What every command shares: consoles, options, the one error handler, formats.

The command modules import no numerical code: they call :mod:`redopt.api`
(imported when a command runs) and render its typed results.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import Progress

from redopt.errors import RedoptError


@dataclass
class Settings:
    """The global options, kept in the Typer context's ``obj``."""

    debug: bool = False


console = Console()
error_console = Console(stderr=True)
#: Exit code of an unexpected error (sysexits' EX_SOFTWARE), apart from 1, a regression.
INTERNAL_ERROR = 70


def progress_bars(*columns, **options) -> Progress:
    """Rich progress bars on stderr, drawn only when stderr is a terminal.

    In a log or a pipe they would print their last frame (cut to the width)
    among the results; there the commands' own lines say what finished.
    """
    return Progress(*columns, console=error_console, disable=not error_console.is_terminal,
                    **options)  # fmt: skip


#: Options several commands share.
PlotOption = Annotated[
    bool,
    typer.Option(
        "--plot", metavar="", help="Also draw the figures and index.html in the result folder."
    ),
]
ForceOption = Annotated[
    bool,
    typer.Option(
        "--force",
        metavar="",
        help="Write into a result folder redopt did not write (deletes nothing there).",
    ),
]
SetOption = Annotated[
    list[str] | None,
    typer.Option(
        "--set",
        "-s",
        metavar="KEY=VALUE",
        help="Override a task field: KEY=VALUE (read as YAML), e.g. planner.ds=0.002.",
    ),
]


def out_option(default: str) -> Any:
    """The ``--out`` option, with its default described."""
    return Annotated[
        Path | None,
        typer.Option("--out", "-o", metavar="DIR", help=f"Result folder \\[default: {default}]."),
    ]


def method_option(registry, what: str, kind: str | None = None) -> Any:
    """``--method``: the registry's names as its metavar, its help and its completions."""
    names = registry.names(kind)
    return Annotated[
        str | None,
        typer.Option(
            "--method",
            "-m",
            metavar="|".join(names),
            help=f"{what} (one of the names shown).",
            autocompletion=lambda: list(names),
        ),
    ]


def fail(exc: BaseException, debug: bool = False) -> None:
    """Print an error as one paragraph and exit with its code (raise it under --debug)."""
    if debug:
        raise exc
    if isinstance(exc, RedoptError):
        error_console.print(
            f"[bold red]error:[/] {escape(str(exc))}", highlight=False, soft_wrap=True
        )
        raise typer.Exit(exc.exit_code)
    error_console.print(
        f"[bold red]internal error:[/] {type(exc).__name__}: {escape(str(exc))}. "
        "Run again with --debug for the traceback, and report it.",
        highlight=False,
        soft_wrap=True,
    )
    raise typer.Exit(INTERNAL_ERROR)


def interrupted(exc: KeyboardInterrupt, outcome: str) -> None:
    """Say how a command was interrupted and what it left, and exit 130 (Ctrl-C) or 143.

    SIGTERM arrives as ``redopt.interrupts.Terminated``, a KeyboardInterrupt.
    """
    terminated = type(exc).__name__ == "Terminated"  # the CLI imports no redopt internals
    word = "terminated" if terminated else "interrupted"
    error_console.print(f"{word}: {outcome}", highlight=False, soft_wrap=True)
    raise typer.Exit(143 if terminated else 130) from None


def reported(command: Callable) -> Callable:
    """A command whose errors are reported by :func:`fail`: the one error handler.

    The command takes the Typer context as its parameter ``context``; its
    ``obj`` holds the global :class:`Settings`.
    """

    @functools.wraps(command)
    def run(*args, **kwargs):
        settings = getattr(kwargs.get("context"), "obj", None)
        try:
            return command(*args, **kwargs)
        except typer.Exit:
            raise
        except KeyboardInterrupt as exc:
            # Outputs are written atomically: an interrupted run leaves the old result.
            interrupted(exc, "no new result was written.")
        except Exception as exc:  # noqa: BLE001 - every error is reported, never a traceback
            fail(exc, isinstance(settings, Settings) and settings.debug)

    return run


def number(value: float | None, spec: str) -> str:
    """A number for a table, or ``-`` if there is none."""
    return "-" if value is None else format(value, spec)


def ratio(value: float | None, applied: bool) -> str:
    """A ratio to a limit, marked when the limit is not applied."""
    return number(value, ".4f") + ("" if applied or value is None else " (not applied)")


def compact(value: Any) -> str:
    """A parameter for a table: a list of equal values as one number."""
    if isinstance(value, list) and value and all(v == value[0] for v in value):
        value = value[0]
    return format(value, "g") if isinstance(value, float) else str(value)


def progress_text(status) -> Callable[[str], None]:
    """A progress callback that prints lines above a Rich status spinner."""
    return lambda text: status.console.print(escape(text))


def plot(folder: Path) -> None:
    """Draw a result folder's figures and index.html, and say how many."""
    from redopt import api

    figures = api.draw(folder)
    noun = "figure" if figures == 1 else "figures"
    console.print(f"{figures} {noun}, shown by {escape(str(folder))}/index.html")


def results_in(folder: Path) -> None:
    """The last line of a command: where its results are."""
    console.print(f"results in {escape(str(folder))}")
