"""Robot models: DH tables or URDF files turned into Pinocchio models.

The names load on first use (PEP 562), so that what needs only a robot's
description or its DH table (``redopt validate``) does not import Pinocchio.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from redopt.lazy import lazy_names

if TYPE_CHECKING:
    from redopt.model.build import build_robot
    from redopt.model.description import TASK_ROWS, RobotDescription
    from redopt.model.dh import DHRow, LinkInertia
    from redopt.model.dh_model import build_dh_model
    from redopt.model.limits import JointLimits
    from redopt.model.robot import Robot

#: Each public name and the module that defines it.
_HOMES = {
    "TASK_ROWS": "description",
    "DHRow": "dh",
    "JointLimits": "limits",
    "LinkInertia": "dh",
    "Robot": "robot",
    "RobotDescription": "description",
    "build_dh_model": "dh_model",
    "build_robot": "build",
}

__all__ = [
    "DHRow",
    "JointLimits",
    "LinkInertia",
    "Robot",
    "RobotDescription",
    "TASK_ROWS",
    "build_dh_model",
    "build_robot",
]


__getattr__ = lazy_names(__name__, _HOMES)
