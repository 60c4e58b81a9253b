"""MTND: minimum torque norm with damping in the null space, eqs. (3.23)-(3.26)."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from redopt.control.controller import ControlParams, Symbols
from redopt.control.mtn import MTN


@dataclass(frozen=True)
class MTNDParams(ControlParams):
    """Parameters of MTND.

    Attributes:
        damping: Diagonal of D_k of eq. (3.23) [1/s], shape (n,).
    """

    damping: np.ndarray | None = None


class MTND(MTN):
    """min ||tau_k - tau_D,k||^2, tau_D,k = -D_k M_k qd_k (3.23): r = M((S + D M) qd + g)."""

    name = "mtnd"
    Params = MTNDParams
    extra_size = (1, 0)

    def damping(self, s: Symbols) -> ca.SX:
        return s.extra

    def extra_parameters(self) -> np.ndarray:
        return np.asarray(self.params.damping, float)
