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

Formats: ``csv`` (one row per sample), ``json`` (arrays and metadata) and
``ros``, a trajectory_msgs/msg/JointTrajectory (ROS 2) as YAML.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from redopt.errors import InputError
from redopt.manifest import verify_files

#: Export formats and the file suffix each writes.
FORMATS = {"csv": ".csv", "json": ".json", "ros": "_ros.yaml"}

#: The highest rate accepted [Hz], and the most samples one export may hold.
MAX_RATE_HZ = 100_000.0
MAX_SAMPLES = 10_000_000


class Motion(Protocol):
    """A planned motion in the planner's own time: duration, and q, qd, qdd at times."""

    @property
    def duration(self) -> float:
        """Motion time t_f [s]."""

    def sample(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions q [rad], qd [rad/s], qdd [rad/s^2] at ``times`` in [0, t_f], (T, n) each."""


@dataclass
class PathMotion:
    """A two-step plan: step 2's s(t) on step 1's joint spline q(s) (eq. 2.2)."""

    joint_path: Any  # redopt.results.JointPath
    timing: Any  # redopt.results.TimeParameterization

    @property
    def duration(self) -> float:
        return self.timing.duration

    def sample(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        s, sd, sdd = self.timing.sample_in_time(times)
        q, qp, qpp = self.joint_path(s), self.joint_path(s, 1), self.joint_path(s, 2)
        return q, qp * sd[:, None], qp * sdd[:, None] + qpp * (sd**2)[:, None]


@dataclass
class NodeMotion:
    """A collocation plan: its accelerations' polynomials integrated from the nodes."""

    solution: Any  # redopt.collocation.solver.Solution

    @property
    def duration(self) -> float:
        return float(self.solution.t[-1])

    def sample(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self.solution.states(times)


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


def controller_samples(motion: Motion, rate_hz: float):
    """The motion at exactly ``rate_hz``, slowed to whole periods: (t, q, qd, qdd, c).

    q, qd, qdd are the active joints' [rad, rad/s, rad/s^2]; c >= 1 is the
    uniform slow-down of the module's notes.
    """
    t, plan_t = sample_times(motion.duration, rate_hz)
    scale = (len(t) - 1) / (rate_hz * motion.duration)
    q, qd, qdd = motion.sample(plan_t)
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
    motion: Motion,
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
        motion: The plan's motion (:class:`PathMotion` or :class:`NodeMotion`).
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
        return _ros(trajectory)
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


def _yaml_float(value: float) -> str:
    """A float YAML 1.1 readers (PyYAML) load as a float: '1.0e-05', not '1e-05'."""
    text = repr(float(value))
    if "e" in text:
        mantissa, exponent = text.split("e")
        if "." not in mantissa:
            mantissa += ".0"
        text = f"{mantissa}e{exponent}"
    elif text in ("inf", "-inf", "nan"):
        text = {"inf": ".inf", "-inf": "-.inf", "nan": ".nan"}[text]
    return text


def _yaml_list(values: np.ndarray) -> str:
    return "[" + ", ".join(_yaml_float(v) for v in values) + "]"


def _ros(trajectory: ExportedTrajectory) -> str:
    """trajectory_msgs/msg/JointTrajectory as YAML (ROS 2 field names)."""
    names = ", ".join(json.dumps(name) for name in trajectory.joint_names)
    lines = [
        "# trajectory_msgs/msg/JointTrajectory (ROS 2), written by redopt export",
        f"# from {trajectory.source}: {len(trajectory.t)} points at {trajectory.rate_hz:g} Hz,",
        f"# t_f = {trajectory.duration_s:.6g} s (the plan's {trajectory.plan_duration_s:.6g} s "
        f"slowed by {trajectory.time_scale:.6g} to a whole number of periods)",
        "header:",
        "  stamp: {sec: 0, nanosec: 0}",
        '  frame_id: ""',
        f"joint_names: [{names}]",
        "points:",
    ]
    for k in range(len(trajectory.t)):
        seconds, nanoseconds = divmod(round(k * 1e9 / trajectory.rate_hz), 1_000_000_000)
        lines += [
            f"- positions: {_yaml_list(trajectory.positions[k])}",
            f"  velocities: {_yaml_list(trajectory.velocities[k])}",
            f"  accelerations: {_yaml_list(trajectory.accelerations[k])}",
            f"  effort: {_yaml_list(trajectory.efforts[k])}",
            f"  time_from_start: {{sec: {seconds}, nanosec: {nanoseconds}}}",
        ]
    return "\n".join(lines) + "\n"


# Reading a result folder ---------------------------------------------------------------


#: How a plan folder's files are made again.
RERUN = "`redopt plan` on its task"


def result_inputs(folder: Path) -> list[Path]:
    """The files of a plan folder that export and track read (those present)."""
    names = ("summary.json", "joint_path.csv", "phase.csv", "nodes.csv")
    return [Path(folder) / name for name in names if (Path(folder) / name).exists()]


def load_result(folder: Path) -> tuple[Any, Motion, dict[str, Any]]:
    """The robot, the motion and the summary of a plan's result folder.

    Raises:
        InputError: Not a plan folder, a plan without a motion, a plan that is
            not ok, or a robot file that no longer matches the plan.
    """
    folder = Path(folder)
    summary_file = folder / "summary.json"
    if not summary_file.is_file():
        raise InputError(
            f"{folder}: not a plan's result folder (no summary.json); give the folder "
            "`redopt plan` wrote, e.g. results/ch2_3r_line/acc."
        )
    verify_files(folder, [path.name for path in result_inputs(folder)], RERUN)
    try:
        summary = json.loads(summary_file.read_text())
    except (OSError, ValueError) as exc:
        raise InputError(f"{summary_file}: cannot be read as JSON ({exc}).") from None
    if (folder / "timeseries.csv").is_file() or "robot_file" not in summary:
        raise InputError(
            f"{folder}: not a plan's result folder (a simulation's or a comparison's cannot be "
            "exported; give one of a comparison's method folders)."
        )
    status = summary.get("status")
    if status != "ok":
        raise InputError(
            f"{folder}: the plan's status is {status!r}, not 'ok' ({summary.get('message', '')}). "
            "Only a plan that passed its check is exported."
        )
    robot_file = summary.get("robot_file")
    if not robot_file or not Path(robot_file).is_file():
        raise InputError(
            f"{summary_file}: field 'robot_file': {robot_file!r} is not a file; the export needs "
            "the plan's robot file."
        )
    from redopt.config.robots import load_robot

    robot = load_robot(robot_file)
    try:
        if summary["method"] == "collocation":
            motion: Motion = NodeMotion(_read_nodes(folder, robot.n))
        else:
            motion = _read_path_motion(folder, robot.n)
    except ValueError as exc:  # scipy's splines: s or t not increasing, too few rows
        raise InputError(
            f"{folder}: its tables do not make a motion ({str(exc).rstrip('.')}); the result was "
            "edited: plan the task again."
        ) from None
    if not math.isclose(motion.duration, summary["duration_s"], rel_tol=1e-9):
        raise InputError(
            f"{folder}: the motion in its files takes {motion.duration:.9g} s but summary.json "
            f"says {summary['duration_s']:.9g} s; plan it again."
        )
    return robot, motion, summary


def _read_table(path: Path, columns: int, more: bool = False) -> tuple[list[str], np.ndarray]:
    """A result CSV of ``columns`` columns (at least that many with ``more``)."""
    if not path.is_file():
        raise InputError(f"{path}: missing; plan the task again to write it.")
    header = path.read_text().split("\n", 1)[0].split(",")
    try:
        table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except ValueError as exc:
        raise InputError(
            f"{path}: not a table of numbers ({str(exc).splitlines()[0]}); the result was cut off "
            "or edited: plan the task again."
        ) from None
    bad = np.argwhere(~np.isfinite(table))
    if len(bad):
        row, column = bad[0]
        name = header[column] if column < len(header) else column + 1
        raise InputError(
            f"{path}: row {row + 2}, column {name} is {table[row, column]}, not a finite number; "
            "the result was edited: plan the task again."
        )
    if table.shape[1] < columns or (table.shape[1] > columns and not more):
        raise InputError(
            f"{path}: {table.shape[1]} columns, expected {columns} for the robot file's "
            "active joints; the robot file changed since the plan: plan it again."
        )
    return header, table


def _read_path_motion(folder: Path, n: int) -> PathMotion:
    from redopt.results import CubicTimeParameterization, JointPath, TimeParameterization

    _, joints = _read_table(folder / "joint_path.csv", 1 + n)
    header, phase = _read_table(folder / "phase.csv", 4, more=True)
    if "t" in header and "sdd" in header:  # a third-order motion, by its knots
        column = {name: phase[:, header.index(name)] for name in ("s", "sd", "t", "sdd")}
        timing = CubicTimeParameterization.from_knots(
            column["t"], column["s"], column["sd"], column["sdd"], phase[:, 2], phase[:, 3]
        )
    else:
        timing = TimeParameterization.from_speeds(
            phase[:, 0], phase[:, 1], phase[:, 2], phase[:, 3]
        )
    return PathMotion(JointPath(joints[:, 0], joints[:, 1:]), timing)


def _read_nodes(folder: Path, n: int):
    from redopt.collocation.solver import Solution

    _, table = _read_table(folder / "nodes.csv", 2 + 4 * n)
    is_middle = table[:, 1] > 0.5

    def parts(rows: np.ndarray) -> tuple[np.ndarray, ...]:
        return tuple(rows[:, 2 + i * n : 2 + (i + 1) * n] for i in range(4))

    nodes = table[~is_middle]
    q, qd, qdd, tau = parts(nodes)
    middle = None
    if is_middle.any():
        mq, mqd, mqdd, mtau = parts(table[is_middle])
        middle = (mq, mqd, mtau, mqdd)
    return Solution(
        t_f=float(nodes[-1, 0]),
        t=nodes[:, 0],
        q=q,
        qd=qd,
        tau=tau,
        intervals=len(nodes) - 1,
        status="exported",
        success=True,
        iterations=0,
        wall_s=0.0,
        qdd=qdd,
        middle=middle,
    )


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
