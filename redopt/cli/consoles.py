"""The CLI's Rich consoles, loaded on a command's first Rich print.

Rich's import is a tenth of the start-up of ``redopt validate``, which prints
one plain line (:func:`redopt.cli.common.say`): so :mod:`redopt.cli.common`
imports this module when a console is first asked for, not before.
"""

from __future__ import annotations

from rich.console import Console
from rich.markup import escape

__all__ = ["console", "error_console", "errors", "escape", "follow"]


class _Console(Console):
    """A Rich console whose closed pipe ends the run with redopt's code, not Rich's exit 1."""

    def on_broken_pipe(self) -> None:
        self.quiet = True
        raise BrokenPipeError  # redopt.entry exits 141, quietly


console = _Console(emoji=False)
#: Notes, warnings and progress: silent under --quiet.
error_console = _Console(stderr=True, emoji=False)
#: Errors: printed whatever the options.
errors = _Console(stderr=True, emoji=False)


def follow(output) -> None:
    """Quiet the consoles that the running command's output settings silence."""
    console.quiet = output.quiet or output.json
    error_console.quiet = output.quiet
