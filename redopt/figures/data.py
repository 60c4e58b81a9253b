"""Read result folders back: CSV columns, summaries, the robot that made them."""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from redopt.errors import InputError
from redopt.summary_check import check_read_summary


def _damaged(path: Path, why: str) -> InputError:
    return InputError(
        f"{path}: {why}; the result folder was cut off or edited. Run the command that "
        "wrote it again."
    )


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """The columns of a result CSV by header name.

    Raises:
        InputError: The file is not a complete CSV of numbers under one header.
    """
    path = Path(path)
    try:
        if path.stat().st_size == 0:
            raise _damaged(path, "empty")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # an empty file: reported below
            table = np.genfromtxt(
                path, delimiter=",", names=True, dtype=float, encoding="utf-8", invalid_raise=True
            )
    except (ValueError, UnicodeDecodeError) as exc:
        reason = str(exc).strip().splitlines()[-1] if str(exc).strip() else type(exc).__name__
        raise _damaged(path, f"not a complete CSV table ({reason.strip()})") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror or exc}).") from None
    table = np.atleast_1d(table)
    if table.dtype.names is None or table.size == 0:
        raise _damaged(path, "no header and rows")
    columns = {name: np.asarray(table[name], float) for name in table.dtype.names}
    if any(not np.all(np.isfinite(column)) for column in columns.values()):
        raise _damaged(path, "a value is missing or not a number")
    return columns


def stacked(columns: dict[str, np.ndarray], prefix: str) -> np.ndarray:
    """Columns prefix1, prefix2, ... as one (rows, count) array."""
    count = 0
    while f"{prefix}{count + 1}" in columns:
        count += 1
    return np.column_stack([columns[f"{prefix}{i}"] for i in range(1, count + 1)])


def read_summary(folder: Path) -> dict[str, Any]:
    """summary.json of a result folder (an InputError if it is damaged)."""
    path = Path(folder) / "summary.json"
    try:
        data = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError):
        raise _damaged(path, "not valid JSON") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror or exc}).") from None
    if not isinstance(data, dict):
        raise _damaged(path, "not a summary")
    return check_read_summary(data, path)


def robot_of(summary: dict[str, Any]):
    """The robot a result was computed with, or None if its file is gone."""
    from redopt.config import load_robot
    from redopt.errors import RedoptError

    source = summary.get("robot_file")
    if not source or not Path(source).is_file():
        return None
    try:
        return load_robot(source)
    except RedoptError:
        return None
