"""File schemas (pydantic) and loaders: the edge where files become plain values."""

from redopt.config.loader import (
    load_robot,
    load_robot_file,
    load_simulation,
    load_task,
    shipped_robots,
    task_kind,
)
from redopt.config.robot import RobotFile
from redopt.config.simulation import SimulationTaskFile
from redopt.config.task import TaskFile

__all__ = [
    "RobotFile",
    "SimulationTaskFile",
    "TaskFile",
    "load_robot",
    "load_robot_file",
    "load_simulation",
    "load_task",
    "shipped_robots",
    "task_kind",
]
