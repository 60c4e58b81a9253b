"""The API's task files: read, load, validate and describe them, and what they hold."""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from redopt.catalog import CONTROLLERS, PATH_TASK, PLANNERS
from redopt.config.source import Overrides, TaskSource
from redopt.errors import InputError

if TYPE_CHECKING:
    from redopt.collocation.plan import PointToPointProblem
    from redopt.model import Robot
    from redopt.model.inspect import RobotReport
    from redopt.problem import PlanningProblem
    from redopt.simulation.run import SimulationProblem

    #: The plain problems :func:`load_task` gives, by the task's kind.
    Problem = PlanningProblem | PointToPointProblem | SimulationProblem


#: What a task may be given as: a task file, its fields as data (or their
#: validated model, ``redopt.Task``), or a source.
TaskLike = Path | str | Mapping[str, Any] | TaskSource | Any


def is_task_model(value: Any) -> bool:
    """Whether ``value`` is a ``redopt.Task`` or ``SimulationTask`` (a validated pydantic model)."""
    return callable(getattr(value, "model_dump", None))


def read_task(
    task: TaskLike,
    overrides: Overrides = None,
    method: str | None = None,
    folder: Path | str | None = None,
) -> TaskSource:
    """A task as a source: its data, ``extends`` resolved, ``overrides`` applied.

    Args:
        task: A task file (YAML); or its fields as data (a dict, as the file
            would load; arrays may be numpy arrays, ``robot`` a robot of
            :func:`load_robot`); or a ``redopt.Task`` (the task file's pydantic
            model, built from keyword arguments or a dict); or a TaskSource.
        overrides: ``{"planner.acc.gamma": 0.8}`` or ``["planner.acc.gamma=0.8"]``.
        method: The scheme (``planner.method`` or ``simulation.method``).
        folder: For a task given as data: what its relative references are
            relative to (default: the current folder).
    """
    if isinstance(task, TaskSource):
        return task.with_overrides(overrides).with_method(method)
    if is_task_model(task):
        task = task.model_dump(exclude_unset=True)
    if isinstance(task, Mapping):
        return TaskSource.from_data(task, folder, overrides).with_method(method)
    return TaskSource.from_file(task, overrides).with_method(method)


def load_task(
    task: TaskLike,
    overrides: Overrides = None,
    method: str | None = None,
    folder: Path | str | None = None,
) -> Problem:
    """The plain problem of a task: a path, point-to-point or simulation problem.

    ``task`` is what :func:`read_task` takes: a file, its fields as data, or a source.

    Raises:
        InputError: Anything in the task, its robot or the overrides is not acceptable.
    """
    return read_task(task, overrides, method, folder).build()


def load_robot(robot: Path | str | Mapping[str, Any]) -> Robot:
    """A robot model (:class:`redopt.model.Robot`) from a robot file, a shipped name or data.

    Data is a mapping of a robot file's fields (docs/files.md, robot files);
    it is kept as a file of the robot store (:func:`redopt.config.robots.robot_store`),
    which results name as their robot file.
    """
    from redopt.config.robots import load_robot as load
    from redopt.config.robots import resolve_robot_reference, store_robot_data
    from redopt.config.source import plain_values

    if isinstance(robot, Mapping):
        stored = store_robot_data(plain_values(robot))
        try:
            return load(stored)
        except InputError as exc:  # name what the user gave, not the store's file
            raise InputError(str(exc).replace(str(stored), "robot (data)")) from None
    return load(resolve_robot_reference(str(robot), Path.cwd() / "robot"))


def robot_from_urdf(
    urdf: Path | str,
    end_effector: str,
    *,
    name: str | None = None,
    task: str = "position",
    frozen: Mapping[int | str, float] | None = None,
    gravity: Iterable[float] = (0.0, 0.0, -9.81),
    **fields: Any,
) -> Robot:
    """A robot from a URDF file or a URDF's text, as a robot file of these fields would give.

    Args:
        urdf: A URDF file, or the text of one (anything that contains ``<robot``),
            or a Pinocchio model saved as text (suffix ``.pinocchio``).
        end_effector: The task frame (a link or frame of the URDF).
        name: The robot's name (default: the URDF's).
        task: ``position``, ``position_xy``, ``axis`` or ``pose``, ...
        frozen: Joints held still, by number or URDF name, and where [rad].
        gravity: Gravity in the base frame [m/s^2].
        **fields: Any other robot-file field (``joints``, ``base`` of the URDF, ...).
    """
    from redopt.config.robots import stored_file

    text = str(urdf)
    if "<robot" in text:
        path = stored_file(text, ".urdf")
    else:
        path = Path(text).resolve()
        if not path.is_file():
            raise InputError(f"urdf: {text!r} is neither a URDF file nor a URDF's text.")
    if name is None:
        found = re.search(r"<robot[^>]*\bname\s*=\s*[\"']([^\"']+)", path.read_text())
        name = found.group(1) if found else path.stem
    kinematics = {"file": str(path), "end_effector": end_effector}
    if "base" in fields:
        kinematics["base"] = fields.pop("base")
    data: dict[str, Any] = {
        "name": name,
        "kinematics": {"urdf": kinematics},
        "gravity": list(gravity),
        "task": task,
        **fields,
    }
    if frozen:
        data["frozen"] = dict(frozen)
    return load_robot(data)


def robot_from_model(
    model: Any,
    end_effector: str,
    *,
    name: str | None = None,
    task: str = "position",
    frozen: Mapping[int | str, float] | None = None,
    gravity: Iterable[float] | None = None,
    **fields: Any,
) -> Robot:
    """A robot from a ``pinocchio.Model`` (its joints, inertias, limits and frames).

    The model is kept, saved as text (``Model.saveToString``), in the robot
    store, and read as a URDF robot is: ``frozen``, ``task``, ``base`` and the
    robot file's other fields work the same.

    Args:
        model: The Pinocchio model (serial chains or trees of one-coordinate joints).
        end_effector: The task frame, one of the model's frames.
        name: The robot's name (default: the model's).
        task: ``position``, ``position_xy``, ``axis`` or ``pose``, ...
        frozen: Joints held still, by number or name, and where [rad].
        gravity: Gravity in the base frame [m/s^2] (default: the model's).
        **fields: Any other robot-file field (``joints``, ``base``, ...).
    """
    from redopt.config.robots import stored_file

    if not callable(getattr(model, "saveToString", None)):
        raise InputError(f"model: expected a pinocchio.Model, not {type(model).__name__}.")
    path = stored_file(model.saveToString(), ".pinocchio")
    if gravity is None:
        gravity = [float(v) for v in model.gravity.linear]
    return robot_from_urdf(
        path, end_effector, name=name or model.name or "robot", task=task, frozen=frozen,
        gravity=gravity, **fields,
    )  # fmt: skip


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


def parse_grid(text: str) -> tuple[str, list[Any]]:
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


def inspect(robot: Path | str, q: Iterable[float] | None = None) -> RobotReport:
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
    """What a valid task or robot file holds, in one line (an InputError if it is not valid).

    The schema and the fields are checked first; a model is built only for the
    checks that need one. A DH robot's path task is checked against its DH
    table's kinematics (:mod:`redopt.model.dh_chain`), without Pinocchio.
    """
    from redopt.config.checks import check_path_task_without_model
    from redopt.config.files import read_yaml
    from redopt.config.robots import load_dh_chain, load_robot, load_robot_file

    path = Path(path)
    if "kinematics" in read_yaml(path):
        spec = load_robot_file(path)
        robot = load_dh_chain(path, spec) or load_robot(path, spec)
        return f"valid robot file: {robot.name}, {robot.n} active joints, task {robot.task} " + (
            f"(m = {robot.m})."
        )
    source = read_task(path)
    checked = check_path_task_without_model(source) if source.kind == PATH_TASK else None
    if checked is not None:
        task, robot = checked
        name, method = task.name, task.planner.method
    else:
        problem = source.build()
        name, robot, method = problem.name, problem.robot, problem.method
    what = "simulation task file" if source.command == "simulate" else "task file"
    text = f"valid {what}: {name} on {robot.name} (n = {robot.n}, m = {robot.m}), "
    text += f"method {method}"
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
