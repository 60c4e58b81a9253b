"""`redopt batch`: run a set of task files, compare with expected figures, for CI."""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from redopt.catalog import PROBLEM_KINDS
from redopt.config import SimulationTaskFile, TaskFile
from redopt.config.files import read_yaml
from redopt.config.source import TaskSource
from redopt.errors import InputError, OutputError
from redopt.executor import Backend, run_all
from redopt.file_output import write_file
from redopt.runs.evaluate import Outcome, evaluate

#: Figures a batch reports (and --expect can check), per kind of task.
FIGURES = {
    "plan": (
        "duration_s",
        "max_torque_ratio",
        "max_velocity_ratio",
        "min_range_margin_rad",
        "max_path_error_m",
    ),
    "simulate": (
        "mean_torque_norm",
        "peak_torque_norm",
        "final_velocity_norm",
        "max_velocity_norm",
        "max_cartesian_error_m",
        "max_torque_ratio",
        "max_velocity_ratio",
        "max_position_violation_rad",
    ),
}
#: A figure pinned both ways: relative 1e-3 (0.1 %), and an absolute floor for
#: values near zero only.
PINNED = {"rel": 1e-3, "abs": 1e-9}
#: A limit ratio (or how far a joint leaves its range) may fall, not rise by more than this.
RATIO_RISE = {"rise": 1e-4}
#: A joint-range margin [rad] may grow, not shrink by more than this.
MARGIN_FALL = {"fall": 1e-4}
#: Figures an expectations file records, with how each is compared.
EXPECTED = {
    "plan": {
        "duration_s": PINNED,
        "max_torque_ratio": RATIO_RISE,
        "max_velocity_ratio": RATIO_RISE,
        "min_range_margin_rad": MARGIN_FALL,
    },
    "simulate": {
        "mean_torque_norm": PINNED,
        "peak_torque_norm": PINNED,
        "final_velocity_norm": PINNED,
        "max_torque_ratio": RATIO_RISE,
        "max_velocity_ratio": RATIO_RISE,
        "max_position_violation_rad": RATIO_RISE,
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


#: The files a folder given to ``redopt batch`` contributes.
TASK_SUFFIXES = (".yaml", ".yml")


def _is_robot_file(path: Path) -> bool:
    try:
        data = read_yaml(path)
    except InputError:
        return False  # unreadable: a task of the batch, reported as an input error
    return "kinematics" in data


def find_tasks(paths: list[Path]) -> list[Path]:
    """Every task file among ``paths`` (folders searched recursively), sorted.

    Each YAML file found is a task of the batch, except robot files (a
    ``kinematics`` section): one that cannot be read or is not a task gets a
    row with status ``input_error`` rather than being left out.

    Raises:
        InputError: A path does not exist.
    """
    found = []
    for path in paths:
        if not path.exists():
            raise InputError(f"{path}: no such file or folder.")
        if path.is_dir():
            candidates = [p for p in path.rglob("*") if p.suffix in TASK_SUFFIXES and p.is_file()]
            found += [p for p in candidates if not _is_robot_file(p)]
        else:
            found.append(path)
    return sorted(set(found))


def task_key(path: Path, root: Path) -> str:
    """A task's name in a batch: its path relative to ``root``, without the suffix."""
    relative = Path(os.path.relpath(Path(path).resolve(), Path(root).resolve()))
    return relative.with_suffix("").as_posix()


def common_root(paths: list[Path]) -> Path:
    """The deepest folder that holds every one of ``paths``."""
    folders = [str(Path(p).resolve().parent) for p in paths]
    return Path(os.path.commonpath(folders)) if folders else Path.cwd()


def read_expected(path: Path) -> dict[str, dict[str, Any]]:
    """Expected figures by name: {name: {"status": s, figure: value or a comparison}}.

    A comparison is ``{value, rel, abs}`` (either way, within the larger of the
    two), ``{value, rise}`` (at most value + rise: limit ratios) or ``{value,
    fall}`` (at least value - fall: range margins).
    """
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
        if "rise" in spec:  # one-sided: may fall
            if have > want + spec["rise"]:
                bound = f"at most {want:.6g} + {spec['rise']:g}"
                found.append(f"{name} = {have:.6g}, expected {bound}")
            continue
        if "fall" in spec:  # one-sided: may grow
            if have < want - spec["fall"]:
                bound = f"at least {want:.6g} - {spec['fall']:g}"
                found.append(f"{name} = {have:.6g}, expected {bound}")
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
    root: Path | None = None,
) -> list[BatchRow]:
    """Run every task with its own method; rows in the order of ``tasks``.

    Args:
        tasks: Task files.
        backend: Where the tasks run.
        expected: Expected figures by task name; rows then list their regressions.
        progress: Called with each row as it finishes.
        root: Task names are paths relative to it (default: the tasks' common folder).
    """
    root = common_root(tasks) if root is None else root
    rows: dict[str, BatchRow] = {}
    work = []
    for path in tasks:
        name = task_key(path, root)
        try:
            source = TaskSource.from_file(path)
            kind = source.kind
            command = source.command
        except InputError as exc:
            row = BatchRow(str(path), name, "plan", "input_error", 0.0, {}, str(exc))
            rows[str(path)] = row
            _finish(row, expected, progress)
            continue
        rows[str(path)] = BatchRow(str(path), name, command, "pending", 0.0, {})
        work.append((str(path), (source, PROBLEM_KINDS.entries[kind].objective)))

    def record(key: str, outcome: Outcome) -> None:
        row = rows[key]
        summary = outcome.summary
        row.status, row.wall_s, row.message = outcome.status, outcome.wall_s, outcome.message
        row.figures = {
            name: None if summary is None else summary.figure(name) for name in FIGURES[row.kind]
        }
        _finish(row, expected, progress)

    def crashed(key: str, message: str) -> None:
        record(key, Outcome(None, "crashed", 0.0, message))

    run_all(backend, evaluate, work, record, crashed)
    return [rows[str(path)] for path in tasks]


def _finish(row: BatchRow, expected, progress) -> None:
    if expected is not None and row.name in expected:
        row.regressions = regressions(row, expected[row.name])
    if progress is not None:
        progress(row)


def missing_expected(
    expected: dict[str, dict[str, Any]], root: Path, rows: list[BatchRow]
) -> list[str]:
    """Expected tasks that this batch did not run and that are gone or invalid, in words.

    A task of the expectations file that was not selected is still read: a
    file that no longer exists, or no longer reads as a task, is a regression.
    """
    ran = {row.name for row in rows}
    problems = []
    for name in sorted(set(expected) - ran):
        candidates = [root / f"{name}{suffix}" for suffix in TASK_SUFFIXES]
        path = next((c for c in candidates if c.is_file()), None)
        if path is None:
            problems.append(f"{name}: expected, but there is no task file {candidates[0]}")
            continue
        try:
            source = TaskSource.from_file(path)
            source.validated(SimulationTaskFile if source.command == "simulate" else TaskFile)
        except InputError as exc:
            problems.append(f"{name}: expected, but the task file is broken: {exc}")
    return problems


def write_batch(folder: Path, rows: list[BatchRow]) -> None:
    """batch.json and batch.csv in ``folder`` (each written atomically; the folder is made)."""
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"--out {folder}: cannot be made ({exc.strerror or exc}).") from None
    write_file(folder / "batch.json", json.dumps([r.as_dict() for r in rows], indent=2) + "\n")
    names = sorted({name for row in rows for name in row.figures})
    lines = [",".join(["task", "name", "kind", "status", "wall_s", *names, "regressions"])]
    for row in rows:
        cells = [row.task, row.name, row.kind, row.status, f"{row.wall_s:.3f}"]
        cells += ["" if row.figures.get(n) is None else repr(row.figures[n]) for n in names]
        cells.append("; ".join(row.regressions).replace(",", ";"))
        lines.append(",".join(cells))
    write_file(folder / "batch.csv", "\n".join(lines) + "\n")


def expectations_from(rows: list[BatchRow]) -> dict[str, dict[str, Any]]:
    """Expected figures, with tolerances, from a batch's results.

    Every task records its status; a run that went to its end (``ok``, or
    ``limit_violation``: complete, but beyond a limit) also its key figures
    (EXPECTED). A failed run's figures are not recorded: how far a diverging
    simulation gets is too sensitive to rounding to be a regression test.
    """
    expected = {}
    for row in rows:
        entry: dict[str, Any] = {"status": row.status}
        if row.status in ("ok", "limit_violation"):
            for name, comparison in EXPECTED[row.kind].items():
                if row.figures.get(name) is not None:
                    entry[name] = {"value": row.figures[name], **comparison}
        expected[row.name] = entry
    return expected
