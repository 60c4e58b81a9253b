"""Cartesian paths x(s), s in [0, 1]: line, circle (arc), ellipse, spline."""

from redopt.paths.ellipse import Circle, Ellipse
from redopt.paths.line import Line
from redopt.paths.path import PATHS, CartesianPath
from redopt.paths.spline import SplinePath

__all__ = ["PATHS", "CartesianPath", "Circle", "Ellipse", "Line", "SplinePath"]
