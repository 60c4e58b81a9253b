"""`redopt schema`: the JSON Schema of task, robot or simulation files."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from redopt.cli.common import OUTPUT, ForceOption, JsonOption, emit, reported, say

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
    json_out: JsonOption = False,
) -> None:
    """Print (or write) the JSON Schema of a kind of file, for editors and CI checks.

    The schemas ship in schemas/; a file's first line
    `# yaml-language-server: $schema=PATH` lets editors complete and check it.
    With --json: {"kind", "schema"} on stdout, or {"kind", "file"} with --out.
    """
    import json

    from redopt import api

    text = api.schema_text(kind)
    if out is None:
        if OUTPUT.json:
            emit({"kind": kind, "schema": json.loads(text)})
        else:
            typer.echo(text, nl=False)
        return
    api.write_text_file(out, text, force)
    say(f"{kind} schema written to {out}")
    emit({"kind": kind, "file": str(out)})
