"""A planned motion at a controller's rate: exact period, URDF joint names, ROS layout.

The planners' own time-uniform ``trajectory.csv`` is sampled at (N - 1) / t_f,
a rate no controller runs at. An export samples the planner's own
interpolation (step 2's s(t) on step 1's spline, or the collocation's
polynomials) at exactly ``rate`` Hz, from t = 0 to the last sample at the
motion's end:

* t_f is rounded up to a whole number of periods, K / rate, and the motion is
  slowed uniformly by c = K / (rate t_f) >= 1 (at most one period, 0.26 % of
  Table 2.1's 0.3846 s at 1 kHz). Velocities scale by 1/c and accelerations
  by 1/c^2, so velocity limits still hold, and each torque moves toward the
  static torque g(q): tau_c = g + (tau - g) / c^2. The first and the last
  sample are the plan's ends, at rest for rest-to-rest plans.
* Every joint of the robot file is listed by its URDF (or DH) name, in the
  file's order; a frozen joint holds its fixed position, with zero velocity
  and acceleration and the effort that holds it there.
* Efforts are recomputed by recursive Newton-Euler (Pinocchio) on the robot
  file's whole model at each exported sample, so they are the torques that
  realise exactly the exported positions, velocities and accelerations.

Formats: ``csv`` (one row per sample), ``json`` (arrays and metadata),
``ros``, a trajectory_msgs/msg/JointTrajectory (ROS 2) as YAML, and
``rosbag2``, a bag folder in MCAP storage (:mod:`redopt.rosbag`).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from redopt.errors import InputError
from redopt.plan_folder import load_result
from redopt.results.planned import PlannedMotion
from redopt.ros_yaml import follow_joint_trajectory_goal_yaml, joint_trajectory_yaml

#: Export formats and the suffix of the file (or folder) each writes.
FORMATS = {
    "csv": ".csv",
    "json": ".json",
    "ros": "_ros.yaml",
    "goal": "_goal.yaml",
    "rosbag2": "_rosbag2",
}
#: The formats written as a folder (a rosbag2 bag), not as one text file.
FOLDER_FORMATS = ("rosbag2",)

#: The highest rate accepted [Hz], and the most samples one export may hold.
MAX_RATE_HZ = 100_000.0
MAX_SAMPLES = 10_000_000


@dataclass
class ExportedTrajectory:
    """A motion sampled at a controller's rate, every joint of the robot file.

    Attributes:
        rate_hz: Sampling rate [Hz]; sample k is at t = k / rate_hz.
        plan_duration_s: The plan's t_f [s].
        time_scale: c = duration_s / plan_duration_s >= 1 (see the module's notes).
        joint_names: Every joint of the robot file, in its order.
        active: Which of them the plan moves.
        t: Sample times [s], shape (K + 1,).
        positions, velocities, accelerations, efforts: Shape (K + 1, len(joint_names))
            [rad, rad/s, rad/s^2, Nm] (m, m/s, m/s^2, N for prismatic joints).
        torque_limits, velocity_limits: The plan's applied limits of the active joints.
        torque_checked, velocity_checked: Whether the plan applied them.
        source: What was exported (a result folder), for the files' headers.
    """

    rate_hz: float
    plan_duration_s: float
    time_scale: float
    joint_names: list[str]
    active: np.ndarray
    t: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    efforts: np.ndarray
    torque_limits: np.ndarray
    velocity_limits: np.ndarray
    torque_checked: bool
    velocity_checked: bool
    source: str = ""
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def duration_s(self) -> float:
        """Time of the last sample [s]."""
        return float(self.t[-1])

    @property
    def max_torque_ratio(self) -> float:
        """Largest |tau_i| / tau_i,max over the samples and the active joints."""
        return _ratio(self.efforts[:, self.active], self.torque_limits)

    @property
    def max_velocity_ratio(self) -> float:
        """Largest |qd_i| / qd_i,max over the samples and the active joints."""
        return _ratio(self.velocities[:, self.active], self.velocity_limits)

    @property
    def end_speeds(self) -> tuple[float, float]:
        """Largest |qd_i| at the first and at the last sample [rad/s]."""
        return float(np.max(np.abs(self.velocities[0]))), float(np.max(np.abs(self.velocities[-1])))

    def summary(self) -> dict[str, Any]:
        """JSON-ready figures of the export (no samples)."""
        start, end = self.end_speeds
        return {
            "rate_hz": self.rate_hz,
            "samples": len(self.t),
            "duration_s": self.duration_s,
            "plan_duration_s": self.plan_duration_s,
            "time_scale": self.time_scale,
            "joint_names": self.joint_names,
            "active_joints": [n for n, a in zip(self.joint_names, self.active, strict=True) if a],
            "max_torque_ratio": self.max_torque_ratio,
            "max_velocity_ratio": self.max_velocity_ratio,
            "torque_checked": self.torque_checked,
            "velocity_checked": self.velocity_checked,
            "start_speed_rad_s": start,
            "end_speed_rad_s": end,
            **self.info,
        }


def _ratio(values: np.ndarray, limits: np.ndarray) -> float:
    limits = np.asarray(limits, float)
    bounded = np.isfinite(limits) & (limits > 0)
    if not bounded.any() or values.size == 0:
        return 0.0
    return float(np.max(np.abs(values[:, bounded]) / limits[bounded]))


def sample_times(duration: float, rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Controller times k / rate and the plan times they show, for a motion of ``duration``.

    Returns (t, plan_t): t_k = k / rate for k = 0..K, K = ceil(duration rate), and
    plan_t = t / c with c = K / (duration rate); both start at 0 and end at the
    motion's end exactly.
    """
    check_rate(rate_hz)
    periods = max(1, math.ceil(duration * rate_hz * (1.0 - 1e-12)))
    if periods + 1 > MAX_SAMPLES:
        raise InputError(
            f"--rate {rate_hz:g} Hz: a {duration:.4g} s motion would take {periods + 1} samples; "
            f"at most {MAX_SAMPLES} are exported."
        )
    k = np.arange(periods + 1)
    t = k / rate_hz
    plan_t = duration * (k / periods)  # k / periods <= 1: the last is t_f exactly
    return t, plan_t


def controller_samples(motion: PlannedMotion, rate_hz: float):
    """The motion at exactly ``rate_hz``, slowed to whole periods: (t, q, qd, qdd, c).

    q, qd, qdd are the active joints' [rad, rad/s, rad/s^2]; c >= 1 is the
    uniform slow-down of the module's notes.
    """
    t, plan_t = sample_times(motion.duration, rate_hz)
    scale = (len(t) - 1) / (rate_hz * motion.duration)
    q, qd, qdd = motion.states(plan_t)
    return t, q, qd / scale, qdd / scale**2, scale


def check_rate(rate_hz: float) -> None:
    """An InputError unless 0 < rate_hz <= MAX_RATE_HZ."""
    if not (math.isfinite(rate_hz) and 0.0 < rate_hz <= MAX_RATE_HZ):
        raise InputError(
            f"--rate {rate_hz:g}: expected a controller rate in Hz, above 0 and at most "
            f"{MAX_RATE_HZ:g} (for example 1000 or 500)."
        )


def export_motion(
    robot: Any,
    motion: PlannedMotion,
    rate_hz: float,
    torque_limits: np.ndarray,
    velocity_limits: np.ndarray,
    torque_checked: bool = True,
    velocity_checked: bool = True,
    source: str = "",
) -> ExportedTrajectory:
    """Sample ``motion`` at ``rate_hz`` for every joint of the robot file (module notes).

    Args:
        robot: The plan's robot (:class:`redopt.model.Robot`); its ``full_model``,
            ``full_joint_names`` and ``frozen_positions`` place the frozen joints.
        motion: The plan's motion (:class:`~redopt.results.planned.PlannedMotion`).
        rate_hz: Controller rate [Hz].
        torque_limits: The plan's applied torque limits, active joints [Nm].
        velocity_limits: The plan's applied velocity limits, active joints [rad/s].
        torque_checked: Whether the plan applied the torque limits.
        velocity_checked: Whether the plan applied the velocity limits.
        source: Where the motion came from, for the files' headers.
    """
    duration = motion.duration
    t, q, qd, qdd, scale = controller_samples(motion, rate_hz)
    model, names, frozen = _whole_model(robot)
    active = np.ones(model.nq, dtype=bool)
    active[list(frozen)] = False
    positions = np.zeros((len(t), model.nq))
    positions[:, active] = q
    for index, value in frozen.items():
        positions[:, index] = value
    velocities = np.zeros_like(positions)
    velocities[:, active] = qd
    accelerations = np.zeros_like(positions)
    accelerations[:, active] = qdd
    efforts = _inverse_dynamics(model, positions, velocities, accelerations)
    # Adding 0.0 turns -0.0 into 0.0, which files show as "0".
    positions, velocities, accelerations, efforts = (
        values + 0.0 for values in (positions, velocities, accelerations, efforts)
    )
    return ExportedTrajectory(
        rate_hz=float(rate_hz),
        plan_duration_s=float(duration),
        time_scale=float(scale),
        joint_names=names,
        active=active,
        t=t,
        positions=positions,
        velocities=velocities,
        accelerations=accelerations,
        efforts=efforts,
        torque_limits=np.asarray(torque_limits, float),
        velocity_limits=np.asarray(velocity_limits, float),
        torque_checked=torque_checked,
        velocity_checked=velocity_checked,
        source=source,
    )


def _whole_model(robot: Any) -> tuple[Any, list[str], dict[int, float]]:
    """The robot file's model, its joint names and the frozen joints' positions."""
    model = getattr(robot, "full_model", robot.model)
    names = list(getattr(robot, "full_joint_names", list(robot.model.names)[1:]))
    frozen = dict(getattr(robot, "frozen_positions", {}))
    return model, names, frozen


def _inverse_dynamics(model: Any, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
    """RNEA at each sample of the whole model [Nm]."""
    import pinocchio as pin

    data = model.createData()
    return np.array(
        [pin.rnea(model, data, *sample).copy() for sample in zip(q, qd, qdd, strict=True)]
    )


# Writing -------------------------------------------------------------------------------


def default_name(rate_hz: float, fmt: str) -> str:
    """``trajectory_1000hz.csv``, ``trajectory_500hz_ros.yaml``, ..."""
    return f"trajectory_{rate_hz:g}hz{FORMATS[fmt]}"


def render(trajectory: ExportedTrajectory, fmt: str) -> str:
    """The text of the export in ``fmt`` (a key of :data:`FORMATS`)."""
    if fmt == "csv":
        return _csv(trajectory)
    if fmt == "json":
        return _json(trajectory)
    if fmt == "ros":
        return joint_trajectory_yaml(trajectory)
    if fmt == "goal":
        return follow_joint_trajectory_goal_yaml(trajectory)
    if fmt in FOLDER_FORMATS:
        raise InputError(f"--format {fmt}: writes a folder, not a text (redopt.rosbag).")
    raise InputError(f"--format {fmt!r}: expected one of {', '.join(FORMATS)}.")


def _csv(trajectory: ExportedTrajectory) -> str:
    names = trajectory.joint_names
    header = ["t"] + [
        f"{kind}.{name}"
        for kind in ("position", "velocity", "acceleration", "effort")
        for name in names
    ]
    table = np.column_stack(
        [
            trajectory.t,
            trajectory.positions,
            trajectory.velocities,
            trajectory.accelerations,
            trajectory.efforts,
        ]
    )
    lines = [",".join(header)]
    lines += [",".join(f"{value:.15g}" for value in row) for row in table]
    return "\n".join(lines) + "\n"


def _json(trajectory: ExportedTrajectory) -> str:
    data = {
        **trajectory.summary(),
        "source": trajectory.source,
        "t": trajectory.t.tolist(),
        "positions": trajectory.positions.tolist(),
        "velocities": trajectory.velocities.tolist(),
        "accelerations": trajectory.accelerations.tolist(),
        "efforts": trajectory.efforts.tolist(),
    }
    return json.dumps(data, indent=1) + "\n"


def export_folder(folder: Path | str, rate_hz: float) -> ExportedTrajectory:
    """The plan in result ``folder`` sampled at ``rate_hz`` (see :func:`export_motion`)."""
    check_rate(rate_hz)
    robot, motion, summary = load_result(Path(folder))
    limits = summary.get("limits", {})
    n = robot.n
    torque = np.asarray(limits.get("torque_max_nm") or robot.limits.torque, float)
    velocity = np.asarray(limits.get("velocity_max_rad_s") or robot.limits.velocity, float)
    if torque.shape != (n,) or velocity.shape != (n,):
        raise InputError(
            f"{folder}/summary.json: field 'limits' has {torque.size} torque limits for a robot "
            f"of {n} active joints; the robot file changed since the plan: plan it again."
        )
    trajectory = export_motion(
        robot,
        motion,
        rate_hz,
        torque,
        velocity,
        torque_checked=bool(limits.get("torque", True)),
        velocity_checked=bool(limits.get("velocity", True)),
        source=str(folder),
    )
    trajectory.info.update(task=summary.get("task"), method=summary.get("method"))
    return trajectory
