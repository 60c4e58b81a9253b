"""Transcriptions of x' = f(x, u) into NLP constraints, as in OptimTraj.

Both use N intervals of equal length h = t_f / N, with states and controls at
the N + 1 nodes; Hermite-Simpson adds a state and a control at each interval
midpoint. A transcription returns the decision variables, the defect
constraints, and how to interpolate the solution.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from typing import ClassVar

import casadi as ca
import numpy as np

from redopt.catalog import TRANSCRIPTIONS  # noqa: F401 - re-exported registry

Dynamics = Callable[[ca.MX, ca.MX], ca.MX]


class Transcription(ABC):
    """A collocation scheme on N equal intervals.

    Args:
        intervals: Number of intervals N.
    """

    name: ClassVar[str]

    def __init__(self, intervals: int) -> None:
        if intervals < 2:
            raise ValueError("collocation needs at least 2 intervals")
        self.intervals = intervals

    @abstractmethod
    def defects(
        self, dynamics: Dynamics, X: ca.MX, U: ca.MX, step: ca.MX, Xm: ca.MX, Um: ca.MX
    ) -> ca.MX:
        """Defect constraints (= 0), one column per interval."""

    @property
    def has_midpoints(self) -> bool:
        """Whether the scheme has midpoint states and controls."""
        return False

    #: Phases sigma in (0, 1) inside each interval where the bounds are
    #: imposed too, on the scheme's own interpolation (``interval_bounds``).
    interior_phases: ClassVar[tuple[float, ...]] = ()


class Trapezoid(Transcription):
    """x_k+1 - x_k = h/2 (f_k + f_k+1); controls linear between nodes."""

    name = "trapezoid"

    def defects(self, dynamics, X, U, step, Xm, Um):
        F = dynamics(X, U)
        return X[:, 1:] - X[:, :-1] - 0.5 * step * (F[:, 1:] + F[:, :-1])

    interior_phases = (0.5,)


class HermiteSimpson(Transcription):
    """Separated Hermite-Simpson: midpoint interpolation and Simpson quadrature.

    x_m = (x_k + x_k+1)/2 + h/8 (f_k - f_k+1), and
    x_k+1 - x_k = h/6 (f_k + 4 f_m + f_k+1); controls quadratic on each interval.
    """

    name = "hermite_simpson"
    interior_phases = (0.25, 0.75)

    @property
    def has_midpoints(self) -> bool:
        return True

    def defects(self, dynamics, X, U, step, Xm, Um):
        F = dynamics(X, U)
        Fm = dynamics(Xm, Um)
        interpolation = Xm - 0.5 * (X[:, 1:] + X[:, :-1]) - step / 8.0 * (F[:, :-1] - F[:, 1:])
        quadrature = X[:, 1:] - X[:, :-1] - step / 6.0 * (F[:, :-1] + 4.0 * Fm + F[:, 1:])
        return ca.vertcat(interpolation, quadrature)


def interval_coefficients(start, end, middle=None):
    """c0, c1, c2 of c0 + c1 sigma + c2 sigma^2 on an interval, sigma in [0, 1].

    Linear from ``start`` to ``end`` (trapezoid), or the quadratic through the
    midpoint value too (Hermite-Simpson). Plain arithmetic: works on numpy
    arrays and CasADi expressions alike.
    """
    if middle is None:
        return start, end - start, 0.0 * start
    return start, 4 * middle - 3 * start - end, 2 * (start + end) - 4 * middle


def integrate_acceleration(q, qd, coefficients, h, sigma):
    """q, qd, qdd at phase sigma of an interval of length h [s] that starts at (q, qd).

    The acceleration is the polynomial of ``interval_coefficients``.
    """
    c0, c1, c2 = coefficients
    acceleration = c0 + c1 * sigma + c2 * sigma**2
    velocity = qd + h * (c0 * sigma + c1 * sigma**2 / 2 + c2 * sigma**3 / 3)
    position = q + h * qd * sigma
    position = position + h**2 * (c0 * sigma**2 / 2 + c1 * sigma**3 / 6 + c2 * sigma**4 / 12)
    return position, velocity, acceleration


def hermite_states(
    times: np.ndarray, nodes_t: np.ndarray, q: np.ndarray, qd: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic Hermite interpolation of q from (q, qd) at the nodes: q, qd, qdd at ``times``."""
    index = np.clip(np.searchsorted(nodes_t, times, side="right") - 1, 0, len(nodes_t) - 2)
    h = (nodes_t[index + 1] - nodes_t[index])[:, None]
    tau = (times - nodes_t[index])[:, None] / h
    q0, q1, v0, v1 = q[index], q[index + 1], qd[index] * h, qd[index + 1] * h
    h00, h10, h01, h11 = (
        2 * tau**3 - 3 * tau**2 + 1,
        tau**3 - 2 * tau**2 + tau,
        -2 * tau**3 + 3 * tau**2,
        tau**3 - tau**2,
    )
    d00, d10, d01, d11 = (
        6 * tau**2 - 6 * tau,
        3 * tau**2 - 4 * tau + 1,
        -6 * tau**2 + 6 * tau,
        3 * tau**2 - 2 * tau,
    )
    e00, e10, e01, e11 = 12 * tau - 6, 6 * tau - 4, -12 * tau + 6, 6 * tau - 2
    position = h00 * q0 + h10 * v0 + h01 * q1 + h11 * v1
    velocity = (d00 * q0 + d10 * v0 + d01 * q1 + d11 * v1) / h
    acceleration = (e00 * q0 + e10 * v0 + e01 * q1 + e11 * v1) / h**2
    return position, velocity, acceleration
