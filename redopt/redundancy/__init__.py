"""Step 1: redundancy resolution along a Cartesian path (PGV, WPV, ACC).

Names load on first use (PEP 562): the parameter classes come without CasADi,
so that a task file is validated without importing the schemes.
"""

from __future__ import annotations

import importlib
from typing import Any

#: Where each exported name lives.
_HOMES = {
    "ACC": "acc",
    "PGV": "pgv",
    "WPV": "wpv",
    "SCHEMES": "scheme",
    "PathLostError": "scheme",
    "RedundancyScheme": "scheme",
    "ResolutionError": "scheme",
    "SingularJacobianError": "scheme",
    "path_grid": "scheme",
    "ACCParams": "params",
    "JointRanges": "params",
    "PGVParams": "params",
    "SchemeParams": "params",
    "WPVParams": "params",
}

__all__ = [*_HOMES, "symbolic_robot"]


def __getattr__(name: str) -> Any:
    if name == "symbolic_robot":  # the symbolic model lives with the model
        return importlib.import_module("redopt.model.symbolic").symbolic_robot
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_HOMES[name]}"), name)
