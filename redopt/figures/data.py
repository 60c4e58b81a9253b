"""Read result folders back: CSV columns, summaries, the robot that made them."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """The columns of a result CSV by header name."""
    table = np.genfromtxt(path, delimiter=",", names=True, dtype=float, encoding=None)
    table = np.atleast_1d(table)
    return {name: np.asarray(table[name], float) for name in table.dtype.names}


def stacked(columns: dict[str, np.ndarray], prefix: str) -> np.ndarray:
    """Columns prefix1, prefix2, ... as one (rows, count) array."""
    count = 0
    while f"{prefix}{count + 1}" in columns:
        count += 1
    return np.column_stack([columns[f"{prefix}{i}"] for i in range(1, count + 1)])


def read_summary(folder: Path) -> dict[str, Any]:
    """summary.json of a result folder."""
    return json.loads((Path(folder) / "summary.json").read_text())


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
