"""redopt: optimal redundancy control of robot manipulators.

Two-step minimum-time planning along Cartesian paths (differential inverse
kinematics, then time-optimal path parameterization), global point-to-point
minimum time, and torque-control simulation, after F. Al Khudir, *Optimal
Redundancy Control for Robot Manipulators* (PhD thesis).

The Python API (:mod:`redopt.api`) is available at the top level, imported
on first use so that ``import redopt`` stays fast::

    import redopt
    result = redopt.plan(redopt.load_task("tasks/thesis/ch2_3r_line.yaml"))
"""

from redopt.version import __version__

#: The API's names: functions of :mod:`redopt.api`; the task models and the source
#: from :mod:`redopt.config` (see _ELSEWHERE).
API = (
    "read_task",
    "load_task",
    "load_robot",
    "robot_from_urdf",
    "robot_from_model",
    "plan",
    "simulate",
    "simulate_all",
    "compare",
    "tune",
    "batch",
    "inspect",
    "summarize",
    "write",
    "export_plan",  # not "export": that name is the module redopt.export
    "export_text",
    "schema_text",
    "TaskSource",
    "Task",
    "SimulationTask",
)

#: API names defined outside :mod:`redopt.api`: (module, name there).
_ELSEWHERE = {
    "TaskSource": ("redopt.config.source", "TaskSource"),
    "Task": ("redopt.config.task", "TaskFile"),  # the task file's pydantic model
    "SimulationTask": ("redopt.config.simulation", "SimulationTaskFile"),
}


def __getattr__(name: str):
    if name in API:
        import importlib

        module, attribute = _ELSEWHERE.get(name, ("redopt.api", name))
        return getattr(importlib.import_module(module), attribute)
    raise AttributeError(f"module 'redopt' has no attribute {name!r}")


__all__ = ["__version__", *API]


def __dir__() -> list[str]:
    return sorted({*globals(), *API})
