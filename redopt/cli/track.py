"""`redopt track`: a plan executed by a joint controller on the simulated robot."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape

from redopt.cli.common import (
    JsonOption,
    QuietOption,
    VerboseOption,
    console,
    emit,
    reported,
    results_in,
    table,
)
from redopt.cli.export import RateOption

CONTROLLER_NAMES = ("computed_torque", "pd")


@reported
def track(
    context: typer.Context,
    result: Annotated[
        Path, typer.Argument(metavar="RESULT", help="A plan's result folder (redopt plan's).")
    ],
    rate: RateOption = 1000.0,
    controller: Annotated[
        str,
        typer.Option(
            "--controller",
            "-c",
            metavar="|".join(CONTROLLER_NAMES),
            help="computed_torque, or pd (feed-forward plus inertia-scaled joint loops).",
            autocompletion=lambda: list(CONTROLLER_NAMES),
        ),
    ] = "computed_torque",
    mass_scale: Annotated[
        float,
        typer.Option("--mass-scale", metavar="X", help="The controller's link masses x X."),
    ] = 1.0,
    inertia_scale: Annotated[
        float,
        typer.Option(
            "--inertia-scale",
            metavar="X",
            help="The controller's inertias x X, besides --mass-scale.",
        ),
    ] = 1.0,
    kp: Annotated[
        float, typer.Option("--kp", metavar="GAIN", help="Position gain [1/s^2].")
    ] = 400.0,
    kd: Annotated[float, typer.Option("--kd", metavar="GAIN", help="Velocity gain [1/s].")] = 40.0,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Execute a plan with a joint controller on the simulated robot: tracking errors.

    The controller runs at --rate with its own model of the robot (perturbed by
    --mass-scale and --inertia-scale for a model mismatch); the torque is held
    over each period and clipped to the robot's limits. Writes tracking.csv and
    tracking.json into the result folder.
    """
    from redopt import api

    _, figures = api.track_plan(result, rate, controller, mass_scale, inertia_scale, kp, kd)
    shown = table(
        f"{figures['task']}, {figures['method']}: tracked by {controller}",
        [("figure", "left"), ("value", "right")],
    )
    for name, value in (
        ("rate [Hz]", f"{rate:g}"),
        ("model mismatch (mass, inertia)", f"{mass_scale:g}, {inertia_scale:g}"),
        ("max task-point error [m]", f"{figures['max_cartesian_error_m']:.3e}"),
        ("mean task-point error [m]", f"{figures['mean_cartesian_error_m']:.3e}"),
        ("max joint error [rad]", f"{figures['max_joint_error_rad']:.3e}"),
        ("periods with a saturated torque", f"{100 * figures['saturated_share']:.1f} %"),
    ):
        shown.add_row(escape(name), escape(value))
    console.print(shown)
    results_in(result)
    emit({**figures, "folder": str(result)})
