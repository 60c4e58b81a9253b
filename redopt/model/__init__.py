"""Robot models: DH tables or URDF files turned into Pinocchio models."""

from redopt.model.build import RobotDescription, build_robot
from redopt.model.dh import DHRow, LinkInertia, build_dh_model
from redopt.model.robot import TASK_ROWS, JointLimits, Robot

__all__ = [
    "TASK_ROWS",
    "DHRow",
    "JointLimits",
    "LinkInertia",
    "Robot",
    "RobotDescription",
    "build_dh_model",
    "build_robot",
]
