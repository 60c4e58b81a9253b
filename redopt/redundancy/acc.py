"""Second-order scheme ACC, eqs. (2.20)-(2.28), with q'(0) from eq. (2.30)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from redopt.paths import CartesianPath
from redopt.redundancy.criteria import (
    normalized_at,
    normalized_criterion,
    projected_gradient,
)
from redopt.redundancy.linalg import (
    inertia_weights,
    null_space_basis,
    null_space_projector,
    weighted_pseudoinverse,
)
from redopt.redundancy.scheme import RedundancyScheme, SchemeParams, path_grid
from redopt.results import JointPath


@dataclass(frozen=True)
class ACCParams(SchemeParams):
    """Parameters of ACC. Gains act on derivatives with respect to s in [0, 1].

    Attributes:
        gamma: Exponent of the weight Q_gamma, eq. (2.17).
        delta2: Ratio bound delta2 in [0, 1] of eq. (2.25).
        delta1_max: Upper bound on the gradient gain delta1, eq. (2.25).
        damping: Diagonal of the null-space damping D of eq. (2.24), shape (n,).
        kp: Diagonal of K_p of eq. (2.27), shape (m,) [per unit s^2].
        kd: Diagonal of K_d of eq. (2.27), shape (m,) [per unit s].
        initial_delta: Gain delta of eq. (2.30) for the initial pseudo-velocity q'(0),
            per path sample as for PGV (a gain of initial_delta / ds per unit s).
    """

    gamma: float = 1.0
    delta2: float = 0.1
    delta1_max: float = 100.0
    damping: np.ndarray = field(default_factory=lambda: np.array([1.0]))
    kp: np.ndarray = field(default_factory=lambda: np.array([2.5e5]))
    kd: np.ndarray = field(default_factory=lambda: np.array([1.0e3]))
    initial_delta: float = 0.0


class ACC(RedundancyScheme):
    """q'' = J#(x'' - J'q' + Kd e' + Kp e) + (I - J# J) q0'', eq. (2.28).

    J# is weighted by Q_gamma; q0'' = -delta1 grad k1 - D q', eq. (2.24), with
    delta1 at the bound of eq. (2.25). Each step holds q'' constant:
    q_k+1 = q_k + ds q'_k + ds^2/2 q''_k, q'_k+1 = q'_k + ds q''_k.
    """

    name = "acc"
    Params = ACCParams

    def resolve(self, path: CartesianPath, q0: np.ndarray, ds: float) -> JointPath:
        p = self.params
        robot = self.robot
        torque_limits = robot.limits.torque
        s = path_grid(ds)
        x_path, xp_path, xpp_path = path.position(s), path.velocity(s), path.acceleration(s)
        tangents = path.tangent(s)
        n = robot.n
        q = np.empty((len(s), n))
        qp = np.empty((len(s), n))
        delta1 = np.zeros(len(s) - 1)
        q[0] = q0

        M0 = robot.mass_matrix(q0)
        J0 = robot.jacobian(q0)
        Q_gamma, Q_gamma_inv = inertia_weights(M0, torque_limits, p.gamma)
        qp[0] = weighted_pseudoinverse(J0, Q_gamma_inv) @ xp_path[0]
        if p.initial_delta:
            # initial_delta is per sample, like PGV's delta: a gain of initial_delta / ds.
            criterion = normalized_at(robot, tangents[0], p.gamma)
            qp[0] -= (p.initial_delta / ds) * projected_gradient(
                criterion, q0, null_space_basis(J0), Q_gamma
            )
        k1_start = float(normalized_criterion(M0, J0, tangents[0], torque_limits, p.gamma))

        sigma_min = np.inf
        for k in range(len(s) - 1):
            x, J = robot.kinematics(q[k])
            error = x_path[k] - x
            sigma_min = min(sigma_min, self._check_sample(J, error, s[k]))
            Q_gamma, Q_gamma_inv = inertia_weights(robot.mass_matrix(q[k]), torque_limits, p.gamma)
            J_pinv = weighted_pseudoinverse(J, Q_gamma_inv)
            task_acceleration = J_pinv @ (xpp_path[k] - robot.jacobian_drift(q[k], qp[k]))
            error_rate = xp_path[k] - J @ qp[k]
            criterion = normalized_at(robot, tangents[k], p.gamma)
            # (I - J# J) grad k1, the only part of the gradient that eq. (2.28) uses.
            gradient = projected_gradient(criterion, q[k], null_space_basis(J), Q_gamma)
            gradient_norm = np.linalg.norm(gradient)
            if gradient_norm > 0.0:
                delta1[k] = min(
                    p.delta2 * np.linalg.norm(task_acceleration) / gradient_norm, p.delta1_max
                )
            qpp = (
                task_acceleration
                + J_pinv @ (p.kd * error_rate + p.kp * error)
                - delta1[k] * gradient
                - null_space_projector(J, J_pinv) @ (p.damping * qp[k])
            )
            q[k + 1] = q[k] + ds * qp[k] + 0.5 * ds**2 * qpp
            qp[k + 1] = qp[k] + ds * qpp

        M1, J1 = robot.mass_matrix(q[-1]), robot.jacobian(q[-1])
        k1_end = float(normalized_criterion(M1, J1, tangents[-1], torque_limits, p.gamma))
        info = {
            "min_singular_value": float(sigma_min),
            "k1_start": k1_start,
            "k1_end": k1_end,
            "delta1_mean": float(np.mean(delta1)),
            "delta1_max_reached": float(np.max(delta1)),
            "initial_pseudo_velocity": qp[0].tolist(),
        }
        return JointPath(s, q, info=info)
