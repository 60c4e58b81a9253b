"""Sampled searches on Optuna (TPE or random) over a tune block's fields, resumable.

Where a grid evaluates every point, a sampler draws ``trials`` points from
the same fields, all stages at once:

* ``start:stop:step`` becomes the interval [start, last value] (integers
  when start and step are integers), ``log:start:stop:count`` the same
  interval on a log scale, and a list its values (a categorical choice).
* The study lives in Optuna's storage: ``sqlite:///<folder>/study.db`` by
  default, or any RDB URL, which several machines (each running
  ``redopt tune`` with the same ``--storage`` and study name) share. A run
  asks for trials until the study holds ``trials`` evaluated ones, so the
  same command resumes a stopped run, and the machines of a shared study
  split the budget.
* Every evaluation is appended to the folder's grid.csv as the grid's are,
  and best.json and best.yaml hold the study's best trial (from any machine).
* A trial whose plan is not ok (infeasible, a limit violation, an error) is
  recorded in grid.csv with its status and told to Optuna as failed: TPE
  then models the feasible trials only. It counts toward ``trials``.
* A trial interrupted (Ctrl-C, SIGTERM) is told as failed without a status
  (its ``redopt_interrupted_by`` attribute says by what) and gets a grid.csv
  row of status ``interrupted``; it does not count, and a resumed run draws
  again. One of a killed run (still "running" in the storage,
  its process gone) is settled by the next run on the same host: completed
  from grid.csv if its evaluation was recorded there, else failed.

Optuna is an optional extra: ``pip install 'redopt[tune]'``.
"""

from __future__ import annotations

import json
import math
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from redopt import interrupts
from redopt.errors import InputError
from redopt.executor import Backend, run_all
from redopt.folders import FolderLock
from redopt.runs.evaluate import Outcome, evaluate
from redopt.tuning.progress import Progress
from redopt.tuning.space import space_of
from redopt.tuning.store import GridStore
from redopt.tuning.trials import (
    DIGEST,
    FULL,
    OWNER,
    best_of,
    counted,
    settle_interrupted,
    settle_stale,
    taken_before,
    tell_from_row,
    this_owner,
)

#: Samplers ``redopt tune --sampler`` takes (``grid`` is :mod:`.tune`'s own).
SAMPLERS = ("grid", "tpe", "random")


def _sampler(name: str, seed: int | None):
    import optuna

    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed)
    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    raise InputError(f"--sampler {name!r}: expected one of {', '.join(SAMPLERS)}.")


def _import_optuna():
    try:
        import optuna
    except ImportError:
        raise InputError(
            "--sampler tpe and random need Optuna: pip install 'redopt[tune]' (or optuna)."
        ) from None
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


@dataclass
class StudySettings:
    """How a sampled search runs.

    Attributes:
        sampler: ``tpe`` or ``random``.
        trials: Evaluated trials the study should hold when the run ends.
        storage: An Optuna storage URL (None: SQLite in the tuning folder).
        seed: The sampler's seed (None: random). A resumed run seeds with
            ``seed + trials already finished``, so it does not draw the same points again.
        name: The study's name (None: ``<task name>-<sampler>``).
    """

    sampler: str = "tpe"
    trials: int = 100
    storage: str | None = None
    seed: int | None = None
    name: str | None = None


def stage_budgets(stages: list[list[tuple[str, list[Any]]]], trials: int) -> list[int]:
    """Trials per stage, in proportion to the stages' grid sizes (at least one each)."""
    sizes = [math.prod(len(values) for _, values in stage) for stage in stages]
    if trials < len(stages):
        raise InputError(
            f"--trials {trials}: at least one per stage ({len(stages)} stages) is needed."
        )
    budgets = [max(1, math.floor(trials * size / sum(sizes))) for size in sizes]
    budgets[-1] += trials - sum(budgets)
    while budgets[-1] < 1:  # the floors of the first stages took too much
        largest = budgets.index(max(budgets[:-1]))
        budgets[largest] -= 1
        budgets[-1] += 1
    return budgets


def run_study(
    base,
    stages: list[list[tuple[str, list[Any]]]],
    folder: Path,
    backend: Backend,
    objective: str,
    settings: StudySettings,
    result,
    progress: Callable[[Any], None] | None = None,
) -> None:
    """Run (or resume) a sampled search; fills ``result`` (a TuneResult) in place.

    Each stage is one study, sampled with the best values of the stages before
    it fixed (as the grid does); the trials are split among the stages in
    proportion to their grid sizes (:func:`stage_budgets`).
    """
    optuna = _import_optuna()
    storage = settings.storage or f"sqlite:///{(Path(folder) / 'study.db').resolve()}"
    name = settings.name or f"{base.name}-{settings.sampler}"
    budgets = stage_budgets(stages, settings.trials)
    keys = [key for stage in stages for key, _ in stage]
    # A storage given is opened before the folder is made: a bad one creates nothing.
    storage_object = None if settings.storage is None else _open_storage(optuna, storage)
    with FolderLock(Path(folder), "tune"), backend.kept() as backend:
        storage_object = storage_object or _open_storage(optuna, storage)
        store = GridStore(folder, keys, objective)
        fixed: dict[str, Any] = {}
        names = []
        try:
            for number, (stage, budget) in enumerate(zip(stages, budgets, strict=True), start=1):
                study_name = name if len(stages) == 1 else f"{name}-stage{number}"
                names.append(study_name)
                study, fixed = _open_study(
                    optuna, study_name, storage_object, base, stage, objective, fixed
                )
                run = _StageRun(base, study, stage, fixed, number, len(stages), budget)
                best = run.run(store, backend, objective, settings, result, progress)
                result.stage_best.append(best)
                if best is None:
                    break
                fixed = dict(best["values"])
        finally:
            store.close()
        found = [row for row in result.stage_best if row is not None]
        result.best = min(found, key=lambda row: row["value"]) if found else None
        result.statuses = store.failure_summary()
        result.info = {
            "study": ", ".join(names),
            "storage": storage,
            "sampler": settings.sampler,
            "trials_per_stage": budgets,
        }


def _open_storage(optuna, url: str):
    """Optuna's RDB storage at ``url``, or an InputError that says why it cannot be opened."""
    for delay in (0.1, 0.3, 1.0, None):
        try:
            return optuna.storages.RDBStorage(url)
        except Exception as exc:  # noqa: BLE001 - a bad URL, not a database, an unreachable server
            reason = str(exc).splitlines()[0][:200]
            # Two runs creating one new SQLite storage race on its schema: try again.
            if delay is None or not any(w in reason for w in ("UNIQUE", "locked", "exists")):
                break
            time.sleep(delay)
    raise InputError(
        f"--storage {url!r}: cannot open an Optuna study storage there ({reason}). Give an "
        "RDB URL such as sqlite:///path/to/study.db (its folder must exist and be writable) "
        "or postgresql://user@host/db."
    )


def _open_study(optuna, name, storage, base, stage, objective, fixed):
    """The stage's study (created, or loaded), and the fixed values it was made with.

    The first run to open a stage's study records the values of the earlier
    stages it fixed; a later run (a resume, another machine) adopts them, so
    every machine of a shared study samples the same stage.
    """
    space = space_of([stage])
    record = json.dumps(
        {"space": [d.as_dict() for d in space], "objective": objective, "task": base.digest()},
        sort_keys=True,
    )
    study = optuna.create_study(
        study_name=name, storage=storage, direction="minimize", load_if_exists=True
    )
    recorded = study.user_attrs.get("redopt_space")
    if recorded is None:
        study.set_user_attr("redopt_space", record)
        study.set_user_attr("redopt_fixed", json.dumps(fixed))
        # The objective's name, which optuna-dashboard shows instead of "Objective 0"
        # (an experimental Optuna API: its warning is not the user's concern).
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            study.set_metric_names([objective])
    elif recorded != record:
        raise InputError(
            f"study {name!r} in {storage.url} was made for another task, space or objective; "
            "give another --study name or --out folder (or remove study.db to start again)."
        )
    return study, json.loads(study.user_attrs.get("redopt_fixed", "{}"))


@dataclass
class _StageRun:
    """One stage's study: ask trials as workers free up, record and tell each."""

    base: Any
    study: Any
    stage: list[tuple[str, list[Any]]]
    fixed: dict[str, Any]
    number: int
    stages: int
    budget: int

    def run(self, store, backend, objective, settings, result, progress):
        """Evaluate until the study holds ``budget`` counted trials; the stage's best row."""
        from optuna.trial import TrialState

        study, base = self.study, self.base
        distributions = {d.key: d.distribution() for d in space_of([self.stage])}
        known = {row["task_hash"]: row for row in store.rows}
        settle_stale(study, known, store)
        finished = [t for t in study.get_trials(deepcopy=False) if counted(t)]
        seed = None if settings.seed is None else settings.seed + len(finished)
        study.sampler = _sampler(settings.sampler, seed)
        best = best_of(study, self.fixed)
        state = Progress(
            self.number, self.stages, len(finished), self.budget, best and best["value"]
        )
        if progress is not None:
            progress(state)
        pending: dict[str, Any] = {}

        def ask() -> tuple[str, tuple] | None:
            """A new trial to evaluate, or None (a repeat, told from grid.csv)."""
            if taken_before(study, math.inf) >= self.budget:
                return FULL  # held already: asking would leave a trial that is not evaluated
            trial = study.ask(distributions)
            # Owned at once: a run killed from here on leaves a trial the next one settles.
            trial.set_user_attr(OWNER, this_owner())
            if taken_before(study, trial.number) >= self.budget:
                # Runs sharing the storage hold the whole budget already: this one
                # is not evaluated (failed without a status: not counted).
                study.tell(trial, state=TrialState.FAIL)
                return FULL
            point = base.with_overrides({**self.fixed, **trial.params})
            digest = point.digest()
            trial.set_user_attr(DIGEST, digest)
            if digest in known or digest in pending:  # drawn before: a repeat
                row = known.get(digest)
                if row is None:  # the same point is being evaluated: ask again
                    study.tell(trial, state=TrialState.FAIL)
                    return None
                tell_from_row(study, trial, store.parsed(row))
                result.skipped += 1
                state.done += 1
                return None
            pending[digest] = trial
            return digest, (point, objective)

        def trials():
            """The next trial to evaluate, asked when a worker is free."""
            while state.done + len(pending) < self.budget:
                # A Ctrl-C waits until the trial is asked and listed in ``pending``.
                with interrupts.deferred():
                    item = ask()
                if item is FULL:
                    return
                if item is not None:
                    yield item

        def record(digest: str, outcome: Outcome) -> None:
            with interrupts.deferred():  # grid.csv and the storage agree
                _record(digest, outcome)

        def _record(digest: str, outcome: Outcome) -> None:
            trial = pending.pop(digest)
            store.append(
                {
                    "stage": self.number,
                    **self.fixed,
                    **trial.params,
                    objective: outcome.value,
                    "status": outcome.status,
                    "wall_s": round(outcome.wall_s, 4),
                    "task_hash": digest,
                    "message": outcome.message[:300],
                }
            )
            known[digest] = store.rows[-1]
            tell_from_row(study, trial, store.parsed(store.rows[-1]))
            result.evaluated += 1
            state.done += 1
            if outcome.status == "ok" and outcome.value is not None:
                state.best = outcome.value if state.best is None else min(state.best, outcome.value)
            if progress is not None:
                progress(state)

        def crashed(digest: str, message: str) -> None:
            record(digest, Outcome(None, "crashed", 0.0, message))

        try:
            run_all(backend, evaluate, trials(), record, crashed)
        except KeyboardInterrupt as stop:
            with interrupts.deferred():
                settle_interrupted(
                    study, store, pending, {"stage": self.number, **self.fixed}, stop
                )
            raise
        finally:
            # Trials asked but not evaluated (an interrupt): failed, not counted.
            with interrupts.deferred():
                for trial in pending.values():
                    study.tell(trial, state=TrialState.FAIL)
        best = best_of(study, self.fixed)
        if best is not None:
            best["stage"] = self.number
        return best
