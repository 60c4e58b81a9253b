"""Projected gradient at the velocity level (PGV), eq. (2.12)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from redopt.paths import CartesianPath
from redopt.redundancy.criteria import chiacchio_at, projected_gradient
from redopt.redundancy.linalg import null_space_basis, weighted_pseudoinverse
from redopt.redundancy.scheme import RedundancyScheme, SchemeParams, path_grid
from redopt.results import JointPath


@dataclass(frozen=True)
class PGVParams(SchemeParams):
    """Parameters of PGV.

    Attributes:
        delta: Gradient gain delta >= 0 of eq. (2.12), per path sample: each step
            moves -delta (I - J# J) grad k(q_k), so the gain per unit s is
            delta / ds. This is the thesis's convention (Table 2.1).
    """

    delta: float = 0.0


class PGV(RedundancyScheme):
    """q' = J# x' - delta (I - J# J) grad k, eq. (2.12), k from eq. (2.14).

    Integrated by first-order steps that close the loop on the task error:
    q_k+1 = q_k + J#(q_k) (x(s_k+1) - f(q_k)) - delta (I - J# J) grad k(q_k),
    then one Gauss-Newton step puts q_k+1 back on the path (see
    ``_project_onto``), so that numerical drift does not accumulate.
    """

    name = "pgv"
    Params = PGVParams

    def resolve(self, path: CartesianPath, q0: np.ndarray, ds: float) -> JointPath:
        s = path_grid(ds)
        targets = path.position(s)
        tangents = path.tangent(s)
        q = np.empty((len(s), self.robot.n))
        q[0] = q0
        sigma_min = np.inf
        for k in range(len(s) - 1):
            x, J = self.robot.kinematics(q[k])
            sigma_min = min(sigma_min, self._check_sample(J, targets[k] - x, s[k]))
            J_pinv = weighted_pseudoinverse(J)
            step = J_pinv @ (targets[k + 1] - x)
            if self.params.delta:
                criterion = chiacchio_at(self.robot, tangents[k])
                step -= self.params.delta * projected_gradient(criterion, q[k], null_space_basis(J))
            q[k + 1] = self._project_onto(q[k] + step, targets[k + 1])
        return JointPath(s, q, info={"min_singular_value": float(sigma_min)})
