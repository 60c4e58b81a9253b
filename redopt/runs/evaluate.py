"""One evaluation of a task source: run it, return its summary and objective.

This is what worker processes (or cluster workers) run. It never raises: a
failure is a status with a message, so that one bad evaluation cannot stop
a grid or a batch.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from redopt.config.source import TaskSource
from redopt.errors import RedoptError
from redopt.planner import plan
from redopt.simulation import run_simulation
from redopt.summaries import Summary, summarize


@dataclass(frozen=True)
class Outcome:
    """What one evaluation gave."""

    value: float | None
    status: str
    wall_s: float
    message: str
    summary: Summary | None = None


def run(source: TaskSource) -> Summary:
    """Plan or simulate a task source (by its kind); the summary of the result.

    Raises:
        InputError: The task is not acceptable.
    """
    problem = source.build()
    if source.command == "simulate":
        return summarize(problem, run_simulation(problem), source.path)
    return summarize(problem, plan(problem), source.path)


def evaluate(source: TaskSource, objective: str) -> Outcome:
    """Run ``source``; its ``objective`` (a summary field) and status."""
    start = time.perf_counter()
    try:
        summary = run(source)
    except RedoptError as exc:
        return Outcome(None, "input_error", time.perf_counter() - start, str(exc))
    except Exception as exc:  # noqa: BLE001 - recorded, and the run goes on
        return Outcome(None, "error", time.perf_counter() - start, f"{type(exc).__name__}: {exc}")
    wall = time.perf_counter() - start
    try:
        value = summary.figure(objective)
    except KeyError:
        message = f"objective {objective!r} is not a field of the summary"
        return Outcome(None, "error", wall, message, summary)
    if value is not None and not math.isfinite(value):
        value = None
    return Outcome(value, summary.status, wall, summary.message or "", summary)
