"""MTN: instantaneous minimum torque norm (Hollerbach and Suh 1987), eqs. (3.10)-(3.12)."""

from __future__ import annotations

import casadi as ca

from redopt.control.controller import SymbolicTerms, Symbols, TorqueController, damping_matrix


class MTN(TorqueController):
    """min ||tau_k||^2 s.t. the task at t_k: Q = M^2, r = M n, A = J, b = x'' - h (3.11)."""

    name = "mtn"

    def damping(self, s: Symbols) -> tuple[ca.SX, bool]:
        """D_k (diagonal) and whether it damps the null-space velocity only; none for MTN."""
        return ca.SX.zeros(s.q.shape[0]), False

    def problem(self, s: Symbols, terms: SymbolicTerms):
        at_k = terms(s.q, s.qd)
        # H3 = 1/2 ||M qdd + (S + D M) qd + g||^2, eq. (3.25); D = 0 gives (3.10).
        M = at_k.M
        damping, null_space = self.damping(s)
        bias = (at_k.S + damping_matrix(damping, M, at_k.J, null_space)) @ s.qd + at_k.g
        return M @ M, M @ bias, at_k.J, self.task_acceleration(s, at_k) - at_k.h
