"""The comparison procedure of Fig. 2.3: an optimum vs the two-step methods.

On a point-to-point task (a ``goal``):

1. Solve the point-to-point task by collocation (2.31): q*(t), t_f*.
2. Map q*(t) to the Cartesian path it traces, x(t) = f(q*(t)), and fit a
   cubic spline by normalized arc length: the derived path x(s).
3. Plan the derived path from the same q0 with PGV, WPV and ACC (each with
   the task's parameters) and compare their durations with t_f*.

On a path task, the fair bar is the optimum along that same path (the path
optimum, ``method: collocation``): PGV, WPV and ACC plan the task's path, their
plans seed the path optimum, and each is compared with it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from redopt.catalog import PLANNERS, POINT_TO_POINT, SCHEMES
from redopt.config.source import TaskSource
from redopt.config.task import POINT_TO_POINT_FIELDS
from redopt.planner import PlanningProblem, path_optimum, plan
from redopt.results import PlanResult

#: The two-step methods compared with the global optimum, in their registration's order.
METHODS = SCHEMES.names()


@dataclass
class Comparison:
    """Durations of the global optimum and of the two-step methods on its path.

    Attributes:
        problem: The point-to-point problem.
        collocation: The point-to-point result.
        points: Cartesian points traced by the optimum, shape (K, m) [m].
        derived: The task source of the derived path (a spline through ``points``).
        two_step: Results by method on the derived path.
        two_step_problems: The problems of those results, by method.
    """

    problem: Any
    collocation: PlanResult
    points: np.ndarray | None = None
    derived: TaskSource | None = None
    two_step: dict[str, PlanResult] = field(default_factory=dict)
    two_step_problems: dict[str, PlanningProblem] = field(default_factory=dict)

    def rows(self) -> list[dict[str, Any]]:
        """One row per method: duration and percentage above the global optimum."""
        best = self.collocation.duration_s
        rows = [
            {
                "method": self.problem.method,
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


def traced_points(problem, result: PlanResult) -> np.ndarray:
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


def derived_source(source: TaskSource, points: np.ndarray) -> TaskSource:
    """The task of the derived path: the same task, with a spline through ``points``.

    The goal and the collocation settings belong to the first stage only.
    """
    data = {k: v for k, v in source.data.items() if k not in POINT_TO_POINT_FIELDS}
    data["name"] = f"{source.name}_derived"
    data["path"] = {"type": "spline", "points": points.tolist()}
    data["planner"] = {**(data.get("planner") or {}), "method": METHODS[-1]}
    return TaskSource(source.path, data)


def compare(source: TaskSource, progress: Callable[[str], None] | None = None) -> Comparison:
    """Run the procedure of Fig. 2.3 for a point-to-point task, or its path form.

    Args:
        source: A task with a ``goal`` or a ``path`` (its method is set to collocation).
        progress: Optional callable taking a line of progress text.
    """
    source = source.with_method(PLANNERS.names(POINT_TO_POINT)[0])
    problem = source.build()
    if isinstance(problem, PlanningProblem):
        return _along_path(problem, progress)
    collocation = plan(problem, progress)
    comparison = Comparison(problem=problem, collocation=collocation)
    if collocation.trajectory is None:
        return comparison
    comparison.points = traced_points(problem, collocation)
    comparison.derived = derived_source(source, comparison.points)
    for method in METHODS:
        two_step = comparison.derived.with_method(method).build()
        comparison.two_step_problems[method] = two_step
        comparison.two_step[method] = plan(two_step)
        if progress is not None:
            result = comparison.two_step[method]
            duration = "-" if result.duration_s is None else f"{result.duration_s:.4f} s"
            progress(f"{method}: {result.status}, t_f = {duration}")
    for result in comparison.two_step.values():
        result.optimum_s = collocation.duration_s
    return comparison


def _along_path(problem: PlanningProblem, progress: Callable[[str], None] | None) -> Comparison:
    """The two-step plans of a path task against the path optimum they seed."""
    two_step = {scheme.method: plan(scheme) for scheme in problem.schemes}
    optimum = path_optimum(problem, progress, two_step)
    for result in two_step.values():
        result.optimum_s = optimum.duration_s
    return Comparison(
        problem=problem,
        collocation=optimum,
        two_step=two_step,
        two_step_problems={scheme.method: scheme for scheme in problem.schemes},
    )
