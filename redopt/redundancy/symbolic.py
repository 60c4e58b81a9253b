"""CasADi expressions for the linear algebra and criteria of §2.3.

Weighted pseudoinverses (1.12), null-space projectors, the weights Q (2.16)
and Q_gamma (2.17) and the criteria k (2.14) and k1 (2.23). Gradients of the
criteria come from CasADi's automatic differentiation. Q_gamma needs an
eigendecomposition, written here as a fixed number of cyclic Jacobi sweeps so
that it stays an expression (and can be differentiated).
"""

from __future__ import annotations

import casadi as ca
import numpy as np


def jacobi_sweeps(n: int) -> int:
    """Cyclic Jacobi sweeps that take a symmetric n x n matrix to machine precision."""
    return max(6, n + 1)


#: Jacobi sweeps from a warm start. Started from the previous sample's
#: eigenvectors, the off-diagonal part is already of the order of the change
#: between samples, and quadratic convergence takes it to round-off in three.
WARM_SWEEPS = 3


def symmetric_eigen(
    A: ca.SX, sweeps: int | None = None, start: ca.SX | None = None
) -> tuple[ca.SX, ca.SX]:
    """Eigenvalues l and eigenvectors V (columns) of a symmetric A: A = V diag(l) V^T.

    Cyclic Jacobi: each rotation in the (p, r) plane zeroes A[p, r]; the
    off-diagonal part shrinks quadratically, so a few sweeps reach machine
    precision for the small matrices of manipulators.

    Args:
        A: Symmetric matrix.
        sweeps: Number of sweeps; default :func:`jacobi_sweeps`, or
            :data:`WARM_SWEEPS` with a ``start``.
        start: Orthogonal matrix whose columns approximate the eigenvectors
            (e.g. those of a nearby matrix); the sweeps begin from start^T A start.
    """
    n = A.shape[0]
    if sweeps is None:
        sweeps = jacobi_sweeps(n) if start is None else WARM_SWEEPS
    if start is not None:
        A = start.T @ A @ start
    a = [[A[i, j] for j in range(n)] for i in range(n)]
    if start is None:
        v = [[ca.SX(1.0 if i == j else 0.0) for j in range(n)] for i in range(n)]
    else:
        v = [[start[i, j] for j in range(n)] for i in range(n)]
    for _ in range(sweeps):
        for p in range(n - 1):
            for r in range(p + 1, n):
                off, gap = a[p][r], a[r][r] - a[p][p]
                # Skip a rotation that has nothing left to zero: atan2(0, 0) has no derivative.
                negligible = ca.fabs(off) <= 1e-300
                theta = ca.if_else(negligible, 0.0, 0.5 * ca.atan2(2.0 * off, gap))
                c, s = ca.cos(theta), ca.sin(theta)
                for k in range(n):
                    a[k][p], a[k][r] = c * a[k][p] - s * a[k][r], s * a[k][p] + c * a[k][r]
                for k in range(n):
                    a[p][k], a[r][k] = c * a[p][k] - s * a[r][k], s * a[p][k] + c * a[r][k]
                for k in range(n):
                    v[k][p], v[k][r] = c * v[k][p] - s * v[k][r], s * v[k][p] + c * v[k][r]
    eigenvalues = ca.vertcat(*[a[i][i] for i in range(n)])
    vectors = ca.vertcat(*[ca.horzcat(*row) for row in v])
    return eigenvalues, vectors


def torque_normalized_inertia(M: ca.SX, torque_limits: np.ndarray) -> ca.SX:
    """L^-1 M with L = diag(tau_max), the normalization of eq. (2.21)."""
    return ca.diag(ca.DM(1.0 / np.asarray(torque_limits, dtype=float))) @ M


#: How Q_gamma of eq. (2.17) is computed from Q (``planner.wpv.q_gamma``, ``planner.acc.q_gamma``).
#: ``matrix``: the matrix power exp(gamma logm Q), as the text of (2.17) says.
#: ``entrywise``: sign(Q_ij) |Q_ij|^gamma, entry by entry: an emulation of what the
#: thesis's code apparently computed (MATLAB's ``Q.^gamma``), which reproduces its
#: Table 2.1; the sign is kept where Q has negative entries (spatial robots).
Q_GAMMA_READINGS = ("matrix", "entrywise")


def inertia_weights(
    M: ca.SX,
    torque_limits: np.ndarray,
    gamma: ca.SX,
    start: ca.SX | None = None,
    reading: str = "matrix",
) -> tuple[ca.SX, ca.SX]:
    """Q_gamma of eq. (2.17) and its inverse; Q = (L^-1 M)^T L^-1 M (2.16).

    ``matrix``: Q is symmetric positive definite, so with Q = V diag(l) V^T,
    Q_gamma = exp(gamma ln Q) = V diag(l^gamma) V^T, the principal logarithm
    scaled and exponentiated. ``entrywise``: Q_gamma[i, j] = sign(Q_ij)
    |Q_ij|^gamma (see :data:`Q_GAMMA_READINGS`). ``start`` warm-starts the
    eigendecomposition (see :func:`symmetric_eigen`).
    """
    Q_gamma, Q_gamma_inv, _ = inertia_weights_and_basis(M, torque_limits, gamma, start, reading)
    return Q_gamma, Q_gamma_inv


def inertia_weights_and_basis(
    M: ca.SX,
    torque_limits: np.ndarray,
    gamma: ca.SX,
    start: ca.SX | None = None,
    reading: str = "matrix",
) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Q_gamma, its inverse, and the eigenvectors V of Q (to warm-start the next sample).

    The entrywise reading needs no eigenvectors: it passes ``start`` on unchanged.
    """
    A = torque_normalized_inertia(M, torque_limits)
    Q = A.T @ A
    if reading == "entrywise":
        Q_gamma = ca.sign(Q) * ca.power(ca.fabs(Q), gamma)
        n = Q.shape[0]
        basis = ca.SX.eye(n) if start is None else start
        return Q_gamma, ca.solve(Q_gamma, ca.SX.eye(n)), basis
    if reading != "matrix":
        raise ValueError(f"unknown Q_gamma reading {reading!r}; expected one of {Q_GAMMA_READINGS}")
    eigenvalues, V = symmetric_eigen(Q, start=start)
    log_eigenvalues = ca.log(eigenvalues)
    Q_gamma = V @ ca.diag(ca.exp(gamma * log_eigenvalues)) @ V.T
    Q_gamma_inv = V @ ca.diag(ca.exp(-gamma * log_eigenvalues)) @ V.T
    return Q_gamma, Q_gamma_inv, V


def weighted_pseudoinverse(J: ca.SX, W_inv: ca.SX | None = None) -> ca.SX:
    """J#_W = W^-1 J^T (J W^-1 J^T)^-1, eq. (1.12); W = I when ``W_inv`` is None."""
    X = J.T if W_inv is None else W_inv @ J.T
    return X @ ca.inv(J @ X)


def null_space_projector(J: ca.SX, J_pinv: ca.SX) -> ca.SX:
    """I - J#_W J, eqs. (1.13) and (2.20)."""
    return ca.SX.eye(J.shape[1]) - J_pinv @ J


def plain_null_space_projector(J: ca.SX) -> ca.SX:
    """I - J+ J with the plain pseudoinverse: symmetric, so -(I - J+ J) grad H descends H.

    A weighted projector I - J#_W J is not symmetric; -(I - J#_W J) grad H can
    climb H, which is why the joint-range term uses this one in every scheme.
    """
    return null_space_projector(J, weighted_pseudoinverse(J))


def chiacchio_criterion(M: ca.SX, J: ca.SX, tangent: ca.SX) -> ca.SX:
    """K = t^T (M J#)^T M J# t, eq. (2.14), with the plain pseudoinverse."""
    w = M @ weighted_pseudoinverse(J) @ tangent
    return ca.dot(w, w)


def normalized_criterion(
    M: ca.SX, J: ca.SX, tangent: ca.SX, torque_limits: np.ndarray, J_pinv: ca.SX
) -> ca.SX:
    """k1 = t^T J#^T Q J# t = ||L^-1 M J#_Qgamma t||^2, eq. (2.23).

    Args:
        M: Inertia matrix M(q).
        J: Task Jacobian J(q).
        tangent: Unit path tangent t.
        torque_limits: Nominal torque bounds tau_max [Nm], the diagonal of L.
        J_pinv: J#_Qgamma at the same configuration, eq. (2.19).
    """
    w = torque_normalized_inertia(M, torque_limits) @ J_pinv @ tangent
    return ca.dot(w, w)


def joint_range_excess(q: ca.SX, inner_lower: ca.SX, inner_upper: ca.SX) -> ca.SX:
    """How far each joint has entered the buffer at the ends of its range [rad].

    e_i = max(0, q_i - inner_upper_i) - max(0, inner_lower_i - q_i), the
    gradient of the joint-range criterion H(q) = 1/2 sum e_i^2 (docs/files.md,
    "Joint ranges in step 1"); zero in the middle of the range.
    """
    return ca.fmax(q - inner_upper, 0.0) - ca.fmax(inner_lower - q, 0.0)


class WeightedTerms:
    """The Q_gamma-weighted quantities of eqs. (2.19)-(2.25) at q = ``sym.q``.

    Shared by ACC (2.28) and the initial-configuration search (2.29).

    Attributes:
        J_pinv: J#_Qgamma, eq. (2.19).
        projector: I - J#_Qgamma J.
        k1: The criterion of eq. (2.23) along ``tangent``.
        projected_gradient: (I - J# J) grad k1, the only part of the gradient
            that eqs. (2.28) and (2.29) use.
        eigenvectors: Eigenvectors of Q, to warm-start the next sample (``start``
            unchanged when ``plain``).

    With ``plain`` (gamma = 0 known when the expression is built), Q_gamma =
    I and ``gamma`` is not used.
    """

    def __init__(
        self,
        sym,
        tangent: ca.SX,
        gamma: ca.SX,
        start: ca.SX | None = None,
        reading: str = "matrix",
        plain: bool = False,
    ) -> None:
        J = sym.jacobian
        if plain:
            # gamma = 0: Q_0 = I, the plain pseudoinverse; no eigendecomposition
            # to build or evaluate (it is most of the step on six or seven joints).
            Q_gamma_inv = None
            self.eigenvectors = ca.SX.eye(J.shape[1]) if start is None else start
        else:
            _, Q_gamma_inv, self.eigenvectors = inertia_weights_and_basis(
                sym.mass_matrix, sym.torque_limits, gamma, start, reading
            )
        self.J_pinv = weighted_pseudoinverse(J, Q_gamma_inv)
        self.projector = null_space_projector(J, self.J_pinv)
        self.k1 = normalized_criterion(sym.mass_matrix, J, tangent, sym.torque_limits, self.J_pinv)
        self.projected_gradient = self.projector @ ca.gradient(self.k1, sym.q)
