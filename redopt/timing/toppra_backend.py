"""The parts of step 2 that need toppra, imported only when step 2 runs.

toppra imports matplotlib.pyplot; commands that do not plan (validate,
inspect, --help) should not pay for it.
"""

from __future__ import annotations

import logging

import numpy as np
import toppra
import toppra.algorithm
import toppra.constraint
from toppra.constraint import DiscretizationType, LinearConstraint
from toppra.constraint.linear_constraint import canlinear_colloc_to_interpolate
from toppra.interpolator import AbstractGeometricPath

from redopt.results import JointPath

# toppra logs a warning for every failed parameterization; redopt reports it as a status.
logging.getLogger("toppra").setLevel(logging.ERROR)


class ToppraPath(AbstractGeometricPath):
    """A :class:`JointPath` seen through toppra's geometric-path interface."""

    def __init__(self, joint_path: JointPath) -> None:
        self._joint_path = joint_path

    def __call__(self, path_positions, order: int = 0):
        return self._joint_path(path_positions, order)

    @property
    def dof(self) -> int:
        return self._joint_path.dof

    @property
    def path_interval(self) -> np.ndarray:
        return np.array([self._joint_path.s[0], self._joint_path.s[-1]])

    @property
    def waypoints(self):
        return self._joint_path.s, self._joint_path.q


class RowsConstraint(LinearConstraint):
    """F (a u + b x + c) <= h with coefficients precomputed on the grid (toppra's canonical form).

    a, b, c have shape (K, m) on the K grid points; F (r, m) and h (r,) are the
    same at every point. u = s-dd, x = s-dot^2.
    """

    def __init__(self, a: np.ndarray, b: np.ndarray, c: np.ndarray, F: np.ndarray, h: np.ndarray):
        super().__init__()
        self.dof = a.shape[1]
        self._coefficients = (a, b, c)
        self._F, self._g = F, h
        self.identical = True
        self.set_discretization_type(DiscretizationType.Interpolation)

    def compute_constraint_params(self, path, gridpoints):
        a, b, c = self._coefficients
        return canlinear_colloc_to_interpolate(
            a, b, c, self._F, self._g, None, None, gridpoints, identical=True
        )


def symmetric_constraint(a: np.ndarray, b: np.ndarray, c: np.ndarray, limits: np.ndarray):
    """|a u + b x + c| <= limits per column: torques, eq. (2.4), or joint accelerations."""
    dof = a.shape[1]
    return RowsConstraint(
        a, b, c, np.vstack([np.eye(dof), -np.eye(dof)]), np.concatenate([limits, limits])
    )


def speed_bound_constraint(bounds: np.ndarray):
    """X = s-dot^2 <= bounds[i] at grid point i (one row: x / bound <= 1; inf: none)."""
    count = len(bounds)
    with np.errstate(divide="ignore"):
        b = np.where(np.isfinite(bounds), 1.0 / bounds, 0.0)[:, None]
    zero = np.zeros((count, 1))
    return RowsConstraint(zero, b, zero, np.ones((1, 1)), np.ones(1))


def toppra_instance(constraints: list, joint_path: JointPath, grid: np.ndarray):
    """TOPP-RA on ``joint_path`` over ``grid`` (seidel, the fastest of toppra's solvers)."""
    return toppra.algorithm.TOPPRA(
        constraints, ToppraPath(joint_path), gridpoints=grid, solver_wrapper="seidel"
    )
