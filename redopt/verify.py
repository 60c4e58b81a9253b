"""Independent checks of a plan: recompute torques and path errors densely.

Nothing here uses toppra or the scheme that made the plan: the joint path and
s(t) are resampled at several points per grid interval, torques come from
Pinocchio's RNEA, task positions from forward kinematics.
"""

from __future__ import annotations

import numpy as np

from redopt.model import Robot
from redopt.model.orientation import orientation_error as orientation_angle
from redopt.paths import CartesianPath
from redopt.paths.oriented import OrientedPath
from redopt.results import JointPath, PathMotion, PlanCheck, TimeParameterization, Trajectory
from redopt.timing import ToppSettings
from redopt.tolerances import CHECK_DENSITY, LIMIT_TOLERANCE, PATH_TOLERANCE_M


def check_plan(
    robot: Robot,
    path: CartesianPath,
    joint_path: JointPath,
    timing: TimeParameterization,
    settings: ToppSettings,
    density: int = CHECK_DENSITY,
    tolerance: float = LIMIT_TOLERANCE,
    path_tolerance_m: float = PATH_TOLERANCE_M,
    orientation_tolerance_rad: float = 1e-4,
) -> PlanCheck:
    """Torque and velocity ratios to the applied limits, joint range excess, path error [m].

    For an oriented path, the orientation error [rad] is the angle between the
    desired and the reached rotation (or tool axis), from the rotation
    matrices: not from the coordinates step 1 integrated.
    """
    s, sd, sdd = timing.dense_samples(density)
    q, qd, qdd = PathMotion(joint_path, timing, robot).states_along(s, sd, sdd)
    rates = None
    if settings.torque_rate is not None:
        rates = torque_rates(robot, joint_path, timing, density)
    return check_motion(
        robot, path, settings, s, q, qd, qdd, rates, tolerance, path_tolerance_m,
        orientation_tolerance_rad, sd,
    )  # fmt: skip


def check_motion(
    robot: Robot,
    path: CartesianPath,
    settings: ToppSettings,
    s: np.ndarray,
    q: np.ndarray,
    qd: np.ndarray,
    qdd: np.ndarray,
    torque_rates: np.ndarray | None = None,
    tolerance: float = LIMIT_TOLERANCE,
    path_tolerance_m: float = PATH_TOLERANCE_M,
    orientation_tolerance_rad: float = 1e-4,
    sd: np.ndarray | None = None,
) -> PlanCheck:
    """The check of :func:`check_plan` on a motion sampled densely: s, q, qd, qdd (and s-dot).

    Torques come from Pinocchio's RNEA at the samples, task positions from
    its forward kinematics; ``torque_rates`` [Nm/s] are the motion's own
    (shape (T - 1, n)), when a bound applies.
    """
    tau = robot.inverse_dynamics_along(q, qd, qdd)
    torque_ratio = float(np.max(np.abs(tau) / settings.torque_limits(robot)))
    velocity_ratio = float(np.max(np.abs(qd) / settings.velocity_limits(robot)))
    beyond = _beyond_the_thesis(robot, settings, q, qd, qdd)
    if torque_rates is not None:
        limits = settings.torque_rate_limits(robot)
        beyond["max_torque_rate_ratio"] = float(np.max(torque_rates / limits))
    lower, upper = robot.limits.position_lower, robot.limits.position_upper
    margin = tolerance * (upper - lower)
    excess = np.maximum(lower - margin - q, q - upper - margin)
    worst_sample, worst_joint = np.unravel_index(np.argmax(excess), excess.shape)
    positions, rotations = robot.end_effector_poses(q)
    reached = positions[:, robot.rows]
    desired = path.position(s)[:, : len(robot.rows)]
    path_error = float(np.max(np.linalg.norm(reached - desired, axis=1)))
    orientation_error = None
    if isinstance(path, OrientedPath):
        kind = path.task.kind
        wanted = path.orientation(s)
        got = rotations if kind == "pose" else rotations @ path.task.tool_axis
        orientation_error = max(
            orientation_angle(kind, w, g) for w, g in zip(wanted, got, strict=True)
        )
    return PlanCheck(
        samples=len(s),
        max_torque_ratio=torque_ratio,
        max_velocity_ratio=velocity_ratio,
        max_path_error_m=path_error,
        torque_checked=settings.torque,
        velocity_checked=settings.velocity,
        tolerance=tolerance,
        path_tolerance_m=path_tolerance_m,
        max_position_excess_rad=float(max(excess[worst_sample, worst_joint], 0.0)),
        position_checked=settings.position,
        worst_position=f"{robot.joint_label(worst_joint)} (at s = {s[worst_sample]:.3f})",
        min_range_margin_rad=range_margin(robot, q),
        max_orientation_error_rad=orientation_error,
        orientation_tolerance_rad=orientation_tolerance_rad,
        s_range=(float(np.min(s)), float(np.max(s))),
        min_s_rate=None if sd is None else float(np.min(sd)),
        **beyond,
    )


def torque_rates(
    robot: Robot, joint_path: JointPath, timing: TimeParameterization, density: int
) -> np.ndarray:
    """|d tau_i / dt| [Nm/s] as finite differences of RNEA torques, shape (T - 1, n).

    The motion is sampled at ``density`` equal steps in time per interval of
    ``timing``: a controller's view of the torques, with no use of the
    program's own rate expressions.
    """
    t = timing.uniform_times(density)
    tau = PathMotion(joint_path, timing, robot).torque(t)
    return np.abs(np.diff(tau, axis=0)) / np.diff(t)[:, None]


def _beyond_the_thesis(robot, settings, q, qd, qdd) -> dict:
    """Ratios to the joint acceleration and path-point limits, where they apply.

    The path point's velocity and acceleration come from Pinocchio's frame
    kinematics at (q, qd, qdd), not from step 2's coefficients.
    """
    figures: dict = {"acceleration_checked": settings.acceleration}
    if settings.acceleration:
        limits = settings.acceleration_limits(robot)
        figures["max_acceleration_ratio"] = float(np.max(np.abs(qdd) / limits))
    if settings.path_limited:
        velocity, acceleration = robot.point_motion(q, qd, qdd)
        if settings.path_speed is not None:
            speed = np.linalg.norm(velocity, axis=1)
            figures["max_path_speed_ratio"] = float(np.max(speed) / settings.path_speed)
        if settings.path_acceleration is not None:
            norm = np.linalg.norm(acceleration, axis=1)
            figures["max_path_acceleration_ratio"] = float(
                np.max(norm) / settings.path_acceleration
            )
    return figures


def range_margin(robot: Robot, q: np.ndarray) -> float | None:
    """The smallest distance of any joint to its range's ends over the samples q [rad].

    Negative when a joint leaves its range; None when no joint has a range
    (continuous joints only).
    """
    lower, upper = robot.limits.position_lower, robot.limits.position_upper
    bounded = np.isfinite(lower) & np.isfinite(upper)
    if not bounded.any():
        return None
    return float(np.min(np.minimum(q - lower, upper - q)[:, bounded]))


def sample_trajectory(
    robot: Robot, joint_path: JointPath, timing: TimeParameterization, rows: int
) -> Trajectory:
    """The planned motion at ``rows`` instants uniform in time over [0, t_f]."""
    t = np.linspace(0.0, timing.duration, rows)
    s, sd, sdd = timing.sample_in_time(t)
    q, qd, qdd = PathMotion(joint_path, timing, robot).states_along(s, sd, sdd)
    tau = robot.inverse_dynamics_along(q, qd, qdd)
    return Trajectory(t=t, s=s, sd=sd, sdd=sdd, q=q, qd=qd, qdd=qdd, tau=tau)
