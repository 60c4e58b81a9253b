"""The Python API: what the command line calls, for scripts and notebooks.

    import redopt

    problem = redopt.load_task("tasks/thesis/ch2_3r_line.yaml", {"planner.method": "wpv"})
    result = redopt.plan(problem)
    print(result.status, result.duration_s)

Every function returns typed results (:class:`~redopt.results.PlanResult`,
:class:`~redopt.results.SimResult`, ...) and reports expected failures as a
status; bad input raises :class:`~redopt.errors.InputError`. See docs/api.md.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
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


def plan(problem: Any, progress: Callable[[str], None] | None = None):
    """The minimum-time plan of a path or point-to-point problem (a PlanResult)."""
    from redopt.planner import plan as make_plan

    return make_plan(problem, progress)


def simulate(
    problem: Any, method: str | None = None, progress: Callable[[float], None] | None = None
):
    """A torque-control simulation (a SimResult) with the problem's controller or ``method``."""
    from redopt.simulation import run_simulation

    return run_simulation(problem, method, progress)


def simulate_all(
    problem: Any,
    methods: Iterable[str] | None = None,
    progress: Callable[[str, float], None] | None = None,
) -> dict[str, Any]:
    """Simulations of ``problem`` with several controllers (default: every registered one)."""
    results = {}
    for name in methods or CONTROLLERS.names():
        report = None if progress is None else (lambda done, name=name: progress(name, done))
        results[name] = simulate(problem, name, report)
    return results


def compare(source: TaskSource, progress: Callable[[str], None] | None = None):
    """The comparison of Fig. 2.3 on a point-to-point task (a Comparison)."""
    from redopt.comparison import compare as run_compare

    return run_compare(source, progress)


def tune(
    source: TaskSource,
    stages: list,
    folder: Path | str,
    backend: str = "local",
    jobs: int | None = None,
    scheduler: str | None = None,
    objective: str | None = None,
    progress: Callable[[Any], None] | None = None,
    max_points: int | None = None,
    sampler: str = "grid",
    trials: int | None = None,
    storage: str | None = None,
    seed: int | None = None,
    study: str | None = None,
):
    """A staged grid search, or a sampled one, over task fields (a TuneResult).

    ``max_points`` raises the budget of grid points (default 1e5, docs/files.md).
    ``sampler`` ``tpe`` or ``random`` samples ``trials`` points of the same
    fields with Optuna, in ``storage`` (:mod:`redopt.tuning.study`). See
    :func:`redopt.tuning.tune`.
    """
    from redopt.config.budget import MAX_GRID_POINTS
    from redopt.executor import Backend, default_jobs
    from redopt.tuning import tune as run_tune
    from redopt.tuning.study import SAMPLERS, StudySettings

    if sampler not in SAMPLERS:
        raise InputError(f"--sampler {sampler!r}: expected one of {', '.join(SAMPLERS)}.")
    sampled = sampler != "grid"
    if not sampled and (trials, storage, seed, study) != (None, None, None, None):
        raise InputError(
            "--trials, --storage, --seed and --study are for a sampled search: add "
            "--sampler tpe (or random)."
        )
    if sampled and trials is None:
        raise InputError(f"--sampler {sampler}: give the number of trials, e.g. --trials 100.")
    if sampled and trials < 1:
        raise InputError(f"--trials {trials}: expected at least 1.")
    settings = Backend(backend, jobs or default_jobs(), scheduler)
    return run_tune(
        source,
        stages,
        Path(folder),
        settings,
        objective=objective,
        progress=progress,
        max_points=max_points or MAX_GRID_POINTS,
        study=StudySettings(sampler, trials, storage, seed, study) if sampled else None,
    )


def batch(
    paths: Iterable[Path | str],
    jobs: int | None = None,
    expected: Mapping[str, Any] | None = None,
    progress: Callable[[Any], None] | None = None,
    found: Callable[[int], None] | None = None,
    root: Path | str | None = None,
):
    """Every task found under ``paths``, each run by its kind (a list of BatchRow).

    Args:
        paths: Task files or folders (searched recursively). Every YAML file
            found but a robot file is a task: one that does not read as a
            task gets a row with status ``input_error``.
        jobs: Parallel tasks (default: the cores).
        expected: Expected figures by task name; rows then list their regressions.
        progress: Called with each row as it finishes.
        found: Called with the number of tasks found, before any runs.
        root: Tasks are named by their path relative to this folder, without
            the suffix (default: the folder that holds them all).
    """
    from redopt.executor import Backend, default_jobs
    from redopt.runs.batch import find_tasks, run_batch

    paths = [Path(p) for p in paths]
    tasks = find_tasks(paths)
    if not tasks:
        raise InputError(f"no task files in {', '.join(str(p) for p in paths)}.")
    if found is not None:
        found(len(tasks))
    backend = Backend("local", jobs or default_jobs())
    return run_batch(tasks, backend, expected, progress, None if root is None else Path(root))


def missing_expected(expected: Mapping[str, Any], root: Path | str, rows: list) -> list[str]:
    """Expected tasks that the batch did not run and whose files are gone or invalid."""
    from redopt.runs.batch import missing_expected as missing

    return missing(dict(expected), Path(root), rows)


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


def write_batch(
    folder: Path | str, rows: list, expected_file: Path | str | None = None, force: bool = False
) -> None:
    """batch.csv and batch.json, and (if given) the figures as an expectations file.

    The expectations file follows :mod:`redopt.file_output`'s rule: an existing
    file is replaced only with ``force``.
    """
    import json

    from redopt.file_output import write_owned_file
    from redopt.runs.batch import expectations_from
    from redopt.runs.batch import write_batch as write_rows

    write_rows(Path(folder), rows)
    if expected_file is not None:
        text = json.dumps(expectations_from(rows), indent=2) + "\n"
        write_owned_file(Path(expected_file), text, "batch", force)


def check_out_file(target: Path | str, command: str, force: bool = False) -> None:
    """An OutputError now if ``command`` may not write the single file ``target`` (before a run)."""
    from redopt.file_output import check_file_target

    check_file_target(Path(target), command, force)


def draw(folder: Path | str) -> int:
    """Draw a result folder's figures and index.html; the number of figures there."""
    from redopt.figures import plot_folder
    from redopt.manifest import own

    own(plot_folder(Path(folder)), "plot")  # the figures belong to the result folder now
    return len(list(Path(folder).rglob("*.png")))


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


def summarize(problem: Any, result: Any, task_file: Path | str | None = None):
    """The typed summary (summary.json) of a plan or a simulation."""
    from redopt.summaries import summarize as summary_of

    return summary_of(problem, result, task_file)


def optimum_of(folder: Path | str, source: TaskSource) -> float:
    """The path optimum's t_f [s] in result ``folder`` (:func:`redopt.summaries.optimum_of`)."""
    from redopt.summaries import optimum_of as read_optimum

    return read_optimum(Path(folder), source.name, source.path)


def check_export(rate_hz: float, fmt: str) -> None:
    """An InputError unless ``rate_hz`` is a controller rate and ``fmt`` an export format."""
    from redopt.export import FORMATS, check_rate

    check_rate(rate_hz)
    if fmt not in FORMATS:
        raise InputError(f"--format {fmt!r}: expected one of {', '.join(FORMATS)}.")


def export_plan(
    folder: Path | str,
    rate_hz: float,
    fmt: str = "csv",
    out: Path | str | None = None,
    force: bool = False,
):
    """Write a plan folder's motion at a controller's rate; returns (trajectory, file).

    The file is ``folder/trajectory_<rate>hz.<format>`` unless ``out`` is
    given, written atomically by the rule of :mod:`redopt.file_output`: never
    over a result's own files or another result's; inside ``folder`` it joins
    the manifest. A file redopt did not write is replaced only with
    ``force``. See :mod:`redopt.export`.
    """
    from redopt.export import default_name, export_folder, render
    from redopt.file_output import check_file_target, write_owned_file
    from redopt.plan_folder import result_inputs

    check_export(rate_hz, fmt)
    folder = Path(folder)
    target = Path(out) if out is not None else folder / default_name(rate_hz, fmt)
    inputs = result_inputs(folder)
    check_file_target(target, "export", force, inputs, home=folder)
    trajectory = export_folder(folder, rate_hz)
    target = write_owned_file(target, render(trajectory, fmt), "export", force, inputs, folder)
    return trajectory, target


def track_plan(
    folder: Path | str,
    rate_hz: float = 1000.0,
    controller: str = "computed_torque",
    mass_scale: float = 1.0,
    inertia_scale: float = 1.0,
    kp: float = 400.0,
    kd: float = 40.0,
):
    """A plan folder's motion executed by a joint controller on the simulated robot.

    The controller runs at ``rate_hz`` with the robot's model perturbed by
    ``mass_scale`` and ``inertia_scale`` (1, 1: no mismatch); see
    :mod:`redopt.simulation.tracking`. Writes ``tracking.csv`` and
    ``tracking.json`` into the folder (its manifest lists them); returns
    (TrackingResult, figures).
    """
    from redopt.export import check_rate, controller_samples
    from redopt.output import write_tracking
    from redopt.plan_folder import load_result
    from redopt.simulation.tracking import CONTROLLERS, track

    check_rate(rate_hz)
    if controller not in CONTROLLERS:
        raise InputError(f"--controller {controller!r}: expected one of {', '.join(CONTROLLERS)}.")
    for name, value in (("--mass-scale", mass_scale), ("--inertia-scale", inertia_scale)):
        if not 0.1 <= value <= 10.0:
            raise InputError(f"{name} {value:g}: expected a factor between 0.1 and 10.")
    for name, value in (("--kp", kp), ("--kd", kd)):
        if not 0.0 <= value <= 1e6:
            raise InputError(f"{name} {value:g}: expected a gain between 0 and 1e6.")
    folder = Path(folder)
    robot, motion, summary = load_result(folder)
    t, q, qd, qdd, scale = controller_samples(motion, rate_hz)
    model = robot.with_scaled_inertia(mass_scale, inertia_scale)
    result = track(robot, model, t, q, qd, qdd, controller, kp, kd)
    figures = {
        "task": summary.get("task"),
        "method": summary.get("method"),
        "controller": controller,
        "rate_hz": rate_hz,
        "mass_scale": mass_scale,
        "inertia_scale": inertia_scale,
        "kp": kp,
        "kd": kd,
        "duration_s": float(t[-1]),
        "plan_duration_s": motion.duration,
        "max_cartesian_error_m": result.max_cartesian_error_m,
        "mean_cartesian_error_m": result.mean_cartesian_error_m,
        "max_joint_error_rad": result.max_joint_error_rad,
        "saturated_share": result.saturated,
    }
    write_tracking(folder, q, result, figures)
    return result, figures


def files_in(folder: Path | str) -> list[tuple[Path, str]]:
    """The files of a result folder (hidden ones aside), each with its size in words."""
    from redopt.folders import size_text

    files = sorted(p for p in Path(folder).rglob("*") if p.is_file() and not p.name.startswith("."))
    return [(file, size_text(file.stat().st_size)) for file in files]


def schema_text(kind: str) -> str:
    """The JSON Schema of a kind of file (task, robot, simulation), as JSON text."""
    import json

    from redopt.config.schema import KINDS, json_schema

    if kind not in KINDS:
        raise InputError(f"schema {kind!r}: expected one of {', '.join(KINDS)}.")
    return json.dumps(json_schema(kind), indent=2) + "\n"


def write_text_file(target: Path | str, text: str, force: bool = False) -> None:
    """Write ``text`` to a file atomically (``schema --out``), by :mod:`redopt.file_output`'s rule.

    A file redopt did not write is replaced only with ``force``; a result's
    files never.
    """
    from redopt.file_output import write_owned_file

    write_owned_file(Path(target), text, "schema", force)


def check_out(folder: Path | str, source: TaskSource | None = None, force: bool = False) -> str:
    """An OutputError now if a result could not be written at ``folder`` (before a long run).

    The rule is :mod:`redopt.folders`'s: redopt replaces only result folders
    it wrote, never over the task's own files, and with ``force`` writes into
    any folder without deleting anything.
    """
    from redopt.folders import check_target

    inputs = [] if source is None else source.input_files()
    return check_target(Path(folder), force, inputs)


def write(
    folder: Path | str,
    problem: Any,
    result: Any,
    task_file: Path | str | None = None,
    force: bool = False,
    source: TaskSource | None = None,
):
    """Write a result folder (atomically) and return it.

    ``result`` is a PlanResult, a SimResult, a dict of SimResults by method
    (``simulate --compare``) or a Comparison (``compare``). ``folder`` is
    replaced only if redopt wrote it (:mod:`redopt.folders`); ``force``
    writes into another folder without deleting anything there. The files of
    ``source`` (the task, its robot) are never written over.
    """
    from redopt import output
    from redopt.comparison import Comparison
    from redopt.results import SimResult

    folder, task_file = Path(folder), None if task_file is None else Path(task_file)
    inputs = [] if source is None else source.input_files()
    if task_file is not None:
        inputs.append(task_file)
    if isinstance(result, Comparison):
        return output.write_comparison(folder, result, task_file, force, inputs)
    if isinstance(result, dict):
        writer = output.write_simulation_comparison
    elif isinstance(result, SimResult):
        writer = output.write_simulation
    else:
        writer = output.write_plan
    return writer(folder, problem, result, task_file, force, inputs)
