"""`redopt simulate`: torque control along a timed Cartesian path (Chapter 3)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.progress import BarColumn, TextColumn, TimeRemainingColumn
from rich.table import Table

from redopt.catalog import CONTROLLERS
from redopt.cli.common import (
    ForceOption,
    JsonOption,
    PlotOption,
    QuietOption,
    SetOption,
    VerboseOption,
    console,
    emit,
    method_option,
    note,
    out_option,
    plot,
    progress_bars,
    reported,
    results_in,
)
from redopt.cli.common import table as new_table
from redopt.errors import InputError, SimulationFailure

#: Rows of the table: heading, summary field, format.
COLUMNS = (
    ("mean ||tau|| [Nm]", "mean_torque_norm", ".4f"),
    ("peak ||tau|| [Nm]", "peak_torque_norm", ".4f"),
    ("final ||qd|| [rad/s]", "final_velocity_norm", ".4f"),
    ("max ||qd|| [rad/s]", "max_velocity_norm", ".4f"),
    ("max error [m]", "max_cartesian_error_m", ".2e"),
    ("max |qd_i| / qd_i,max", "max_velocity_ratio", ".3f"),
    ("max |tau_i| / tau_i,max", "max_torque_ratio", ".3f"),
    ("out of joint range [rad]", "max_position_violation_rad", ".3g"),
    ("real-time factor", "real_time_factor", ".1f"),
)
#: The row an orientation task adds after the position error.
ORIENTATION_COLUMN = ("max orientation error [rad]", "max_orientation_error_rad", ".2e")


@reported
def simulate(
    context: typer.Context,
    task: Annotated[
        Path, typer.Argument(metavar="TASK", help="Simulation task file (YAML, with 'simulation').")
    ],
    method: method_option(CONTROLLERS, "Controller") = None,
    set_: SetOption = None,
    out: out_option("<task output>/<method> or /compare") = None,
    compare_all: Annotated[
        bool,
        typer.Option("--compare", metavar="", help="Run every controller and print one table."),
    ] = False,
    plot_figures: PlotOption = False,
    force: ForceOption = False,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Simulate torque control along the task's timed Cartesian path (Chapter 3)."""
    from redopt import api

    if compare_all and method is not None:
        raise InputError("--compare runs every method: leave out --method.")
    source = api.expect(api.read_task(task, set_), "simulate").with_method(method)
    problem = source.build()
    methods = CONTROLLERS.names() if compare_all else (problem.method,)
    name = "compare" if compare_all else problem.method
    folder = out if out is not None else source.output_folder() / name
    api.check_out(folder, source, force)
    with progress_bars(
        TextColumn("{task.description}"),
        BarColumn(),
        TextColumn("{task.percentage:>3.0f} %"),
        TimeRemainingColumn(),
        transient=True,
    ) as bar:
        jobs = {name: bar.add_task(f"{problem.name}: {name}", total=1.0) for name in methods}
        results = api.simulate_all(
            problem, methods, lambda name, done: bar.update(jobs[name], completed=done)
        )
    result = results if compare_all else results[problem.method]
    api.write(folder, problem, result, task, force, source)
    if plot_figures:
        plot(folder)
    title = f"{problem.name}: {problem.robot.name}, t_f = {problem.law.duration:.4f} s"
    summaries = {name: api.summarize(problem, result, task) for name, result in results.items()}
    console.print(_table(title, summaries))
    for text in problem.notes:
        note(text)
    results_in(folder)
    figures = {name: summary.as_dict() for name, summary in summaries.items()}
    emit({**(figures if compare_all else figures[problem.method]), "folder": str(folder)})
    failed = [(name, s) for name, s in summaries.items() if s.status != "ok"]
    if failed:
        raise SimulationFailure("; ".join(f"{n} {s.status}: {s.message}" for n, s in failed) + ".")


def _table(title: str, summaries: dict) -> Table:
    # One row per figure and one column per method: it fits 80 columns.
    table = new_table(title, [("figure", "left")] + [(m, "right") for m in summaries])
    table.caption = (
        "max error: of the end effector's position, ||x_d - x||; real-time factor: "
        "simulated s per wall s"
    )
    table.add_row("status", *(s.status for s in summaries.values()))
    columns = COLUMNS
    if any(s.max_orientation_error_rad is not None for s in summaries.values()):
        columns = (*COLUMNS[:5], ORIENTATION_COLUMN, *COLUMNS[5:])
    for heading, field, spec in columns:
        values = (getattr(summary, field) for summary in summaries.values())
        table.add_row(escape(heading), *("-" if v is None else format(v, spec) for v in values))
    return table
