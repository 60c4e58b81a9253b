"""A position path with an orientation along it (tasks of m = 5 or 6)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from redopt.model.orientation import OrientationTask
from redopt.paths.path import CartesianPath, _as_column, _shaped


class OrientedPath(CartesianPath):
    """x(s) = (p(s), s * x_end): a position path and a uniform change of orientation.

    The orientation coordinates (:mod:`redopt.model.orientation`) are centred
    on the start orientation, and a slerp (or a great circle of the tool
    axis) at constant rate is linear in them, so x' = (p', x_end), x'' =
    (p'', 0). :meth:`orientation` gives the desired rotation (or tool axis)
    itself, computed from the endpoints, for the independent check.

    Args:
        position: The position path p(s) (3-D).
        task: The orientation task (its reference is the start orientation).
        end: The end orientation: a rotation matrix (``pose``) or a unit
            tool axis (``axis``), less than pi from the start.
    """

    def __init__(self, position: CartesianPath, task: OrientationTask, end: np.ndarray) -> None:
        if position.dim != 3:
            raise ValueError("an orientation needs a spatial (3-D) position path")
        self.position_path = position
        self.task = task
        end = np.asarray(end, float)
        if task.kind == "pose":
            self.start = task.reference
            self.end_coordinates = task.coordinates(end)
        else:
            self.start = task.reference[:, 2]
            self.end_coordinates = task.coordinates(_rotation_taking_z_to(end, task.tool_axis))
        self.end = end
        self.angle = float(np.linalg.norm(self.end_coordinates))

    @property
    def dim(self) -> int:
        return 3 + self.task.dim

    @property
    def position_rows(self) -> int:
        return 3

    def position(self, s: float | np.ndarray) -> np.ndarray:
        column, scalar = _as_column(s)
        p = np.atleast_2d(self.position_path.position(column[:, 0]))
        return _shaped(np.hstack([p, column * self.end_coordinates]), scalar)

    def velocity(self, s: float | np.ndarray) -> np.ndarray:
        column, scalar = _as_column(s)
        p = np.atleast_2d(self.position_path.velocity(column[:, 0]))
        rate = np.broadcast_to(self.end_coordinates, (len(column), self.task.dim))
        return _shaped(np.hstack([p, rate]), scalar)

    def acceleration(self, s: float | np.ndarray) -> np.ndarray:
        column, scalar = _as_column(s)
        p = np.atleast_2d(self.position_path.acceleration(column[:, 0]))
        return _shaped(np.hstack([p, np.zeros((len(column), self.task.dim))]), scalar)

    def length(self, samples: int = 2001) -> float:
        """Arc length of the position path [m]."""
        return self.position_path.length(samples)

    def orientation(self, s: np.ndarray) -> np.ndarray:
        """The desired rotations (N, 3, 3) for ``pose``, or tool axes (N, 3) for ``axis``.

        A slerp from the start to the end rotation, or the great circle from
        the start to the end axis, at constant rate in s.
        """
        s = np.atleast_1d(np.asarray(s, float))
        if self.task.kind == "pose":
            step = pin.log3(self.start.T @ self.end)
            return np.array([self.start @ pin.exp3(si * step) for si in s])
        cosine = float(np.clip(self.start @ self.end, -1.0, 1.0))
        if self.angle < 1e-12:
            return np.broadcast_to(self.start, (len(s), 3)).copy()
        normal = self.end - cosine * self.start
        normal /= np.linalg.norm(normal)
        angles = s[:, None] * self.angle
        return np.cos(angles) * self.start + np.sin(angles) * normal


def _rotation_taking_z_to(axis: np.ndarray, tool_axis: np.ndarray) -> np.ndarray:
    """A rotation R with R tool_axis = axis (any one: the chart ignores the roll)."""
    axis = axis / np.linalg.norm(axis)
    tool_axis = tool_axis / np.linalg.norm(tool_axis)
    cross = np.cross(tool_axis, axis)
    sine, cosine = np.linalg.norm(cross), float(tool_axis @ axis)
    if sine < 1e-12:
        if cosine > 0:
            return np.eye(3)
        raise ValueError("the end tool axis is opposite the start one (pi away)")
    return pin.exp3(cross / sine * np.arctan2(sine, cosine))
