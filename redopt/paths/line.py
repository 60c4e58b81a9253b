"""Straight line x(s) = x_start + s (x_end - x_start), eq. (2.33)."""

from __future__ import annotations

import numpy as np

from redopt.paths.path import CartesianPath, _as_column, _shaped


class Line(CartesianPath):
    """Straight segment from ``start`` to ``end`` [m], uniform in s."""

    kind = "line"

    def __init__(self, start: np.ndarray, end: np.ndarray) -> None:
        self.start = np.asarray(start, dtype=float)
        self.end = np.asarray(end, dtype=float)
        if self.start.shape != self.end.shape or self.start.ndim != 1:
            raise ValueError("start and end must be vectors of the same length")
        if np.allclose(self.start, self.end, rtol=0.0, atol=1e-12):
            raise ValueError("a line needs distinct start and end points")

    @property
    def dim(self) -> int:
        return self.start.size

    def position(self, s: float | np.ndarray) -> np.ndarray:
        column, scalar = _as_column(s)
        return _shaped(self.start + column * (self.end - self.start), scalar)

    def velocity(self, s: float | np.ndarray) -> np.ndarray:
        column, scalar = _as_column(s)
        return _shaped(np.broadcast_to(self.end - self.start, (len(column), self.dim)), scalar)

    def acceleration(self, s: float | np.ndarray) -> np.ndarray:
        column, scalar = _as_column(s)
        return _shaped(np.zeros((len(column), self.dim)), scalar)
