"""Step 1: redundancy resolution along a Cartesian path (PGV, WPV, ACC)."""

#: The symbolic model lives with the model; re-exported here for step 1.
from redopt.model.symbolic import symbolic_robot  # noqa: E402
from redopt.redundancy.acc import ACC, ACCParams
from redopt.redundancy.pgv import PGV, PGVParams
from redopt.redundancy.scheme import (
    SCHEMES,
    JointRanges,
    PathLostError,
    RedundancyScheme,
    ResolutionError,
    SchemeParams,
    SingularJacobianError,
    path_grid,
)
from redopt.redundancy.wpv import WPV, WPVParams

__all__ = [
    "ACC",
    "PGV",
    "SCHEMES",
    "WPV",
    "ACCParams",
    "JointRanges",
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
