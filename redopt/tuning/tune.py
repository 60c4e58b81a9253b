"""Staged parameter grids over any task field (§2.4): run, record, resume, pick the best."""

from __future__ import annotations

import itertools
import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from redopt.config.loader import absolute_references, kind_of, read_task_data, task_data
from redopt.errors import InputError
from redopt.output import atomic_file
from redopt.tuning.evaluate import (
    DEFAULT_OBJECTIVE,
    SECTION,
    Outcome,
    evaluate,
    override_text,
    task_hash,
)
from redopt.tuning.executor import Backend, run_all
from redopt.tuning.store import GridStore

Stage = list[tuple[str, list[Any]]]


@dataclass
class Progress:
    """What a progress display shows: counts, the stage, the best so far."""

    stage: int
    stages: int
    done: int
    total: int
    best: float | None


@dataclass
class TuneResult:
    """The outcome of a tuning run.

    Attributes:
        folder: Where grid.csv, best.json and best.yaml are.
        objective: The minimized summary field.
        best: The best row (values, objective, status, ...), or None if none is feasible.
        evaluated: Evaluations run now.
        skipped: Evaluations found in grid.csv and not run again.
        stage_best: The best row of each stage (None where none is feasible).
        figures: PNG files written.
    """

    folder: Path
    objective: str
    best: dict[str, Any] | None
    evaluated: int = 0
    skipped: int = 0
    stage_best: list[dict[str, Any] | None] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)


def stages_from_task(task: Path) -> tuple[list[Stage], str | None, str | None]:
    """Stages, method and objective of a task file's ``tune:`` block (empty if none)."""
    from redopt.tuning.spec import parse_values

    data = read_task_data(task)
    block = data.get("tune") or {}
    if not isinstance(block, dict):
        raise InputError(f"{task}: field 'tune' must be a section with fields.")
    stages = []
    for number, stage in enumerate(block.get("stages") or [], start=1):
        if not isinstance(stage, dict) or not stage:
            raise InputError(f"{task}: field 'tune.stages[{number}]': expected KEY: SPEC pairs.")
        stages.append([(str(key), parse_values(spec)) for key, spec in stage.items()])
    return stages, block.get("method"), block.get("objective")


def tune(
    task: Path,
    stages: list[Stage],
    folder: Path,
    backend: Backend,
    method: str | None = None,
    objective: str | None = None,
    overrides: list[str] | None = None,
    progress: Callable[[Progress], None] | None = None,
) -> TuneResult:
    """Run the stages in order, each fixing the best values of the ones before.

    Every finished evaluation is appended to ``folder/grid.csv`` at once;
    evaluations whose task hash is already there are not run again.

    Raises:
        InputError: Bad keys, specs, or a grid.csv of another grid.
    """
    task = Path(task)
    base = list(overrides or [])
    data, _ = task_data(task, base, "planner", None)
    kind = kind_of(data)
    section = SECTION[kind]
    objective = objective or DEFAULT_OBJECTIVE[kind]
    if not stages:
        raise InputError(
            f"{task}: nothing to tune: give --grid KEY=SPEC (or --stage), or a 'tune:' block."
        )
    keys = [key for stage in stages for key, _ in stage]
    if len(set(keys)) != len(keys):
        raise InputError("a task field appears in two grids or stages: " + ", ".join(keys))
    # Fail on a bad key or value before starting any worker.
    _check(task, base, section, method, kind, stages)
    store = GridStore(folder, keys, objective)
    result = TuneResult(folder=Path(folder), objective=objective, best=None)
    known = {row["task_hash"]: row for row in store.rows}
    fixed: dict[str, Any] = {}
    fixed_per_stage: list[dict[str, Any]] = []
    run = _Run(
        task, base, method, kind, section, objective, store, known, backend, result, progress
    )
    try:
        for number, stage in enumerate(stages, start=1):
            fixed_per_stage.append(dict(fixed))
            stage_rows = run.stage(number, len(stages), stage, fixed)
            winner = _best(stage_rows)
            result.stage_best.append(winner)
            if winner is None:
                break
            fixed.update({key: winner["values"][key] for key, _ in stage})
    finally:
        store.close()
    result.best = _best(_rows(store))
    _write_best(task, base, method, section, objective, result, stages)
    from redopt.tuning.figures import stage_figures

    name = str(data.get("name", task.stem))
    result.figures = stage_figures(folder, store, stages, objective, name, fixed_per_stage)
    return result


def _check(task, base, section, method, kind, stages) -> None:
    from redopt.config import load_simulation, load_task

    load = load_simulation if kind == "simulate" else load_task
    first = [override_text(key, values[0]) for stage in stages for key, values in stage]
    load(task, base + first, method)


@dataclass
class _Run:
    """What every stage of one tuning run shares."""

    task: Path
    base: list[str]
    method: str | None
    kind: str
    section: str
    objective: str
    store: GridStore
    known: dict[str, dict[str, str]]
    backend: Backend
    result: TuneResult
    progress: Callable[[Progress], None] | None

    def stage(
        self, number: int, count: int, stage: Stage, fixed: dict[str, Any]
    ) -> list[dict[str, Any]]:
        """Evaluate one stage's product (with ``fixed`` set); its rows."""
        keys = [key for key, _ in stage]
        work, rows = [], []
        for combination in itertools.product(*(values for _, values in stage)):
            values = {**fixed, **dict(zip(keys, combination, strict=True))}
            overrides = self.base + [override_text(key, value) for key, value in values.items()]
            data, _ = task_data(self.task, overrides, self.section, self.method)
            digest = task_hash(data)
            if digest in self.known:
                rows.append(_parsed(self.known[digest], self.objective, values))
                self.result.skipped += 1
                continue
            arguments = (str(self.task), overrides, self.method, self.kind, self.objective)
            work.append((digest, arguments))
            rows.append({"values": values, "task_hash": digest, "pending": True})
        by_hash = {row["task_hash"]: row for row in rows}
        best = _value(_best(rows))
        state = Progress(number, count, len(rows) - len(work), len(rows), best)
        if self.progress is not None:
            self.progress(state)

        def record(digest: str, outcome: Outcome) -> None:
            if outcome.summary is not None and self.objective not in outcome.summary:
                numeric = sorted(
                    key
                    for key, value in outcome.summary.items()
                    if isinstance(value, (int, float)) and not isinstance(value, bool)
                )
                raise InputError(
                    f"--objective {self.objective!r} is not a field of a {self.kind} summary; "
                    f"numeric fields: {', '.join(numeric)}."
                )
            row = by_hash[digest]
            row.pop("pending", None)
            row.update(
                value=outcome.value,
                status=outcome.status,
                wall_s=outcome.wall_s,
                message=outcome.message[:300],
                stage=number,
            )
            self.store.append(
                {
                    "stage": number,
                    **row["values"],
                    self.objective: outcome.value,
                    "status": outcome.status,
                    "wall_s": round(outcome.wall_s, 4),
                    "task_hash": digest,
                    "message": row["message"],
                }
            )
            self.known[digest] = self.store.rows[-1]
            self.result.evaluated += 1
            state.done += 1
            if outcome.status == "ok" and outcome.value is not None:
                state.best = outcome.value if state.best is None else min(state.best, outcome.value)
            if self.progress is not None:
                self.progress(state)

        def crashed(digest: str, message: str) -> None:
            record(digest, Outcome(None, "crashed", 0.0, message))

        run_all(self.backend, evaluate, work, record, crashed)
        return [row for row in rows if not row.get("pending")]


def _parsed(row: dict[str, str], objective: str, values: dict[str, Any] | None = None) -> dict:
    """A grid.csv row as values: parameters, objective, status, wall time."""
    text = row[objective]
    return {
        "values": values if values is not None else {},
        "task_hash": row["task_hash"],
        "value": float(text) if _numeric(text) else None,
        "status": row["status"],
        "wall_s": float(row["wall_s"] or 0.0),
        "message": row["message"],
        "stage": int(row["stage"]),
    }


def _numeric(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def _rows(store: GridStore) -> list[dict[str, Any]]:
    """Every row of grid.csv, with its parameter values read back."""
    return [
        _parsed(row, store.objective, {k: _value_of(row[k]) for k in store.keys if row[k] != ""})
        for row in store.rows
    ]


def _value_of(text: str) -> Any:
    try:
        return float(text)
    except ValueError:
        return text


def _best(rows: list[dict[str, Any]]) -> dict[str, Any] | None:
    feasible = [r for r in rows if r.get("status") == "ok" and r.get("value") is not None]
    return min(feasible, key=lambda r: r["value"]) if feasible else None


def _value(row: dict[str, Any] | None) -> float | None:
    return None if row is None else row["value"]


def _write_best(task, base, method, section, objective, result: TuneResult, stages) -> None:
    folder = result.folder
    summary = {
        "task": str(task),
        "objective": objective,
        "stages": [{key: values for key, values in stage} for stage in stages],
        "evaluated": result.evaluated,
        "skipped": result.skipped,
        "best": None,
        "written": time.strftime("%Y-%m-%dT%H:%M:%S"),
    }
    if result.best is not None:
        best = result.best
        overrides = base + [override_text(k, v) for k, v in best["values"].items()]
        data, _ = task_data(task, overrides, section, method)
        data = absolute_references(data, task.parent)
        data.pop("tune", None)
        summary["best"] = {
            "value": best["value"],
            "values": best["values"],
            "status": best["status"],
            "stage": best["stage"],
            "task_hash": best["task_hash"],
            "overrides": overrides,
            "method": data.get(section, {}).get("method"),
        }
        text = (
            f"# The best of `redopt tune` on {task} ({objective} = {best['value']!r}).\n"
            f"# Reproduce: redopt {'simulate' if section == 'simulation' else 'plan'} "
            f"{folder / 'best.yaml'}\n"
        ) + yaml.safe_dump(data, sort_keys=False)
        atomic_file(folder / "best.yaml", text)
    atomic_file(folder / "best.json", json.dumps(summary, indent=2) + "\n")
