"""Second-order scheme ACC, eqs. (2.20)-(2.28), with q'(0) from eq. (2.30)."""

from __future__ import annotations

import dataclasses
from typing import Any

import casadi as ca
import numpy as np

from redopt.cache import source_digest
from redopt.compiled import compiled_or_cached
from redopt.model.symbolic import SymbolicRobot, model_fingerprint, symbolic_robot
from redopt.paths import CartesianPath
from redopt.redundancy.params import ACCParams
from redopt.redundancy.scheme import (
    RedundancyScheme,
    ResolutionError,
    SingularJacobianError,
    StepExpressions,
    inertia_eigenvectors,
    range_symbols,
)
from redopt.redundancy.symbolic import (
    WeightedTerms,
    plain_null_space_projector,
    weighted_pseudoinverse,
)
from redopt.results import JointPath

#: This scheme's line in the catalog (redopt.catalog reads it without importing
#: the module): its class, one line of help, its colour, its parameter class and
#: the section that validates ``planner.acc`` (derived from the parameter
#: class when left out), and its place in tables.
CATALOG = {
    "class": "ACC",
    "help": "second-order scheme on accelerations, eq. (2.28)",
    "color": "tab:blue",
    "params": "redopt.redundancy.params:ACCParams",
    "section": "redopt.config.schemes:ACCSection",
    "order": 3,
}


class ACC(RedundancyScheme):
    """q'' = J#(x'' - J'q' + Kd e' + Kp e) + (I - J# J) q0'', eq. (2.28).

    J# is weighted by Q_gamma; q0'' = -delta1 grad k1 - D q', eq. (2.24), with
    delta1 at the bound of eq. (2.25), plus the joint-range term
    -(lambda^2 e + 2 lambda e') near the ends of the joint ranges. Each step holds q'' constant:
    q_k+1 = q_k + ds q'_k + ds^2/2 q''_k, q'_k+1 = q'_k + ds q''_k, then one
    Gauss-Newton step puts q_k+1 on x(s_k+1) and q'_k+1 on x'(s_k+1), as the
    first-order schemes do; the PD term of eq. (2.27) acts on what remains.
    """

    name = "acc"
    Params = ACCParams
    extra_names = ("delta1",)

    def step(self, sym: SymbolicRobot) -> StepExpressions:
        n, m = sym.n, sym.m
        q = sym.q
        qp = ca.SX.sym("qp", n)
        previous_basis = ca.SX.sym("basis", n * n)  # eigenvectors of Q at s_k-1
        sample = ca.SX.sym("sample", 6 * m)  # x, x', x'', t at s_k; x, x' at s_k+1
        x, xp, xpp, tangent, x_next, xp_next = (sample[i * m : (i + 1) * m] for i in range(6))
        params = ca.SX.sym("params", 4 + n + 2 * m)
        gamma, delta2, delta1_max, ds = params[0], params[1], params[2], params[3]
        damping = params[4 : 4 + n]
        kp, kd = params[4 + n : 4 + n + m], params[4 + n + m :]
        ranges = range_symbols(sym)

        terms = WeightedTerms(
            sym,
            tangent,
            gamma,
            ca.reshape(previous_basis, n, n),
            self.params.q_gamma,
            plain=self._plain(),
        )
        J = sym.jacobian
        task_acceleration = terms.J_pinv @ (xpp - sym.drift(q, qp))
        gradient = terms.projected_gradient
        gradient_norm = ca.norm_2(gradient)
        delta1 = ca.if_else(
            gradient_norm > 0.0,
            ca.fmin(delta2 * ca.norm_2(task_acceleration) / gradient_norm, delta1_max),
            0.0,
        )
        error, error_rate = x - sym.position, xp - J @ qp
        # The joint-range term, critically damped: e'' = -lambda^2 e - 2 lambda e'.
        excess_rate = ca.jacobian(ranges.excess, q) @ qp
        range_acceleration = ranges.gain**2 * ranges.excess + 2.0 * ranges.gain * excess_rate
        qpp = (
            task_acceleration
            + terms.J_pinv @ (kd * error_rate + kp * error)
            - delta1 * gradient
            - terms.projector @ (damping * qp)
            - plain_null_space_projector(J) @ range_acceleration
        )
        q_next = q + ds * qp + 0.5 * ds**2 * qpp
        qp_next = qp + ds * qpp
        # Back onto x(s_k+1) and x'(s_k+1): the constant-q'' step leaves a task
        # error of order ds^3 q''', large when the null-space motion is fast.
        position, jacobian, _ = sym.at(q_next)
        correction = weighted_pseudoinverse(jacobian)
        return StepExpressions(
            state=ca.vertcat(q, qp, previous_basis),
            sample=sample,
            params=ca.vertcat(params, ranges.params),
            next_state=ca.vertcat(
                q_next + correction @ (x_next - position),
                qp_next + correction @ (xp_next - jacobian @ qp_next),
                ca.vec(terms.eigenvectors),
            ),
            extras=delta1,
        )

    def resolve(self, path: CartesianPath, q0: np.ndarray, ds: float) -> JointPath:
        """Step 1 with ``damping``, then with each stronger fallback damping if needed.

        With little damping, ACC's null-space velocity can build up until the
        joints move too fast for the step ds, on robots and paths the default
        was not chosen for; more damping slows it. A singular Jacobian is not
        retried: damping does not move the arm away from a singularity.
        """
        original = self.params
        largest = float(np.max(original.damping))
        candidates = [original] + [
            dataclasses.replace(original, damping=np.full(self.robot.n, d))
            for d in original.fallback_damping
            if d > largest
        ]
        tried: list[dict[str, Any]] = []
        try:
            for self.params in candidates:
                try:
                    joint_path = super().resolve(path, q0, ds)
                except SingularJacobianError:
                    raise
                except ResolutionError as exc:
                    tried.append({"damping": self.params.damping.tolist(), "stopped": str(exc)})
                    stopped = exc
                    continue
                if tried:
                    joint_path.info["damping_fallback"] = {
                        "tried": tried,
                        "used": self.params.damping.tolist(),
                    }
                return joint_path
        finally:
            self.params = original
        raise stopped

    def sample_data(self, path: CartesianPath, s: np.ndarray, ds: float) -> np.ndarray:
        head, tail = s[:-1], s[1:]
        return np.vstack(
            [
                path.position(head).T,
                path.velocity(head).T,
                path.acceleration(head).T,
                path.tangent(head).T,
                path.position(tail).T,
                path.velocity(tail).T,
            ]
        )

    def param_vector(self, ds: float) -> np.ndarray:
        p = self.params
        n, m = self.robot.n, self.robot.m
        return np.concatenate(
            [
                [p.gamma, p.delta2, p.delta1_max, ds],
                np.broadcast_to(p.damping, (n,)),
                np.broadcast_to(p.kp, (m,)),
                np.broadcast_to(p.kd, (m,)),
            ]
        )

    def _evaluate(self, q: np.ndarray, tangent: np.ndarray) -> tuple[np.ndarray, float, np.ndarray]:
        """J#_Qgamma, k1 and (I - J# J) grad k1 at a configuration."""

        def build() -> ca.Function:
            sym = symbolic_robot(self.robot)
            tangent_sym, gamma = ca.SX.sym("t", sym.m), ca.SX.sym("gamma")
            terms = WeightedTerms(
                sym, tangent_sym, gamma, reading=self.params.q_gamma, plain=self._plain()
            )
            return ca.Function(
                "acc_terms",
                [sym.q, tangent_sym, gamma],
                [terms.J_pinv, terms.k1, terms.projected_gradient],
            )

        code = source_digest(__name__, "redopt.redundancy.symbolic", "redopt.model.symbolic")
        key = ("acc_terms", model_fingerprint(self.robot), code, self.structure())
        function = compiled_or_cached(key, build, self.robot.n >= self.COMPILE_FROM_JOINTS)
        J_pinv, k1, gradient = function(q, tangent, self.params.gamma)
        return np.asarray(J_pinv), float(k1), np.asarray(gradient).ravel()

    def structure(self) -> tuple:
        return (self.params.q_gamma, self._plain())

    def _plain(self) -> bool:
        """Gamma = 0 (the default): the plain pseudoinverse, built without Q_gamma."""
        return float(self.params.gamma) == 0.0

    def initial_state(self, path: CartesianPath, q0: np.ndarray, ds: float) -> np.ndarray:
        """q0 and q'(0) of eq. (2.30): J#(q0) x'(0) - delta (I - J# J) grad k1(q0)."""
        J_pinv, _, gradient = self._evaluate(q0, path.tangent(0.0))
        # initial_delta is per sample, like PGV's delta: a gain of initial_delta / ds.
        qp0 = J_pinv @ path.velocity(0.0) - (self.params.initial_delta / ds) * gradient
        basis = inertia_eigenvectors(self.robot, q0)
        return np.concatenate([q0, qp0, basis.ravel(order="F")])

    def finish(self, joint_path: JointPath, path: CartesianPath, ds: float) -> None:
        q0 = joint_path.q[0]
        J_pinv, k1_start, gradient = self._evaluate(q0, path.tangent(0.0))
        qp0 = J_pinv @ path.velocity(0.0) - (self.params.initial_delta / ds) * gradient
        _, k1_end, _ = self._evaluate(joint_path.q[-1], path.tangent(1.0))
        joint_path.info.update(
            k1_start=k1_start, k1_end=k1_end, initial_pseudo_velocity=qp0.tolist()
        )
