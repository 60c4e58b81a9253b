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

#: The API's names, from :mod:`redopt.api` (TaskSource from :mod:`redopt.config.source`).
API = (
    "read_task",
    "load_task",
    "load_robot",
    "robot_from_urdf",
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
)


def __getattr__(name: str):
    if name in API:
        from redopt import api
        from redopt.config.source import TaskSource

        return TaskSource if name == "TaskSource" else getattr(api, name)
    raise AttributeError(f"module 'redopt' has no attribute {name!r}")


__all__ = ["__version__", *API]


def __dir__() -> list[str]:
    return sorted({*globals(), *API})
