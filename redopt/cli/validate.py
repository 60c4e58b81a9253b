"""`redopt validate`: check a task or robot file, its robot and its start point."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from redopt.cli.common import console, reported


@reported
def validate(
    context: typer.Context,
    file: Annotated[Path, typer.Argument(help="Task or robot file (YAML).")],
) -> None:
    """Check a task or robot file against its schema, and its robot and start point."""
    from redopt import api

    console.print(f"{file}: {api.describe_file(file)}")
