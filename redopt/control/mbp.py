"""MBP: model-based preview of the torque at t_k + T, eqs. (3.13)-(3.22)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import casadi as ca
import numpy as np

from redopt.control.controller import (
    ControlParams,
    SymbolicTerms,
    Symbols,
    TorqueController,
    damping_matrix,
)
from redopt.control.mtn import MTN
from redopt.control.window import NullSpaceWindow, PredictiveWindow


@dataclass(frozen=True)
class MBPParams(ControlParams):
    """Parameters of MBP and MBPD.

    Attributes:
        preview: Preview window T > 0 [s] (T = p Ts).
        omega_k: Weight of ||tau_k||^2, > 0.
        omega_next: Weight of ||tau_k+1||^2, > 0.
        damping: Diagonal of D_k of eq. (3.27) [1/s] (MBPD only).
        damping_next: Diagonal of D_k+1 of eq. (3.27) [1/s] (MBPD only).
        damping_target: ``momentum`` (3.27) or ``null_space_momentum`` (MBPD only;
            :class:`~redopt.control.mtnd.MTNDParams`).
        window: How T is chosen: ``fixed`` (``preview``); ``null_space``, at
            each step from the local null-space dynamics; or ``predictive``,
            by simulating the scheme's model ahead (:mod:`redopt.control.window`).
        window_steps: The candidate windows of ``predictive`` [periods Ts].
        window_every: Periods between the choices of ``predictive``.
    """

    preview: float = 1e-3
    omega_k: float = 1.0
    omega_next: float = 1.0
    damping: np.ndarray | None = None
    damping_next: np.ndarray | None = None
    damping_target: str = "momentum"
    window: str = "fixed"
    window_steps: tuple[int, ...] = (1, 10, 100, 500, 900, 1000)
    window_every: int = 100


class MBP(TorqueController):
    """Joint LQ problem in (qdd_k, qdd_k+1) with the preview approximations (3.15)-(3.16).

    The model terms of the preview instant are taken at q_k+ = q_k + qd_k T:
    J_k+, M_k+, g_k+ and S_k+ = S(q_k+, qd_k). Only qdd_k is applied; the task
    feedback (3.12) enters the current instant only, the preview instant keeps
    x''_d(t_k + T).
    """

    name = "mbp"
    Params = MBPParams
    extra_size = (0, 3)

    @property
    def preview(self) -> float:
        return float(self.params.preview)

    def extra_parameters(self) -> np.ndarray:
        p = self.params
        return np.array([p.preview, p.omega_k, p.omega_next], float)

    def window_rule(
        self, desired, settings, rollout=None
    ) -> NullSpaceWindow | PredictiveWindow | None:
        """The online rule for T of ``params.window`` (None for a fixed window).

        ``null_space`` linearizes the scheme without its preview (MTN for MBP);
        ``predictive`` simulates a copy of this scheme on its model.
        """
        p = self.params
        if p.window == "null_space":
            return NullSpaceWindow(self.without_preview(), settings.ts, desired.duration)
        if p.window == "predictive":
            if rollout is None:
                raise ValueError("the predictive window simulates ahead: pass the loop (rollout)")
            candidates = [steps * settings.ts for steps in p.window_steps]
            candidates = [T for T in candidates if T <= desired.duration] or [settings.ts]
            schemes = {T: type(self)(self.model, replace(p, window="fixed", preview=T))
                       for T in candidates}  # fmt: skip
            return PredictiveWindow(schemes, desired, settings, p.window_every, rollout)
        return None

    def without_preview(self) -> TorqueController:
        """The scheme with the same gains and no preview (MTN)."""
        p = self.params
        return MTN(self.model, ControlParams(kp=p.kp, kd=p.kd,
                                             min_singular_value=p.min_singular_value))  # fmt: skip

    def set_preview(self, window: float) -> None:
        """Use the window T [s] from the next command on."""
        n, m = self.model.n, self.model.m
        index = 2 * n + 4 * m + np.size(self.params.kp) + np.size(self.params.kd)
        self._input[index] = window

    def dampings(self, s: Symbols) -> tuple[ca.SX, ca.SX, bool]:
        """D_k and D_k+1 (diagonals), and whether they damp the null space only; none for MBP."""
        n = s.q.shape[0]
        return ca.SX.zeros(n), ca.SX.zeros(n), False

    def rank_checked_jacobians(self, s: Symbols, terms: SymbolicTerms):
        T = s.extra[0]
        return [terms(s.q, s.qd).J, terms(s.q + s.qd * T, s.qd).J]

    def problem(self, s: Symbols, terms: SymbolicTerms):
        n = s.q.shape[0]
        T, omega_k, omega_next = s.extra[0], s.extra[1], s.extra[2]
        at_k, ahead = terms(s.q, s.qd), terms(s.q + s.qd * T, s.qd)
        damping, damping_next, null_space = self.dampings(s)
        # tau - tau_D written as G (qdd_k, qdd_k+1) + c; Q = G^T G and r = G^T c
        # are (3.19), and (3.27) once S_k and S_k+ carry their damping terms.
        S_ahead = ahead.S + damping_matrix(damping_next, ahead.M, ahead.J, null_space)
        S_k = at_k.S + damping_matrix(damping, at_k.M, at_k.J, null_space)
        root_k, root_next = ca.sqrt(omega_k), ca.sqrt(omega_next)
        G = ca.vertcat(
            ca.horzcat(root_k * at_k.M, ca.SX(n, n)),
            ca.horzcat(root_next * T * S_ahead, root_next * ahead.M),
        )
        c = ca.vertcat(
            root_k * (S_k @ s.qd + at_k.g),
            root_next * (S_ahead @ s.qd + ahead.g),
        )
        jacobian_change = ahead.J - at_k.J
        A = ca.vertcat(
            ca.horzcat(at_k.J, ca.SX(*at_k.J.shape)),
            ca.horzcat(jacobian_change, ahead.J),
        )
        b = ca.vertcat(
            self.task_acceleration(s, at_k) - at_k.h,
            s.xdd_preview - jacobian_change @ s.qd / T,
        )
        return G.T @ G, G.T @ c, A, b
