"""Dynamic-manipulability criteria k(q), eq. (2.14), and k1(q), eq. (2.23).

Both measure, along the path tangent t, how much (normalized) joint torque a
unit Cartesian acceleration costs at rest without gravity; the schemes move
the arm in the null space to reduce them. Gradients are by central finite
differences over the joint positions, evaluated as one batch.
"""

from __future__ import annotations

import numpy as np

from redopt.model import Robot
from redopt.redundancy.linalg import (
    inertia_weights,
    torque_normalized_inertia,
    weighted_pseudoinverse,
)

#: Step of the central differences [rad]: truncation ~h^2, round-off ~eps/h.
GRADIENT_STEP = 1e-5


def chiacchio_criterion(M: np.ndarray, J: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    """K = t^T (M J#)^T M J# t, eq. (2.14), with the plain pseudoinverse J#.

    Args:
        M: Inertia matrix (matrices), shape (..., n, n).
        J: Task Jacobian(s), shape (..., m, n).
        tangent: Unit path tangent t, shape (m,).
    """
    u = weighted_pseudoinverse(J) @ tangent
    w = M @ u[..., None]
    return np.sum(w[..., 0] ** 2, axis=-1)


def normalized_criterion(
    M: np.ndarray, J: np.ndarray, tangent: np.ndarray, torque_limits: np.ndarray, gamma: float
) -> np.ndarray:
    """k1 = t^T J#_Qgamma^T Q J#_Qgamma t, eq. (2.23).

    Since Q = (L^-1 M)^T L^-1 M, k1 = ||L^-1 M J#_Qgamma t||^2: the squared
    norm of the normalized torque of eq. (2.21) for a unit acceleration along t.
    """
    _, Q_gamma_inv = inertia_weights(M, torque_limits, gamma)
    u = weighted_pseudoinverse(J, Q_gamma_inv) @ tangent
    w = torque_normalized_inertia(M, torque_limits) @ u[..., None]
    return np.sum(w[..., 0] ** 2, axis=-1)


def perturbed_models(robot: Robot, q: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray]:
    """M and J at q +- step e_i, i = 1..n, stacked as (2n, n, n) and (2n, m, n)."""
    n = robot.n
    offsets = np.concatenate([np.eye(n), -np.eye(n)]) * step
    masses = np.empty((2 * n, n, n))
    jacobians = np.empty((2 * n, robot.m, n))
    for row, offset in enumerate(offsets):
        masses[row] = robot.mass_matrix(q + offset)
        jacobians[row] = robot.jacobian(q + offset)
    return masses, jacobians


def central_difference(values: np.ndarray, step: float) -> np.ndarray:
    """Gradient from criterion values at q + h e_i (first n) and q - h e_i (last n)."""
    n = len(values) // 2
    return (values[:n] - values[n:]) / (2.0 * step)


def chiacchio_gradient(
    robot: Robot, q: np.ndarray, tangent: np.ndarray, step: float = GRADIENT_STEP
) -> np.ndarray:
    """Gradient of k(q), eq. (2.14), at fixed tangent [1/rad]."""
    masses, jacobians = perturbed_models(robot, q, step)
    return central_difference(chiacchio_criterion(masses, jacobians, tangent), step)


def normalized_gradient(
    robot: Robot, q: np.ndarray, tangent: np.ndarray, gamma: float, step: float = GRADIENT_STEP
) -> np.ndarray:
    """Gradient of k1(q), eq. (2.23), at fixed tangent [1/rad]."""
    masses, jacobians = perturbed_models(robot, q, step)
    values = normalized_criterion(masses, jacobians, tangent, robot.limits.torque, gamma)
    return central_difference(values, step)
