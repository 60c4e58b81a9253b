"""`redopt plan`: the minimum-time motion along a task's path (or to its goal)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from redopt.catalog import PLANNERS
from redopt.cli.common import (
    ForceOption,
    JsonOption,
    PlotOption,
    QuietOption,
    SetOption,
    VerboseOption,
    compact,
    console,
    emit,
    method_option,
    note,
    number,
    out_option,
    plot,
    progress_text,
    ratio,
    reported,
    results_in,
    table,
)
from redopt.cli.export import FormatOption
from redopt.errors import PlanFailure


@reported
def plan(
    context: typer.Context,
    task: Annotated[Path, typer.Argument(metavar="TASK", help="Task file (YAML).")],
    method: method_option(PLANNERS, "Planner method") = None,
    set_: SetOption = None,
    out: out_option("<task output>/<method>") = None,
    plot_figures: PlotOption = False,
    force: ForceOption = False,
    rate: Annotated[
        float | None,
        typer.Option(
            "--rate",
            "-r",
            metavar="HZ",
            help="Also export the motion at this controller rate [Hz] (as `redopt export`).",
        ),
    ] = None,
    fmt: FormatOption = "csv",
    optimum: Annotated[
        Path | None,
        typer.Option(
            "--optimum",
            metavar="RESULT",
            help="A path optimum's result folder (`redopt plan TASK -m collocation`) of the "
            "same task: the table and summary.json give the plan's gap to it.",
        ),
    ] = None,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Plan the minimum-time motion along the task's Cartesian path (or to its goal)."""
    from redopt import api

    if rate is not None:
        api.check_export(rate, fmt)
    source = api.read_task(task, set_, method)
    if optimum is not None:
        source = source.with_overrides({"check.optimum_s": api.optimum_of(optimum, source)})
    problem = source.build()
    for text in api.unused_overrides(source):
        note(text)
    folder = out if out is not None else source.output_folder() / problem.method
    api.check_out(folder, source, force)
    with console.status(f"planning {problem.name} with {problem.method} ...") as status:
        result = api.plan(problem, progress_text(status))
    api.write(folder, problem, result, task, force, source)
    exported = None
    if rate is not None and result.status == "ok":
        trajectory, file = api.export_plan(folder, rate, fmt)
        exported = {**trajectory.summary(), "file": str(file)}
    if plot_figures:
        plot(folder)
    summary = api.summarize(problem, result, task)
    console.print(_table(problem, summary))
    for text in result.notes:
        note(text)
    if exported is not None:
        console.print(
            f"exported at {rate:g} Hz: {exported['samples']} samples to t_f = "
            f"{exported['duration_s']:.6g} s, max torque ratio "
            f"{exported['max_torque_ratio']:.4f}, in {escape(exported['file'])}",
            soft_wrap=True,
        )
    elif rate is not None:
        note(f"not exported: the plan's status is {result.status}")
    results_in(folder)
    emit({**summary.as_dict(), "folder": str(folder), "export": exported})
    if result.status != "ok":
        raise PlanFailure(result.message)


def _table(problem, summary) -> Table:
    result = table(
        f"{problem.name}: {problem.robot.name}, {problem.method}",
        [("figure", "left"), ("value", "right")],
    )
    limits = summary.limits
    parameters = ", ".join(f"{key}={compact(value)}" for key, value in summary.params.items())
    rows = [
        ("status", summary.status),
        ("parameters", parameters),
        ("minimum time t_f [s]", number(summary.duration_s, ".4f")),
    ]
    if problem.path is None:  # point to point: one solve, checked on its own motion
        verification = summary.verification
        rows += [
            ("solve wall time [s]", f"{summary.step2_wall_s:.3f}"),
            ("TOPP on the optimal path [s]", number(verification.get("topp_duration_s"), ".4f")),
        ]
    else:
        rows += [
            ("step 1 wall time [s]", f"{summary.step1_wall_s:.3f}"),
            ("step 2 wall time [s]", f"{summary.step2_wall_s:.3f}"),
        ]
    rows += [
        ("max |tau_i| / tau_i,max", ratio(summary.max_torque_ratio, limits["torque"])),
        ("max |qd_i| / qd_i,max", ratio(summary.max_velocity_ratio, limits["velocity"])),
    ]
    for name, value in (
        ("max |qdd_i| / qdd_i,max", summary.max_acceleration_ratio),
        ("max ||x-dot|| / path_speed", summary.max_path_speed_ratio),
        ("max ||x-ddot|| / path_acceleration", summary.max_path_acceleration_ratio),
        ("max |dtau_i/dt| / torque_rate", summary.max_torque_rate_ratio),
    ):
        if value is not None:
            rows.append((name, f"{value:.4f}"))
    if summary.minimum_duration_s is not None:
        rows.append(("TOPP-RA's minimum time t_f* [s]", f"{summary.minimum_duration_s:.4f}"))
    if summary.gap_percent is not None and summary.method != "collocation":
        gap = f"{summary.gap_percent:+.2f} (optimum {summary.optimum_s:.4f} s)"
        rows.append(("above the path optimum [%]", gap))
    if summary.two_step_s is not None:
        method = summary.two_step_method.upper()
        rows.append((f"best two-step t_f [s] ({method})", f"{summary.two_step_s:.4f}"))
        if summary.two_step_gap_percent is not None:
            start = summary.optimum_start
            rows.append(("path optimum t_f [s]", f"{summary.optimum_s:.4f}"))
            rows.append(("two-step above the optimum [%]", f"{summary.two_step_gap_percent:+.2f}"))
            if start:
                rows.append(("optimum from the plan of", start.upper()))
    if problem.path is None:
        rows.append(("terminal error", number(summary.verification.get("terminal_error"), ".2e")))
    else:
        rows.append(("max path error [m]", number(summary.max_path_error_m, ".2e")))
        if summary.max_orientation_error_rad is not None:
            rows.append(
                ("max orientation error [rad]", number(summary.max_orientation_error_rad, ".2e"))
            )
        rows.append(
            ("smallest joint-range margin [rad]", number(summary.min_range_margin_rad, ".4f"))
        )
    for name, value in rows:
        result.add_row(escape(name), escape(value))
    return result
