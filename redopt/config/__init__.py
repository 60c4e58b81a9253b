"""The edge where files become plain values: schemas (pydantic), task sources, builders.

- :mod:`redopt.config.files`: YAML, ``extends``, ``--set`` overrides, the kind of a file;
- :mod:`redopt.config.source`: :class:`TaskSource`, a task's data and what changed it;
- :mod:`redopt.config.robots`: robot files (a path or a shipped name) and their models;
- :mod:`redopt.config.problems`: one builder per problem kind;
- the schemas: ``task.py``, ``paths.py``, ``simulation.py``, ``robot.py``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from redopt.lazy import lazy_names

if TYPE_CHECKING:
    from redopt.config.files import task_kind
    from redopt.config.loading import load_simulation, load_task
    from redopt.config.robot import RobotFile
    from redopt.config.robots import load_robot, load_robot_file, shipped_robots
    from redopt.config.simulation import SimulationTaskFile
    from redopt.config.source import TaskSource
    from redopt.config.task import TaskFile

#: Each public name and the module that defines it. They load on first use
#: (PEP 562), so that reading one schema does not import every other one.
_HOMES = {
    "RobotFile": "robot",
    "SimulationTaskFile": "simulation",
    "TaskFile": "task",
    "TaskSource": "source",
    "load_robot": "robots",
    "load_robot_file": "robots",
    "load_simulation": "loading",
    "load_task": "loading",
    "shipped_robots": "robots",
    "task_kind": "files",
}

__all__ = [
    "RobotFile",
    "SimulationTaskFile",
    "TaskFile",
    "TaskSource",
    "load_robot",
    "load_robot_file",
    "load_simulation",
    "load_task",
    "shipped_robots",
    "task_kind",
]


__getattr__ = lazy_names(__name__, _HOMES)
