"""Task files to validated models and plain problems, in one call each."""

from __future__ import annotations

from pathlib import Path

from redopt.catalog import SIMULATION
from redopt.config.simulation import SimulationTaskFile
from redopt.config.source import Overrides, TaskSource
from redopt.config.task import TaskFile


def load_task(path: Path | str, overrides: Overrides = None, method: str | None = None):
    """A planning task file, validated, and its plain problem (path or point-to-point).

    Args:
        path: Task file.
        overrides: ``KEY=VALUE`` texts or ``{dotted key: value}``, applied before validation.
        method: Planner method overriding ``planner.method``.

    Returns:
        ``(TaskFile, problem)``.

    Raises:
        InputError: Anything in the task, its robot or the overrides is not acceptable.
    """
    source = TaskSource.from_file(path, overrides).with_method(method)
    if source.kind == SIMULATION:  # not a planning task: name the fields that say so
        source.validated(TaskFile)
    problem = source.build()
    return source.validated(TaskFile), problem


def load_simulation(path: Path | str, overrides: Overrides = None, method: str | None = None):
    """A simulation task file, validated, and its :class:`~redopt.simulation.SimulationProblem`.

    Raises:
        InputError: Anything in the task, its robot or the overrides is not acceptable.
    """
    source = TaskSource.from_file(path, overrides)
    if source.kind != SIMULATION:
        source.validated(SimulationTaskFile)
    source = source.with_method(method)
    return source.validated(SimulationTaskFile), source.build()
