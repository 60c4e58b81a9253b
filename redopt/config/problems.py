"""Plain problems from validated task files, one builder per problem kind.

Each builder takes a :class:`~redopt.config.source.TaskSource` and returns
the problem the numerical code solves; :data:`redopt.catalog.PROBLEM_KINDS`
registers them. Sizes are checked against the robot here and in
:mod:`redopt.config.checks`, so the numerical code receives arrays of the
right shape.
"""

from __future__ import annotations

import numpy as np

from redopt.catalog import SCHEMES
from redopt.config.budget import MAX_CHECK_SAMPLES, within
from redopt.config.checks import checked_path_task, joint_vector, task_robot
from redopt.config.gains import diagonal, scheme_params
from redopt.config.path_optimum import (
    PATH_ONLY,
    path_collocation_settings,
    refuse_given,
    schemes_run,
    unsupported_by_optimum,
)
from redopt.config.source import TaskSource
from redopt.config.task import TaskFile
from redopt.errors import InputError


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
    robot, cartesian_path, q0, auto = checked_path_task(
        source, task, task_robot(source, task.robot)
    )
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
        collocation=path_collocation_settings(source, task),
        schemes=tuple(source.with_method(name).build() for name in schemes_run(task)),
        optimum_s=task.check.optimum_s,
        unsupported_by_optimum=tuple(unsupported_by_optimum(task)),
    )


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
    q0 = joint_vector(source, "q0", task.q0, robot)
    spec = task.goal
    if spec.position is not None and len(spec.position) != robot.m:
        raise InputError(
            f"{source.path}: field 'goal.position' has {len(spec.position)} coordinates but the "
            f"task of robot {robot.name!r} ({robot.task_name}) has {robot.m}."
        )
    goal = Goal(
        position=None if spec.position is None else np.array(spec.position, float),
        q=None if spec.q is None else joint_vector(source, "goal.q", spec.q, robot),
    )
    c = task.collocation
    refuse_given(
        source, c, PATH_ONLY,
        "applies to the path optimum (a task with a 'path'); a point-to-point task's "
        "collocation starts from its own guesses (collocation.starts)",
    )  # fmt: skip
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
