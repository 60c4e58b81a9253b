"""Plain problems from validated task files, one builder per problem kind.

Each builder takes a :class:`~redopt.config.source.TaskSource` and returns
the problem the numerical code solves; :data:`redopt.catalog.PROBLEM_KINDS`
registers them. Sizes are checked against the robot here, so the numerical
code receives arrays of the right shape.
"""

from __future__ import annotations

import numpy as np

from redopt.catalog import SCHEMES
from redopt.config.budget import MAX_CHECK_SAMPLES, MAX_SIMULATION_STEPS, within
from redopt.config.gains import diagonal, scheme_params
from redopt.config.path_optimum import path_collocation_settings, schemes_run
from redopt.config.paths import build_orientation, build_path
from redopt.config.robots import load_robot, resolve_robot_reference
from redopt.config.source import TaskSource
from redopt.config.task import AutoQ0Spec, TaskFile
from redopt.errors import InputError
from redopt.paths.oriented import OrientedPath


def task_robot(source: TaskSource, reference: str):
    """The robot a task names, loaded (a path relative to the task, or a shipped name)."""
    return load_robot(resolve_robot_reference(reference, source.path))


def _joint_vector(source: TaskSource, field: str, values, robot) -> np.ndarray:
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
    rng = np.random.default_rng(0)
    postures = [q0] + [q0 + rng.normal(scale=0.3, size=robot.n) for _ in range(3)]
    norms = np.array([np.linalg.norm(robot.jacobian(q), axis=0) for q in postures])
    scale = max(float(norms.max()), 1e-300)
    idle = [i for i in range(robot.n) if np.all(norms[:, i] < 1e-9 * scale)]
    if not idle:
        return
    numbers = getattr(robot, "joint_numbers", list(range(1, robot.n + 1)))
    frozen = ", ".join(f"{numbers[i]}: {q0[i]:.6g}" for i in idle)
    names = ", ".join(f"{numbers[i]} ('{robot.model.names[i + 1]}')" for i in idle)
    raise InputError(
        f"{source.path}: joint {names} of robot {robot.name!r} cannot move the task point "
        f"(its Jacobian column is zero), so it would only drift in the null space. Freeze "
        f"it in the robot file ({robot.source}): frozen: {{{frozen}}}"
    )


def check_start(source, field, q0, robot, cartesian_path, tolerance_m, on_path=True) -> None:
    """Q0's size, the path's dimension, and (``on_path``) f(q0) = x(0) within tolerance.

    Raises:
        InputError: One of them does not hold.
    """
    _joint_vector(source, field, q0, robot)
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


def applied_limits(limits) -> dict:
    """The fields of :class:`~redopt.model.limits.AppliedLimits` a task's ``limits:`` sets."""
    return {
        "torque": limits.torque,
        "velocity": limits.velocity,
        "position": limits.position,
        "torque_scale": limits.torque_scale,
        "velocity_scale": limits.velocity_scale,
    }


def topp_settings(task: TaskFile):
    """What step 2 enforces, from ``topp`` and ``limits``."""
    from redopt.timing import ToppSettings

    limits = task.limits
    return ToppSettings(
        gridpoints=task.topp.gridpoints,
        **applied_limits(limits),
        acceleration=limits.acceleration,
        acceleration_scale=limits.acceleration_scale,
        path_speed=limits.path_speed,
        path_acceleration=limits.path_acceleration,
        torque_rate=(
            None
            if limits.torque_rate is None
            else tuple(np.atleast_1d(np.asarray(limits.torque_rate, float)).tolist())
        ),
        rate_intervals=task.topp.rate_intervals,
        sd_start=task.topp.sd_start,
        sd_end=task.topp.sd_end,
        refine_tolerance=task.topp.refine_tolerance,
        max_gridpoints=task.topp.max_gridpoints,
        regrid=task.topp.regrid,
        duration=task.topp.duration,
    )


def build_path_problem(source: TaskSource):
    """The :class:`~redopt.planner.PlanningProblem` of a path task."""
    from redopt.problem import PlanningProblem
    from redopt.redundancy.params import InitialSearchSettings, JointRanges

    task = source.validated(TaskFile)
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
    robot = task_robot(source, task.robot)
    auto = task.q0.auto if isinstance(task.q0, AutoQ0Spec) else None
    origin = None if auto else path_origin(source, robot, task.q0)
    cartesian_path = build_path(task.path, source.path, origin)
    q_start = None if auto else np.asarray(task.q0, float)
    robot, cartesian_path = with_orientation(source, task, robot, cartesian_path, q_start)
    if auto is not None:
        steps = auto.max_time / auto.dt
        within(source.path, "q0.auto.max_time / q0.auto.dt", steps, MAX_SIMULATION_STEPS, "steps")
    if task.limits.acceleration:
        check_acceleration_limits(source, robot)
    if task.limits.torque_rate is not None:
        check_torque_rate(source, task, robot)
    field = "q0.auto.seed" if auto else "q0"
    q0 = np.array(auto.seed if auto else task.q0, float)
    check_start(source, field, q0, robot, cartesian_path, task.start_tolerance_m, auto is None)
    acc = task.planner.acc
    initial_search = None
    if auto is not None:
        initial_search = InitialSearchSettings(
            seed=q0,
            gamma=acc.gamma if auto.gamma is None else auto.gamma,
            q_gamma=acc.q_gamma,
            delta1=acc.delta1_max if auto.delta1 is None else auto.delta1,
            damping=diagonal(source, "q0.auto.D", auto.D, robot.n),
            kp=diagonal(source, "q0.auto.kp", auto.kp, robot.m),
            kd=diagonal(source, "q0.auto.kd", auto.kd, robot.m),
            epsilon=auto.epsilon,
            settle_time=auto.settle_time,
            dt=auto.dt,
            max_time=auto.max_time,
            tolerance_m=auto.tolerance_m,
        )
    optimum = task.planner.method not in SCHEMES
    return PlanningProblem(
        name=task.name,
        robot=robot,
        path=cartesian_path,
        q0=q0,
        method=task.planner.method,
        params=None if optimum else scheme_params(source, task, robot.n, robot.m),
        ds=task.planner.ds,
        topp=topp_settings(task),
        min_singular_value=task.planner.min_singular_value,
        check_density=task.check.density,
        limit_tolerance=task.check.limit_tolerance,
        path_tolerance_m=task.check.path_tolerance_m,
        orientation_tolerance_rad=task.check.orientation_tolerance_rad,
        joint_ranges=JointRanges(
            gain=task.planner.joint_ranges.gain, buffer=task.planner.joint_ranges.buffer
        ),
        initial_search=initial_search,
        source=source,
        collocation=(
            path_collocation_settings(source, task)
            if task.planner.method == "collocation"
            else None
        ),
        schemes=tuple(source.with_method(name).build() for name in schemes_run(task)),
        optimum_s=task.check.optimum_s,
    )


def with_orientation(source: TaskSource, task, robot, cartesian_path, q_start):
    """The robot and path with the task's ``path.orientation`` rows (m = 5 or 6), if any.

    Raises:
        InputError: The task has more coordinates than the robot has active joints.
    """
    if task.path.orientation is not None:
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


def build_point_to_point_problem(source: TaskSource):
    """The :class:`~redopt.collocation.plan.PointToPointProblem` of a goal task."""
    from redopt.collocation import CollocationSettings, Goal
    from redopt.collocation.plan import PointToPointProblem

    task = source.validated(TaskFile)
    beyond = [
        f"limits.{name}"
        for name in ("acceleration", "path_speed", "path_acceleration", "torque_rate")
        if getattr(task.limits, name) not in (None, False)
    ]
    if beyond:
        raise InputError(
            f"{source.path}: field '{beyond[0]}' applies to path tasks (step 2); the "
            "collocation of a goal task enforces torque and velocity limits only: remove it."
        )
    robot = task_robot(source, task.robot)
    q0 = _joint_vector(source, "q0", task.q0, robot)
    spec = task.goal
    if spec.position is not None and len(spec.position) != robot.m:
        raise InputError(
            f"{source.path}: field 'goal.position' has {len(spec.position)} coordinates but the "
            f"task of robot {robot.name!r} ({robot.task_name}) has {robot.m}."
        )
    goal = Goal(
        position=None if spec.position is None else np.array(spec.position, float),
        q=None if spec.q is None else _joint_vector(source, "goal.q", spec.q, robot),
    )
    c = task.collocation
    intervals = max([c.intervals, *c.refine])
    fields = "check.density x collocation intervals (collocation.intervals, refine)"
    within(source.path, fields, task.check.density * intervals, MAX_CHECK_SAMPLES, "check samples")
    settings = CollocationSettings(
        transcription=c.transcription,
        intervals=c.intervals,
        refine=tuple(c.refine),
        starts=c.starts,
        seed=c.seed,
        max_cpu_s=c.max_cpu_s,
        max_wall_s=c.max_wall_s,
        ipopt=dict(c.ipopt),
        interval_bounds=c.interval_bounds,
        auto_refine=c.auto_refine,
        hessian=c.hessian,
        jobs=c.jobs,
    )
    return PointToPointProblem(
        name=task.name,
        robot=robot,
        q0=q0,
        goal=goal,
        topp=topp_settings(task),
        collocation=settings,
        method=task.planner.method,
        check_density=task.check.density,
        limit_tolerance=task.check.limit_tolerance,
        goal_tolerance=task.check.goal_tolerance,
        source=source,
    )
