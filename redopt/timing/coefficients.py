"""The coefficients of the torque constraints along a joint path, eq. (2.4).

Both forms of step 2 use them: TOPP-RA (:mod:`redopt.timing.topp`) and the
torque-rate program (:mod:`redopt.timing.torque_rate`).
"""

from __future__ import annotations

import numpy as np

from redopt.model import Robot
from redopt.results import JointPath


def dynamics_coefficients(
    robot: Robot, joint_path: JointPath, grid: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Coefficients a(s), b(s), g(s) of eq. (2.4) at the grid points, each (K, n).

    a = M q' and b = M q'' + c(q, q') come from RNEA without gravity, with
    (velocity, acceleration) = (0, q') and (q', q''); g(s) = g(q(s)).
    """
    q, qp, qpp = joint_path(grid), joint_path(grid, 1), joint_path(grid, 2)
    zero = np.zeros(robot.n)
    inverse_dynamics = robot.inverse_dynamics_without_gravity
    a = np.array([inverse_dynamics(qi, zero, d1) for qi, d1 in zip(q, qp, strict=True)])
    b = np.array([inverse_dynamics(qi, d1, d2) for qi, d1, d2 in zip(q, qp, qpp, strict=True)])
    g = np.array([robot.gravity_torque(qi) for qi in q])
    return a, b, g
