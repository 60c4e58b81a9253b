"""The linear-quadratic problem (3.1) and its closed-form solution (3.8)."""

from __future__ import annotations

import casadi as ca


class RankLoss(ArithmeticError):
    """A in (3.1c) has lost (row) rank."""


def solve_lq(Q: ca.SX, r: ca.SX, A: ca.SX, b: ca.SX) -> ca.SX:
    """Minimizer of 1/2 a^T Q a + r^T a subject to A a = b, eq. (3.8), as an expression.

    a = A#_Q (b + A Q^-1 r) - Q^-1 r with A#_Q = Q^-1 A^T (A Q^-1 A^T)^-1. Every
    inverse is a linear solve (CasADi's QR on the symbolic matrices): no
    explicit inverse of an ill-conditioned matrix is formed.

    Args:
        Q: Positive definite weight, shape (k, k).
        r: Linear term, shape (k, 1).
        A: Task matrix of full row rank, shape (p, k).
        b: Task vector, shape (p, 1).
    """
    weighted_transpose = ca.solve(Q, A.T)
    weighted_r = ca.solve(Q, r)
    multiplier = ca.solve(A @ weighted_transpose, b + A @ weighted_r)
    return weighted_transpose @ multiplier - weighted_r
