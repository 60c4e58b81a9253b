"""File schemas (pydantic) and loaders: the edge where files become plain values."""

from redopt.config.loader import load_robot, load_robot_file, load_task, shipped_robots
from redopt.config.robot import RobotFile
from redopt.config.task import TaskFile

__all__ = ["RobotFile", "TaskFile", "load_robot", "load_robot_file", "load_task", "shipped_robots"]
