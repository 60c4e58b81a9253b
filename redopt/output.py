"""Write plan and simulation results: summary.json and CSV files, atomically.

A result folder is written in a hidden staging folder and swapped into place
at the end, so an interrupted run never leaves a half-written folder, and it
replaces only a folder redopt wrote (see :mod:`redopt.folders`).
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from redopt.folders import result_folder
from redopt.results import PlanResult, SimResult
from redopt.summaries import PlanSummary, SimSummary


@contextmanager
def _folder(
    target: Path, force: bool, inputs: Iterable[Path], nested: bool, by: str
) -> Iterator[Path]:
    """The top level of a result goes through :func:`result_folder`; a part of it is a mkdir."""
    if nested:
        target.mkdir(parents=True)
        yield target
        return
    with result_folder(target, force, inputs, by) as staging:
        yield staging


def _write_csv(
    path: Path, header: list[str], columns: list[np.ndarray], fmt: str = "%.10g"
) -> None:
    table = np.column_stack([np.asarray(c, float).reshape(len(columns[0]), -1) for c in columns])
    np.savetxt(path, table, delimiter=",", header=",".join(header), comments="", fmt=fmt)


#: Full precision, for the files `redopt export` rebuilds the planner's interpolation from.
EXACT = "%.17g"


def _write_json(path: Path, data: Any) -> None:
    with path.open("w") as handle:
        json.dump(data, handle, indent=2)
        handle.write("\n")


def _joint_names(prefix: str, n: int) -> list[str]:
    return [f"{prefix}{i}" for i in range(1, n + 1)]


def write_plan(
    folder: Path,
    problem,
    result: PlanResult,
    task_file: Path | None = None,
    force: bool = False,
    inputs: Iterable[Path] = (),
    nested: bool = False,
) -> Path:
    """Write a plan's results to ``folder`` (replaced atomically); returns ``folder``.

    Files: summary.json always; joint_path.csv once step 1 succeeded;
    phase.csv and trajectory.csv once step 2 succeeded. joint_path.csv and
    phase.csv are at full precision: `redopt export` rebuilds the planner's
    interpolation from them. A collocation plan writes nodes.csv (its nodes,
    and Hermite-Simpson's midpoints, at full precision); a point-to-point
    plan's trajectory.csv has no path columns.
    """
    n = problem.robot.n
    joints = [*_joint_names("q", n), *_joint_names("dq", n), *_joint_names("ddq", n)]
    joints += _joint_names("tau", n)
    with _folder(Path(folder), force, inputs, nested, "plan") as staging:
        _write_json(staging / "summary.json", PlanSummary.of(problem, result, task_file).as_dict())
        if result.joint_path is not None:
            jp = result.joint_path
            _write_csv(
                staging / "joint_path.csv", ["s", *_joint_names("q", n)], [jp.s, jp.q], EXACT
            )
        if result.timing is not None:
            timing = result.timing
            extra = [(name, values) for name, values in (
                ("mvc_a", timing.mvc_acceleration),
                ("mvc_path_v", timing.mvc_path_speed),
                ("mvc_path_a", timing.mvc_path_acceleration),
                # A third-order motion's knots (redopt.timing.torque_rate).
                ("t", getattr(timing, "knot_times", None)),
                ("sdd", getattr(timing, "knot_sdd", None)),
            ) if values is not None]  # fmt: skip
            _write_csv(
                staging / "phase.csv",
                ["s", "sd", "mvc_t", "mvc_v", *(name for name, _ in extra)],
                [timing.grid, timing.sd, timing.mvc_torque, timing.mvc_velocity,
                 *(values for _, values in extra)],
                EXACT,
            )  # fmt: skip
        if result.solution is not None:
            _write_nodes(staging / "nodes.csv", result.solution, joints)
        if result.trajectory is not None:
            tr = result.trajectory
            if problem.path is None:  # no path: s and s-dot would be made up
                _write_csv(
                    staging / "trajectory.csv", ["t", *joints], [tr.t, tr.q, tr.qd, tr.qdd, tr.tau]
                )
            else:
                _write_csv(
                    staging / "trajectory.csv",
                    ["t", "s", "sd", "sdd", *joints],
                    [tr.t, tr.s, tr.sd, tr.sdd, tr.q, tr.qd, tr.qdd, tr.tau],
                )
    return folder


def _write_nodes(path: Path, solution, joints: list[str]) -> None:
    """A collocation's nodes and midpoints in time order; ``midpoint`` is 1 on midpoints."""
    t, q, qd, qdd, tau = solution.t, solution.q, solution.qd, solution.qdd, solution.tau
    flags = np.zeros(len(t))
    if solution.middle is not None:
        mq, mqd, mtau, mqdd = solution.middle
        order = np.argsort(np.concatenate([t, 0.5 * (t[:-1] + t[1:])]), kind="stable")
        t = np.concatenate([t, 0.5 * (solution.t[:-1] + solution.t[1:])])[order]
        q, qd, qdd, tau = (
            np.concatenate([a, b])[order] for a, b in ((q, mq), (qd, mqd), (qdd, mqdd), (tau, mtau))
        )
        flags = np.concatenate([flags, np.ones(len(mq))])[order]
    _write_csv(path, ["t", "midpoint", *joints], [t, flags, q, qd, qdd, tau], EXACT)


def write_comparison(
    folder: Path,
    comparison,
    task_file: Path | None = None,
    force: bool = False,
    inputs: Iterable[Path] = (),
) -> Path:
    """A comparison's folder (replaced atomically); returns ``folder``.

    Files: compare.json and compare.csv; one plan folder per method; for a
    point-to-point task, points.csv (the traced path) and task.yaml (the
    derived task, complete, as it was planned).
    """
    rows = comparison.rows()
    with result_folder(folder, force, inputs, "compare") as staging:
        _write_json(staging / "compare.json", rows)
        columns = ["method", "status", "duration_s", "above_optimum_percent"]
        lines = [",".join(columns)] + [",".join(str(row[c]) for c in columns) for row in rows]
        (staging / "compare.csv").write_text("\n".join(lines) + "\n")
        problem = comparison.problem
        write_plan(
            staging / problem.method, problem, comparison.collocation, task_file, nested=True
        )
        for method, result in comparison.two_step.items():
            problem = comparison.two_step_problems[method]
            task = task_file if comparison.derived is None else Path(folder) / "task.yaml"
            write_plan(staging / method, problem, result, task, nested=True)
        if comparison.points is None:  # a path task: the two-step plans are of its own path
            return folder
        header = "x,y" if comparison.points.shape[1] == 2 else "x,y,z"
        np.savetxt(
            staging / "points.csv",
            comparison.points,
            delimiter=",",
            header=header,
            comments="",
            fmt="%.17g",
        )
        derived_file = staging / "task.yaml"
        note = f"# The path traced by the global optimum of {task_file} (redopt compare).\n"
        derived_file.write_text(comparison.derived.to_yaml(note))
    return folder


def write_simulation(
    folder: Path,
    problem,
    result: SimResult,
    task_file: Path | None = None,
    force: bool = False,
    inputs: Iterable[Path] = (),
    nested: bool = False,
) -> Path:
    """summary.json and timeseries.csv of a simulation in ``folder`` (replaced atomically).

    timeseries.csv columns: t, q1..qn, dq1..dqn, ddq1..ddqn, tau1..taun,
    x1..xm, x_d1..x_dm, error (of the position [m]), dq_norm, tau_norm,
    preview [s] when MBP or MBPD chose its window online, and
    orientation_error [rad] for an orientation task.
    """
    n, m = problem.robot.n, problem.robot.m
    with _folder(Path(folder), force, inputs, nested, "simulate") as staging:
        _write_json(staging / "summary.json", SimSummary.of(problem, result, task_file).as_dict())
        header = [
            "t",
            *_joint_names("q", n),
            *_joint_names("dq", n),
            *_joint_names("ddq", n),
            *_joint_names("tau", n),
            *_joint_names("x", m),
            *_joint_names("x_d", m),
            "error",
            "dq_norm",
            "tau_norm",
        ]
        columns = [result.t, result.q, result.qd, result.qdd, result.tau, result.x, result.x_d]
        columns += [result.error, result.velocity_norm, result.torque_norm]
        if result.preview_s is not None:
            header.append("preview")
            columns.append(result.preview_s)
        if result.orientation_error_rad is not None:
            header.append("orientation_error")
            columns.append(result.orientation_error_rad)
        _write_csv(staging / "timeseries.csv", header, columns)
    return folder


def write_simulation_comparison(
    folder: Path,
    problem,
    results: dict[str, SimResult],
    task_file: Path | None = None,
    force: bool = False,
    inputs: Iterable[Path] = (),
) -> Path:
    """compare.json and compare.csv of `simulate --compare`, and one folder per method."""
    rows = [
        {"method": method, "status": str(r.status), **r.indices()} for method, r in results.items()
    ]
    with result_folder(folder, force, inputs, "compare") as staging:
        _write_json(staging / "compare.json", rows)
        columns = list(rows[0])
        lines = [",".join(columns)] + [",".join(str(row[c]) for c in columns) for row in rows]
        (staging / "compare.csv").write_text("\n".join(lines) + "\n")
        for method, result in results.items():
            write_simulation(staging / method, problem, result, task_file, nested=True)
    return folder


def write_tracking(folder: Path, q_desired: np.ndarray, result, figures: dict[str, Any]) -> None:
    """tracking.csv and tracking.json of `redopt track` in a plan's folder, in its manifest.

    tracking.csv columns: t, q_d1..q_dn (desired), q1..qn (reached), joint_error
    [rad], cartesian_error [m]. Each file is written atomically.
    """
    import io

    from redopt.file_output import write_owned_file

    n = q_desired.shape[1]
    header = ["t", *_joint_names("q_d", n), *_joint_names("q", n), "joint_error", "cartesian_error"]
    table = np.column_stack(
        [result.t, q_desired, result.q, result.joint_error, result.cartesian_error]
    )
    text = io.StringIO()
    np.savetxt(text, table, delimiter=",", header=",".join(header), comments="", fmt="%.12g")
    folder = Path(folder)
    write_owned_file(folder / "tracking.csv", text.getvalue(), "track", home=folder)
    write_owned_file(folder / "tracking.json", json.dumps(figures, indent=2) + "\n", "track",
                     home=folder)  # fmt: skip
