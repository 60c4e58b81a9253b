"""The API's runs: plan, simulate, compare, tune and batch."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from redopt.api.tasks import is_task_model, load_task
from redopt.catalog import CONTROLLERS
from redopt.config.source import TaskSource
from redopt.errors import InputError

if TYPE_CHECKING:
    from redopt.comparison import Comparison
    from redopt.results import PlanResult, SimResult
    from redopt.runs.batch import BatchRow
    from redopt.tuning.tune import TuneResult


def problem_of(task: Any) -> Any:
    """``task`` as a plain problem: built if it is a task (a file, data or a TaskSource)."""
    if isinstance(task, str | Path | Mapping | TaskSource) or is_task_model(task):
        return load_task(task)
    return task


def plan(task: Any, progress: Callable[[str], None] | None = None) -> PlanResult:
    """The minimum-time plan of a path or point-to-point task (a PlanResult).

    ``task`` is a problem (:func:`redopt.api.load_task`'s), or what
    :func:`~redopt.api.read_task` takes: a task file, its fields as data, or a source.
    """
    from redopt.planner import plan as make_plan

    return make_plan(problem_of(task), progress)


def simulate(
    task: Any, method: str | None = None, progress: Callable[[float], None] | None = None
) -> SimResult:
    """A torque-control simulation (a SimResult) with the task's controller or ``method``.

    ``task`` is a simulation problem, or a task file, its fields as data, or a source.
    """
    from redopt.simulation import run_simulation

    return run_simulation(problem_of(task), method, progress)


def simulate_all(
    problem: Any,
    methods: Iterable[str] | None = None,
    progress: Callable[[str, float], None] | None = None,
) -> dict[str, Any]:
    """Simulations of ``problem`` with several controllers (default: every registered one)."""
    results = {}
    problem = problem_of(problem)
    for name in methods or CONTROLLERS.names():
        report = None if progress is None else (lambda done, name=name: progress(name, done))
        results[name] = simulate(problem, name, report)
    return results


def compare(source: TaskSource, progress: Callable[[str], None] | None = None) -> Comparison:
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
) -> TuneResult:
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
) -> list[BatchRow]:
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
