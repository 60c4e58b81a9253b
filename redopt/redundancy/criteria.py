"""Dynamic-manipulability criteria k(q), eq. (2.14), and k1(q), eq. (2.23).

Both measure, along the path tangent t, how much (normalized) joint torque a
unit Cartesian acceleration costs at rest without gravity; the schemes move
the arm in the null space to reduce them. Gradients are by central finite
differences over the joint positions, evaluated as one batch. The schemes
need only the gradient projected into the null space, (I - J#_W J) grad k,
which takes n - m directional derivatives instead of n (see
:func:`projected_gradient`).
"""

from __future__ import annotations

from collections.abc import Callable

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


#: A criterion over stacked configurations: (B, n) -> (B,).
Criterion = Callable[[np.ndarray], np.ndarray]


def stacked_models(robot: Robot, configurations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """M and J at each configuration, stacked as (B, n, n) and (B, m, n)."""
    return (
        np.array([robot.mass_matrix(q) for q in configurations]),
        np.array([robot.jacobian(q) for q in configurations]),
    )


def chiacchio_at(robot: Robot, tangent: np.ndarray) -> Criterion:
    """k(q) of eq. (2.14) at fixed tangent, over stacked configurations."""

    def evaluate(configurations: np.ndarray) -> np.ndarray:
        return chiacchio_criterion(*stacked_models(robot, configurations), tangent)

    return evaluate


def normalized_at(robot: Robot, tangent: np.ndarray, gamma: float) -> Criterion:
    """k1(q) of eq. (2.23) at fixed tangent, over stacked configurations."""

    def evaluate(configurations: np.ndarray) -> np.ndarray:
        masses, jacobians = stacked_models(robot, configurations)
        return normalized_criterion(masses, jacobians, tangent, robot.limits.torque, gamma)

    return evaluate


def directional_derivatives(
    criterion: Criterion, q: np.ndarray, directions: np.ndarray, step: float = GRADIENT_STEP
) -> np.ndarray:
    """d_j = grad k . u_j for the rows u_j of ``directions``, by central differences."""
    scale = np.linalg.norm(directions, axis=1, keepdims=True)
    unit = directions / scale
    values = criterion(np.concatenate([q + step * unit, q - step * unit]))
    count = len(directions)
    return (values[:count] - values[count:]) / (2.0 * step) * scale[:, 0]


def gradient(criterion: Criterion, q: np.ndarray, step: float = GRADIENT_STEP) -> np.ndarray:
    """Full gradient of a criterion [1/rad]."""
    return directional_derivatives(criterion, q, np.eye(len(q)), step)


def projected_gradient(
    criterion: Criterion,
    q: np.ndarray,
    null_basis: np.ndarray,
    weight: np.ndarray | None = None,
    step: float = GRADIENT_STEP,
) -> np.ndarray:
    """(I - J#_W J) grad k from n - m directional derivatives.

    With Z an orthonormal basis of the null space of J, the W-weighted
    projector is I - J#_W J = Z (Z^T W Z)^-1 Z^T W, so the projected gradient
    needs only (W Z)^T grad k: the derivatives along the columns of W Z.

    Args:
        criterion: The criterion k over stacked configurations.
        q: Configuration [rad].
        null_basis: Z, shape (n, n - m).
        weight: W of the pseudoinverse, shape (n, n); None for W = I.
        step: Finite-difference step [rad].
    """
    WZ = null_basis if weight is None else weight @ null_basis
    derivatives = directional_derivatives(criterion, q, WZ.T, step)
    return null_basis @ np.linalg.solve(null_basis.T @ WZ, derivatives)


def chiacchio_gradient(
    robot: Robot, q: np.ndarray, tangent: np.ndarray, step: float = GRADIENT_STEP
) -> np.ndarray:
    """Gradient of k(q), eq. (2.14), at fixed tangent [1/rad]."""
    return gradient(chiacchio_at(robot, tangent), q, step)


def normalized_gradient(
    robot: Robot, q: np.ndarray, tangent: np.ndarray, gamma: float, step: float = GRADIENT_STEP
) -> np.ndarray:
    """Gradient of k1(q), eq. (2.23), at fixed tangent [1/rad]."""
    return gradient(normalized_at(robot, tangent, gamma), q, step)
