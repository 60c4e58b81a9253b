"""Weighted pseudoinverse at the velocity level (WPV), eqs. (2.15)-(2.17)."""

from __future__ import annotations

import casadi as ca
import numpy as np

from redopt.model.symbolic import SymbolicRobot
from redopt.paths import CartesianPath
from redopt.redundancy.params import WPVParams
from redopt.redundancy.scheme import (
    RedundancyScheme,
    StepExpressions,
    first_order_step,
    inertia_eigenvectors,
    range_symbols,
)
from redopt.redundancy.symbolic import (
    inertia_weights_and_basis,
    plain_null_space_projector,
    weighted_pseudoinverse,
)

#: This scheme's line in the catalog (redopt.catalog reads it without importing
#: the module): its class, one line of help, its colour, its parameter class and
#: the section that validates ``planner.wpv`` (derived from the parameter
#: class when left out), and its place in tables.
CATALOG = {
    "class": "WPV",
    "help": "weighted pseudoinverse of velocities, eq. (2.15)",
    "color": "tab:green",
    "params": "redopt.redundancy.params:WPVParams",
    "section": "redopt.config.schemes:WPVSection",
    "order": 2,
}


class WPV(RedundancyScheme):
    """q' = J#_Qgamma x', eq. (2.15), with Q of eq. (2.16) raised to gamma.

    Integrated like PGV, closing the loop on the task error:
    q_k+1 = q_k + J#_Qgamma(q_k) (x(s_k+1) - f(q_k)) - (I - J#_Qgamma J) ds lambda e,
    then back onto the path; lambda e is the joint-range term (zero mid-range).
    """

    name = "wpv"
    Params = WPVParams

    def step(self, sym: SymbolicRobot) -> StepExpressions:
        n = sym.n
        target = ca.SX.sym("target", sym.m)
        gamma, ds = ca.SX.sym("gamma"), ca.SX.sym("ds")
        ranges = range_symbols(sym)
        previous_basis = ca.SX.sym("basis", n * n)  # eigenvectors of Q at s_k-1
        _, Q_gamma_inv, basis = inertia_weights_and_basis(
            sym.mass_matrix,
            sym.torque_limits,
            gamma,
            ca.reshape(previous_basis, n, n),
            self.params.q_gamma,
        )
        J_pinv = weighted_pseudoinverse(sym.jacobian, Q_gamma_inv)
        range_step = ds * ranges.gain * ranges.excess
        moved = (
            sym.q
            + J_pinv @ (target - sym.position)
            - plain_null_space_projector(sym.jacobian) @ range_step
        )
        carried = (previous_basis, ca.vec(basis))
        params = ca.vertcat(gamma, ds, ranges.params)
        return first_order_step(sym, target, params, moved, target, carried)

    def structure(self) -> tuple:
        return (self.params.q_gamma,)

    def initial_state(self, path: CartesianPath, q0: np.ndarray, ds: float) -> np.ndarray:
        basis = inertia_eigenvectors(self.robot, q0)
        return np.concatenate([q0, basis.ravel(order="F")])

    def sample_data(self, path: CartesianPath, s: np.ndarray, ds: float) -> np.ndarray:
        return path.position(s[1:]).T

    def param_vector(self, ds: float) -> np.ndarray:
        return np.array([self.params.gamma, ds])
