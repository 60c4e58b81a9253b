"""Cubic spline through points, parameterized by normalized arc length."""

from __future__ import annotations

from functools import cache

import numpy as np

from redopt.paths.path import CartesianPath


@cache
def _gauss_rule() -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights of 8 points on [-1, 1] (made on first use)."""
    return np.polynomial.legendre.leggauss(8)


class SplinePath(CartesianPath):
    """C2 cubic spline through ``points``, knots at normalized arc length.

    The knots start at the chord-length parameterization and are moved, a few
    times, to the arc length of the spline between the points (Gauss-Legendre
    quadrature), so that s is the normalized arc length at every knot and
    close to it in between.

    Args:
        points: Points to pass through, shape (K, m), K >= 2 [m].
        refinements: Arc-length re-parameterizations after the chord-length one.
    """

    kind = "spline"

    def __init__(self, points: np.ndarray, refinements: int = 3) -> None:
        self.points = np.asarray(points, dtype=float)
        if self.points.ndim != 2 or len(self.points) < 2:
            raise ValueError("a spline needs at least two points, as rows")
        chords = np.linalg.norm(np.diff(self.points, axis=0), axis=1)
        if np.any(chords <= 0):
            raise ValueError("consecutive spline points must be distinct")
        knots = np.concatenate([[0.0], np.cumsum(chords)]) / np.sum(chords)
        spline = self._fit(knots)
        for _ in range(refinements):
            lengths = self._segment_lengths(spline, knots)
            knots = np.concatenate([[0.0], np.cumsum(lengths)]) / np.sum(lengths)
            spline = self._fit(knots)
        self.knots = knots
        self._spline = spline
        self._velocity = spline.derivative(1)
        self._acceleration = spline.derivative(2)

    def _fit(self, knots: np.ndarray):
        from scipy.interpolate import CubicSpline  # loaded when a spline is built

        # Two points give a straight line; not-a-knot needs at least four.
        bc_type = "not-a-knot" if len(knots) >= 4 else "natural"
        return CubicSpline(knots, self.points, axis=0, bc_type=bc_type)

    @staticmethod
    def _segment_lengths(spline, knots: np.ndarray) -> np.ndarray:
        left, right = knots[:-1, None], knots[1:, None]
        half = 0.5 * (right - left)
        gauss_nodes, gauss_weights = _gauss_rule()
        nodes = left + half * (gauss_nodes[None, :] + 1.0)
        speed = np.linalg.norm(spline(nodes, 1), axis=-1)
        return np.sum(half * gauss_weights[None, :] * speed, axis=1)

    @property
    def dim(self) -> int:
        return self.points.shape[1]

    def position(self, s: float | np.ndarray) -> np.ndarray:
        return self._spline(s)

    def velocity(self, s: float | np.ndarray) -> np.ndarray:
        return self._velocity(s)

    def acceleration(self, s: float | np.ndarray) -> np.ndarray:
        return self._acceleration(s)
