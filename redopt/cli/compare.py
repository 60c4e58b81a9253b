"""`redopt compare`: the global optimum against the two-step methods (Fig. 2.3)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from redopt.cli.common import (
    ForceOption,
    PlotOption,
    SetOption,
    console,
    number,
    out_option,
    plot,
    progress_text,
    reported,
    results_in,
)
from redopt.errors import PlanFailure


@reported
def compare(
    context: typer.Context,
    task: Annotated[Path, typer.Argument(help="Point-to-point task (a goal).")],
    set_: SetOption = None,
    out: out_option("<task output>/compare") = None,
    plot_figures: PlotOption = False,
    force: ForceOption = False,
) -> None:
    """Fig. 2.3: global minimum time by collocation vs PGV, WPV, ACC on its path."""
    from redopt import api

    source = api.read_task(task, set_)
    folder = out if out is not None else source.output_folder() / "compare"
    api.check_out(folder, source, force)
    with console.status(f"comparing {source.name} ...") as status:
        comparison = api.compare(source, progress_text(status))
    api.write(folder, comparison.problem, comparison, task, force, source)
    if plot_figures:
        plot(folder)
    table = Table(title=f"{source.name}: global optimum vs two-step methods (Fig. 2.3)")
    for column in ("method", "status", "t_f [s]", "above optimum [%]"):
        table.add_column(escape(column), justify="right")
    for row in comparison.rows():
        above = row["above_optimum_percent"]
        table.add_row(
            row["method"],
            row["status"],
            number(row["duration_s"], ".4f"),
            "-" if above is None else f"{above:+.1f}",
        )
    console.print(table)
    results_in(folder)
    if comparison.collocation.status != "ok":
        raise PlanFailure(comparison.collocation.message)
