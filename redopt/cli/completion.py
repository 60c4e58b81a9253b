"""`redopt completion SHELL`: the shell's completion script, on stdout."""

from __future__ import annotations

from enum import StrEnum
from typing import Annotated

import typer

from redopt.cli.common import OUTPUT, JsonOption, emit, reported

#: The environment variable through which a shell asks redopt for completions.
COMPLETE_VAR = "_REDOPT_COMPLETE"


class Shell(StrEnum):
    """Shells redopt writes a completion script for."""

    bash = "bash"
    zsh = "zsh"
    fish = "fish"


@reported
def completion(
    context: typer.Context,
    shell: Annotated[Shell, typer.Argument(metavar="SHELL", help="The shell: bash, zsh or fish.")],
    json_out: JsonOption = False,
) -> None:
    """Print the completion script of SHELL: commands, options, choices and files.

    bash: redopt completion bash > ~/.local/share/bash-completion/completions/redopt;
    zsh: redopt completion zsh > "${fpath[1]}/_redopt";
    fish: redopt completion fish > ~/.config/fish/completions/redopt.fish.
    With --json: {"shell", "script"} on stdout.
    """
    from typer._completion_shared import get_completion_script

    script = get_completion_script(prog_name="redopt", complete_var=COMPLETE_VAR, shell=shell.value)
    if OUTPUT.json:
        emit({"shell": shell.value, "script": script})
    else:
        typer.echo(script)


def enable_if_asked() -> None:
    """Register typer's completion classes when a shell asks for completions.

    The app is built without typer's --install-completion options, which guess
    the shell (and failed here with "Shell bash not supported"); a shell's
    request carries COMPLETE_VAR, and only then are the classes needed.
    """
    import os

    if os.environ.get(COMPLETE_VAR):
        from typer.completion import completion_init

        completion_init()
