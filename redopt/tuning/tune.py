"""Staged parameter grids over any task field (§2.4): run, record, resume, pick the best.

A grid point is the task source with its values set (in memory, no YAML
text); its digest keys grid.csv, so a run resumes where it stopped, and the
best point's source is written out whole as best.yaml.
"""

from __future__ import annotations

import itertools
import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from redopt.catalog import PATH_TASK, PROBLEM_KINDS, SCHEMES
from redopt.config.budget import MAX_GRID_POINTS
from redopt.config.source import Overrides, TaskSource
from redopt.config.task import TaskFile
from redopt.errors import InputError
from redopt.executor import Backend, run_all
from redopt.file_output import write_file
from redopt.folders import FolderLock
from redopt.planner import plan
from redopt.runs.evaluate import Outcome, evaluate
from redopt.tuning.figures import stage_figures, trials_figure
from redopt.tuning.progress import Progress
from redopt.tuning.spec import parse_values
from redopt.tuning.store import GridStore, best_row
from redopt.tuning.study import StudySettings, run_study

Stage = list[tuple[str, list[Any]]]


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
        statuses: The statuses of grid.csv's rows counted, and a message quoted.
        warnings: Best values that lie on the edge of their grid, in words: the
            optimum may lie beyond it.
        info: A sampled search's study: its name, storage and sampler.
    """

    folder: Path
    objective: str
    best: dict[str, Any] | None
    evaluated: int = 0
    skipped: int = 0
    stage_best: list[dict[str, Any] | None] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)
    statuses: str = ""
    warnings: list[str] = field(default_factory=list)
    info: dict[str, Any] = field(default_factory=dict)


def edge_warnings(stages: list[Stage], stage_best: list[dict[str, Any] | None]) -> list[str]:
    """A note for each stage's best value that is its grid's smallest or largest number."""
    notes = []
    for number, (stage, best) in enumerate(zip(stages, stage_best, strict=False), start=1):
        if best is None:
            continue
        for key, values in stage:
            numbers = [v for v in values if isinstance(v, int | float) and not isinstance(v, bool)]
            if len(numbers) < 3 or len(numbers) != len(values):
                continue
            value = best["values"][key]
            low, high = min(numbers), max(numbers)
            if value in (low, high) and not (value == 0 and low == 0):
                side = "largest" if value == high else "smallest"
                notes.append(
                    f"stage {number}: the best {key} = {value:g} is the {side} value of its "
                    f"grid [{low:g}, {high:g}]; the optimum may lie beyond it, widen the grid"
                )
    return notes


def stages_of(source: TaskSource) -> tuple[list[Stage], str | None, str | None]:
    """Stages, method and objective of a task's ``tune:`` block (empty if none)."""
    block = source.data.get("tune") or {}
    if not isinstance(block, dict):
        raise InputError(f"{source.path}: field 'tune' must be a section with fields.")
    stages = []
    for number, stage in enumerate(block.get("stages") or [], start=1):
        if not isinstance(stage, dict) or not stage:
            raise InputError(
                f"{source.path}: field 'tune.stages[{number}]': expected KEY: SPEC pairs."
            )
        stages.append([(str(key), parse_values(spec)) for key, spec in stage.items()])
    return stages, block.get("method"), block.get("objective")


def stages_from_task(task: Path | str) -> tuple[list[Stage], str | None, str | None]:
    """Stages, method and objective of a task file's ``tune:`` block (empty if none)."""
    return stages_of(TaskSource.from_file(task))


#: Objective names that stand for a summary field.
OBJECTIVE_ALIASES = {"gap": "gap_percent"}


def with_path_optimum(source: TaskSource) -> TaskSource:
    """The source with ``check.optimum_s`` set, planning the path optimum once if it is not.

    Every evaluation's summary then has ``gap_percent``, its t_f over the
    optimum along the same path, in %.

    Raises:
        InputError: Not a path task, or its path optimum failed.
    """
    if source.kind != PATH_TASK:
        raise InputError(
            f"{source.path}: objective 'gap' is a path plan's gap to the path optimum; this "
            "task has no path."
        )
    if source.validated(TaskFile).check.optimum_s is not None:
        return source
    optimum = plan(source.with_method("collocation").build())
    if optimum.status != "ok":
        raise InputError(
            f"{source.path}: objective 'gap' needs the path optimum, which failed "
            f"({optimum.status}: {optimum.message}); give check.optimum_s instead."
        )
    return source.with_overrides({"check.optimum_s": optimum.duration_s})


def _scheme_of_grid(source: TaskSource, keys: list[str]) -> TaskSource:
    """The scheme a grid tunes, when the task runs ``auto`` and the grid is one scheme's.

    Auto is the path optimum seeded by the three schemes (or the fastest of
    them), so a grid over ``planner.acc.*`` would mostly report another
    method's time: such a grid runs ACC alone.
    """
    planner = source.data.get("planner")
    method = planner.get("method", "auto") if isinstance(planner, dict) else "auto"
    if source.kind != PATH_TASK or method != "auto":
        return source
    schemes = {key.split(".")[1] for key in keys if key.startswith("planner.")} & set(SCHEMES)
    return source.with_method(schemes.pop()) if len(schemes) == 1 else source


def _without_fallback(source: TaskSource) -> TaskSource:
    """The task with ACC's damping fallback off, unless the task sets it.

    A grid point that fell back to a stronger damping would report the result
    of parameters other than its own.
    """
    planner = source.data.get("planner")
    acc = planner.get("acc") if isinstance(planner, dict) else None
    if source.kind != PATH_TASK or (isinstance(acc, dict) and "fallback_D" in acc):
        return source
    return source.with_overrides({"planner.acc.fallback_D": []})


def tune(
    task: TaskSource | Path | str,
    stages: list[Stage],
    folder: Path,
    backend: Backend,
    method: str | None = None,
    objective: str | None = None,
    overrides: Overrides = None,
    progress: Callable[[Progress], None] | None = None,
    max_points: int = MAX_GRID_POINTS,
    study: StudySettings | None = None,
) -> TuneResult:
    """Run the stages in order, each fixing the best values of the ones before.

    Every finished evaluation is appended to ``folder/grid.csv`` at once;
    evaluations whose task digest is already there are not run again. With
    ``study`` (a sampler other than the grid), the stages' fields are one
    search space sampled by Optuna instead (:mod:`redopt.tuning.study`).

    Args:
        task: The task (a source, or a file read once).
        stages: Each a list of (dotted key, values); a stage is their product.
        folder: Where grid.csv, best.json, best.yaml and the figures go.
        backend: Where evaluations run.
        method: The scheme of every evaluation (else the task's).
        objective: Summary field to minimize (else the kind's default).
        overrides: Set before the grid's values.
        progress: Called with counts as evaluations finish.
        max_points: The most grid points, over all stages, this run may evaluate.
        study: A sampled search's settings (None: the grid).

    Raises:
        InputError: Bad keys, specs, a grid larger than ``max_points``, a
            grid.csv of another grid, or a folder another run is writing.
    """
    if not isinstance(task, TaskSource):
        task = TaskSource.from_file(task)
    base = _without_fallback(task.with_overrides(overrides).with_method(method))
    objective = OBJECTIVE_ALIASES.get(objective, objective)
    objective = objective or PROBLEM_KINDS.entries[base.kind].objective
    if objective == "gap_percent":
        base = with_path_optimum(base)
    if not stages:
        raise InputError(
            f"{task.path}: nothing to tune: give --grid KEY=SPEC (or --stage), or a 'tune:' block."
        )
    keys = [key for stage in stages for key, _ in stage]
    base = _scheme_of_grid(base, keys)
    if len(set(keys)) != len(keys):
        raise InputError("a task field appears in two grids or stages: " + ", ".join(keys))
    sizes = [math.prod(len(values) for _, values in stage) for stage in stages]
    if study is not None:
        # Fail on a bad key or value before starting any worker.
        base.with_overrides({key: values[0] for stage in stages for key, values in stage}).build()
        result = TuneResult(folder=Path(folder), objective=objective, best=None)
        run_study(base, stages, Path(folder), backend, objective, study, result, progress)
        _write_best(base, objective, result, stages)
        store = GridStore(folder, keys, objective)
        try:
            rows = store.all_parsed()
        finally:
            store.close()
        figure = trials_figure(folder, rows, objective, base.name, study.sampler)
        result.figures = [figure] if figure is not None else []
        return result
    if sum(sizes) > max_points:
        shapes = "; ".join(
            f"stage {number}: " + " x ".join(str(len(values)) for _, values in stage)
            for number, stage in enumerate(stages, start=1)
        )
        raise InputError(
            f"the grid has {sum(sizes):,} points ({shapes}); redopt evaluates at most "
            f"{max_points:,} in one run. Give coarser SPECs, split it into stages, or pass "
            "--max-points to allow more."
        )
    # Fail on a bad key or value before starting any worker.
    base.with_overrides({key: values[0] for stage in stages for key, values in stage}).build()
    with FolderLock(Path(folder), "tune"), backend.kept() as backend:  # one run per folder
        store = GridStore(folder, keys, objective)
        result = TuneResult(folder=Path(folder), objective=objective, best=None)
        run = _Run(base, objective, store, backend, result, progress)
        fixed: dict[str, Any] = {}
        fixed_per_stage: list[dict[str, Any]] = []
        try:
            for number, stage in enumerate(stages, start=1):
                fixed_per_stage.append(dict(fixed))
                winner = best_row(run.stage(number, len(stages), stage, fixed))
                result.stage_best.append(winner)
                if winner is None:
                    break
                fixed.update({key: winner["values"][key] for key, _ in stage})
        finally:
            store.close()
        result.best = best_row(store.all_parsed())
        result.statuses = store.failure_summary()
        result.warnings = edge_warnings(stages, result.stage_best)
        _write_best(base, objective, result, stages)
        result.figures = stage_figures(folder, store, stages, objective, base.name, fixed_per_stage)
    return result


@dataclass
class _Run:
    """What every stage of one tuning run shares."""

    base: TaskSource
    objective: str
    store: GridStore
    backend: Backend
    result: TuneResult
    progress: Callable[[Progress], None] | None

    def stage(
        self, number: int, count: int, stage: Stage, fixed: dict[str, Any]
    ) -> list[dict[str, Any]]:
        """Evaluate one stage's product (with ``fixed`` set); its rows."""
        known = {row["task_hash"]: row for row in self.store.rows}
        keys = [key for key, _ in stage]
        work, rows = [], []
        for combination in itertools.product(*(values for _, values in stage)):
            values = {**fixed, **dict(zip(keys, combination, strict=True))}
            point = self.base.with_overrides(values)
            digest = point.digest()
            if digest in known:
                rows.append(self.store.parsed(known[digest], values))
                self.result.skipped += 1
                continue
            work.append((digest, (point, self.objective)))
            rows.append({"values": values, "task_hash": digest, "pending": True})
        by_hash = {row["task_hash"]: row for row in rows}
        best = best_row(rows)
        state = Progress(number, count, len(rows) - len(work), len(rows), best and best["value"])
        if self.progress is not None:
            self.progress(state)

        def record(digest: str, outcome: Outcome) -> None:
            summary = outcome.summary
            if summary is not None and self.objective not in summary.as_dict():
                raise InputError(
                    f"--objective {self.objective!r} is not a field of a {self.base.command} "
                    f"summary; numeric fields: {', '.join(summary.numeric_fields())}."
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


def _write_best(base: TaskSource, objective: str, result: TuneResult, stages) -> None:
    folder = result.folder
    summary = {
        "task": str(base.path),
        "objective": objective,
        "stages": [{key: values for key, values in stage} for stage in stages],
        "evaluated": result.evaluated,
        "skipped": result.skipped,
        "best": None,
        "warnings": result.warnings,
        "written": time.strftime("%Y-%m-%dT%H:%M:%S"),
        **result.info,
    }
    if result.best is not None:
        best = result.best
        point = base.with_overrides(best["values"])
        summary["best"] = {
            "value": best["value"],
            "values": best["values"],
            "status": best["status"],
            "stage": best["stage"],
            "task_hash": best["task_hash"],
            "overrides": {key: value for key, value in point.overrides},
            "method": (point.data.get(point.section) or {}).get("method"),
        }
        header = (
            f"# The best of `redopt tune` on {base.path} ({objective} = {best['value']!r}).\n"
            f"# Reproduce: redopt {point.command} {folder / 'best.yaml'}\n"
        )
        write_file(folder / "best.yaml", point.to_yaml(header, drop=("tune",)))
    write_file(folder / "best.json", json.dumps(summary, indent=2) + "\n")
