"""`redopt compare`: an optimum against the two-step methods (Fig. 2.3)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from redopt.cli.common import (
    ForceOption,
    JsonOption,
    PlotOption,
    QuietOption,
    SetOption,
    VerboseOption,
    console,
    emit,
    number,
    out_option,
    plot,
    progress_text,
    reported,
    results_in,
    table,
)
from redopt.errors import PlanFailure


@reported
def compare(
    context: typer.Context,
    task: Annotated[
        Path,
        typer.Argument(
            metavar="TASK", help="A point-to-point task (a goal) or a path task (a path)."
        ),
    ],
    set_: SetOption = None,
    out: out_option("<task output>/compare") = None,
    plot_figures: PlotOption = False,
    force: ForceOption = False,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Fig. 2.3: PGV, WPV and ACC against the optimum (point-to-point, or along the path)."""
    from redopt import api

    source = api.read_task(task, set_)
    folder = out if out is not None else source.output_folder() / "compare"
    api.check_out(folder, source, force)
    with console.status(f"comparing {source.name} ...") as status:
        comparison = api.compare(source, progress_text(status))
    api.write(folder, comparison.problem, comparison, task, force, source)
    if plot_figures:
        plot(folder)
    kind = "global optimum" if comparison.problem.path is None else "path optimum"
    shown = table(
        f"{source.name}: {kind} vs two-step methods (Fig. 2.3)",
        [(c, "right") for c in ("method", "status", "t_f [s]", "above optimum [%]")],
    )
    for row in comparison.rows():
        above = row["above_optimum_percent"]
        shown.add_row(
            row["method"],
            row["status"],
            number(row["duration_s"], ".4f"),
            "-" if above is None else f"{above:+.1f}",
        )
    console.print(shown)
    results_in(folder)
    emit({"task": source.name, "methods": comparison.rows(), "folder": str(folder)})
    if comparison.collocation.status != "ok":
        raise PlanFailure(comparison.collocation.message)
