"""Ellipses and circles in a plane: x(s) = c + a cos(phi) u + b sin(phi) v."""

from __future__ import annotations

import numpy as np

from redopt.paths.path import CartesianPath, _as_column, _shaped


class Ellipse(CartesianPath):
    """Elliptic arc, phi(s) = start_angle + sweep * s.

    Args:
        centre: Centre c [m].
        semi_axes: Semi-axes (a, b) along ``axes[0]`` and ``axes[1]`` [m].
        axes: Two orthonormal in-plane axes u, v (rows), each of the task's dimension.
        start_angle: phi(0) [rad].
        sweep: phi(1) - phi(0) [rad]; 2 pi for a full turn, negative to go clockwise.
    """

    kind = "ellipse"

    def __init__(
        self,
        centre: np.ndarray,
        semi_axes: tuple[float, float],
        axes: np.ndarray,
        start_angle: float = 0.0,
        sweep: float = 2.0 * np.pi,
    ) -> None:
        self.centre = np.asarray(centre, dtype=float)
        self.semi_axes = np.asarray(semi_axes, dtype=float)
        self.axes = np.asarray(axes, dtype=float)
        if self.axes.shape != (2, self.centre.size):
            raise ValueError("axes must be two vectors of the centre's dimension")
        if not np.allclose(self.axes @ self.axes.T, np.eye(2), atol=1e-9):
            raise ValueError("the two in-plane axes must be orthonormal")
        if np.any(self.semi_axes <= 0):
            raise ValueError("semi-axes must be positive")
        if sweep == 0:
            raise ValueError("sweep must be non-zero")
        self.start_angle = float(start_angle)
        self.sweep = float(sweep)
        # Scaled axes, so that x(s) = c + cos(phi) A[0] + sin(phi) A[1].
        self._scaled_axes = self.semi_axes[:, None] * self.axes

    @property
    def dim(self) -> int:
        return self.centre.size

    def _angle(self, s: float | np.ndarray) -> tuple[np.ndarray, bool]:
        column, scalar = _as_column(s)
        return self.start_angle + self.sweep * column, scalar

    def position(self, s: float | np.ndarray) -> np.ndarray:
        phi, scalar = self._angle(s)
        planar = np.cos(phi) * self._scaled_axes[0] + np.sin(phi) * self._scaled_axes[1]
        return _shaped(self.centre + planar, scalar)

    def velocity(self, s: float | np.ndarray) -> np.ndarray:
        phi, scalar = self._angle(s)
        planar = -np.sin(phi) * self._scaled_axes[0] + np.cos(phi) * self._scaled_axes[1]
        return _shaped(self.sweep * planar, scalar)

    def acceleration(self, s: float | np.ndarray) -> np.ndarray:
        phi, scalar = self._angle(s)
        planar = np.cos(phi) * self._scaled_axes[0] + np.sin(phi) * self._scaled_axes[1]
        return _shaped(-(self.sweep**2) * planar, scalar)


class Circle(Ellipse):
    """Circular arc of ``radius`` [m]: an ellipse with equal semi-axes."""

    kind = "circle"
    aliases = ("arc",)

    def __init__(
        self,
        centre: np.ndarray,
        radius: float,
        axes: np.ndarray,
        start_angle: float = 0.0,
        sweep: float = 2.0 * np.pi,
    ) -> None:
        super().__init__(centre, (radius, radius), axes, start_angle, sweep)
        self.radius = float(radius)
