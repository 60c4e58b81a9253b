"""Projected gradient at the velocity level (PGV), eq. (2.12)."""

from __future__ import annotations

import casadi as ca
import numpy as np

from redopt.model.symbolic import SymbolicRobot
from redopt.paths import CartesianPath
from redopt.redundancy.params import PGVParams
from redopt.redundancy.scheme import (
    RedundancyScheme,
    StepExpressions,
    first_order_step,
    range_symbols,
)
from redopt.redundancy.symbolic import (
    chiacchio_criterion,
    null_space_projector,
    weighted_pseudoinverse,
)

#: This scheme's line in the catalog (redopt.catalog reads it without importing
#: the module): its class, one line of help, its colour, its parameter class and
#: the section that validates ``planner.pgv`` (derived from the parameter
#: class when left out), and its place in tables.
CATALOG = {
    "class": "PGV",
    "help": "projected gradient of velocities, eq. (2.12)",
    "color": "tab:orange",
    "params": "redopt.redundancy.params:PGVParams",
    "section": "redopt.config.schemes:PGVSection",
    "order": 1,
}


class PGV(RedundancyScheme):
    """q' = J# x' - delta (I - J# J) grad k, eq. (2.12), k from eq. (2.14).

    Integrated by first-order steps that close the loop on the task error:
    q_k+1 = q_k + J#(q_k) (x(s_k+1) - f(q_k)) - (I - J# J) (delta grad k(q_k) + ds lambda e),
    with lambda e the joint-range term (:class:`~redopt.redundancy.scheme.JointRanges`),
    then one Gauss-Newton step puts q_k+1 back on the path, so that numerical
    drift does not accumulate. grad k is exact (automatic differentiation).
    """

    name = "pgv"
    Params = PGVParams

    def step(self, sym: SymbolicRobot) -> StepExpressions:
        m = sym.m
        sample = ca.SX.sym("sample", 2 * m)  # x(s_k+1), tangent t(s_k)
        target, tangent = sample[:m], sample[m:]
        delta, ds = ca.SX.sym("delta"), ca.SX.sym("ds")
        ranges = range_symbols(sym)
        J = sym.jacobian
        J_pinv = weighted_pseudoinverse(J)
        gradient = ca.gradient(chiacchio_criterion(sym.mass_matrix, J, tangent), sym.q)
        null_space_step = delta * gradient + ds * ranges.gain * ranges.excess
        moved = (
            sym.q
            + J_pinv @ (target - sym.position)
            - null_space_projector(J, J_pinv) @ null_space_step
        )
        params = ca.vertcat(delta, ds, ranges.params)
        return first_order_step(sym, sample, params, moved, target)

    def sample_data(self, path: CartesianPath, s: np.ndarray, ds: float) -> np.ndarray:
        return np.vstack([path.position(s[1:]).T, path.tangent(s[:-1]).T])

    def param_vector(self, ds: float) -> np.ndarray:
        return np.array([self.params.delta, ds])
