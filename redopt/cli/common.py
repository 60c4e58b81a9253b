"""What every command shares: consoles, options, the one error handler, formats.

The command modules import no numerical code: they call :mod:`redopt.api`
(imported when a command runs) and render its typed results.
"""

from __future__ import annotations

import errno
import functools
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Annotated, Any

import typer

from redopt.errors import InputError, RedoptError

if TYPE_CHECKING:
    from rich.progress import Progress
    from rich.table import Table


@dataclass
class Settings:
    """The global options, kept in the Typer context's ``obj``."""

    debug: bool = False


@dataclass
class Output:
    """How much a command prints: set from ``--quiet``, ``--verbose`` and ``--json``."""

    quiet: bool = False
    verbose: bool = False
    json: bool = False
    #: Whether the command's JSON document is out (one per command).
    emitted: bool = False


#: The running command's output settings (set by :func:`reported`).
OUTPUT = Output()


def _rich() -> ModuleType:
    """:mod:`redopt.cli.consoles`, imported on the first Rich print and kept following OUTPUT."""
    consoles = sys.modules.get("redopt.cli.consoles")
    if consoles is None:
        from redopt.cli import consoles  # on use: `validate` and `--version` print without Rich

        consoles.follow(OUTPUT)
    return consoles


def __getattr__(name: str) -> Any:
    """``console`` (stdout) and ``error_console`` (notes, progress): Rich consoles, on first use."""
    if name in ("console", "error_console"):
        return getattr(_rich(), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def escape(text: str) -> str:
    """``text`` with Rich's markup escaped."""
    return _rich().escape(text)


def say(text: str) -> None:
    """A plain line on stdout (not under --quiet or --json), printed without Rich."""
    if not (OUTPUT.quiet or OUTPUT.json):
        sys.stdout.write(text + "\n")


#: OSErrors that only a user's path causes: too long, a loop of links.
_PATH_ERRORS = (errno.ENAMETOOLONG, errno.ELOOP)
#: Exit code of an unexpected error (sysexits' EX_SOFTWARE), apart from 1, a regression.
INTERNAL_ERROR = 70


def progress_bars(*columns, **options) -> Progress:
    """Rich progress bars on stderr, drawn only when stderr is a terminal.

    In a log or a pipe they would print their last frame (cut to the width)
    among the results; there the commands' own lines say what finished.
    """
    from rich.progress import Progress  # on use: ``validate`` and ``schema`` draw none

    stderr = _rich().error_console
    return Progress(*columns, console=stderr, disable=not stderr.is_terminal, **options)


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
QuietOption = Annotated[
    bool,
    typer.Option(
        "--quiet", "-q", metavar="", help="Print nothing but errors: the exit code tells."
    ),
]
VerboseOption = Annotated[
    bool,
    typer.Option(
        "--verbose", "-v", metavar="", help="Also list every file written, with its size."
    ),
]
JsonOption = Annotated[
    bool,
    typer.Option(
        "--json",
        metavar="",
        help="Print the summary as JSON on stdout, and nothing else there (errors too, "
        'as {"error": ..., "exit_code": ...}).',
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
    if isinstance(exc, OSError) and exc.errno in _PATH_ERRORS:
        # Only a path the user gave can be too long or loop: an input error, not a bug.
        name = str(exc.filename or "")
        shown = name if len(name) <= 80 else name[:60] + "..."
        exc = InputError(f"{shown}: {exc.strerror}; give a shorter path (or one without a loop).")
    if isinstance(exc, RedoptError):
        message, code = str(exc), exc.exit_code
        _rich().errors.print(
            f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True
        )
    else:
        message = (
            f"{type(exc).__name__}: {exc}. Run again with --debug for the traceback, and report it."
        )
        code = INTERNAL_ERROR
        _rich().errors.print(
            f"[bold red]internal error:[/] {escape(message)}", highlight=False, soft_wrap=True
        )
    if OUTPUT.json and not OUTPUT.emitted:
        emit({"error": message, "exit_code": code})
    raise typer.Exit(code)


def emit(data: Any) -> None:
    """Under --json, ``data`` as one JSON document on stdout (once per command)."""
    if not OUTPUT.json or OUTPUT.emitted:
        return
    import json

    OUTPUT.emitted = True
    sys.stdout.write(json.dumps(data, indent=2, default=_plain) + "\n")
    sys.stdout.flush()


def _plain(value: Any) -> Any:
    """JSON for what json does not know: paths, numpy numbers and arrays."""
    if isinstance(value, Path):
        return str(value)
    for name in ("tolist", "item"):
        if hasattr(value, name):
            return getattr(value, name)()
    return str(value)


def set_output(quiet: bool = False, verbose: bool = False, json_out: bool = False) -> None:
    """Set the running command's output settings and quiet the consoles they silence."""
    OUTPUT.quiet, OUTPUT.verbose, OUTPUT.json = quiet, verbose and not quiet, json_out
    OUTPUT.emitted = False
    if "redopt.cli.consoles" in sys.modules:
        _rich().follow(OUTPUT)


def note(text: str) -> None:
    """A note on stderr (not under --quiet)."""
    _rich().error_console.print(f"note: {escape(text)}", highlight=False, soft_wrap=True)


def table(title: str, columns: list[tuple[str, str]]) -> Table:
    """A Rich table whose cells fold onto more lines instead of being cut ("1.01e-...")."""
    from rich.table import Table  # on use, as Progress

    result = Table(title=escape(title))
    for name, justify in columns:
        result.add_column(escape(name), justify=justify, overflow="fold")
    return result


def interrupted(exc: KeyboardInterrupt, outcome: str) -> None:
    """Say how a command was interrupted and what it left, and exit 130 (Ctrl-C) or 143.

    SIGTERM arrives as ``redopt.interrupts.Terminated``, a KeyboardInterrupt.
    """
    terminated = type(exc).__name__ == "Terminated"  # the CLI imports no redopt internals
    word = "terminated" if terminated else "interrupted"
    _rich().error_console.print(f"{word}: {outcome}", highlight=False, soft_wrap=True)
    raise typer.Exit(143 if terminated else 130) from None


#: Exit code when stdout was closed under redopt (``redopt ... | head``): 128 + SIGPIPE,
#: as a shell reports a program its pipe ended.
CLOSED_PIPE = 141


def closed_pipe() -> None:
    """End quietly with :data:`CLOSED_PIPE`: stdout was closed, nothing more can be said there."""
    # Point stdout at /dev/null, so that the interpreter's last flush does not fail again.
    with open(os.devnull, "w") as sink:
        os.dup2(sink.fileno(), sys.stdout.fileno())
    raise typer.Exit(CLOSED_PIPE)


def reported(command: Callable) -> Callable:
    """A command whose errors are reported by :func:`fail`: the one error handler.

    The command takes the Typer context as its parameter ``context``; its
    ``obj`` holds the global :class:`Settings`. Its ``quiet``, ``verbose`` and
    ``json_out`` options (QuietOption, ...) are taken here, into :data:`OUTPUT`,
    and not passed on.
    """

    @functools.wraps(command)
    def run(*args, **kwargs):
        settings = getattr(kwargs.get("context"), "obj", None)
        set_output(
            kwargs.pop("quiet", False), kwargs.pop("verbose", False), kwargs.pop("json_out", False)
        )
        try:
            return command(*args, **kwargs)
        except typer.Exit:
            raise
        except KeyboardInterrupt as exc:
            # Outputs are written atomically: an interrupted run leaves the old result.
            interrupted(exc, "no new result was written.")
        except BrokenPipeError:
            closed_pipe()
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


def plot(folder: Path) -> int:
    """Draw a result folder's figures and index.html, say how many, and return it."""
    from redopt import api

    figures = api.draw(folder)
    noun = "figure" if figures == 1 else "figures"
    _rich().console.print(f"{figures} {noun}, shown by {escape(str(folder))}/index.html")
    return figures


def results_in(folder: Path) -> None:
    """The last line of a command: where its results are (and, --verbose, each file)."""
    if OUTPUT.verbose:
        from redopt import api

        for file, size in api.files_in(folder):
            _rich().console.print(
                f"  {escape(str(file))}  ({size})", highlight=False, soft_wrap=True
            )
    _rich().console.print(f"results in {escape(str(folder))}", soft_wrap=True)
