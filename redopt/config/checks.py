"""A task's checks against its robot: sizes, limits, the path and the start point.

The checks take the task's :class:`~redopt.model.Robot`, or, for a DH robot
whose checks need no model (:func:`check_path_task_without_model`), its
:class:`~redopt.model.dh_chain.DHChain`: both answer ``n``, ``m``, ``limits``,
``joint_numbers``, ``joint_label``, f(q) and J(q).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from redopt.catalog import SCHEMES
from redopt.config.budget import MAX_CHECK_SAMPLES, MAX_SIMULATION_STEPS, within
from redopt.config.gains import scheme_params
from redopt.config.path_optimum import schemes_run
from redopt.config.paths import build_orientation, build_path
from redopt.config.robots import load_dh_chain, load_robot, resolve_robot_reference
from redopt.config.source import TaskSource
from redopt.config.task import AutoQ0Spec, TaskFile
from redopt.errors import InputError


def task_robot(source: TaskSource, reference: str):
    """The robot a task names, loaded (a path relative to the task, or a shipped name)."""
    return load_robot(resolve_robot_reference(reference, source.path))


def joint_vector(source: TaskSource, field: str, values, robot) -> np.ndarray:
    """``values`` as one angle per active joint [rad], or an InputError naming ``field``."""
    q = np.array(values, float)
    if q.shape != (robot.n,):
        raise InputError(
            f"{source.path}: field '{field}' has {q.size} values but robot {robot.name!r} has "
            f"{robot.n} active joints: give one angle [rad] per active joint."
        )
    return q


def check_idle_joints(source, robot, q0: np.ndarray) -> None:
    """An InputError for joints that cannot move the task point, with the line to add.

    A joint whose column of J is zero at q0 and at random postures near it
    (for example a last joint spinning about the tool axis, under a position
    task) only drifts in the null space: the schemes' null-space terms then
    move it without bound. It belongs in the robot file's ``frozen:``.
    """
    # Three postures around q0, fixed and unlike each other (no random generator to load).
    offsets = 0.3 * np.sin(np.outer(np.arange(1, 4), np.arange(1, robot.n + 1)) * 1.7)
    postures = [q0, *(q0 + offset for offset in offsets)]
    norms = np.array([np.linalg.norm(robot.jacobian(q), axis=0) for q in postures])
    scale = max(float(norms.max()), 1e-300)
    idle = [i for i in range(robot.n) if np.all(norms[:, i] < 1e-9 * scale)]
    if not idle:
        return
    numbers = getattr(robot, "joint_numbers", list(range(1, robot.n + 1)))
    frozen = ", ".join(f"{numbers[i]}: {q0[i]:.6g}" for i in idle)
    names = ", ".join(robot.joint_label(i) for i in idle)
    raise InputError(
        f"{source.path}: {names} of robot {robot.name!r} cannot move the task point "
        f"(its Jacobian column is zero), so it would only drift in the null space. Freeze "
        f"it in the robot file ({robot.source}): frozen: {{{frozen}}}"
    )


def check_start(source, field, q0, robot, cartesian_path, tolerance_m, on_path=True) -> None:
    """Q0's size, the path's dimension, and (``on_path``) f(q0) = x(0) within tolerance.

    Raises:
        InputError: One of them does not hold.
    """
    joint_vector(source, field, q0, robot)
    check_idle_joints(source, robot, np.asarray(q0, float))
    if cartesian_path.dim != robot.m:
        raise InputError(
            f"{source.path}: field 'path' is {cartesian_path.dim}-dimensional but the task of "
            f"robot {robot.name!r} ({robot.task_name}) has {robot.m} coordinates."
        )
    start, reached = cartesian_path.position(0.0), robot.forward_kinematics(q0)
    gap = float(np.linalg.norm(start - reached))
    if on_path and gap > tolerance_m:
        raise InputError(
            f"{source.path}: the path starts at x(0) = {np.round(start, 6).tolist()} m but q0 "
            f"puts the end effector at f(q0) = {np.round(reached, 6).tolist()} m, "
            f"{gap * 1e3:.3f} mm away; expected at most {tolerance_m * 1e3:g} mm (fields "
            "'path' and 'q0', or 'start_tolerance_m')."
        )


def check_acceleration_limits(source: TaskSource, robot) -> None:
    """An InputError if ``limits.acceleration`` is on and an active joint has no bound."""
    missing = [
        number
        for number, bound in zip(
            getattr(robot, "joint_numbers", range(1, robot.n + 1)),
            robot.limits.acceleration,
            strict=True,
        )
        if not np.isfinite(bound)
    ]
    if missing:
        names = ", ".join(str(number) for number in missing)
        raise InputError(
            f"{source.path}: field 'limits.acceleration' is true, but joints {names} of robot "
            f"{robot.name!r} have no acceleration limit: give each an 'acceleration' [rad/s^2] "
            f"in the robot file ({robot.source}), e.g. joints: {{{missing[0]}: "
            "{acceleration: 10}}, or set limits.acceleration: false."
        )


def check_torque_rate(source: TaskSource, task: TaskFile, robot) -> None:
    """A torque-rate bound: one value or one per active joint, and what it combines with."""
    rate = task.limits.torque_rate
    where = f"{source.path}: field 'limits.torque_rate'"
    if isinstance(rate, list) and len(rate) != robot.n:
        raise InputError(
            f"{where} has {len(rate)} values but robot {robot.name!r} has {robot.n} active "
            "joints: give one bound [Nm/s] for all joints, or one per active joint."
        )
    if not task.topp.rest_to_rest:
        raise InputError(
            f"{where} needs topp.rest_to_rest: true (the third-order motion starts and ends "
            "at rest, with the static torques)."
        )
    others = [
        name
        for name, value in (
            ("limits.acceleration", task.limits.acceleration),
            ("limits.path_speed", task.limits.path_speed),
            ("limits.path_acceleration", task.limits.path_acceleration),
            ("topp.refine_tolerance", task.topp.refine_tolerance),
        )
        if value not in (None, False)
    ]
    if others:
        raise InputError(
            f"{where} cannot be combined with {', '.join(others)} yet: the third-order step 2 "
            "enforces torque, joint velocity and torque-rate bounds. Remove one of them."
        )


class CheckedPathTask(NamedTuple):
    """A path task's pieces that :func:`checked_path_task` checked against its robot."""

    robot: Any
    path: Any
    q0: np.ndarray
    auto: AutoQ0Spec | None


def checked_path_task(source: TaskSource, task: TaskFile, robot) -> CheckedPathTask:
    """A path task's robot checks: its path, orientation rows, limits and start point.

    Args:
        source: The task.
        task: Its validated model.
        robot: Its :class:`~redopt.model.Robot`, or (for the checks alone, with no
            orientation rows) its :class:`~redopt.model.dh_chain.DHChain`.

    Raises:
        InputError: One of them does not hold.
    """
    intervals = task.topp.gridpoints or round(1.0 / task.planner.ds)
    if task.topp.refine_tolerance is not None:
        intervals = max(intervals, task.topp.max_gridpoints - 1)
    intervals = min(intervals * 2**task.topp.regrid, max(intervals, task.topp.max_gridpoints - 1))
    within(
        source.path,
        "check.density x TOPP grid intervals (topp.gridpoints, or 1/planner.ds, or "
        "topp.max_gridpoints with refine_tolerance; times 2^topp.regrid)",
        task.check.density * intervals,
        MAX_CHECK_SAMPLES,
        "check samples",
    )
    auto = task.q0.auto if isinstance(task.q0, AutoQ0Spec) else None
    # Q0's size first: ``path.start: auto`` begins at f(q0).
    q_start = None if auto else joint_vector(source, "q0", task.q0, robot)
    origin = None if q_start is None else robot.forward_kinematics(q_start)
    cartesian_path = build_path(task.path, source.path, origin)
    robot, cartesian_path = with_orientation(source, task, robot, cartesian_path, q_start)
    if auto is not None:
        steps = auto.max_time / auto.dt
        within(source.path, "q0.auto.max_time / q0.auto.dt", steps, MAX_SIMULATION_STEPS, "steps")
    if task.limits.acceleration:
        check_acceleration_limits(source, robot)
    if task.limits.torque_rate is not None:
        check_torque_rate(source, task, robot)
    field = "q0.auto.seed" if auto else "q0"
    q0 = np.array(auto.seed, float) if auto else q_start
    check_start(source, field, q0, robot, cartesian_path, task.start_tolerance_m, auto is None)
    return CheckedPathTask(robot, cartesian_path, q0, auto)


def check_path_task_without_model(source: TaskSource) -> tuple[TaskFile, Any] | None:
    """Every check :func:`build_path_problem` makes, against a DH chain: no model is built.

    A DH table's kinematics need no Pinocchio model (:mod:`redopt.model.dh_chain`),
    so ``redopt validate`` checks such a task in a fraction of the time.

    Returns:
        The validated task and its :class:`~redopt.model.dh_chain.DHChain`, or None
        when a check needs the model built: a URDF robot, orientation rows,
        ``q0: auto``, or the path optimum (method ``collocation``).

    Raises:
        InputError: A check does not hold.
    """
    task = source.validated(TaskFile)
    needs_model = (
        task.path.orientation is not None
        or isinstance(task.q0, AutoQ0Spec)
        or task.planner.method == "collocation"
    )
    chain = None if needs_model else load_dh_chain(resolve_robot_reference(task.robot, source.path))
    if chain is None:
        return None
    checked_path_task(source, task, chain)
    for name in (task.planner.method, *schemes_run(task)):
        if name in SCHEMES:
            named = source.with_method(name)
            scheme_params(named, named.validated(TaskFile), chain.n, chain.m)
    return task, chain


def with_orientation(source: TaskSource, task, robot, cartesian_path, q_start):
    """The robot and path with the task's ``path.orientation`` rows (m = 5 or 6), if any.

    Raises:
        InputError: The task has more coordinates than the robot has active joints.
    """
    if task.path.orientation is not None:
        # On use: the module loads Pinocchio, which a DH task's checks do without.
        from redopt.paths.oriented import OrientedPath

        orientation, end = build_orientation(task.path.orientation, source.path, robot, q_start)
        robot = robot.with_orientation(orientation)
        cartesian_path = OrientedPath(cartesian_path, orientation, end)
    if robot.m > robot.n:
        field = "path.orientation" if task.path.orientation is not None else "robot"
        raise InputError(
            f"{source.path}: field {field!r}: the task has m = {robot.m} coordinates but robot "
            f"{robot.name!r} has {robot.n} active joints; redundancy resolution needs at least "
            "as many joints as task coordinates (n >= m). Drop orientation rows (m = 5 keeps "
            "only the tool axis), or use a robot file with more active joints (fewer frozen)."
        )
    return robot, cartesian_path


def path_origin(source: TaskSource, robot, q0) -> np.ndarray | None:
    """f(q0), where ``path.start: auto`` begins (None if q0 has the wrong size)."""
    q0 = np.asarray(q0, float)
    return robot.forward_kinematics(q0) if q0.shape == (robot.n,) else None
