"""Write plan and simulation results: summary.json and CSV files, atomically.

A result folder is written in a temporary sibling folder and renamed into
place at the end, so an interrupted run never leaves a half-written folder.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from redopt import __version__
from redopt.planner import PlanningProblem
from redopt.results import PlanResult, SimResult


@contextmanager
def atomic_folder(target: Path) -> Iterator[Path]:
    """A temporary folder that replaces ``target`` when the block ends without error."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        yield staging
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    old = None
    if target.exists():
        old = target.with_name(f".{target.name}.old-{os.getpid()}")
        os.replace(target, old)
    os.replace(staging, target)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def atomic_file(target: Path, text: str) -> None:
    """Write ``text`` to ``target`` through a temporary sibling and a rename."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, staging = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    try:
        with os.fdopen(handle, "w") as stream:
            stream.write(text)
        os.replace(staging, target)
    except BaseException:
        Path(staging).unlink(missing_ok=True)
        raise


def _write_csv(path: Path, header: list[str], columns: list[np.ndarray]) -> None:
    table = np.column_stack([np.asarray(c, float).reshape(len(columns[0]), -1) for c in columns])
    np.savetxt(path, table, delimiter=",", header=",".join(header), comments="", fmt="%.10g")


def _joint_names(prefix: str, n: int) -> list[str]:
    return [f"{prefix}{i}" for i in range(1, n + 1)]


def summary(problem: PlanningProblem, result: PlanResult, task_file: Path | None) -> dict[str, Any]:
    """The summary.json content of a plan."""
    check = result.check
    joint_path = result.joint_path
    data: dict[str, Any] = {
        "task": problem.name,
        "task_file": str(task_file) if task_file else None,
        "robot": problem.robot.name,
        "robot_file": problem.robot.source,
        "method": result.method,
        "params": result.params,
        "ds": problem.ds,
        "status": str(result.status),
        "message": result.message,
        "duration_s": result.duration_s,
        "q0": (problem.q0 if result.q0 is None else result.q0).tolist(),
        "q0_given": problem.q0.tolist(),
        "initial_configuration": (
            None if result.initial_search is None else result.initial_search.as_dict()
        ),
        "q_final": None if joint_path is None else joint_path.q[-1].tolist(),
        "joint_path_length_rad": None if joint_path is None else joint_path.joint_length(),
        "step1_wall_s": result.step1_wall_s,
        "step2_wall_s": result.step2_wall_s,
        "check_wall_s": result.check_wall_s,
        "max_torque_ratio": None if check is None else check.max_torque_ratio,
        "max_velocity_ratio": None if check is None else check.max_velocity_ratio,
        # A point-to-point plan has no path; its terminal error is under "collocation".
        "max_path_error_m": (
            None if check is None or result.method == "collocation" else check.max_path_error_m
        ),
        "max_position_excess_rad": None if check is None else check.max_position_excess_rad,
        "check_samples": None if check is None else check.samples,
        "limits": {
            "torque": problem.topp.torque,
            "velocity": problem.topp.velocity,
            "position": problem.topp.position,
            "torque_scale": problem.topp.torque_scale,
            "velocity_scale": problem.topp.velocity_scale,
            "torque_max_nm": problem.topp.torque_limits(problem.robot).tolist(),
            "velocity_max_rad_s": problem.topp.velocity_limits(problem.robot).tolist(),
        },
        "topp_gridpoints": None if result.timing is None else len(result.timing.grid),
        "step1_info": {} if joint_path is None else joint_path.info,
        "collocation": result.collocation,
        "redopt_version": __version__,
    }
    return data


def write_plan(
    folder: Path, problem: PlanningProblem, result: PlanResult, task_file: Path | None = None
) -> Path:
    """Write a plan's results to ``folder`` (replaced atomically); returns ``folder``.

    Files: summary.json always; joint_path.csv once step 1 succeeded;
    phase.csv and trajectory.csv once step 2 succeeded.
    """
    n = problem.robot.n
    with atomic_folder(folder) as staging:
        with (staging / "summary.json").open("w") as handle:
            json.dump(summary(problem, result, task_file), handle, indent=2)
            handle.write("\n")
        if result.joint_path is not None:
            jp = result.joint_path
            _write_csv(staging / "joint_path.csv", ["s", *_joint_names("q", n)], [jp.s, jp.q])
        if result.timing is not None:
            timing = result.timing
            _write_csv(
                staging / "phase.csv",
                ["s", "sd", "mvc_t", "mvc_v"],
                [timing.grid, timing.sd, timing.mvc_torque, timing.mvc_velocity],
            )
        if result.trajectory is not None:
            tr = result.trajectory
            header = [
                "t",
                "s",
                "sd",
                "sdd",
                *_joint_names("q", n),
                *_joint_names("dq", n),
                *_joint_names("ddq", n),
                *_joint_names("tau", n),
            ]
            _write_csv(
                staging / "trajectory.csv",
                header,
                [tr.t, tr.s, tr.sd, tr.sdd, tr.q, tr.qd, tr.qdd, tr.tau],
            )
    return folder


def write_comparison(folder: Path, comparison, task_file: Path | None = None) -> None:
    """compare.json, compare.csv and one plan folder per method, inside ``folder``.

    ``folder`` is the staging folder that the comparison already wrote its
    derived path (points.csv) and task (task.yaml) into.
    """
    rows = comparison.rows()
    with (folder / "compare.json").open("w") as handle:
        json.dump(rows, handle, indent=2)
        handle.write("\n")
    columns = ["method", "status", "duration_s", "above_optimum_percent"]
    lines = [",".join(columns)] + [",".join(str(row[c]) for c in columns) for row in rows]
    (folder / "compare.csv").write_text("\n".join(lines) + "\n")
    write_plan(folder / "collocation", comparison.problem, comparison.collocation, task_file)
    for method, result in comparison.two_step.items():
        write_plan(
            folder / method,
            comparison.two_step_problems[method],
            result,
            comparison.derived_task_file,
        )


def simulation_summary(problem, result: SimResult, task_file: Path | None) -> dict[str, Any]:
    """The summary.json content of a simulation."""
    return {
        "task": problem.name,
        "task_file": str(task_file) if task_file else None,
        "kind": "simulate",
        "robot": problem.robot.name,
        "robot_file": problem.robot.source,
        "method": result.method,
        "status": str(result.status),
        "message": result.message,
        "stopped_at_s": result.stopped_at_s,
        "duration_s": result.duration_s,
        "params": result.params,
        **result.indices(),
        "redopt_version": __version__,
    }


def write_simulation(
    folder: Path, problem, result: SimResult, task_file: Path | None = None
) -> Path:
    """summary.json and timeseries.csv of a simulation in ``folder`` (replaced atomically).

    timeseries.csv columns: t, q1..qn, dq1..dqn, ddq1..ddqn, tau1..taun,
    x1..xm, x_d1..x_dm, error, dq_norm, tau_norm.
    """
    n, m = problem.robot.n, problem.robot.m
    with atomic_folder(folder) as staging:
        with (staging / "summary.json").open("w") as handle:
            json.dump(simulation_summary(problem, result, task_file), handle, indent=2)
            handle.write("\n")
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
        _write_csv(staging / "timeseries.csv", header, columns)
    return folder


def write_simulation_comparison(
    folder: Path, problem, results: dict[str, SimResult], task_file: Path | None = None
) -> Path:
    """compare.json and compare.csv of `simulate --compare`, and one folder per method."""
    rows = [
        {"method": method, "status": str(r.status), **r.indices()} for method, r in results.items()
    ]
    with atomic_folder(folder) as staging:
        with (staging / "compare.json").open("w") as handle:
            json.dump(rows, handle, indent=2)
            handle.write("\n")
        columns = list(rows[0])
        lines = [",".join(columns)] + [",".join(str(row[c]) for c in columns) for row in rows]
        (staging / "compare.csv").write_text("\n".join(lines) + "\n")
        for method, result in results.items():
            write_simulation(staging / method, problem, result, task_file)
    return folder
