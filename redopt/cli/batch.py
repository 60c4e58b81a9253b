"""`redopt batch`: run every task found, each by its kind, and check regressions."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn
from rich.table import Table

from redopt.cli.common import (
    JsonOption,
    QuietOption,
    VerboseOption,
    console,
    emit,
    error_console,
    progress_bars,
    reported,
    results_in,
    table,
)
from redopt.errors import BatchFailure


@reported
def batch(
    context: typer.Context,
    paths: Annotated[
        list[Path],
        typer.Argument(metavar="PATHS", help="Task files or folders (searched recursively)."),
    ],
    expect: Annotated[
        Path | None,
        typer.Option(
            "--expect",
            metavar="FILE",
            help="JSON of expected figures per task name; exit 1 on a regression.",
        ),
    ] = None,
    out: Annotated[
        Path,
        typer.Option("--out", "-o", metavar="DIR", help="Folder for batch.csv and batch.json."),
    ] = Path("results/batch"),
    jobs: Annotated[
        int | None,
        typer.Option("--jobs", "-j", min=1, metavar="N", help="Parallel tasks \\[default: cores]."),
    ] = None,
    write_expected: Annotated[
        Path | None,
        typer.Option(
            "--write-expected",
            metavar="FILE",
            help="Write the figures measured as an expectations file.",
        ),
    ] = None,
    force: Annotated[
        bool,
        typer.Option(
            "--force",
            metavar="",
            help="Replace an existing --write-expected file redopt did not write.",
        ),
    ] = False,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Run every task found (plan or simulate, by its kind) and check regressions."""
    from redopt import api

    if write_expected is not None:
        api.check_out_file(write_expected, "batch", force)
    expected = api.read_expected(expect) if expect is not None else None
    # Tasks are named by their path relative to the expectations file's folder.
    reference = expect if expect is not None else write_expected
    root = None if reference is None else reference.parent
    with progress_bars(
        TextColumn("batch"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("{task.fields[last]}"),
    ) as bar:
        job = bar.add_task("batch", total=None, last="")

        def show(row) -> None:
            bar.update(job, advance=1, last=f"{row.name}: {row.status}")

        rows = api.batch(
            paths, jobs, expected, show, lambda count: bar.update(job, total=count), root
        )
    api.write_batch(out, rows, write_expected, force)
    console.print(_table(rows, expected))
    results_in(out)
    failed = []
    if expected is not None:
        failed = [f"{r.name}: {', '.join(r.regressions)}" for r in rows if r.regressions]
        failed += api.missing_expected(expected, root, rows)
    emit({"tasks": [row.as_dict() for row in rows], "regressions": failed, "folder": str(out)})
    if expected is not None:
        if failed:
            error_console.print(
                "[bold red]regression:[/] " + escape("; ".join(failed)),
                highlight=False,
                soft_wrap=True,
            )
            raise typer.Exit(1)
    elif any(row.status != "ok" for row in rows):
        bad = ", ".join(f"{r.name} ({r.status})" for r in rows if r.status != "ok")
        raise BatchFailure(f"not every task succeeded: {bad}.")


def _table(rows, expected) -> Table:
    shown = table(
        f"batch: {len(rows)} tasks",
        [(c, "right" if c in ("figure", "wall [s]") else "left")
         for c in ("task", "status", "figure", "wall [s]", "check")],
    )  # fmt: skip
    for row in rows:
        key = row.headline
        value = row.figures.get(key)
        if expected is None:
            check = ""
        elif row.name not in expected:
            check = "no expectation"
        else:
            check = (
                "REGRESSION: " + "; ".join(row.regressions) if row.regressions else "as expected"
            )
        shown.add_row(
            escape(row.name),
            row.status,
            "-" if value is None else f"{key}={value:.6g}",
            f"{row.wall_s:.2f}",
            escape(check),
        )
    return shown
