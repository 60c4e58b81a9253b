"""The settings of ``method: collocation`` on a path task (the path optimum), and of auto."""

from __future__ import annotations

from redopt.catalog import SCHEMES
from redopt.collocation.settings import CollocationSettings
from redopt.config.budget import MAX_CHECK_SAMPLES, within
from redopt.config.source import TaskSource
from redopt.config.task import TaskFile
from redopt.errors import InputError

#: The finest mesh the path optimum's settling may refine to (its check's size).
MAX_INTERVALS = 400

#: ``collocation`` fields that shape the point-to-point solver only.
POINT_TO_POINT_ONLY = ("transcription", "starts", "seed", "interval_bounds", "auto_refine")

#: ``collocation`` fields that shape the path optimum only.
PATH_ONLY = ("warm_starts", "barriers")


def path_collocation_settings(source: TaskSource, task: TaskFile):
    """The path optimum's mesh and IPOPT settings, or an InputError for what does not apply.

    ``method: collocation`` is the path optimum; ``method: auto`` (a task
    without a method) too, where the task has nothing it does not support
    (otherwise auto keeps the best two-step plan and says why, from
    :func:`unsupported_by_optimum`); a named scheme has none (None).

    The first mesh is ``collocation.intervals`` (50 unless given); without a
    ``refine`` list, the winner is solved again on twice the intervals, and
    finer only where its dense check asks for it (a path error, or a limit
    exceeded by more than a tightening fixes).
    """
    method = task.planner.method
    if method in SCHEMES or (method == "auto" and unsupported_by_optimum(task)):
        return None
    c = task.collocation
    refuse_given(
        source, c, POINT_TO_POINT_ONLY,
        "applies to a point-to-point task (a 'goal'); along a path, collocation is seeded by "
        "the two-step plans (collocation.warm_starts) on its own transcription",
    )  # fmt: skip
    unsupported = unsupported_by_optimum(task)
    if unsupported:
        field, reason = unsupported[0]
        raise InputError(
            f"{source.path}: field '{field}' {reason}, which the path optimum (method "
            "collocation) does not support yet: plan it with pgv, wpv or acc."
        )
    refine = tuple(c.refine)
    if any(b != 2 * a for a, b in zip((c.intervals, *refine), refine, strict=False)):
        raise InputError(
            f"{source.path}: field 'collocation.refine' is {list(refine)}: along a path each "
            f"mesh doubles the last (from collocation.intervals = {c.intervals}), e.g. "
            f"[{2 * c.intervals}, {4 * c.intervals}]."
        )
    fields = "check.density x collocation intervals (collocation.intervals, refine)"
    most = max(c.intervals, *refine, MAX_INTERVALS)
    within(source.path, fields, task.check.density * most, MAX_CHECK_SAMPLES, "check samples")
    return CollocationSettings(
        intervals=c.intervals,
        refine=refine,
        max_intervals=max(MAX_INTERVALS, c.intervals, *refine),
        max_cpu_s=c.max_cpu_s,
        budget_cpu_s=c.budget_cpu_s,
        max_wall_s=c.max_wall_s,
        ipopt=dict(c.ipopt),
        hessian="exact" if c.hessian == "auto" else c.hessian,
        jobs=c.jobs,
        barriers=tuple(dict.fromkeys(c.barriers)),
    )


def refuse_given(source: TaskSource, collocation, names: tuple[str, ...], why: str) -> None:
    """An InputError naming the first of ``collocation``'s fields ``names`` the file sets."""
    given = [name for name in names if name in collocation.model_fields_set]
    if given:
        raise InputError(f"{source.path}: field 'collocation.{given[0]}' {why}: remove it.")


def unsupported_by_optimum(task: TaskFile) -> list[tuple[str, str]]:
    """(field, what it asks) of each setting of ``task`` the path optimum does not support."""
    return [
        (field, reason)
        for field, reason, applies in (
            ("limits.torque_rate", "bounds torque rates", task.limits.torque_rate is not None),
            ("topp.duration", "prescribes the motion time", task.topp.duration is not None),
            ("topp.rest_to_rest", "starts or ends in motion", not task.topp.rest_to_rest),
        )
        if applies
    ]


def schemes_run(task: TaskFile) -> tuple[str, ...]:
    """The two-step schemes a method runs first: all (auto), the warm starts (collocation)."""
    method = task.planner.method
    if method in SCHEMES:
        return ()
    return SCHEMES.names() if method == "auto" else tuple(task.collocation.warm_starts)
