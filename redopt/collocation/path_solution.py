"""A solution along a path: joint knots, and s, s-dot, s-ddot at them.

The accelerations (joint and path) are linear between knots and integrated
exactly, as :mod:`redopt.collocation.along_path` transcribes them; the same
interpolation samples the motion for the check, the files and exports.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from redopt.collocation.problem import Solution
from redopt.collocation.transcription import integrate_acceleration, interval_coefficients


@dataclass
class PathSolution(Solution):
    """A collocation solution along a path: the joint nodes and s, sd, sdd at them.

    ``qdd`` holds the knots' joint accelerations (linear between knots);
    ``multipliers`` the NLP's (lam_x, lam_g) at the solution (None for a guess
    or a refined motion), which a solve on the same mesh starts from.
    """

    s: np.ndarray | None = None
    sd: np.ndarray | None = None
    sdd: np.ndarray | None = None
    multipliers: tuple[np.ndarray, np.ndarray] | None = None
    cpu_s: float = 0.0
    #: The NLP solution's t_f [s] when this is that solution slowed (:meth:`time_scaled`).
    slowed_from_s: float | None = None

    def path_states(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """S, sd, sdd at ``times``, integrating the linear sdd from the knots."""
        k, h, sigma = self._locate(times)
        coefficients = interval_coefficients(self.sdd[k, None], self.sdd[k + 1, None])
        s, sd, sdd = integrate_acceleration(
            self.s[k, None], self.sd[k, None], coefficients, h, sigma
        )
        return s[:, 0], sd[:, 0], sdd[:, 0]

    def time_scaled(self, factor: float) -> PathSolution:
        """The same motion ``factor`` times slower, s-dot / k and s-ddot / k^2 with it.

        The NLP's multipliers belong to the unscaled point: they are dropped.
        """
        k = float(factor)
        scaled = super().time_scaled(k)
        return replace(scaled, sd=self.sd / k, sdd=self.sdd / k**2, multipliers=None,
                       status="slowed", iterations=0, wall_s=0.0, cpu_s=0.0,
                       slowed_from_s=self.slowed_from_s or self.t_f)  # fmt: skip

    def refined(self) -> PathSolution:
        """The same motion on twice the intervals (each one split at its middle)."""
        middle = 0.5 * (self.t[:-1] + self.t[1:])
        q, qd, qdd = self.states(middle)
        s, sd, sdd = self.path_states(middle)

        def interleave(nodes, middles):
            values = np.empty((2 * len(nodes) - 1, *nodes.shape[1:]))
            values[0::2], values[1::2] = nodes, middles
            return values

        t = interleave(self.t, middle)
        return PathSolution(
            t_f=self.t_f, t=t, q=interleave(self.q, q), qd=interleave(self.qd, qd),
            tau=np.zeros((len(t), self.q.shape[1])), intervals=2 * self.intervals,
            status="refined", success=self.success, iterations=0, wall_s=0.0,
            qdd=interleave(self.qdd, qdd), s=interleave(self.s, s),
            sd=interleave(self.sd, sd), sdd=interleave(self.sdd, sdd),
        )  # fmt: skip


def guess_from_samples(t, q, qd, qdd, s, sd, sdd, intervals: int) -> PathSolution:
    """A start for the NLP from a motion sampled in time (a two-step plan's trajectory)."""
    t = np.asarray(t, float)
    knots = np.linspace(0.0, t[-1], intervals + 1)

    def at(values):
        values = np.asarray(values, float)
        if values.ndim == 1:
            return np.interp(knots, t, values)
        return np.array([np.interp(knots, t, column) for column in values.T]).T

    return PathSolution(
        t_f=float(t[-1]), t=knots, q=at(q), qd=at(qd), tau=np.zeros((len(knots), q.shape[1])),
        intervals=intervals, status="guess", success=True, iterations=0, wall_s=0.0,
        qdd=at(qdd), s=at(s), sd=at(sd), sdd=at(sdd),
    )  # fmt: skip
