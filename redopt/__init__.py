"""redopt: optimal redundancy control of robot manipulators.

Two-step minimum-time planning along Cartesian paths (differential inverse
kinematics, then time-optimal path parameterization), after
F. Al Khudir, *Optimal Redundancy Control for Robot Manipulators* (PhD thesis).
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("redopt")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
