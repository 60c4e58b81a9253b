"""Cartesian paths x(s) as CasADi expressions, for the NLP along a path.

Lines and ellipses (circles) have closed forms, whose points are a
parameter vector (so that one compiled NLP piece serves every line or every
circle); an oriented path appends its orientation coordinates, linear in s.
Any other path (a spline) becomes a cubic B-spline interpolant through dense
samples of x(s), whose derivatives CasADi takes like any other expression's:
its samples are then part of the expression, and of its kind.
"""

from __future__ import annotations

import hashlib

import casadi as ca
import numpy as np

from redopt.paths import CartesianPath, Ellipse, Line
from redopt.paths.oriented import OrientedPath

#: Samples of x(s) on [0, 1] behind the interpolant of a path without a closed form.
INTERPOLANT_SAMPLES = 2001


def path_parameters(path: CartesianPath) -> tuple[np.ndarray, tuple]:
    """The path's parameter vector, and its kind (what the expression's code depends on)."""
    if isinstance(path, OrientedPath):
        values, kind = path_parameters(path.position_path)
        coordinates = np.asarray(path.end_coordinates, float)
        return np.concatenate([values, coordinates]), ("oriented", len(coordinates), kind)
    if isinstance(path, Line):
        return np.concatenate([path.start, path.end - path.start]), ("line", path.dim)
    if isinstance(path, Ellipse):
        axes = path._scaled_axes
        values = np.concatenate([path.centre, axes[0], axes[1], [path.start_angle, path.sweep]])
        return values, ("ellipse", path.dim)
    samples = np.asarray(path.position(np.linspace(0.0, 1.0, INTERPOLANT_SAMPLES)), float)
    return np.zeros(0), ("samples", hashlib.sha1(samples.tobytes()).hexdigest())


def path_expression(
    path: CartesianPath, s: ca.SX, parameters: ca.SX | None = None
) -> tuple[ca.SX, ca.SX, ca.SX]:
    """X(s), x'(s) and x''(s) [m, m, m] as expressions of the symbol ``s``.

    ``parameters`` is a symbol of :func:`path_parameters`' size (None: its values).
    """
    if parameters is None:
        parameters = ca.DM(path_parameters(path)[0])
    position = _position(path, s, parameters)
    velocity = ca.jacobian(position, s)
    return position, velocity, ca.jacobian(velocity, s)


def _position(path: CartesianPath, s: ca.SX, p) -> ca.SX:
    if isinstance(path, OrientedPath):
        inner = len(path_parameters(path.position_path)[0])
        return ca.vertcat(_position(path.position_path, s, p[:inner]), p[inner:] * s)
    if isinstance(path, Line):
        d = path.dim
        return p[:d] + s * p[d : 2 * d]
    if isinstance(path, Ellipse):
        d = path.dim
        phi = p[3 * d] + p[3 * d + 1] * s
        return p[:d] + ca.cos(phi) * p[d : 2 * d] + ca.sin(phi) * p[2 * d : 3 * d]
    grid = np.linspace(0.0, 1.0, INTERPOLANT_SAMPLES)
    samples = np.asarray(path.position(grid), float)
    interpolant = ca.interpolant(
        "path", "bspline", [grid.tolist()], samples.ravel(order="C").tolist()
    )
    return interpolant(s)
