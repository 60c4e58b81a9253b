"""`redopt schema`: the JSON Schema of task, robot or simulation files."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from redopt.cli.common import ForceOption, console, reported

KIND_NAMES = ("task", "robot", "simulation")


@reported
def schema(
    context: typer.Context,
    kind: Annotated[
        str,
        typer.Argument(
            metavar="task|robot|simulation",
            help="Which files: plan tasks, robot files, or simulation tasks.",
            autocompletion=lambda: list(KIND_NAMES),
            show_default=False,
        ),
    ],
    out: Annotated[
        Path | None,
        typer.Option("--out", "-o", metavar="FILE", help="Write it there \\[default: stdout]."),
    ] = None,
    force: ForceOption = False,
) -> None:
    """Print (or write) the JSON Schema of a kind of file, for editors and CI checks.

    The schemas ship in schemas/; a file's first line
    `# yaml-language-server: $schema=PATH` lets editors complete and check it.
    """
    from redopt import api

    text = api.schema_text(kind)
    if out is None:
        typer.echo(text, nl=False)
        return
    api.write_text_file(out, text, force)
    console.print(f"{kind} schema written to {out}", highlight=False)
