"""Weighted pseudoinverse at the velocity level (WPV), eqs. (2.15)-(2.17)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from redopt.paths import CartesianPath
from redopt.redundancy.linalg import inertia_weights, weighted_pseudoinverse
from redopt.redundancy.scheme import RedundancyScheme, SchemeParams, path_grid
from redopt.results import JointPath


@dataclass(frozen=True)
class WPVParams(SchemeParams):
    """Parameters of WPV.

    Attributes:
        gamma: Exponent gamma >= 0 of Q_gamma = exp(gamma ln Q), eq. (2.17);
            0 is the plain pseudoinverse (2.11), 1 the weight Q of eq. (2.16).
    """

    gamma: float = 1.0


class WPV(RedundancyScheme):
    """q' = J#_Qgamma x', eq. (2.15), with Q of eq. (2.16) raised to gamma.

    Integrated like PGV, closing the loop on the task error:
    q_k+1 = q_k + J#_Qgamma(q_k) (x(s_k+1) - f(q_k)), then back onto the path.
    """

    name = "wpv"
    Params = WPVParams

    def resolve(self, path: CartesianPath, q0: np.ndarray, ds: float) -> JointPath:
        s = path_grid(ds)
        targets = path.position(s)
        torque_limits = self.robot.limits.torque
        q = np.empty((len(s), self.robot.n))
        q[0] = q0
        sigma_min = np.inf
        for k in range(len(s) - 1):
            x, J = self.robot.kinematics(q[k])
            sigma_min = min(sigma_min, self._check_sample(J, targets[k] - x, s[k]))
            _, Q_gamma_inv = inertia_weights(
                self.robot.mass_matrix(q[k]), torque_limits, self.params.gamma
            )
            step = weighted_pseudoinverse(J, Q_gamma_inv) @ (targets[k + 1] - x)
            q[k + 1] = self._project_onto(q[k] + step, targets[k + 1])
        return JointPath(s, q, info={"min_singular_value": float(sigma_min)})
