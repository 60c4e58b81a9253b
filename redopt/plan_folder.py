"""A plan's result folder read back: its robot, its motion and its summary, all checked.

``export`` and ``track`` start here. The files are checked against the
manifest's records first (:func:`redopt.manifest.verify_files`), the
summary against the fields redopt writes (:func:`redopt.summary_check.check_read_summary`),
and each table's values (finite numbers, the robot's columns) as they are
read, so an edited or cut-off result is an input error that names the file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from redopt.errors import InputError
from redopt.manifest import verify_files
from redopt.results.planned import NodeMotion, PathMotion, PlannedMotion
from redopt.summary_check import check_read_summary

#: How a plan folder's files are made again.
RERUN = "`redopt plan` on its task"


def result_inputs(folder: Path) -> list[Path]:
    """The files of a plan folder that export and track read (those present)."""
    names = ("summary.json", "joint_path.csv", "phase.csv", "nodes.csv")
    return [Path(folder) / name for name in names if (Path(folder) / name).exists()]


def load_result(folder: Path) -> tuple[Any, PlannedMotion, dict[str, Any]]:
    """The robot, the motion and the summary of a plan's result folder.

    Raises:
        InputError: Not a plan folder, a plan without a motion, a plan that is
            not ok, or a robot file that no longer matches the plan.
    """
    folder = Path(folder)
    summary_file = folder / "summary.json"
    if not summary_file.is_file():
        raise InputError(
            f"{folder}: not a plan's result folder (no summary.json); give the folder "
            "`redopt plan` wrote, e.g. results/ch2_3r_line/acc."
        )
    verify_files(folder, [path.name for path in result_inputs(folder)], RERUN)
    try:
        summary = check_read_summary(json.loads(summary_file.read_text()), summary_file)
    except (OSError, ValueError) as exc:
        raise InputError(f"{summary_file}: cannot be read as JSON ({exc}).") from None
    if (folder / "timeseries.csv").is_file() or "robot_file" not in summary:
        raise InputError(
            f"{folder}: not a plan's result folder (a simulation's or a comparison's cannot be "
            "exported; give one of a comparison's method folders)."
        )
    status = summary.get("status")
    if status != "ok":
        raise InputError(
            f"{folder}: the plan's status is {status!r}, not 'ok' ({summary.get('message', '')}). "
            "Only a plan that passed its check is exported."
        )
    duration = summary.get("duration_s")
    if isinstance(duration, bool) or not isinstance(duration, int | float) or not duration > 0:
        raise InputError(
            f"{summary_file}: field 'duration_s' is {duration!r}, but an ok plan has a positive "
            "motion time; the result was edited: plan it again."
        )
    robot_file = summary.get("robot_file")
    if not robot_file or not Path(robot_file).is_file():
        raise InputError(
            f"{summary_file}: field 'robot_file': {robot_file!r} is not a file; the export needs "
            "the plan's robot file."
        )
    from redopt.config.robots import load_robot

    robot = load_robot(robot_file)
    try:
        if summary["method"] == "collocation":
            motion: PlannedMotion = NodeMotion(_read_nodes(folder, robot.n), robot)
        else:
            motion = _read_path_motion(folder, robot)
    except ValueError as exc:  # scipy's splines: s or t not increasing, too few rows
        raise InputError(
            f"{folder}: its tables do not make a motion ({str(exc).rstrip('.')}); the result was "
            "edited: plan the task again."
        ) from None
    if not math.isclose(motion.duration, summary["duration_s"], rel_tol=1e-9):
        raise InputError(
            f"{folder}: the motion in its files takes {motion.duration:.9g} s but summary.json "
            f"says {summary['duration_s']:.9g} s; plan it again."
        )
    return robot, motion, summary


def _read_table(
    path: Path, columns: int, more: bool = False, increasing: bool = False
) -> tuple[list[str], np.ndarray]:
    """A result CSV of ``columns`` columns (at least that many with ``more``).

    With ``increasing``, its first column (s) must rise strictly from row to
    row, as the splines built on it need.
    """
    if not path.is_file():
        raise InputError(f"{path}: missing; plan the task again to write it.")
    header = path.read_text().split("\n", 1)[0].split(",")
    try:
        table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except ValueError as exc:
        raise InputError(
            f"{path}: not a table of numbers ({str(exc).splitlines()[0]}); the result was cut off "
            "or edited: plan the task again."
        ) from None
    bad = np.argwhere(~np.isfinite(table))
    if len(bad):
        row, column = bad[0]
        name = header[column] if column < len(header) else column + 1
        raise InputError(
            f"{path}: row {row + 2}, column {name} is {table[row, column]}, not a finite number; "
            "the result was edited: plan the task again."
        )
    if table.shape[1] < columns or (table.shape[1] > columns and not more):
        raise InputError(
            f"{path}: {table.shape[1]} columns, expected {columns} for the robot file's "
            "active joints; the robot file changed since the plan: plan it again."
        )
    if increasing and len(table) > 1:
        falls = np.flatnonzero(np.diff(table[:, 0]) <= 0.0)
        if len(falls):
            row = falls[0] + 1
            raise InputError(
                f"{path}: column {header[0]} falls from {table[row - 1, 0]:.9g} (row {row + 1}) "
                f"to {table[row, 0]:.9g} (row {row + 2}), where it must rise from row to row; "
                "the result was edited: plan the task again."
            )
    return header, table


def _read_path_motion(folder: Path, robot: Any) -> PathMotion:
    from redopt.results import CubicTimeParameterization, JointPath, TimeParameterization

    _, joints = _read_table(folder / "joint_path.csv", 1 + robot.n, increasing=True)
    header, phase = _read_table(folder / "phase.csv", 4, more=True, increasing=True)
    if "t" in header and "sdd" in header:  # a third-order motion, by its knots
        column = {name: phase[:, header.index(name)] for name in ("s", "sd", "t", "sdd")}
        timing = CubicTimeParameterization.from_knots(
            column["t"], column["s"], column["sd"], column["sdd"], phase[:, 2], phase[:, 3]
        )
    else:
        timing = TimeParameterization.from_speeds(
            phase[:, 0], phase[:, 1], phase[:, 2], phase[:, 3]
        )
    return PathMotion(JointPath(joints[:, 0], joints[:, 1:]), timing, robot)


def _read_nodes(folder: Path, n: int):
    from redopt.collocation.problem import Solution

    _, table = _read_table(folder / "nodes.csv", 2 + 4 * n)
    is_middle = table[:, 1] > 0.5

    def parts(rows: np.ndarray) -> tuple[np.ndarray, ...]:
        return tuple(rows[:, 2 + i * n : 2 + (i + 1) * n] for i in range(4))

    nodes = table[~is_middle]
    q, qd, qdd, tau = parts(nodes)
    middle = None
    if is_middle.any():
        mq, mqd, mqdd, mtau = parts(table[is_middle])
        middle = (mq, mqd, mtau, mqdd)
    return Solution(
        t_f=float(nodes[-1, 0]),
        t=nodes[:, 0],
        q=q,
        qd=qd,
        tau=tau,
        intervals=len(nodes) - 1,
        status="exported",
        success=True,
        iterations=0,
        wall_s=0.0,
        qdd=qdd,
        middle=middle,
    )
