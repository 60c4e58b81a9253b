"""`redopt plot`: the figures (PNG) and index.html of a result folder."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from redopt.cli.common import plot as draw
from redopt.cli.common import reported


@reported
def plot(
    context: typer.Context,
    folder: Annotated[Path, typer.Argument(help="A result folder written by redopt.")],
) -> None:
    """Draw the figures of a result folder (PNG) and its index.html."""
    draw(folder)
