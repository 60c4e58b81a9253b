"""Load robot and task files, apply ``--set`` overrides, build plain problems.

Every way a file can be wrong ends here as an :class:`InputError` whose
message names the file, the field, the value and what is expected.
"""

from __future__ import annotations

import copy
import csv
import importlib.metadata
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import BaseModel, ValidationError

from redopt.collocation import CollocationSettings, Goal
from redopt.config.robot import RobotFile
from redopt.config.simulation import SimulationTaskFile
from redopt.config.task import METHOD_FIELDS, AutoQ0Spec, SplineSpec, TaskFile
from redopt.control import ControlParams, MBPParams, MTNDParams
from redopt.errors import InputError
from redopt.model import Robot, build_robot
from redopt.paths import PATHS, CartesianPath, SplinePath
from redopt.planner import PlanningProblem
from redopt.redundancy import SCHEMES, SchemeParams
from redopt.redundancy.initial import InitialSearchSettings
from redopt.simulation import SimulationProblem, SimulationSettings
from redopt.timing import ToppSettings
from redopt.timing.law import ArcLengthPath, TimingLawError, TrapezoidalSpeed


def shipped_robots() -> dict[str, Path]:
    """Robot files that ship with redopt, by name.

    An installed redopt carries the repository's ``robots/`` folder as the
    package ``redopt.shipped_robots``; run from a source tree, it is read in place.
    """
    try:
        folder = Path(str(resources.files("redopt.shipped_robots")))
    except ModuleNotFoundError:
        folder = Path(__file__).resolve().parents[2] / "robots"
    return {path.stem: path for path in sorted(folder.glob("*.yaml"))}


def read_yaml(path: Path | str) -> dict[str, Any]:
    """A YAML mapping from ``path``, or an InputError naming the problem and the line."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise InputError(f"{path}: no such file.") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror}).") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        where = ""
        mark = getattr(exc, "problem_mark", None)
        if mark is not None:
            where = f" at line {mark.line + 1}, column {mark.column + 1}"
        problem = getattr(exc, "problem", None) or str(exc)
        raise InputError(f"{path}: malformed YAML{where}: {problem}.") from None
    if not isinstance(data, dict):
        raise InputError(
            f"{path}: expected a YAML mapping of fields at the top level, "
            f"got {type(data).__name__}."
        )
    return data


_UNION_TAGS = {"q0 angles", "q0 search", "line", "circle", "arc", "ellipse", "spline"}


def _describe(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def validation_message(path: Path, exc: ValidationError, overridden: set[str] | None = None) -> str:
    """One paragraph listing each invalid field of ``path`` with its value."""
    parts = []
    for error in exc.errors(include_url=False):
        # Tags of tagged unions (q0, the path type) are not fields.
        parts_of_loc = [str(item) for item in error["loc"] if item not in _UNION_TAGS]
        location = ".".join(parts_of_loc) or "(top level)"
        message = error["msg"].removeprefix("Value error, ")
        if error["type"] == "extra_forbidden":
            message = "unknown field (check its spelling and the schema in docs/)"
        if error["type"] == "missing":
            parts.append(f"field '{location}' is missing: it is required")
            continue
        source = ""
        if overridden and any(
            location == key or location.startswith(key + ".") for key in overridden
        ):
            source = " (set on the command line)"
        parts.append(f"field '{location}' = {_describe(error['input'])}{source}: {message}")
    return f"{path}: " + "; ".join(parts) + "."


def validate(model: type[BaseModel], data: dict[str, Any], path: Path, overridden=None):
    """``model`` validated from ``data``, or an InputError naming the fields."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise InputError(validation_message(path, exc, overridden)) from None


def parse_override(text: str) -> tuple[str, Any]:
    """``key.sub=value`` into its dotted key and YAML-parsed value."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise InputError(f"--set {text!r}: expected KEY=VALUE, e.g. --set planner.delta=0.005.")
    try:
        value = yaml.safe_load(raw) if raw.strip() else None
    except yaml.YAMLError:
        raise InputError(f"--set {text!r}: the value {raw!r} is not valid YAML.") from None
    return key, value


def apply_overrides(data: dict[str, Any], overrides: list[str]) -> tuple[dict[str, Any], set[str]]:
    """A copy of ``data`` with each ``key.sub=value`` set, and the keys set."""
    result = copy.deepcopy(data)
    keys = set()
    for text in overrides:
        key, value = parse_override(text)
        node = result
        parts = key.split(".")
        for part in parts[:-1]:
            child = node.get(part)
            if child is None:
                child = node[part] = {}
            if not isinstance(child, dict):
                raise InputError(f"--set {text!r}: '{part}' is not a section with fields.")
            node = child
        node[parts[-1]] = value
        keys.add(key)
    return result, keys


def resolve_robot_reference(reference: str, task_path: Path) -> Path:
    """The robot file a task names: a path relative to the task, or a shipped name."""
    candidate = (task_path.parent / reference).resolve()
    if candidate.is_file():
        return candidate
    shipped = shipped_robots()
    if reference in shipped:
        return shipped[reference]
    raise InputError(
        f"{task_path}: field 'robot' = {reference!r}: no such robot file (looked for "
        f"{candidate}) and no shipped robot of that name; shipped robots are "
        f"{', '.join(sorted(shipped))}."
    )


def load_robot_file(path: Path | str) -> RobotFile:
    """Validated robot file."""
    path = Path(path)
    return validate(RobotFile, read_yaml(path), path)


def example_robot_data_folder() -> Path | None:
    """The robots folder of the example-robot-data package, if it is installed."""
    try:
        files = importlib.metadata.files("example-robot-data") or []
    except importlib.metadata.PackageNotFoundError:
        return None
    marker = "share/example-robot-data/robots/"
    for file in files:
        location = str(file.locate())
        if marker in location:
            return Path(location[: location.index(marker) + len(marker)])
    return None


def resolve_urdf(spec: RobotFile, path: Path) -> Path | None:
    """The URDF file of a URDF robot, or an InputError naming the field."""
    urdf = spec.kinematics.urdf
    if urdf is None:
        return None
    if urdf.file is not None:
        candidate = (path.parent / urdf.file).resolve()
        if not candidate.is_file():
            raise InputError(
                f"{path}: field 'kinematics.urdf.file' = {urdf.file!r}: no such file (looked "
                f"for {candidate})."
            )
        return candidate
    folder = example_robot_data_folder()
    if folder is None:
        raise InputError(
            f"{path}: field 'kinematics.urdf.example_robot_data' = {urdf.example_robot_data!r}: "
            "the example-robot-data package is not installed (pip install example-robot-data, "
            "or pip install 'redopt[robots]')."
        )
    candidate = folder / urdf.example_robot_data
    if not candidate.is_file():
        raise InputError(
            f"{path}: field 'kinematics.urdf.example_robot_data' = {urdf.example_robot_data!r}: "
            f"no such file in example-robot-data (looked for {candidate})."
        )
    return candidate


def load_robot(path: Path | str) -> Robot:
    """Robot built from a robot file."""
    path = Path(path)
    spec = load_robot_file(path)
    description = spec.to_description(resolve_urdf(spec, path))
    try:
        robot = build_robot(description)
    except ValueError as exc:
        raise InputError(f"{path}: the model cannot be built: {exc}.") from None
    robot.source = str(path.resolve())
    return robot


def build_path(spec, task_path: Path) -> CartesianPath:
    """Plain path object from a validated path spec."""
    if not isinstance(spec, SplineSpec):
        return PATHS[spec.type](**spec.arguments())
    if spec.points is not None:
        points = np.array(spec.points, float)
    else:
        points = _read_points_csv(task_path.parent / spec.csv, task_path)
    try:
        return SplinePath(points)
    except ValueError as exc:
        raise InputError(f"{task_path}: field 'path': {exc}.") from None


def _read_points_csv(path: Path, task_path: Path) -> np.ndarray:
    if not path.is_file():
        raise InputError(f"{task_path}: field 'path.csv': no such file {path}.")
    rows = []
    first = True
    with path.open(newline="") as handle:
        for number, row in enumerate(csv.reader(handle), start=1):
            if not row or row[0].lstrip().startswith("#"):
                continue
            try:
                rows.append([float(cell) for cell in row])
            except ValueError:
                if not first:  # only the first row may be a header
                    raise InputError(
                        f"{path}: line {number} is not a row of numbers: {row!r}."
                    ) from None
            first = False
    if len(rows) < 2 or len({len(r) for r in rows}) != 1:
        raise InputError(f"{path}: expected at least two rows of equal length (x, y[, z]).")
    return np.array(rows)


def _diagonal(task_path: Path, field: str, value, size: int) -> np.ndarray:
    """A diagonal gain: a number for all entries, or one value per entry."""
    vector = np.full(size, float(value)) if np.isscalar(value) else np.array(value, float)
    if vector.shape != (size,):
        raise InputError(
            f"{task_path}: field '{field}' = {value!r}: expected a number or {size} numbers."
        )
    return vector


def scheme_params(
    planner, method: str, n: int, m: int, task_path: Path, overridden: set[str] = frozenset()
):
    """Parameters of ``method`` from the planner section, sized to the robot."""

    def value(name: str) -> Any:
        return planner.value(method, name, f"planner.{name}" in overridden)

    def diagonal(name: str, size: int) -> np.ndarray:
        return _diagonal(task_path, f"planner.{name}", value(name), size)

    params_class = SCHEMES[method].Params
    values: dict[str, Any] = {}
    for name in METHOD_FIELDS[method]:
        if name == "D":
            values["damping"] = diagonal("D", n)
        elif name in ("kp", "kd"):
            values[name] = diagonal(name, m)
        else:
            values[name] = value(name)
    return params_class(**values)


def _topp_settings(task: TaskFile) -> ToppSettings:
    limits = task.limits
    return ToppSettings(
        gridpoints=task.topp.gridpoints,
        torque=limits.torque,
        velocity=limits.velocity,
        position=limits.position,
        torque_scale=limits.torque_scale,
        velocity_scale=limits.velocity_scale,
        sd_start=task.topp.sd_start,
        sd_end=task.topp.sd_end,
    )


def _point_to_point_problem(task: TaskFile, robot: Robot, path: Path) -> PlanningProblem:
    """The plain problem of a collocation task (a goal instead of a path)."""
    q0 = np.array(task.q0, float)
    if q0.shape != (robot.n,):
        raise InputError(
            f"{path}: field 'q0' has {q0.size} values but robot {robot.name!r} has "
            f"{robot.n} active joints: give one angle [rad] per active joint."
        )
    spec = task.goal
    if spec.position is not None and len(spec.position) != robot.m:
        raise InputError(
            f"{path}: field 'goal.position' has {len(spec.position)} coordinates but the task "
            f"of robot {robot.name!r} ({robot.task}) has {robot.m}."
        )
    if spec.q is not None and len(spec.q) != robot.n:
        raise InputError(
            f"{path}: field 'goal.q' has {len(spec.q)} values but robot {robot.name!r} has "
            f"{robot.n} active joints."
        )
    goal = Goal(
        position=None if spec.position is None else np.array(spec.position, float),
        q=None if spec.q is None else np.array(spec.q, float),
    )
    c = task.collocation
    settings = CollocationSettings(
        transcription=c.transcription,
        intervals=c.intervals,
        refine=tuple(c.refine),
        starts=c.starts,
        seed=c.seed,
        max_wall_s=c.max_wall_s,
        ipopt=dict(c.ipopt),
        interval_bounds=c.interval_bounds,
    )
    return PlanningProblem(
        name=task.name,
        robot=robot,
        path=None,
        q0=q0,
        method="collocation",
        params=SchemeParams(),
        topp=_topp_settings(task),
        goal=goal,
        collocation=settings,
    )


def _deep_merge(base: dict[str, Any], child: dict[str, Any]) -> dict[str, Any]:
    merged = dict(base)
    for key, value in child.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _deep_merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def read_task_data(path: Path, chain: tuple[Path, ...] = ()) -> dict[str, Any]:
    """A task file's fields, with ``extends: base.yaml`` merged in.

    A task may extend another: its fields override the base's, section by
    section (lists are replaced whole). Relative file references of the base
    (``robot``, ``path.csv``) stay relative to the base file.
    """
    path = path.resolve()
    if path in chain:
        cycle = " -> ".join(str(p) for p in (*chain, path))
        raise InputError(f"{path}: field 'extends' makes a cycle: {cycle}.")
    data = read_yaml(path)
    reference = data.pop("extends", None)
    if reference is None:
        return data
    if not isinstance(reference, str):
        raise InputError(f"{path}: field 'extends' = {reference!r}: expected a task file path.")
    base_path = path.parent / reference
    if not base_path.is_file():
        raise InputError(
            f"{path}: field 'extends' = {reference!r}: no such task file (looked for "
            f"{base_path.resolve()})."
        )
    base = absolute_references(read_task_data(base_path, (*chain, path)), base_path.parent)
    return _deep_merge(base, data)


def absolute_references(data: dict[str, Any], folder: Path) -> dict[str, Any]:
    """``data`` with its relative file references (``robot``, ``path.csv``) made absolute.

    References are relative to ``folder``, the task file's; a robot given by a
    shipped name stays a name.
    """
    robot = data.get("robot")
    if isinstance(robot, str) and (folder / robot).is_file():
        data["robot"] = str((folder / robot).resolve())
    route = data.get("path")
    if isinstance(route, dict) and isinstance(route.get("csv"), str):
        route["csv"] = str((folder / route["csv"]).resolve())
    return data


def task_data(
    path: Path, overrides: list[str] | None, section: str, method: str | None
) -> tuple[dict[str, Any], set[str]]:
    """A task file's data and its overridden keys.

    ``extends`` is resolved, the overrides applied, and ``--method`` set as
    ``<section>.method``.
    """
    data, overridden = apply_overrides(read_task_data(path), list(overrides or []))
    if method is not None:
        data.setdefault(section, {})
        if not isinstance(data[section], dict):
            raise InputError(f"{path}: field '{section}' must be a section with fields.")
        data[section]["method"] = method
        overridden.add(f"{section}.method")
    return data, overridden


def check_start(
    path: Path,
    field: str,
    q0: np.ndarray,
    robot: Robot,
    cartesian_path: CartesianPath,
    tolerance_m: float,
    on_path: bool = True,
) -> None:
    """Q0's size, the path's dimension, and (``on_path``) f(q0) = x(0) within tolerance.

    Raises:
        InputError: One of them does not hold.
    """
    if q0.shape != (robot.n,):
        raise InputError(
            f"{path}: field '{field}' has {q0.size} values but robot {robot.name!r} has "
            f"{robot.n} active joints: give one angle [rad] per active joint."
        )
    if cartesian_path.dim != robot.m:
        raise InputError(
            f"{path}: field 'path' is {cartesian_path.dim}-dimensional but the task of robot "
            f"{robot.name!r} ({robot.task}) has {robot.m} coordinates."
        )
    start, reached = cartesian_path.position(0.0), robot.forward_kinematics(q0)
    gap = float(np.linalg.norm(start - reached))
    if on_path and gap > tolerance_m:
        raise InputError(
            f"{path}: the path starts at x(0) = {np.round(start, 6).tolist()} m but q0 puts "
            f"the end effector at f(q0) = {np.round(reached, 6).tolist()} m, {gap * 1e3:.3f} mm "
            f"away; expected at most {tolerance_m * 1e3:g} mm (fields 'path' and "
            "'q0', or 'start_tolerance_m')."
        )


def load_task(
    path: Path | str, overrides: list[str] | None = None, method: str | None = None
) -> tuple[TaskFile, PlanningProblem]:
    """Validated task file and its plain planning problem.

    Args:
        path: Task file.
        overrides: ``key.sub=value`` strings, applied before validation.
        method: Scheme overriding ``planner.method``.

    Raises:
        InputError: Anything in the task, its robot or the overrides is not acceptable.
    """
    path = Path(path)
    data, overridden = task_data(path, overrides, "planner", method)
    task = validate(TaskFile, data, path, overridden)
    robot = load_robot(resolve_robot_reference(task.robot, path))
    if task.planner.method == "collocation":
        return task, _point_to_point_problem(task, robot, path)
    cartesian_path = build_path(task.path, path)

    auto = task.q0.auto if isinstance(task.q0, AutoQ0Spec) else None
    field = "q0.auto.seed" if auto else "q0"
    q0 = np.array(auto.seed if auto else task.q0, float)
    check_start(path, field, q0, robot, cartesian_path, task.start_tolerance_m, auto is None)

    planner = task.planner
    topp = _topp_settings(task)
    initial_search = None
    if auto is not None:
        initial_search = InitialSearchSettings(
            seed=q0,
            gamma=planner.value("acc", "gamma") if auto.gamma is None else auto.gamma,
            delta1=planner.value("acc", "delta1_max") if auto.delta1 is None else auto.delta1,
            damping=_diagonal(path, "q0.auto.D", auto.D, robot.n),
            kp=_diagonal(path, "q0.auto.kp", auto.kp, robot.m),
            kd=_diagonal(path, "q0.auto.kd", auto.kd, robot.m),
            epsilon=auto.epsilon,
            settle_time=auto.settle_time,
            dt=auto.dt,
            max_time=auto.max_time,
            tolerance_m=auto.tolerance_m,
        )
    problem = PlanningProblem(
        name=task.name,
        robot=robot,
        path=cartesian_path,
        q0=q0,
        method=planner.method,
        params=scheme_params(planner, planner.method, robot.n, robot.m, path, overridden),
        ds=planner.ds,
        topp=topp,
        min_singular_value=planner.min_singular_value,
        check_density=task.check.density,
        limit_tolerance=task.check.limit_tolerance,
        path_tolerance_m=task.check.path_tolerance_m,
        initial_search=initial_search,
    )
    return task, problem


def load_simulation(
    path: Path | str, overrides: list[str] | None = None, method: str | None = None
) -> tuple[SimulationTaskFile, SimulationProblem]:
    """Validated simulation task file and its plain problem.

    Args:
        path: Task file (with a ``simulation`` section).
        overrides: ``key.sub=value`` strings, applied before validation.
        method: Controller overriding ``simulation.method``.

    Raises:
        InputError: Anything in the task, its robot or the overrides is not acceptable.
    """
    path = Path(path)
    data, overridden = task_data(path, overrides, "simulation", method)
    task = validate(SimulationTaskFile, data, path, overridden)
    robot = load_robot(resolve_robot_reference(task.robot, path))
    cartesian_path = build_path(task.path, path)
    q0 = np.array(task.q0, float)
    check_start(path, "q0", q0, robot, cartesian_path, task.start_tolerance_m)
    sim = task.simulation
    try:
        length = ArcLengthPath(cartesian_path).length
        law = TrapezoidalSpeed.from_limits(
            length, v_max=task.timing.v_max, a_max=task.timing.a_max, t_f=task.timing.t_f
        )
    except TimingLawError as exc:
        raise InputError(f"{path}: field 'timing': {exc}.") from None
    n, m = robot.n, robot.m

    def diagonal(field: str, value, size: int) -> np.ndarray:
        vector = _diagonal(path, f"simulation.{field}", value, size)
        if np.any(vector < 0):
            raise InputError(
                f"{path}: field 'simulation.{field}' = {value!r}: expected values >= 0."
            )
        return vector

    shared = {
        "kp": diagonal("kp", sim.kp, m),
        "kd": diagonal("kd", sim.kd, m),
        "min_singular_value": sim.min_singular_value,
    }

    def window(section) -> float:
        if section.T is not None:
            return float(section.T)
        return (section.preview_steps or 1) * sim.ts

    params = {
        "mtn": ControlParams(**shared),
        "mtnd": MTNDParams(**shared, damping=diagonal("mtnd.D", sim.mtnd.D, n)),
        "mbp": MBPParams(
            **shared,
            preview=window(sim.mbp),
            omega_k=sim.mbp.omega_k,
            omega_next=sim.mbp.omega_next,
        ),
        "mbpd": MBPParams(
            **shared,
            preview=window(sim.mbpd),
            omega_k=sim.mbpd.omega_k,
            omega_next=sim.mbpd.omega_next,
            damping=diagonal("mbpd.D", sim.mbpd.D, n),
            damping_next=diagonal("mbpd.D_next", sim.mbpd.D_next, n),
        ),
    }
    mismatch = (sim.model_mismatch.mass_scale, sim.model_mismatch.inertia_scale)
    model = robot if mismatch == (1.0, 1.0) else robot.with_scaled_inertia(*mismatch)
    problem = SimulationProblem(
        name=task.name,
        robot=robot,
        model=model,
        path=cartesian_path,
        law=law,
        q0=q0,
        method=sim.method,
        params=params,
        settings=SimulationSettings(
            ts=sim.ts,
            integrator=sim.integrator,
            substeps=sim.substeps,
            max_velocity_norm=sim.max_velocity_norm,
        ),
        mismatch=mismatch,
    )
    return task, problem


def task_kind(path: Path | str) -> str:
    """'simulate' for a file with a ``simulation`` section, else 'plan'."""
    return kind_of(read_task_data(Path(path)))


def kind_of(data: dict[str, Any]) -> str:
    """'simulate' for task data with a ``simulation`` section, else 'plan'."""
    return "simulate" if "simulation" in data else "plan"
