"""`redopt export`: a plan's motion at a controller's rate (CSV, JSON, or ROS YAML)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from redopt.cli.common import (
    OUTPUT,
    ForceOption,
    JsonOption,
    QuietOption,
    VerboseOption,
    console,
    emit,
    error_console,
    reported,
    table,
)
from redopt.errors import InputError

FORMAT_NAMES = ("csv", "json", "ros", "goal", "rosbag2")

RateOption = Annotated[
    float,
    typer.Option(
        "--rate",
        "-r",
        metavar="HZ",
        help="Controller rate [Hz], e.g. 1000 or 500: sample k is at k / rate.",
    ),
]
FormatOption = Annotated[
    str,
    typer.Option(
        "--format",
        "-f",
        metavar="|".join(FORMAT_NAMES),
        help="csv (a row per sample), json (arrays and figures), ros (a "
        "trajectory_msgs/JointTrajectory as YAML, ROS 2 field names), goal (a "
        "control_msgs/FollowJointTrajectory goal as YAML), or rosbag2 (a bag "
        "folder, MCAP storage: /joint_trajectory and /joint_states; pip install "
        "'redopt[ros]').",
        autocompletion=lambda: list(FORMAT_NAMES),
    ),
]


@reported
def export(
    context: typer.Context,
    result: Annotated[
        Path, typer.Argument(metavar="RESULT", help="A plan's result folder (redopt plan's).")
    ],
    rate: RateOption,
    fmt: FormatOption = "csv",
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            "-o",
            metavar="FILE",
            help="File to write, or - for stdout (a text format; the table then goes to "
            "stderr) \\[default: RESULT/trajectory_<rate>hz.<format>].",
        ),
    ] = None,
    force: ForceOption = False,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Resample a plan at a controller's rate, with the robot file's joint names.

    The motion is the planner's own interpolation, sampled at exactly k / rate
    up to its end: t_f is rounded up to a whole number of periods by slowing
    the motion uniformly (which keeps the limits). Frozen joints are listed at
    their fixed positions; efforts are recomputed by RNEA at every sample.
    """
    from redopt import api

    if out is not None and str(out) == "-":
        if OUTPUT.json:  # the decorator took --json into OUTPUT
            raise InputError("--out - writes the export to stdout, where --json also writes.")
        trajectory, text = api.export_text(result, rate, fmt)
        sys.stdout.write(text)
        sys.stdout.flush()
        if not OUTPUT.quiet:
            error_console.print(export_table(trajectory, Path("-")))
        return
    trajectory, file = api.export_plan(result, rate, fmt, out, force)
    console.print(export_table(trajectory, file))
    emit({**trajectory.summary(), "file": str(file)})


def export_table(trajectory, file: Path) -> Table:
    """What an export holds, and its torque and velocity ratios."""
    summary = trajectory.summary()
    shown = table(
        f"{summary.get('task')}, {summary.get('method')}: export",
        [("figure", "left"), ("value", "right")],
    )
    applied = {True: "", False: " (not applied)"}
    rows = [
        ("file", str(file)),
        ("rate [Hz]", f"{trajectory.rate_hz:g}"),
        ("samples", str(summary["samples"])),
        ("t_f [s], last sample", f"{trajectory.duration_s:.6g}"),
        ("plan's t_f [s]", f"{trajectory.plan_duration_s:.6g}"),
        ("time scale c", f"{trajectory.time_scale:.6f}"),
        ("joints (moving)", f"{len(trajectory.joint_names)} ({len(summary['active_joints'])})"),
        (
            "max |tau_i| / tau_i,max",
            f"{summary['max_torque_ratio']:.4f}{applied[trajectory.torque_checked]}",
        ),
        (
            "max |qd_i| / qd_i,max",
            f"{summary['max_velocity_ratio']:.4f}{applied[trajectory.velocity_checked]}",
        ),
        (
            "max |qd_i| at start, end [rad/s]",
            f"{summary['start_speed_rad_s']:.1e}, {summary['end_speed_rad_s']:.1e}",
        ),
    ]
    for name, value in rows:
        shown.add_row(escape(name), escape(value))
    return shown
