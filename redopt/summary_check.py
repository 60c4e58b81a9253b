"""summary.json read back: each field checked against what redopt writes there.

And the path optimum's t_f read from a result folder (``--optimum``, ``compare``).
"""

from __future__ import annotations

import json
import types
import typing
from pathlib import Path
from typing import Any

from redopt.errors import InputError
from redopt.manifest import verify_files
from redopt.summaries import PlanSummary, SimSummary, numeric


def _fits(value: Any, annotation: Any) -> bool:
    """Whether a JSON value read back fits a summary field's annotation."""
    origin, arguments = typing.get_origin(annotation), typing.get_args(annotation)
    if annotation is Any:
        return True
    if annotation is type(None):
        return value is None
    if origin in (types.UnionType, typing.Union):
        return any(_fits(value, argument) for argument in arguments)
    if annotation is float:
        return numeric(value)
    if annotation is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if annotation in (str, bool):
        return isinstance(value, annotation)
    if origin is list or annotation is list:
        return isinstance(value, list) and (
            not arguments or all(_fits(item, arguments[0]) for item in value)
        )
    if origin is dict or annotation is dict:
        return isinstance(value, dict) and (
            not arguments or all(_fits(item, arguments[1]) for item in value.values())
        )
    return True


def check_read_summary(data: Any, path: Path) -> dict[str, Any]:
    """``data``, a summary.json read back, if each field has its type; else an InputError.

    A result redopt wrote always passes (and its manifest's records say it is
    unchanged); this stops a summary edited by hand, or one of a result
    written before 0.8 without records, from reaching the readers' code.
    """
    if not isinstance(data, dict):
        raise InputError(f"{path}: not a summary (a JSON object of fields); run its command again.")
    for name in ("method", "status"):
        if name not in data:
            raise InputError(
                f"{path}: has no field {name!r}; the result was edited: run its command again."
            )
    kind = (
        SimSummary if data.get("kind") == "simulate" or "mean_torque_norm" in data else PlanSummary
    )
    hints = typing.get_type_hints(kind)
    for name, annotation in hints.items():
        if name in data and not _fits(data[name], annotation):
            shown = repr(data[name])
            shown = shown if len(shown) <= 60 else shown[:57] + "..."
            raise InputError(
                f"{path}: field {name!r} is {shown}, not what redopt writes there; the result "
                "was edited: run the command that wrote it again."
            )
    return data


def optimum_of(folder: Path, name: str, task_file: Path) -> float:
    """The path optimum's t_f [s] in ``folder``, a ``method: collocation`` plan of task ``name``.

    Raises:
        InputError: Not a plan folder, not a path optimum that passed, or of another task.
    """
    summary_file = Path(folder) / "summary.json"
    verify_files(Path(folder), ["summary.json"], f"`redopt plan {task_file} -m collocation`")
    try:
        summary = check_read_summary(json.loads(summary_file.read_text()), summary_file)
    except (OSError, ValueError) as exc:
        raise InputError(
            f"{folder}: not a plan's result folder ({exc}); give the folder of "
            f"`redopt plan {task_file} -m collocation`."
        ) from None
    method, status, task = summary.get("method"), summary.get("status"), summary.get("task")
    if method != "collocation" or summary.get("max_path_error_m") is None or status != "ok":
        raise InputError(
            f"{summary_file}: a {method!r} plan with status {status!r}; --optimum takes a path "
            f"optimum that passed its check (`redopt plan {task_file} -m collocation`)."
        )
    if task != name:
        raise InputError(
            f"{summary_file}: the path optimum of task {task!r}, not of {name!r}: a gap "
            "is measured on the same task."
        )
    return float(summary["duration_s"])
