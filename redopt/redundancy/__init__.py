"""Step 1: redundancy resolution along a Cartesian path (PGV, WPV, ACC)."""

from redopt.redundancy.acc import ACC, ACCParams
from redopt.redundancy.pgv import PGV, PGVParams
from redopt.redundancy.scheme import (
    SCHEMES,
    PathLostError,
    RedundancyScheme,
    ResolutionError,
    SchemeParams,
    SingularJacobianError,
    path_grid,
    symbolic_robot,
)
from redopt.redundancy.wpv import WPV, WPVParams

__all__ = [
    "ACC",
    "PGV",
    "SCHEMES",
    "WPV",
    "ACCParams",
    "PGVParams",
    "PathLostError",
    "RedundancyScheme",
    "ResolutionError",
    "SchemeParams",
    "SingularJacobianError",
    "WPVParams",
    "path_grid",
    "symbolic_robot",
]
