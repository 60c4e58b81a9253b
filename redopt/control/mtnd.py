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
        damping_target: ``momentum``: tau_D = -D_k M_k qd_k, eq. (3.23);
            ``null_space_momentum``: tau_D = -D_k M_k (I - J+ J) qd_k, the
            momentum of the self-motion only (:func:`damping_matrix`).
    """

    damping: np.ndarray | None = None
    damping_target: str = "momentum"


#: The values of ``damping_target``: whether each damps the null-space momentum only.
DAMPING_TARGETS = {"momentum": False, "null_space_momentum": True}


class MTND(MTN):
    """min ||tau_k - tau_D,k||^2, tau_D,k = -D_k M_k qd_k (3.23): r = M((S + D M) qd + g).

    With ``damping_target: null_space_momentum``, D M becomes D M (I - J+ J)
    (:func:`~redopt.control.controller.damping_matrix`).
    """

    name = "mtnd"
    Params = MTNDParams
    extra_size = (1, 0)

    @property
    def variant(self) -> str:
        return self.params.damping_target

    def damping(self, s: Symbols) -> tuple[ca.SX, bool]:
        return s.extra, DAMPING_TARGETS[self.params.damping_target]

    def extra_parameters(self) -> np.ndarray:
        return np.asarray(self.params.damping, float)
