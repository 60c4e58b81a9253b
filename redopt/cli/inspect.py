"""`redopt inspect`: a robot's joints, limits, frames, and its end effector at q."""

from __future__ import annotations

import dataclasses
import math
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
    table,
)


@reported
def inspect(
    context: typer.Context,
    robot: Annotated[
        str, typer.Argument(metavar="ROBOT", help="Robot file (YAML) or shipped robot name.")
    ],
    q: Annotated[
        str | None,
        typer.Option(
            "--q", metavar="Q1,Q2,...", help="Configuration [rad], e.g. '0, -0.3, 0, 0.6, 0, 0.9'."
        ),
    ] = None,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Show a robot's joints and limits, its frames, and f(q) with the Jacobian's rank."""
    from redopt import api
    from redopt.errors import InputError

    values = None
    if q is not None:
        try:
            values = [float(v) for v in q.replace("[", "").replace("]", "").split(",")]
        except ValueError:
            raise InputError(f"--q {q!r}: expected numbers separated by commas.") from None
    report = api.inspect(robot, values)
    shown = table(
        f"{report.name}: {len(report.joints)} active joints, task {report.task}",
        [(c, "left") for c in ("joint", "name", "type", "range [rad]", "velocity", "torque")],
    )
    for joint in report.joints:
        shown.add_row(
            str(joint.index),
            escape(joint.name),
            joint.kind,
            (
                f"[{joint.lower_rad:.4g}, {joint.upper_rad:.4g}]"
                if math.isfinite(joint.lower_rad) and math.isfinite(joint.upper_rad)
                else "none"
            ),
            f"{joint.velocity:.4g}",
            f"{joint.torque:.4g}",
        )
    console.print(shown)
    console.print(f"frames: {escape(', '.join(report.frames))}", soft_wrap=True)
    if report.locked:
        console.print(
            f"{len(report.locked)} joints off the chain to {escape(report.end_effector)} are "
            f"locked (at 0, or their frozen: value): {escape(', '.join(report.locked))}",
            soft_wrap=True,
        )
    position = ", ".join(f"{v:.6f}" for v in report.position)
    console.print(f"q = [{', '.join(f'{v:.6g}' for v in report.q)}] rad")
    console.print(
        f"end effector {escape(report.end_effector)}: f(q) = [{position}] m "
        "(path.start: auto takes it from q0)"
    )
    sv = ", ".join(f"{v:.4g}" for v in report.singular_values)
    console.print(f"Jacobian: rank {report.rank} of {report.m}; singular values {sv}")
    if report.idle_joints:
        names = {joint.index: joint.name for joint in report.joints}
        idle = ", ".join(f"{number} ({names.get(number, '?')})" for number in report.idle_joints)
        line = ", ".join(f"{number}: {value:.6g}" for number, value in report.idle_joints.items())
        several = len(report.idle_joints) > 1
        console.print(
            f"joint{'s' if several else ''} {escape(idle)} do{'' if several else 'es'} not move "
            f"the task point at q: if that holds everywhere, add frozen: {{{line}}} to the "
            "robot file"
        )
    emit(dataclasses.asdict(report))
