"""One evaluation of a task with some fields set: run it, return its figures.

This is what worker processes (or cluster workers) run. It never raises: a
failure is a status with a message, so that one bad evaluation cannot stop
a grid.
"""

from __future__ import annotations

import hashlib
import json
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from redopt.errors import RedoptError

#: Default objective per kind of task.
DEFAULT_OBJECTIVE = {"plan": "duration_s", "simulate": "mean_torque_norm"}
#: The task section whose ``method`` --method sets, per kind.
SECTION = {"plan": "planner", "simulate": "simulation"}


def override_text(key: str, value: Any) -> str:
    """``key=value`` for :func:`redopt.config.loader.apply_overrides`, exact for floats."""
    text = yaml.safe_dump(value, default_flow_style=True).strip()
    if text.endswith("\n..."):
        text = text[: -len("\n...")]
    if text.endswith("..."):
        text = text[:-3].strip()
    return f"{key}={text}"


def task_hash(data: dict[str, Any]) -> str:
    """A short hash of an evaluated task's full data (after extends and overrides)."""
    text = json.dumps(data, sort_keys=True, default=str)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Outcome:
    """What one evaluation gave."""

    value: float | None
    status: str
    wall_s: float
    message: str
    summary: dict[str, Any] | None = None


def evaluate(
    task: str, overrides: list[str], method: str | None, kind: str, objective: str
) -> Outcome:
    """Plan or simulate ``task`` with ``overrides``; its ``objective`` and status."""
    start = time.perf_counter()
    try:
        summary = _run(Path(task), overrides, method, kind)
    except RedoptError as exc:
        return Outcome(None, "input_error", time.perf_counter() - start, str(exc))
    except Exception as exc:  # noqa: BLE001 - recorded, and the grid goes on
        return Outcome(None, "error", time.perf_counter() - start, f"{type(exc).__name__}: {exc}")
    wall = time.perf_counter() - start
    value = summary.get(objective)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        if objective not in summary:
            return Outcome(
                None,
                "error",
                wall,
                f"objective {objective!r} is not a field of the summary",
                summary,
            )
        value = None
    return Outcome(
        None if value is None else float(value),
        str(summary.get("status")),
        wall,
        str(summary.get("message") or ""),
        summary,
    )


def _run(task: Path, overrides: list[str], method: str | None, kind: str) -> dict[str, Any]:
    if kind == "simulate":
        from redopt.config import load_simulation
        from redopt.output import simulation_summary
        from redopt.simulation import run_simulation

        _, problem = load_simulation(task, overrides, method)
        return simulation_summary(problem, run_simulation(problem), task)
    from redopt.config import load_task
    from redopt.output import summary
    from redopt.planner import plan

    _, problem = load_task(task, overrides, method)
    return summary(problem, plan(problem), task)
