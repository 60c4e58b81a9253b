"""`redopt plot`: the figures (PNG) and index.html of a result folder."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from redopt.cli.common import JsonOption, QuietOption, VerboseOption, emit, reported
from redopt.cli.common import plot as draw


@reported
def plot(
    context: typer.Context,
    folder: Annotated[
        Path, typer.Argument(metavar="RESULT", help="A result folder written by redopt.")
    ],
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Draw the figures of a result folder (PNG) and its index.html."""
    figures = draw(folder)
    emit({"folder": str(folder), "figures": figures, "index": str(Path(folder) / "index.html")})
