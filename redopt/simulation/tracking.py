"""A planned motion executed by a joint controller on a simulated robot (issue 17, item 3).

The plan gives desired joint positions, velocities and accelerations at a
controller's rate (:mod:`redopt.export`). At each period the controller
computes a torque from its own model of the robot, which may differ from
the plant's (a model mismatch); the torque is held over the period (zero-order
hold), clipped to the plant's torque limits, and the plant's forward
dynamics (Pinocchio's ABA) are integrated by RK4.

Controllers:
    computed_torque: tau = M^(q) (qdd_d + Kd (qd_d - qd) + Kp (q_d - q)) + n^(q, qd),
        with the controller's model (^).
    pd: tau = tau_d + diag(M^(q_d)) (Kp (q_d - q) + Kd (qd_d - qd)), with tau_d
        the controller's model's inverse dynamics of the desired motion (a
        feed-forward, so that a perfect model tracks exactly) and independent
        joint loops whose gains are scaled by each joint's own inertia, so that
        Kp and Kd mean the same [1/s^2, 1/s] for both controllers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from redopt.model import Robot

#: Controllers :func:`track` runs.
CONTROLLERS = ("computed_torque", "pd")


@dataclass
class TrackingResult:
    """What the plant did under the controller.

    Attributes:
        t: Control instants [s], shape (K + 1,).
        q, qd: The plant's joint positions [rad] and velocities [rad/s] at them.
        tau: The torques applied over each period [Nm], shape (K, n).
        joint_error: ||q_d - q|| at each instant [rad].
        cartesian_error: ||f(q_d) - f(q)|| of the task point at each instant [m].
        saturated: Share of the periods in which a torque hit its limit.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    joint_error: np.ndarray
    cartesian_error: np.ndarray
    saturated: float

    @property
    def max_cartesian_error_m(self) -> float:
        """Largest task-point error over the motion [m]."""
        return float(self.cartesian_error.max())

    @property
    def mean_cartesian_error_m(self) -> float:
        """Task-point error averaged over the control instants [m]."""
        return float(self.cartesian_error.mean())

    @property
    def max_joint_error_rad(self) -> float:
        """Largest joint-space error over the motion [rad]."""
        return float(self.joint_error.max())


def track(
    plant: Robot,
    model: Robot,
    t: np.ndarray,
    q_d: np.ndarray,
    qd_d: np.ndarray,
    qdd_d: np.ndarray,
    controller: str = "computed_torque",
    kp: float | np.ndarray = 400.0,
    kd: float | np.ndarray = 40.0,
    substeps: int = 4,
    torque_limits: np.ndarray | None = None,
) -> TrackingResult:
    """Run ``controller`` (with ``model``) on ``plant`` along a desired motion.

    Args:
        plant: The simulated robot.
        model: The controller's robot model (``plant`` itself for no mismatch, or
            e.g. ``plant.with_scaled_inertia(1.1)``).
        t: Control instants [s], uniform, shape (K + 1,); the plant starts at
            the desired state of t[0].
        q_d: Desired joint positions at ``t`` (active joints) [rad], shape (K + 1, n).
        qd_d: Desired joint velocities [rad/s], same shape.
        qdd_d: Desired joint accelerations [rad/s^2], same shape.
        controller: One of :data:`CONTROLLERS`.
        kp: Position gain [1/s^2] (a number, or one per joint).
        kd: Velocity gain [1/s].
        substeps: RK4 steps per control period.
        torque_limits: The plant's torque limits [Nm] (default: its own).
    """
    if controller not in CONTROLLERS:
        raise ValueError(f"controller {controller!r}: expected one of {', '.join(CONTROLLERS)}")
    limits = plant.limits.torque if torque_limits is None else np.asarray(torque_limits, float)
    kp = np.broadcast_to(np.asarray(kp, float), (plant.n,))
    kd = np.broadcast_to(np.asarray(kd, float), (plant.n,))
    q, qd = q_d[0].copy(), qd_d[0].copy()
    rows_q, rows_qd, rows_tau = [q.copy()], [qd.copy()], []
    saturated = 0
    for k in range(len(t) - 1):
        error, error_rate = q_d[k] - q, qd_d[k] - qd
        if controller == "computed_torque":
            command = qdd_d[k] + kd * error_rate + kp * error
            tau = model.inverse_dynamics(q, qd, command)
        else:
            inertia = np.diag(model.mass_matrix(q_d[k]))
            feedback = inertia * (kp * error + kd * error_rate)
            tau = model.inverse_dynamics(q_d[k], qd_d[k], qdd_d[k]) + feedback
        clipped = np.clip(tau, -limits, limits)
        saturated += bool(np.any(clipped != tau))
        h = (t[k + 1] - t[k]) / substeps
        for _ in range(substeps):
            q, qd, _ = plant.rk4_step(q, qd, h, clipped)
        rows_q.append(q.copy())
        rows_qd.append(qd.copy())
        rows_tau.append(clipped)
    q_all, qd_all = np.array(rows_q), np.array(rows_qd)
    reached = plant.end_effector_poses(q_all)[0][:, plant.rows]
    desired = plant.end_effector_poses(q_d)[0][:, plant.rows]
    return TrackingResult(
        t=np.asarray(t, float),
        q=q_all,
        qd=qd_all,
        tau=np.array(rows_tau),
        joint_error=np.linalg.norm(q_d - q_all, axis=1),
        cartesian_error=np.linalg.norm(desired - reached, axis=1),
        saturated=saturated / max(1, len(t) - 1),
    )
