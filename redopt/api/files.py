"""The API's result files: where they go, writing them, reading them back, exports."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from redopt.config.source import TaskSource
from redopt.errors import InputError

if TYPE_CHECKING:
    from redopt.export import ExportedTrajectory
    from redopt.simulation.tracking import TrackingResult
    from redopt.summaries import PlanSummary, SimSummary


def check_out_file(target: Path | str, command: str, force: bool = False) -> None:
    """An OutputError now if ``command`` may not write the single file ``target`` (before a run)."""
    from redopt.file_output import check_file_target

    check_file_target(Path(target), command, force)


def draw(folder: Path | str) -> int:
    """Draw a result folder's figures and index.html; the number of figures there."""
    from redopt.figures import plot_folder
    from redopt.manifest import own

    own(plot_folder(Path(folder)), "plot")  # the figures belong to the result folder now
    return len(list(Path(folder).rglob("*.png")))


def summarize(
    problem: Any, result: Any, task_file: Path | str | None = None
) -> PlanSummary | SimSummary:
    """The typed summary (summary.json) of a plan or a simulation."""
    from redopt.summaries import summarize as summary_of

    return summary_of(problem, result, task_file)


def optimum_of(folder: Path | str, source: TaskSource) -> float:
    """The path optimum's t_f [s] in result ``folder`` (:func:`redopt.summary_check.optimum_of`)."""
    from redopt.summary_check import optimum_of as read_optimum

    return read_optimum(Path(folder), source.name, source.path)


def check_export(rate_hz: float, fmt: str) -> None:
    """An InputError unless ``rate_hz`` is a controller rate and ``fmt`` an export format."""
    from redopt.export import FORMATS, check_rate

    check_rate(rate_hz)
    if fmt not in FORMATS:
        raise InputError(f"--format {fmt!r}: expected one of {', '.join(FORMATS)}.")


def export_text(
    folder: Path | str, rate_hz: float, fmt: str = "csv"
) -> tuple[ExportedTrajectory, str]:
    """A plan folder's motion at a controller's rate as text, written nowhere.

    Returns (trajectory, text) for a text format (``csv``, ``json``, ``ros``):
    what ``redopt export RESULT --out -`` streams to stdout.
    """
    from redopt.export import FOLDER_FORMATS, export_folder, render

    check_export(rate_hz, fmt)
    if fmt in FOLDER_FORMATS:
        raise InputError(f"--format {fmt} writes a folder: give --out FOLDER, not '-'.")
    trajectory = export_folder(Path(folder), rate_hz)
    return trajectory, render(trajectory, fmt)


def export_plan(
    folder: Path | str,
    rate_hz: float,
    fmt: str = "csv",
    out: Path | str | None = None,
    force: bool = False,
) -> tuple[ExportedTrajectory, Path]:
    """Write a plan folder's motion at a controller's rate; returns (trajectory, file).

    ``rosbag2`` writes a bag folder (MCAP storage, :mod:`redopt.rosbag`),
    ``folder/trajectory_<rate>hz_rosbag2``, which replaces only a bag this
    command wrote there. The file is ``folder/trajectory_<rate>hz.<format>`` unless ``out`` is
    given, written atomically by the rule of :mod:`redopt.file_output`: never
    over a result's own files or another result's; inside ``folder`` it joins
    the manifest. A file redopt did not write is replaced only with
    ``force``. See :mod:`redopt.export`.
    """
    from redopt.export import FOLDER_FORMATS, default_name, export_folder, render
    from redopt.file_output import (
        check_file_target,
        check_folder_target,
        write_owned_file,
        write_owned_folder,
    )
    from redopt.plan_folder import result_inputs
    from redopt.rosbag import write_bag

    check_export(rate_hz, fmt)
    folder = Path(folder)
    target = Path(out) if out is not None else folder / default_name(rate_hz, fmt)
    inputs = result_inputs(folder)
    if fmt in FOLDER_FORMATS:
        check_folder_target(target, "export", inputs, home=folder)  # before the work
        trajectory = export_folder(folder, rate_hz)
        write_owned_folder(target, lambda bag: write_bag(trajectory, bag), "export", inputs, folder)
        return trajectory, Path(os.path.abspath(target))
    check_file_target(target, "export", force, inputs, home=folder)
    trajectory = export_folder(folder, rate_hz)
    target = write_owned_file(target, render(trajectory, fmt), "export", force, inputs, folder)
    return trajectory, target


def track_plan(
    folder: Path | str,
    rate_hz: float = 1000.0,
    controller: str = "computed_torque",
    mass_scale: float = 1.0,
    inertia_scale: float = 1.0,
    kp: float = 400.0,
    kd: float = 40.0,
) -> tuple[TrackingResult, dict[str, Any]]:
    """A plan folder's motion executed by a joint controller on the simulated robot.

    The controller runs at ``rate_hz`` with the robot's model perturbed by
    ``mass_scale`` and ``inertia_scale`` (1, 1: no mismatch); see
    :mod:`redopt.simulation.tracking`. Writes ``tracking.csv`` and
    ``tracking.json`` into the folder (its manifest lists them); returns
    (TrackingResult, figures).
    """
    from redopt.export import check_rate, controller_samples
    from redopt.output import write_tracking
    from redopt.plan_folder import load_result
    from redopt.simulation.tracking import CONTROLLERS, track

    check_rate(rate_hz)
    if controller not in CONTROLLERS:
        raise InputError(f"--controller {controller!r}: expected one of {', '.join(CONTROLLERS)}.")
    for name, value in (("--mass-scale", mass_scale), ("--inertia-scale", inertia_scale)):
        if not 0.1 <= value <= 10.0:
            raise InputError(f"{name} {value:g}: expected a factor between 0.1 and 10.")
    for name, value in (("--kp", kp), ("--kd", kd)):
        if not 0.0 <= value <= 1e6:
            raise InputError(f"{name} {value:g}: expected a gain between 0 and 1e6.")
    folder = Path(folder)
    robot, motion, summary = load_result(folder)
    t, q, qd, qdd, scale = controller_samples(motion, rate_hz)
    model = robot.with_scaled_inertia(mass_scale, inertia_scale)
    result = track(robot, model, t, q, qd, qdd, controller, kp, kd)
    figures = {
        "task": summary.get("task"),
        "method": summary.get("method"),
        "controller": controller,
        "rate_hz": rate_hz,
        "mass_scale": mass_scale,
        "inertia_scale": inertia_scale,
        "kp": kp,
        "kd": kd,
        "duration_s": float(t[-1]),
        "plan_duration_s": motion.duration,
        "max_cartesian_error_m": result.max_cartesian_error_m,
        "mean_cartesian_error_m": result.mean_cartesian_error_m,
        "max_joint_error_rad": result.max_joint_error_rad,
        "saturated_share": result.saturated,
    }
    write_tracking(folder, q, result, figures)
    return result, figures


def files_in(folder: Path | str) -> list[tuple[Path, str]]:
    """The files of a result folder (hidden ones aside), each with its size in words."""
    from redopt.folders import size_text

    files = sorted(p for p in Path(folder).rglob("*") if p.is_file() and not p.name.startswith("."))
    return [(file, size_text(file.stat().st_size)) for file in files]


def write_text_file(target: Path | str, text: str, force: bool = False) -> None:
    """Write ``text`` to a file atomically (``schema --out``), by :mod:`redopt.file_output`'s rule.

    A file redopt did not write is replaced only with ``force``; a result's
    files never.
    """
    from redopt.file_output import write_owned_file

    write_owned_file(Path(target), text, "schema", force)


def check_out(folder: Path | str, source: TaskSource | None = None, force: bool = False) -> str:
    """An OutputError now if a result could not be written at ``folder`` (before a long run).

    The rule is :mod:`redopt.folders`'s: redopt replaces only result folders
    it wrote, never over the task's own files, and with ``force`` writes into
    any folder without deleting anything.
    """
    from redopt.folders import check_target

    inputs = [] if source is None else source.input_files()
    return check_target(Path(folder), force, inputs)


def write(
    folder: Path | str,
    problem: Any,
    result: Any,
    task_file: Path | str | None = None,
    force: bool = False,
    source: TaskSource | None = None,
) -> Path:
    """Write a result folder (atomically) and return it.

    ``result`` is a PlanResult, a SimResult, a dict of SimResults by method
    (``simulate --compare``) or a Comparison (``compare``). ``folder`` is
    replaced only if redopt wrote it (:mod:`redopt.folders`); ``force``
    writes into another folder without deleting anything there. The files of
    ``source`` (the task, its robot) are never written over.
    """
    from redopt import output
    from redopt.comparison import Comparison
    from redopt.results import SimResult

    folder, task_file = Path(folder), None if task_file is None else Path(task_file)
    inputs = [] if source is None else source.input_files()
    if task_file is not None:
        inputs.append(task_file)
    if isinstance(result, Comparison):
        return output.write_comparison(folder, result, task_file, force, inputs)
    if isinstance(result, dict):
        writer = output.write_simulation_comparison
    elif isinstance(result, SimResult):
        writer = output.write_simulation
    else:
        writer = output.write_plan
    return writer(folder, problem, result, task_file, force, inputs)
