"""Cartesian paths x(s) as CasADi expressions, for the NLP along a path.

Lines and ellipses (circles) have closed forms; an oriented path appends its
orientation coordinates, linear in s. Any other path (a spline) becomes a
cubic B-spline interpolant through dense samples of x(s), whose derivatives
CasADi takes like any other expression's.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from redopt.paths import CartesianPath, Ellipse, Line
from redopt.paths.oriented import OrientedPath

#: Samples of x(s) on [0, 1] behind the interpolant of a path without a closed form.
INTERPOLANT_SAMPLES = 2001


def path_expression(path: CartesianPath, s: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """X(s), x'(s) and x''(s) [m, m, m] as expressions of the symbol ``s``."""
    position = _position(path, s)
    velocity = ca.jacobian(position, s)
    return position, velocity, ca.jacobian(velocity, s)


def _position(path: CartesianPath, s: ca.SX) -> ca.SX:
    if isinstance(path, OrientedPath):
        coordinates = ca.DM(path.end_coordinates) * s
        return ca.vertcat(_position(path.position_path, s), coordinates)
    if isinstance(path, Line):
        return ca.DM(path.start) + s * ca.DM(path.end - path.start)
    if isinstance(path, Ellipse):
        phi = path.start_angle + path.sweep * s
        axes = path._scaled_axes
        return ca.DM(path.centre) + ca.cos(phi) * ca.DM(axes[0]) + ca.sin(phi) * ca.DM(axes[1])
    grid = np.linspace(0.0, 1.0, INTERPOLANT_SAMPLES)
    samples = np.asarray(path.position(grid), float)
    interpolant = ca.interpolant(
        "path", "bspline", [grid.tolist()], samples.ravel(order="C").tolist()
    )
    return interpolant(s)
