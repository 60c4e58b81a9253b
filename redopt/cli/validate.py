"""`redopt validate`: check a task or robot file, its robot and its start point."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from redopt.cli.common import (
    JsonOption,
    QuietOption,
    VerboseOption,
    emit,
    reported,
    say,
)


@reported
def validate(
    context: typer.Context,
    file: Annotated[Path, typer.Argument(metavar="FILE", help="Task or robot file (YAML).")],
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Check a task or robot file against its schema, and its robot and start point."""
    from redopt import api

    description = api.describe_file(file)
    say(f"{file}: {description}")
    emit({"file": str(file), "valid": True, "description": description})
