"""Initial guesses of a collocation solve: goal configurations and straight motions."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from redopt.collocation.problem import Goal, Solution
from redopt.model import Robot
from redopt.timing import ToppSettings


def goal_configuration(robot: Robot, q_start: np.ndarray, goal: Goal) -> np.ndarray | None:
    """A configuration meeting the goal, reached from q_start (None if out of reach).

    For a Cartesian goal: minimum-norm Gauss-Newton steps toward targets moved
    along the straight task-space line from f(q_start) to x_f.
    """
    if goal.q is not None:
        return np.asarray(goal.q, float)
    q = np.asarray(q_start, float).copy()
    start = robot.forward_kinematics(q)
    for fraction in np.linspace(0.0, 1.0, 21)[1:]:
        q = robot.move_to(q, start + fraction * (goal.position - start), 20, 1e-10)
    if np.linalg.norm(robot.forward_kinematics(q) - goal.position) > 1e-6:
        return None
    return q


def straight_guess(
    robot: Robot, q0: np.ndarray, qf: np.ndarray, t_f: float, nodes: int
) -> Solution:
    """Rest-to-rest joint interpolation with a smooth (3 tau^2 - 2 tau^3) profile."""
    t = np.linspace(0.0, t_f, nodes)
    phase = t / t_f
    blend = 3 * phase**2 - 2 * phase**3
    rate = (6 * phase - 6 * phase**2) / t_f
    curvature = (6 - 12 * phase) / t_f**2
    delta = qf - q0
    q = q0 + blend[:, None] * delta
    qd = rate[:, None] * delta
    qdd = curvature[:, None] * delta
    tau = robot.inverse_dynamics_along(q, qd, qdd)
    return Solution(t_f, t, q, qd, tau, nodes - 1, "guess", False, 0, 0.0)


def time_guess(robot: Robot, q0: np.ndarray, qf: np.ndarray, limits: ToppSettings) -> float:
    """Minimum time of the straight joint path under the limits (TOPP), or 1 s.

    On 100 intervals, not the task's step-2 grid: a guess needs no finer.
    """
    from redopt.results import JointPath
    from redopt.timing import InfeasibleParameterization, parameterize

    s = np.linspace(0.0, 1.0, 101)
    path = JointPath(s, q0 + s[:, None] * (qf - q0))
    coarse = replace(limits, gridpoints=None, refine_tolerance=None)
    try:
        return max(parameterize(robot, path, coarse).duration, 1e-2)
    except InfeasibleParameterization:
        return 1.0
