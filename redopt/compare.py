"""The comparison procedure of Fig. 2.3: global optimum vs two-step methods.

1. Solve the point-to-point task by collocation (2.31): q*(t), t_f*.
2. Map q*(t) to the Cartesian path it traces, x(t) = f(q*(t)), and fit a
   cubic spline by normalized arc length: the derived path x(s).
3. Plan the derived path from the same q0 with PGV, WPV and ACC (each with
   the task's parameters) and compare their durations with t_f*.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from redopt.config.loader import load_task, read_task_data
from redopt.planner import PlanningProblem, plan
from redopt.results import PlanResult

METHODS = ("pgv", "wpv", "acc")


@dataclass
class Comparison:
    """Durations of the global optimum and of the two-step methods on its path.

    Attributes:
        problem: The point-to-point problem.
        collocation: The point-to-point result.
        points: Cartesian points traced by the optimum, shape (K, m) [m].
        derived_task: The task file data of the derived path (path points in
            ``points.csv`` next to it).
        derived_task_file: Where that task file was written.
        two_step: Results by method on the derived path.
        two_step_problems: The problems of those results, by method.
    """

    problem: PlanningProblem
    collocation: PlanResult
    points: np.ndarray | None = None
    derived_task: dict[str, Any] | None = None
    derived_task_file: Path | None = None
    two_step: dict[str, PlanResult] = field(default_factory=dict)
    two_step_problems: dict[str, PlanningProblem] = field(default_factory=dict)

    def rows(self) -> list[dict[str, Any]]:
        """One row per method: duration and percentage above the global optimum."""
        best = self.collocation.duration_s
        rows = [
            {
                "method": "collocation",
                "status": str(self.collocation.status),
                "duration_s": best,
                "above_optimum_percent": 0.0 if best else None,
            }
        ]
        for method, result in self.two_step.items():
            duration = result.duration_s
            above = None if duration is None or not best else 100.0 * (duration / best - 1.0)
            rows.append(
                {
                    "method": method,
                    "status": str(result.status),
                    "duration_s": duration,
                    "above_optimum_percent": above,
                }
            )
        return rows


#: Points of the derived Cartesian path: about this many, evenly spread in length.
DERIVED_POINTS = 200


def traced_points(problem: PlanningProblem, result: PlanResult) -> np.ndarray:
    """X = f(q*) along the optimum, thinned to points evenly spread along the path.

    Sampled uniformly in time, the points crowd where the arm starts and
    stops at rest; a spline through such uneven points wiggles. Keeping one
    point per 1/DERIVED_POINTS of the length avoids that.
    """
    points = np.array([problem.robot.forward_kinematics(q) for q in result.trajectory.q])
    chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
    spacing = np.sum(chords) / DERIVED_POINTS
    keep = [0]
    for index in range(1, len(points) - 1):
        if np.linalg.norm(points[index] - points[keep[-1]]) >= spacing:
            keep.append(index)
    if np.linalg.norm(points[-1] - points[keep[-1]]) < 0.5 * spacing and len(keep) > 1:
        keep[-1] = len(points) - 1
    else:
        keep.append(len(points) - 1)
    return points[keep]


def derived_task(task_path: Path, points_file: str) -> dict[str, Any]:
    """The task of the derived path: the original task, with a spline path for a goal."""
    data = copy.deepcopy(read_task_data(Path(task_path)))
    for key in ("goal", "collocation"):
        data.pop(key, None)
    data["name"] = f"{data.get('name', 'task')}_derived"
    data["path"] = {"type": "spline", "csv": points_file}
    data.setdefault("planner", {})["method"] = "acc"
    return data


def compare(
    task_path: Path,
    overrides: list[str] | None = None,
    folder: Path | None = None,
    progress=None,
) -> Comparison:
    """Run the procedure of Fig. 2.3 for a point-to-point task.

    Args:
        task_path: A task with ``planner.method: collocation`` and a ``goal``.
        overrides: ``--set`` overrides, applied to the task before both stages.
        folder: Where the derived path (points.csv) and task (task.yaml) go;
            they must exist as files for the two-step stage to read them.
        progress: Optional callable taking a line of progress text.
    """
    overrides = list(overrides or [])
    # Goal and collocation settings only exist for the first stage.
    first_only = ("goal", "collocation", "planner.method")
    two_step_overrides = [o for o in overrides if not o.startswith(first_only)]
    _, problem = load_task(task_path, overrides, "collocation")
    collocation = plan(problem, progress)
    comparison = Comparison(problem=problem, collocation=collocation)
    if collocation.trajectory is None or folder is None:
        return comparison
    comparison.points = traced_points(problem, collocation)
    folder.mkdir(parents=True, exist_ok=True)
    points_file = folder / "points.csv"
    header = "x,y" if comparison.points.shape[1] == 2 else "x,y,z"
    np.savetxt(
        points_file, comparison.points, delimiter=",", header=header, comments="", fmt="%.12g"
    )
    data = derived_task(task_path, points_file.name)
    robot = data.get("robot")
    if isinstance(robot, str) and (Path(task_path).parent / robot).is_file():
        data["robot"] = str((Path(task_path).parent / robot).resolve())
    derived_path = folder / "task.yaml"
    derived_path.write_text(yaml.safe_dump(data, sort_keys=False))
    comparison.derived_task, comparison.derived_task_file = data, derived_path
    for method in METHODS:
        _, two_step = load_task(derived_path, two_step_overrides, method)
        comparison.two_step_problems[method] = two_step
        comparison.two_step[method] = plan(two_step)
        if progress is not None:
            result = comparison.two_step[method]
            duration = "-" if result.duration_s is None else f"{result.duration_s:.4f} s"
            progress(f"{method}: {result.status}, t_f = {duration}")
    return comparison
