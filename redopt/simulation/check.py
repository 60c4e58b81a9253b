"""A simulated motion checked against the robot file's limits, like a plan.

The torque-control schemes of Chapter 3 enforce no joint limits: a run may
reach its path while a joint leaves its range or exceeds its velocity or
torque limit. The check holds every sample of the run to the limits a task
applies (``limits:``, all by default); a run beyond them by more than
``check.limit_tolerance`` is a ``limit_violation``.

The torques checked are recomputed, not taken from the log: under the
kinematic integrators the plant moves with the logged accelerations, so its
torques are Pinocchio's RNEA of the plant's model at the logged states, eq.
(1.32), whatever model the controller used (its CasADi expressions, a
mismatched model). A logged torque that differs from them is a defect of the
simulator, not of the motion: :class:`SimulationDefect`. Under the dynamic
integrator the logged torque is the input the plant's forward dynamics
integrated, and is checked as it is.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from redopt.model import Robot
from redopt.model.orientation import orientation_error
from redopt.model.robot import AppliedLimits
from redopt.paths.oriented import OrientedPath
from redopt.results import SimCheck, SimResult, SimStatus
from redopt.timing.law import DesiredTrajectory

#: How far a logged torque may be from the plant's RNEA of the logged motion, in
#: units of the joint's torque limit, before the simulator is taken to be wrong.
RECOMPUTED_TORQUE_TOLERANCE = 1e-9


class SimulationDefect(RuntimeError):
    """The simulator logged torques that its plant's dynamics do not give: a redopt bug."""


@dataclass(frozen=True)
class SimulationLimits(AppliedLimits):
    """The limits of the robot file a simulation is held to, and the tolerance.

    Attributes:
        tolerance: Relative excess over a limit that fails (of the smallest
            range's width for joint positions).
    """

    tolerance: float = 0.01


def _worst(robot: Robot, values: np.ndarray, t: np.ndarray, limits=None, unit=""):
    """The largest value, and where: the joint by name, the time, and its limit."""
    sample, joint = np.unravel_index(int(np.argmax(values)), values.shape)
    worst = float(values[sample, joint])
    if not worst > 0:
        return worst, ""
    where = f"{robot.joint_label(joint)} at t = {t[sample]:.4f} s"
    if limits is not None:
        where += f" (limit {limits[joint]:.4g} {unit})"
    return worst, where


def plant_torques(robot: Robot, result: SimResult, integrator: str) -> np.ndarray:
    """The torques the plant ``robot`` applied along ``result`` [Nm], shape (K, n).

    RNEA of the plant's model at the logged q, qd, qdd (kinematic integrators,
    which move the plant with qdd), or the logged torque (the dynamic
    integrator's input, held over each period).

    Raises:
        SimulationDefect: A logged torque is not the plant's.
    """
    if integrator == "dynamic":
        return result.tau
    recomputed = robot.inverse_dynamics_along(result.q, result.qd, result.qdd)
    gap = np.abs(recomputed - result.tau) / robot.limits.torque
    if gap.size and not float(gap.max()) <= RECOMPUTED_TORQUE_TOLERANCE:  # also nan
        sample, joint = np.unravel_index(int(np.nanargmax(gap)), gap.shape)
        raise SimulationDefect(
            f"the simulation logged {result.tau[sample, joint]:.6g} Nm for "
            f"{robot.joint_label(joint)} at t = {result.t[sample]:.4f} s, but the plant's "
            f"dynamics (RNEA at the logged state) give {recomputed[sample, joint]:.6g} Nm: "
            "the controller's model of the plant or the simulator is wrong"
        )
    return recomputed


def check_simulation(
    robot: Robot, result: SimResult, limits: SimulationLimits, integrator: str = "kinematic"
) -> SimCheck:
    """The limit ratios of every sample of ``result`` (none if it has no samples).

    Args:
        robot: The plant.
        result: Its logged motion.
        limits: The limits it is held to.
        integrator: How the plant moved (``simulation.integrator``): the torques
            checked are recomputed from it (:func:`plant_torques`).

    Raises:
        SimulationDefect: A logged torque is not the plant's.
    """
    if len(result.t) == 0:
        return SimCheck(0.0, 0.0, 0.0, "", "", "", [], tolerance=limits.tolerance)
    joint_limits = robot.limits
    lower, upper = joint_limits.position_lower, joint_limits.position_upper
    outside = np.maximum(np.maximum(lower - result.q, result.q - upper), 0.0)
    velocity_limits, torque_limits = limits.velocity_limits(robot), limits.torque_limits(robot)
    velocity = np.abs(result.qd) / velocity_limits
    torque = np.abs(plant_torques(robot, result, integrator)) / torque_limits
    position_violation, worst_position = _worst(robot, outside, result.t)
    velocity_ratio, worst_velocity = _worst(robot, velocity, result.t, velocity_limits, "rad/s")
    torque_ratio, worst_torque = _worst(robot, torque, result.t, torque_limits, "Nm")
    return SimCheck(
        max_position_violation_rad=position_violation,
        max_velocity_ratio=velocity_ratio,
        max_torque_ratio=torque_ratio,
        worst_position=worst_position,
        worst_velocity=worst_velocity,
        worst_torque=worst_torque,
        final_joint_velocity=[float(v) for v in result.qd[-1]],
        position_checked=limits.position,
        velocity_checked=limits.velocity,
        torque_checked=limits.torque,
        tolerance=limits.tolerance,
        position_allowance_rad=float(limits.tolerance * np.min(upper - lower)),
    )


def checked(
    robot: Robot, result: SimResult, limits: SimulationLimits, integrator: str = "kinematic"
) -> SimResult:
    """``result`` with its check, and status ``limit_violation`` if an ok run breaks a limit."""
    check = check_simulation(robot, result, limits, integrator)
    status, message = result.status, result.message
    if status == SimStatus.OK and check.violations:
        status = SimStatus.LIMIT_VIOLATION
        message = "the motion breaks the robot's limits: " + "; ".join(check.violations)
    return dataclasses.replace(result, check=check, status=status, message=message)


def orientation_errors(robot: Robot, desired: DesiredTrajectory, result: SimResult):
    """The orientation error of every sample [rad] (None for a position task).

    The angle between the desired orientation at the sample's arc length and
    the end effector's, from the rotation matrices (or tool axes) of the
    robot's forward kinematics, not from the controller's chart.
    """
    path = desired.path.path
    if not isinstance(path, OrientedPath):
        return None
    if len(result.t) == 0:
        return np.zeros(0)
    sigma = np.asarray(desired.law.evaluate(result.t)[0], float)
    wanted = path.orientation(desired.path.parameter(sigma))
    _, rotations = robot.end_effector_poses(result.q)
    kind = path.task.kind
    reached = rotations if kind == "pose" else rotations @ path.task.tool_axis
    return np.array([orientation_error(kind, w, r) for w, r in zip(wanted, reached, strict=True)])
