"""The API's task files: read, load, validate and describe them, and what they hold."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

from redopt.catalog import CONTROLLERS, PLANNERS
from redopt.config.source import Overrides, TaskSource
from redopt.errors import InputError


def read_task(
    path: Path | str, overrides: Overrides = None, method: str | None = None
) -> TaskSource:
    """A task file as a source: its data, ``extends`` resolved, ``overrides`` applied.

    Args:
        path: Task file (YAML).
        overrides: ``{"planner.acc.gamma": 0.8}`` or ``["planner.acc.gamma=0.8"]``.
        method: The scheme (``planner.method`` or ``simulation.method``).
    """
    return TaskSource.from_file(path, overrides).with_method(method)


def load_task(path: Path | str, overrides: Overrides = None, method: str | None = None) -> Any:
    """The plain problem of a task file: a path, point-to-point or simulation problem.

    Raises:
        InputError: Anything in the task, its robot or the overrides is not acceptable.
    """
    return read_task(path, overrides, method).build()


def expect(source: TaskSource, command: str) -> TaskSource:
    """``source`` if ``command`` (plan or simulate) runs it, else an InputError naming fields."""
    if source.command != command:
        from redopt.config import SimulationTaskFile, TaskFile

        source.validated(SimulationTaskFile if command == "simulate" else TaskFile)
        raise InputError(f"{source.path}: not a task for `redopt {command}`.")
    return source


def unused_overrides(source: TaskSource) -> list[str]:
    """Notes on overridden scheme parameters that the chosen method does not use."""
    method = (source.data.get(source.section) or {}).get("method")
    sections = PLANNERS.names() if source.section == "planner" else CONTROLLERS.names()
    unused = [
        key
        for key in sorted(source.overridden)
        if key.startswith(f"{source.section}.")
        and key.split(".")[1] in sections
        and key.split(".")[1] != method
    ]
    if not unused:
        return []
    return [f"{', '.join(unused)} set on the command line but not used by {method}."]


def parse_grid(text: str):
    """One ``KEY=SPEC`` grid option: the dotted key and its values."""
    from redopt.tuning.spec import parse_grid_option

    return parse_grid_option(text)


def tune_block(source: TaskSource):
    """The stages, method and objective of a task's ``tune:`` block."""
    from redopt.tuning import stages_of

    return stages_of(source)


def read_expected(path: Path | str) -> dict[str, Any]:
    """An expectations file of ``redopt batch --expect``."""
    from redopt.runs.batch import read_expected as read

    return read(Path(path))


#: The largest joint value ``inspect --q`` takes [rad]: beyond any joint's range.
MAX_ANGLE_RAD = 1e4


def inspect(robot: Path | str, q: Iterable[float] | None = None):
    """A :class:`~redopt.model.inspect.RobotReport`: joints, limits, frames and f(q).

    Args:
        robot: A robot file, or the name of a shipped robot.
        q: The configuration [rad], one value per active joint (default: the
            middle of each joint's range).
    """
    from redopt.config.robots import load_robot, resolve_robot_reference
    from redopt.model.inspect import inspect_robot

    path = resolve_robot_reference(str(robot), Path.cwd() / "robot")
    model = load_robot(path)
    values = None if q is None else [float(v) for v in q]
    if values is not None and len(values) != model.n:
        raise InputError(
            f"--q has {len(values)} values but robot {model.name!r} has {model.n} active "
            "joints: give one angle [rad] per active joint."
        )
    for i, value in enumerate(values or []):
        if not abs(value) <= MAX_ANGLE_RAD:  # also nan
            raise InputError(
                f"--q: value {i + 1} is {value!r}; expected a finite angle [rad] (at most "
                f"{MAX_ANGLE_RAD:g} in magnitude) for each active joint."
            )
    return inspect_robot(model, values)


def describe_file(path: Path | str) -> str:
    """What a valid task or robot file holds, in one line (an InputError if it is not valid)."""
    from redopt.config.files import read_yaml
    from redopt.config.robots import load_robot

    path = Path(path)
    if "kinematics" in read_yaml(path):
        robot = load_robot(path)
        return f"valid robot file: {robot.name}, {robot.n} active joints, task {robot.task} " + (
            f"(m = {robot.m})."
        )
    source = read_task(path)
    problem = source.build()
    robot = problem.robot
    what = "simulation task file" if source.command == "simulate" else "task file"
    text = f"valid {what}: {problem.name} on {robot.name} (n = {robot.n}, m = {robot.m}), "
    text += f"method {problem.method}"
    if source.command == "simulate":
        text += f", t_f = {problem.law.duration:.4f} s"
    return text + "."


def schema_text(kind: str) -> str:
    """The JSON Schema of a kind of file (task, robot, simulation), as JSON text."""
    import json

    from redopt.config.schema import KINDS, json_schema

    if kind not in KINDS:
        raise InputError(f"schema {kind!r}: expected one of {', '.join(KINDS)}.")
    return json.dumps(json_schema(kind), indent=2) + "\n"
