"""What a point-to-point problem asks and what a solve returns: goal, settings, solution.

The NLP itself is :mod:`redopt.collocation.solver`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from redopt.collocation.settings import CollocationSettings  # noqa: F401 - re-exported
from redopt.collocation.transcription import (
    hermite_states,
    integrate_acceleration,
    interval_coefficients,
)


@dataclass(frozen=True)
class Goal:
    """Terminal constraint: a task position x_f [m] or a configuration q_f [rad]."""

    position: np.ndarray | None = None
    q: np.ndarray | None = None


@dataclass
class Solution:
    """A collocation solution on its nodes (t, q, qd, tau), and how it was found.

    ``qdd`` are the accelerations the dynamics give at the nodes; ``middle``
    holds Hermite-Simpson's midpoint (q, qd, tau, qdd), or None.
    """

    t_f: float
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    intervals: int
    status: str
    success: bool
    iterations: int
    wall_s: float
    qdd: np.ndarray | None = None
    middle: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None

    def states(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, qd, qdd at ``times``, integrating the collocation's own acceleration.

        The acceleration is linear on each interval (trapezoid) or quadratic
        through the midpoint (Hermite-Simpson), as the transcription assumes,
        and is integrated from the interval's first node; without node
        accelerations (a guess), a cubic Hermite interpolation.
        """
        if self.qdd is None:
            return hermite_states(times, self.t, self.q, self.qd)
        k, h, sigma = self._locate(times)
        middles = None if self.middle is None else self.middle[3][k]
        coefficients = interval_coefficients(self.qdd[k], self.qdd[k + 1], middles)
        return integrate_acceleration(self.q[k], self.qd[k], coefficients, h, sigma)

    def time_scaled(self, factor: float) -> Solution:
        """The same motion ``factor`` times slower: t * k, qd / k, qdd / k^2 (tau as it was).

        Rest to rest stays rest to rest along the same joint path; the caller
        recomputes the torques, whose dynamic part falls as 1 / k^2.
        """
        k = float(factor)
        middle = self.middle
        if middle is not None:
            middle = (middle[0], middle[1] / k, middle[2], middle[3] / k**2)
        qdd = None if self.qdd is None else self.qdd / k**2
        return replace(self, t_f=self.t_f * k, t=self.t * k, qd=self.qd / k, qdd=qdd, middle=middle)

    def torque(self, times: np.ndarray) -> np.ndarray:
        """The control at ``times``.

        Linear on each interval (trapezoid), or quadratic through the midpoint
        (Hermite-Simpson): its mean over an interval is then the Simpson
        quadrature the defects use.
        """
        k, _, sigma = self._locate(times)
        middles = None if self.middle is None else self.middle[2][k]
        c0, c1, c2 = interval_coefficients(self.tau[k], self.tau[k + 1], middles)
        return c0 + c1 * sigma + c2 * sigma**2

    def _locate(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Interval index, interval length and local phase sigma in [0, 1] of ``times``."""
        times = np.asarray(times, float)
        k = np.clip(np.searchsorted(self.t, times, side="right") - 1, 0, len(self.t) - 2)
        h = (self.t[k + 1] - self.t[k])[:, None]
        return k, h, (times - self.t[k])[:, None] / h


@dataclass
class StartRecord:
    """One initial guess and what IPOPT made of it."""

    index: int
    guess: str
    status: str
    success: bool
    t_f: float | None
    iterations: int
    wall_s: float
    verified: bool = False
    verification: dict[str, Any] | None = None

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready record."""
        return dict(self.__dict__)
