"""Bounds tighter than the limits where a dense check found an excess between samples."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Tightening:
    """Bounds of an NLP made tighter where a dense check found an excess between samples.

    Each factor (at most 1) multiplies a limit at one knot or middle: torque
    per joint, (knots + 1, n) and (intervals, n); path speed at the knots;
    path acceleration at the knots and middles.
    """

    torque_knots: np.ndarray
    torque_middles: np.ndarray
    speed_knots: np.ndarray
    acceleration_knots: np.ndarray
    acceleration_middles: np.ndarray

    @classmethod
    def none(cls, intervals: int, n: int) -> Tightening:
        """No tightening on ``intervals`` intervals of an ``n``-joint arm."""
        return cls(np.ones((intervals + 1, n)), np.ones((intervals, n)), np.ones(intervals + 1),
                   np.ones(intervals + 1), np.ones(intervals))  # fmt: skip

    def refined(self) -> Tightening:
        """The same factors on twice the intervals (each split at its middle)."""

        def interleave(knots, middles):
            values = np.empty((2 * len(knots) - 1, *knots.shape[1:]))
            values[0::2], values[1::2] = knots, middles
            return values

        return Tightening(
            interleave(self.torque_knots, self.torque_middles),
            np.repeat(self.torque_middles, 2, axis=0),
            interleave(self.speed_knots, np.minimum(self.speed_knots[:-1], self.speed_knots[1:])),
            interleave(self.acceleration_knots, self.acceleration_middles),
            np.repeat(self.acceleration_middles, 2),
        )

    @property
    def tightened(self) -> bool:
        """Whether any bound is tighter than its limit."""
        return any(np.any(f < 1.0) for f in self.__dict__.values())

    def bounds(
        self,
        lbg: np.ndarray,
        ubg: np.ndarray,
        torque_rows: tuple[np.ndarray, np.ndarray],
        speed_rows: np.ndarray,
        acceleration_rows: tuple[np.ndarray, np.ndarray],
    ) -> tuple[np.ndarray, np.ndarray]:
        """Constraint bounds with these factors on their rows.

        Args:
            lbg: Lower bounds of the NLP's constraints.
            ubg: Upper bounds of the NLP's constraints.
            torque_rows: Indices of the torque rows at the knots and at the
                middles (one row per joint).
            speed_rows: Indices of the path point's squared speed at the knots.
            acceleration_rows: Indices of its squared acceleration at the knots
                and at the middles.

        Returns:
            The new (lbg, ubg); a torque bound scales with its factor, a squared
            bound with its factor squared.
        """
        lbg, ubg = lbg.copy(), ubg.copy()
        for rows, factors in zip(
            torque_rows, (self.torque_knots, self.torque_middles), strict=True
        ):
            lbg[rows], ubg[rows] = lbg[rows] * factors, ubg[rows] * factors
        squared = [(speed_rows, self.speed_knots)]
        squared += zip(
            acceleration_rows, (self.acceleration_knots, self.acceleration_middles), strict=True
        )
        for rows, factors in squared:
            if rows.size:
                ubg[rows] = ubg[rows] * factors**2
        return lbg, ubg
