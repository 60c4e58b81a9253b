"""`redopt batch`: run a set of task files, compare with expected figures, for CI."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from redopt.catalog import PROBLEM_KINDS
from redopt.config.files import read_yaml
from redopt.config.source import TaskSource
from redopt.errors import InputError
from redopt.output import atomic_file
from redopt.runs.evaluate import Outcome, evaluate
from redopt.runs.executor import Backend, run_all

#: Figures a batch reports (and --expect can check), per kind of task.
FIGURES = {
    "plan": ("duration_s", "max_torque_ratio", "max_velocity_ratio", "max_path_error_m"),
    "simulate": (
        "mean_torque_norm",
        "peak_torque_norm",
        "final_velocity_norm",
        "max_velocity_norm",
        "max_cartesian_error_m",
    ),
}
#: Figures an expectations file records, with (relative, absolute) tolerances.
EXPECTED = {
    "plan": {"duration_s": (1e-3, 0.0)},
    "simulate": {
        "mean_torque_norm": (1e-3, 0.0),
        "peak_torque_norm": (1e-3, 0.0),
        "final_velocity_norm": (1e-3, 1e-3),
    },
}
#: Relative tolerance of an expected figure that gives none.
DEFAULT_RELATIVE = 1e-3


@dataclass
class BatchRow:
    """One task of a batch and what it gave."""

    task: str
    name: str
    kind: str
    status: str
    wall_s: float
    figures: dict[str, float | None]
    message: str = ""
    regressions: list[str] = field(default_factory=list)

    @property
    def headline(self) -> str:
        """The figure a table shows for this row."""
        return FIGURES[self.kind][0]

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready row."""
        return dict(self.__dict__)


def find_tasks(paths: list[Path]) -> list[Path]:
    """Task files among ``paths`` (folders searched recursively), sorted.

    A YAML file is a task when it has a ``planner``, ``path``, ``goal`` or
    ``simulation`` section with a ``q0``; robot files and other YAML are skipped.
    """
    found = []
    for path in paths:
        if not path.exists():
            raise InputError(f"{path}: no such file or folder.")
        candidates = sorted(path.rglob("*.yaml")) if path.is_dir() else [path]
        for candidate in candidates:
            try:
                data = read_yaml(candidate)
            except InputError:
                if path.is_dir():
                    continue
                raise
            if isinstance(data, dict) and "q0" in data and "kinematics" not in data:
                found.append(candidate)
            elif isinstance(data, dict) and "extends" in data:
                found.append(candidate)
            elif not path.is_dir():
                raise InputError(f"{candidate}: not a task file (no q0).")
    return sorted(set(found))


def read_expected(path: Path) -> dict[str, dict[str, Any]]:
    """Expected figures by name: {name: {"status": s, figure: value or {value, rel, abs}}}."""
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise InputError(f"--expect {path}: cannot read it as JSON ({exc}).") from None
    if not isinstance(data, dict) or not all(isinstance(v, dict) for v in data.values()):
        raise InputError(f"--expect {path}: expected an object of task names to objects.")
    return data


def regressions(row: BatchRow, expected: dict[str, Any]) -> list[str]:
    """How ``row`` differs from its expectation, in words (empty: no regression)."""
    found = []
    status = expected.get("status")
    if status is not None and row.status != status:
        found.append(f"status {row.status} (expected {status})")
    for name, spec in expected.items():
        if name == "status":
            continue
        spec = spec if isinstance(spec, dict) else {"value": spec}
        want = spec.get("value")
        have = row.figures.get(name)
        if want is None:
            continue
        if have is None or not math.isfinite(have):
            found.append(f"{name} missing (expected {want:.6g})")
            continue
        tolerance = max(spec.get("rel", DEFAULT_RELATIVE) * abs(want), spec.get("abs", 0.0))
        if abs(have - want) > tolerance:
            found.append(f"{name} = {have:.6g}, expected {want:.6g} +- {tolerance:.2g}")
    return found


def run_batch(
    tasks: list[Path],
    backend: Backend,
    expected: dict[str, dict[str, Any]] | None = None,
    progress: Callable[[BatchRow], None] | None = None,
) -> list[BatchRow]:
    """Run every task with its own method; rows in the order of ``tasks``."""
    rows: dict[str, BatchRow] = {}
    work = []
    for path in tasks:
        source = TaskSource.from_file(path)
        rows[str(path)] = BatchRow(str(path), source.name, source.command, "pending", 0.0, {})
        objective = PROBLEM_KINDS.entries[source.kind].objective
        work.append((str(path), (source, objective)))

    def record(key: str, outcome: Outcome) -> None:
        row = rows[key]
        summary = outcome.summary
        row.status, row.wall_s, row.message = outcome.status, outcome.wall_s, outcome.message
        row.figures = {
            name: None if summary is None else summary.figure(name) for name in FIGURES[row.kind]
        }
        if expected is not None and row.name in expected:
            row.regressions = regressions(row, expected[row.name])
        if progress is not None:
            progress(row)

    def crashed(key: str, message: str) -> None:
        record(key, Outcome(None, "crashed", 0.0, message))

    run_all(backend, evaluate, work, record, crashed)
    return [rows[str(path)] for path in tasks]


def write_batch(folder: Path, rows: list[BatchRow]) -> None:
    """batch.json and batch.csv in ``folder`` (each written atomically)."""
    folder = Path(folder)
    atomic_file(folder / "batch.json", json.dumps([r.as_dict() for r in rows], indent=2) + "\n")
    names = sorted({name for row in rows for name in row.figures})
    lines = [",".join(["task", "name", "kind", "status", "wall_s", *names, "regressions"])]
    for row in rows:
        cells = [row.task, row.name, row.kind, row.status, f"{row.wall_s:.3f}"]
        cells += ["" if row.figures.get(n) is None else repr(row.figures[n]) for n in names]
        cells.append("; ".join(row.regressions).replace(",", ";"))
        lines.append(",".join(cells))
    atomic_file(folder / "batch.csv", "\n".join(lines) + "\n")


def expectations_from(rows: list[BatchRow]) -> dict[str, dict[str, Any]]:
    """Expected figures, with tolerances, from a batch's results.

    Every task records its status; a successful one also its key figures
    (EXPECTED). A failed run's figures are not recorded: how far a diverging
    simulation gets is too sensitive to rounding to be a regression test.
    """
    expected = {}
    for row in rows:
        entry: dict[str, Any] = {"status": row.status}
        if row.status == "ok":
            for name, (relative, absolute) in EXPECTED[row.kind].items():
                if row.figures.get(name) is not None:
                    entry[name] = {"value": row.figures[name], "rel": relative, "abs": absolute}
        expected[row.name] = entry
    return expected
