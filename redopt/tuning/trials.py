"""Which trials of a study count toward its budget, and who holds the running ones.

A trial records its owner (``host:pid``) and its task digest as user
attributes, and, once evaluated, its status. Evaluated trials count, feasible
or not; a trial interrupted fails without a status and does not. Runs that
share a storage take their trials from one budget (:func:`taken_before`).
"""

from __future__ import annotations

import math
import os
import socket
import time
from datetime import datetime
from typing import Any

from redopt import interrupts
from redopt.tuning.store import INTERRUPTED, GridStore

#: User attributes of a trial: who asked it, its evaluation's status, its task's digest.
OWNER, STATUS, DIGEST = "redopt_owner", "redopt_status", "redopt_task_hash"
#: User attribute of a trial stopped by Ctrl-C or SIGTERM: by what (it has no STATUS).
INTERRUPTED_BY = "redopt_interrupted_by"


def this_owner() -> str:
    """This run's owner attribute: ``host:pid``."""
    return f"{socket.gethostname()}:{os.getpid()}"


def alive(owner: str) -> bool:
    """Whether the run ``owner`` still runs (another host's is taken to)."""
    host, _, pid = owner.rpartition(":")
    if host != socket.gethostname():
        return True  # another machine's: not ours to settle
    try:
        os.kill(int(pid), 0)
    except (ValueError, ProcessLookupError):
        return False
    except PermissionError:
        return True
    return True


#: What ``ask`` returns once the study's budget is taken (by this run or others).
FULL = object()


def taken_before(study, number: int) -> int:
    """Trials of the study that hold a share of the budget before trial ``number``.

    Counted (evaluated) trials, and the running trials asked before it by a
    live run (this one or another sharing the storage). The earlier trial
    wins a race, so runs sharing a storage together evaluate the budget.
    """
    from optuna.trial import TrialState

    taken = 0
    for trial in study.get_trials(deepcopy=False):
        if counted(trial):
            taken += 1
        elif trial.state == TrialState.RUNNING and trial.number < number:
            owner = trial.user_attrs.get(OWNER)
            taken += owner is None or alive(owner)  # None: asked just now, owner not yet set
    return taken


def counted(trial) -> bool:
    """A finished trial that counts toward the budget: evaluated, feasible or not."""
    from optuna.trial import TrialState

    return trial.state == TrialState.COMPLETE or (
        trial.state == TrialState.FAIL and STATUS in trial.user_attrs
    )


def tell_from_row(study, trial, row: dict[str, Any]) -> None:
    """Tell a trial what its grid.csv row says: its objective, or failed (counted).

    ``trial`` is a Trial of this run, or a stale trial's number: a stale one
    carries no status attribute, so a failed one is not counted and is drawn again.
    """
    from optuna.trial import TrialState

    if not isinstance(trial, int):
        trial.set_user_attr(STATUS, row["status"])
    if row["status"] == "ok" and row["value"] is not None and math.isfinite(row["value"]):
        study.tell(trial, row["value"])
    else:
        study.tell(trial, state=TrialState.FAIL)


def settle_interrupted(
    study, store: GridStore, pending: dict[str, Any], row: dict[str, Any], stop: BaseException
) -> None:
    """The trials under way when a run is stopped: failed, marked by what, and in grid.csv.

    Told as failed without a status, they do not count toward the budget, and
    a later run draws again; their grid.csv rows (status ``interrupted``, the
    stage's ``row`` fields and the trial's parameters) are a record only.
    """
    from optuna.trial import TrialState

    how = "terminated (SIGTERM)" if isinstance(stop, interrupts.Terminated) else "interrupted"
    for digest, trial in pending.items():
        trial.set_user_attr(INTERRUPTED_BY, how)
        store.append(
            {
                **row,
                **trial.params,
                "status": INTERRUPTED,
                "task_hash": digest,
                "message": f"the run was {how} during this trial; it does not count toward "
                "--trials, and a later run draws again",
            }
        )
        study.tell(trial, state=TrialState.FAIL)
    pending.clear()


#: A running trial with no owner this long after it was asked is a killed run's [s].
UNOWNED_STALE_S = 10.0


def _older_than(trial, seconds: float) -> bool:
    started = trial.datetime_start
    return started is not None and (datetime.now() - started).total_seconds() > seconds


def _owner_of(study, trial) -> str | None:
    """The owner of a running trial; None if its run was killed before it could name it.

    A run names its trial right after asking it (and the sampler drawing its
    values): a trial unnamed for :data:`UNOWNED_STALE_S` was asked by a run
    killed in between. One asked just now is waited for, so that a run
    resuming at once after such a kill settles it too. The wait is bounded by
    this host's clock as well: another host's clock may run ahead of it.
    """
    deadline = time.monotonic() + UNOWNED_STALE_S
    while (
        trial.user_attrs.get(OWNER) is None
        and not _older_than(trial, UNOWNED_STALE_S)
        and time.monotonic() < deadline
    ):
        time.sleep(0.1)
        trial = study.get_trials(deepcopy=False)[trial.number]
    return trial.user_attrs.get(OWNER)


def settle_stale(study, known: dict[str, dict[str, str]], store: GridStore) -> None:
    """Finish the running trials of this host's dead runs (a kill): from grid.csv, or failed."""
    from optuna.trial import TrialState

    for trial in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        owner = _owner_of(study, trial)
        if owner is not None and alive(owner):
            continue
        if study.get_trials(deepcopy=False)[trial.number].state != TrialState.RUNNING:
            continue  # finished by its run while we waited for its name
        row = known.get(trial.user_attrs.get(DIGEST, ""))
        if row is not None and row["status"] == "ok":
            tell_from_row(study, trial.number, store.parsed(row))
        else:
            study.tell(trial.number, state=TrialState.FAIL)


def best_of(study, fixed: dict[str, Any]) -> dict[str, Any] | None:
    """The study's best trial as a grid row (values, value, status, stage, task_hash)."""
    from optuna.trial import TrialState

    complete = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    if not complete:
        return None
    best = min(complete, key=lambda t: t.value)
    digest = best.user_attrs.get(DIGEST, "")
    return {
        "values": {**fixed, **best.params},
        "value": best.value,
        "status": "ok",
        "stage": 1,
        "task_hash": digest,
        "trial": best.number,
    }
