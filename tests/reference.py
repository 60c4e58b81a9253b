"""Reference implementations in numpy/scipy, independent of redopt's CasADi code.

Used only by the tests: weighted pseudoinverse, Q_gamma by scipy's expm and
logm, the criteria k (2.14) and k1 (2.23) on Pinocchio's M and J, and their
gradients by central differences.
"""

import numpy as np
from scipy.linalg import expm, logm


def weighted_pseudoinverse(J, W=None):
    """J#_W = W^-1 J^T (J W^-1 J^T)^-1, eq. (1.12)."""
    W_inv = np.eye(J.shape[1]) if W is None else np.linalg.inv(W)
    return W_inv @ J.T @ np.linalg.inv(J @ W_inv @ J.T)


def q_gamma(M, torque_limits, gamma):
    """Q_gamma = expm(gamma logm(Q)), Q = (L^-1 M)^T L^-1 M, eqs. (2.16)-(2.17)."""
    A = M / np.asarray(torque_limits)[:, None]
    return expm(gamma * logm(A.T @ A)).real


def k_criterion(M, J, tangent):
    """Eq. (2.14)."""
    w = M @ np.linalg.pinv(J) @ tangent
    return float(w @ w)


def k1_criterion(M, J, tangent, torque_limits, gamma):
    """Eq. (2.23)."""
    A = M / np.asarray(torque_limits)[:, None]
    J_pinv = weighted_pseudoinverse(J, q_gamma(M, torque_limits, gamma))
    w = A @ J_pinv @ tangent
    return float(w @ w)


def gradient(function, q, step=1e-6):
    """Central-difference gradient."""
    return np.array(
        [(function(q + step * e) - function(q - step * e)) / (2 * step) for e in np.eye(len(q))]
    )


def k_gradient(robot, q, tangent):
    return gradient(lambda x: k_criterion(robot.mass_matrix(x), robot.jacobian(x), tangent), q)


def k1_gradient(robot, q, tangent, gamma):
    return gradient(
        lambda x: k1_criterion(
            robot.mass_matrix(x), robot.jacobian(x), tangent, robot.limits.torque, gamma
        ),
        q,
    )
