"""Weighted pseudoinverses and the inertia-related weights of §2.3.

All functions broadcast over leading batch dimensions, so the finite
differences of a criterion can evaluate all perturbed configurations at once.
"""

from __future__ import annotations

import numpy as np


def weighted_pseudoinverse(J: np.ndarray, W_inv: np.ndarray | None = None) -> np.ndarray:
    """Weighted pseudoinverse J#_W = W^-1 J^T (J W^-1 J^T)^-1, eq. (1.12).

    Args:
        J: Full-row-rank Jacobian(s), shape (..., m, n).
        W_inv: Inverse weight(s) W^-1, shape (..., n, n); None for W = I, eq. (2.11).

    Returns:
        J#_W, shape (..., n, m).
    """
    JT = np.swapaxes(J, -1, -2)
    X = JT if W_inv is None else W_inv @ JT
    # J W^-1 J^T is symmetric, so solving with X^T gives (J#_W)^T directly.
    return np.swapaxes(np.linalg.solve(J @ X, np.swapaxes(X, -1, -2)), -1, -2)


def null_space_projector(J: np.ndarray, J_pinv: np.ndarray) -> np.ndarray:
    """Projector I - J#_W J into the null space of J, eqs. (1.13), (2.20)."""
    n = J.shape[-1]
    return np.eye(n) - J_pinv @ J


def torque_normalized_inertia(M: np.ndarray, torque_limits: np.ndarray) -> np.ndarray:
    """L^-1 M with L = diag(tau_max), the normalization of eq. (2.21)."""
    return M / np.asarray(torque_limits)[:, None]


def inertia_weights(
    M: np.ndarray, torque_limits: np.ndarray, gamma: float
) -> tuple[np.ndarray, np.ndarray]:
    """Q_gamma = exp(gamma ln Q), eq. (2.17), and its inverse, with Q of eq. (2.16).

    Q = (L^-1 M)^T L^-1 M is symmetric positive definite, so its principal
    logarithm and Q_gamma come from its eigendecomposition. With the singular
    values sigma and right singular vectors V of L^-1 M, Q = V diag(sigma^2) V^T,
    Q_gamma = V diag(sigma^(2 gamma)) V^T and Q_gamma^-1 = V diag(sigma^(-2 gamma)) V^T;
    the SVD of L^-1 M keeps the small eigenvalues of Q accurate, where an
    eigendecomposition of Q itself would square the condition number first.

    Args:
        M: Inertia matrix (matrices), shape (..., n, n) [kg m^2].
        torque_limits: Nominal torque bounds tau_max, shape (n,) [Nm].
        gamma: Exponent gamma >= 0; 0 gives the plain pseudoinverse, 1 gives Q.

    Returns:
        Q_gamma and Q_gamma^-1, each of shape (..., n, n).
    """
    if gamma == 0.0:
        identity = np.broadcast_to(np.eye(M.shape[-1]), M.shape)
        return identity, identity
    _, sigma, VT = np.linalg.svd(torque_normalized_inertia(M, torque_limits))
    V = np.swapaxes(VT, -1, -2)
    power = sigma[..., None, :] ** (2.0 * gamma)
    return (V * power) @ VT, (V / power) @ VT


def null_space_basis(J: np.ndarray) -> np.ndarray:
    """Orthonormal basis Z of the null space of a full-row-rank J, shape (n, n - m)."""
    m = J.shape[0]
    _, _, VT = np.linalg.svd(J)
    return VT[m:].T


def matrix_power_spd(Q: np.ndarray, gamma: float) -> np.ndarray:
    """Q_gamma = exp(gamma ln Q) for a symmetric positive definite Q, eq. (2.17)."""
    eigenvalues, V = np.linalg.eigh(Q)
    return (V * eigenvalues[..., None, :] ** gamma) @ np.swapaxes(V, -1, -2)
