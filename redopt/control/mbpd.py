"""MBPD: model-based preview with damping, eq. (3.27)."""

from __future__ import annotations

import casadi as ca
import numpy as np

from redopt.control.controller import Symbols
from redopt.control.mbp import MBP
from redopt.control.mtnd import DAMPING_TARGETS, MTND, MTNDParams


class MBPD(MBP):
    """MBP minimizing ||tau_k - tau_D,k||^2 and ||tau_k+1 - tau_D,k+||^2, eq. (3.27).

    tau_D,k+ = -D_k+1 M_k+ (qd_k + T qdd_k): S_k becomes S_k + D_k M_k in r and
    every S_k+ becomes S_k+ + D_k+1 M_k+ in Q and r (each D M times (I - J+ J),
    at its own instant, with ``damping_target: null_space_momentum``).
    """

    name = "mbpd"
    extra_size = (2, 3)

    @property
    def variant(self) -> str:
        return self.params.damping_target

    def extra_parameters(self) -> np.ndarray:
        p = self.params
        return np.concatenate([super().extra_parameters(), p.damping, p.damping_next])

    def without_preview(self) -> MTND:
        """MTND with the damping D_k: the null-space dynamics the window rule linearizes."""
        p = self.params
        return MTND(self.model, MTNDParams(kp=p.kp, kd=p.kd, damping=p.damping,
                                           damping_target=p.damping_target,
                                           min_singular_value=p.min_singular_value))  # fmt: skip

    def dampings(self, s: Symbols) -> tuple[ca.SX, ca.SX, bool]:
        n = s.q.shape[0]
        return (s.extra[3 : 3 + n], s.extra[3 + n : 3 + 2 * n],
                DAMPING_TARGETS[self.params.damping_target])  # fmt: skip
