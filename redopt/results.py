"""Typed results of the planner: joint path, time parameterization, checks, plan."""

from __future__ import annotations

import dataclasses
from dataclasses import asdict, dataclass, field
from enum import StrEnum
from typing import Any

import numpy as np


def plain_fields(instance: Any) -> dict[str, Any]:
    """A dataclass's fields as JSON-ready values (arrays as lists)."""
    return {
        key: value.tolist() if isinstance(value, np.ndarray) else value
        for key, value in asdict(instance).items()
    }


class PlanStatus(StrEnum):
    """Outcome of a plan."""

    OK = "ok"
    SINGULAR = "singular"  # the task Jacobian lost rank along the path (step 1)
    PATH_LOST = "path_lost"  # the arm cannot follow the path, e.g. out of reach (step 1)
    DIVERGED = "diverged"  # the joint path of step 1 stopped being finite
    START_NOT_FOUND = "start_not_found"  # the initial-configuration search failed
    INFEASIBLE = "infeasible"  # no parameterization meets the limits (step 2)
    LIMIT_VIOLATION = "limit_violation"  # the plan fails its independent check
    TIME_LIMIT = "time_limit"  # a solver reached its wall-time limit (collocation)
    ITERATION_LIMIT = "iteration_limit"  # a solver reached its iteration limit (collocation)
    SOLVER_FAILED = "solver_failed"  # the solver stopped on a numerical error (collocation)


#: IPOPT's return statuses by what they mean for a plan (others: solver_failed).
IPOPT_OUTCOMES = {
    "Maximum_WallTime_Exceeded": PlanStatus.TIME_LIMIT,
    "Maximum_CpuTime_Exceeded": PlanStatus.TIME_LIMIT,
    "Maximum_Iterations_Exceeded": PlanStatus.ITERATION_LIMIT,
    "Diverging_Iterates": PlanStatus.DIVERGED,
    "Infeasible_Problem_Detected": PlanStatus.INFEASIBLE,
    "Restoration_Failed": PlanStatus.INFEASIBLE,
    "goal out of reach": PlanStatus.INFEASIBLE,
}


@dataclass
class JointPath:
    """Joint path q(s) from step 1: samples on the s grid and a C2 interpolant.

    The interpolant is a cubic spline through all samples (not-a-knot ends),
    as in §2.4; its derivatives give q'(s) and q''(s).

    Attributes:
        s: Path parameter samples, shape (N,).
        q: Joint positions at the samples [rad], shape (N, n).
        info: Scheme-specific figures (e.g. minimum singular value of J).
    """

    s: np.ndarray
    q: np.ndarray
    info: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        from scipy.interpolate import CubicSpline  # loaded when a joint path is made

        self.spline = CubicSpline(self.s, self.q, axis=0, bc_type="not-a-knot")
        self._d1 = self.spline.derivative(1)
        self._d2 = self.spline.derivative(2)

    @property
    def dof(self) -> int:
        """Number of joints n."""
        return self.q.shape[1]

    def __call__(self, s: float | np.ndarray, order: int = 0) -> np.ndarray:
        """q(s), q'(s) or q''(s) for order 0, 1, 2 [rad per unit s^order]."""
        if order == 0:
            return self.spline(s)
        if order == 1:
            return self._d1(s)
        if order == 2:
            return self._d2(s)
        return self.spline(s, order)

    def joint_length(self) -> float:
        """Length of the path in joint space, sum of ||q_k+1 - q_k|| [rad]."""
        return float(np.sum(np.linalg.norm(np.diff(self.q, axis=0), axis=1)))


@dataclass
class TimeParameterization:
    """Time-optimal s(t) on a grid from step 2 (§2.2).

    Between grid points the path acceleration is constant, so
    sd^2 is linear in s and the time of interval i is 2 ds_i / (sd_i + sd_i+1).

    Attributes:
        grid: Grid points s_i, shape (K,).
        sd: Path velocity s-dot at the grid points [1/s], shape (K,).
        sdd: Path acceleration on each interval [1/s^2], shape (K - 1,).
        mvc_torque: Maximum velocity curve MVC_t at the grid points [1/s] (inf where
            torque limits are not applied or do not bound s-dot).
        mvc_velocity: Maximum velocity curve MVC_v, eq. (2.8) [1/s].
        refinement: (grid points, t_f [s]) of each grid tried when step 2 refines
            its grid until t_f converges (``topp.refine_tolerance``); empty otherwise.
        mvc_acceleration: The maximum velocity curve of the joint acceleration
            limits [1/s] (None unless ``limits.acceleration``).
        mvc_path_speed, mvc_path_acceleration: Those of the path point's speed and
            acceleration bounds [1/s] (None unless set).
        minimum_duration: The minimum time t_f* [s] of a motion slowed to a
            prescribed duration (None for a minimum-time motion).
    """

    grid: np.ndarray
    sd: np.ndarray
    sdd: np.ndarray
    mvc_torque: np.ndarray
    mvc_velocity: np.ndarray
    refinement: tuple[tuple[int, float], ...] = ()
    mvc_acceleration: np.ndarray | None = None
    mvc_path_speed: np.ndarray | None = None
    mvc_path_acceleration: np.ndarray | None = None
    minimum_duration: float | None = None

    @classmethod
    def from_speeds(
        cls,
        grid: np.ndarray,
        sd: np.ndarray,
        mvc_torque: np.ndarray,
        mvc_velocity: np.ndarray,
        **curves: np.ndarray,
    ) -> TimeParameterization:
        """The parameterization of s-dot at the grid points, with s-dd consistent with it.

        On each interval sd^2 is linear in s, so s-dd = (sd_i+1^2 - sd_i^2) / (2 ds_i).
        """  # fmt: skip
        sdd = np.diff(sd**2) / (2.0 * np.diff(grid))
        return cls(grid=grid, sd=sd, sdd=sdd, mvc_torque=mvc_torque, mvc_velocity=mvc_velocity,
                   **curves)  # fmt: skip

    def slowed_to(self, duration: float) -> TimeParameterization:
        """The same motion slowed uniformly to take ``duration`` [s] (>= this t_f).

        s(t) = s*(t / c) with c = duration / t_f*: s-dot scales by 1/c and s-dd
        by 1/c^2, so joint velocities and accelerations and the path point's
        speed and acceleration shrink, and each torque moves toward the static
        torque, tau = g + (tau* - g) / c^2. The extra time is spread over the
        whole motion in proportion (the rule of ``topp.duration``).
        """
        factor = self.duration / duration
        return dataclasses.replace(
            self,
            sd=self.sd * factor,
            sdd=self.sdd * factor**2,
            minimum_duration=self.duration,
        )

    @property
    def interval_times(self) -> np.ndarray:
        """Duration of each grid interval [s]."""
        return 2.0 * np.diff(self.grid) / (self.sd[1:] + self.sd[:-1])

    @property
    def times(self) -> np.ndarray:
        """Time at each grid point [s]."""
        return np.concatenate([[0.0], np.cumsum(self.interval_times)])

    @property
    def duration(self) -> float:
        """Motion time t_f [s], summed over the grid intervals."""
        return float(np.sum(self.interval_times))

    def locate(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Path velocity, acceleration and time at path positions s (inside [0, 1])."""
        index = np.clip(np.searchsorted(self.grid, s, side="right") - 1, 0, len(self.sdd) - 1)
        ds = s - self.grid[index]
        sdd = self.sdd[index]
        sd = np.sqrt(np.maximum(self.sd[index] ** 2 + 2.0 * sdd * ds, 0.0))
        t = self.times[index] + 2.0 * ds / np.maximum(self.sd[index] + sd, 1e-300)
        return sd, sdd, t

    def uniform_times(self, density: int) -> np.ndarray:
        """``density`` equal steps in time over every interval, and t_f [s]."""
        times = self.times
        fractions = np.arange(density) / density
        inner = times[:-1, None] + np.diff(times)[:, None] * fractions[None, :]
        return np.concatenate([inner.ravel(), times[-1:]])

    def dense_samples(self, density: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s, s-dot, s-dd) at ``density`` points per grid interval, for the check.

        At a switch of s-dd the torque jumps; every grid point after the first
        is sampled twice, with the s-dd of the interval on either side.
        """
        fractions = np.arange(density) / density
        inner = self.grid[:-1, None] + np.diff(self.grid)[:, None] * fractions[None, :]
        s = np.concatenate([inner.ravel(), self.grid[-1:]])
        sd, sdd, _ = self.locate(s)
        return (
            np.concatenate([s, self.grid[1:]]),
            np.concatenate([sd, self.sd[1:]]),
            np.concatenate([sdd, self.sdd]),
        )

    def sample_in_time(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Path position, velocity and acceleration at times t [s], shape (T,) each."""
        grid_times = self.times
        index = np.clip(np.searchsorted(grid_times, times, side="right") - 1, 0, len(self.sdd) - 1)
        tau = times - grid_times[index]
        sdd = self.sdd[index]
        sd = np.maximum(self.sd[index] + sdd * tau, 0.0)
        s = np.minimum(self.grid[index] + self.sd[index] * tau + 0.5 * sdd * tau**2, self.grid[-1])
        return s, sd, sdd


@dataclass
class CubicTimeParameterization(TimeParameterization):
    """A third-order s(t): a cubic on each of N equal time intervals (constant path jerk).

    Made by :mod:`redopt.timing.torque_rate`. s, s-dot and s-dd are continuous,
    so the torques are too. ``grid`` and ``sd`` hold s and s-dot at the knots
    (not a uniform grid in s), ``sdd`` the mean s-dd of each interval, and
    ``knot_sdd`` s-dd at the knots.

    Attributes:
        knot_times: Times of the knots [s], shape (N + 1,).
        knot_sdd: s-dd at the knots [1/s^2], shape (N + 1,).
    """

    knot_times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    knot_sdd: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @classmethod
    def from_knots(
        cls,
        times: np.ndarray,
        s: np.ndarray,
        sd: np.ndarray,
        sdd: np.ndarray,
        mvc_torque: np.ndarray,
        mvc_velocity: np.ndarray,
        **extra: Any,
    ) -> CubicTimeParameterization:
        """The motion through (t_k, s_k, s-dot_k, s-dd_k), with constant jerk between knots."""
        mean_sdd = np.diff(sd) / np.diff(times)
        return cls(grid=s, sd=sd, sdd=mean_sdd, mvc_torque=mvc_torque, mvc_velocity=mvc_velocity,
                   knot_times=times, knot_sdd=sdd, **extra)  # fmt: skip

    @property
    def jerk(self) -> np.ndarray:
        """Path jerk s-ddd on each interval [1/s^3], shape (N,)."""
        return np.diff(self.knot_sdd) / np.diff(self.knot_times)

    @property
    def interval_times(self) -> np.ndarray:
        """Duration of each interval [s]."""
        return np.diff(self.knot_times)

    @property
    def times(self) -> np.ndarray:
        """Time at each knot [s]."""
        return self.knot_times

    @property
    def duration(self) -> float:
        """Motion time t_f [s]."""
        return float(self.knot_times[-1] - self.knot_times[0])

    def slowed_to(self, duration: float) -> CubicTimeParameterization:
        """The same motion slowed uniformly to ``duration`` [s]: s(t) = s*(t / c).

        The jerk scales by 1/c^3, and every torque rate by at most 1/c.
        """
        c = duration / self.duration
        return dataclasses.replace(
            self,
            sd=self.sd / c,
            sdd=self.sdd / c**2,
            knot_times=self.knot_times * c,
            knot_sdd=self.knot_sdd / c**2,
            minimum_duration=self.duration,
        )

    def sample_in_time(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """s, s-dot and s-dd at times t [s] (exact: the cubic of each interval)."""
        times = np.asarray(times, float)
        index = np.clip(
            np.searchsorted(self.knot_times, times, side="right") - 1, 0, len(self.jerk) - 1
        )
        tau = times - self.knot_times[index]
        s0, v0, w0, j = self.grid[index], self.sd[index], self.knot_sdd[index], self.jerk[index]
        s = s0 + v0 * tau + w0 * tau**2 / 2 + j * tau**3 / 6
        sd = v0 + w0 * tau + j * tau**2 / 2
        sdd = w0 + j * tau
        return np.minimum(s, self.grid[-1]), np.maximum(sd, 0.0), sdd

    def locate(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """s-dot, s-dd and time at path positions s, by bisection on s(t) (monotone)."""
        s = np.asarray(s, float)
        index = np.clip(np.searchsorted(self.grid, s, side="right") - 1, 0, len(self.jerk) - 1)
        low, high = self.knot_times[index], self.knot_times[index + 1]
        for _ in range(60):
            middle = 0.5 * (low + high)
            below = self.sample_in_time(middle)[0] < s
            low, high = np.where(below, middle, low), np.where(below, high, middle)
        t = 0.5 * (low + high)
        _, sd, sdd = self.sample_in_time(t)
        return sd, sdd, t

    def dense_samples(self, density: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s, s-dot, s-dd) at ``density`` instants per interval and the last knot."""
        return self.sample_in_time(self.uniform_times(density))


@dataclass
class Trajectory:
    """Joint trajectory sampled uniformly in time.

    Attributes:
        t: Times [s], shape (T,).
        s, sd, sdd: Path position, velocity [1/s], acceleration [1/s^2].
        q, qd, qdd: Joint positions [rad], velocities [rad/s], accelerations [rad/s^2].
        tau: Joint torques from inverse dynamics [Nm].
    """

    t: np.ndarray
    s: np.ndarray
    sd: np.ndarray
    sdd: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray


@dataclass
class PlanCheck:
    """Independent check of a plan on a dense resampling (see :mod:`redopt.verify`).

    Ratios are to the applied (scaled) limits; a ratio above 1 + tolerance fails.
    Joint ranges are checked as given (``max_position_excess_rad`` is how far the
    worst joint goes past its range, beyond ``tolerance`` of the range's width).
    A point-to-point plan has no path: its ``max_path_error_m`` is None.
    ``min_range_margin_rad`` is the smallest distance of any joint to an end of
    its range over the dense samples (negative outside the range).
    ``max_orientation_error_rad`` is the largest angle between the desired and
    the reached orientation (None without an orientation task). The joint
    acceleration and path-point ratios are None where those limits do not apply.
    """

    samples: int
    max_torque_ratio: float
    max_velocity_ratio: float
    max_path_error_m: float | None
    torque_checked: bool
    velocity_checked: bool
    tolerance: float = 0.01
    path_tolerance_m: float = 1e-4
    max_position_excess_rad: float = 0.0
    position_checked: bool = False
    worst_position: str = ""
    min_range_margin_rad: float | None = None
    max_orientation_error_rad: float | None = None
    orientation_tolerance_rad: float = 1e-4
    acceleration_checked: bool = False
    max_acceleration_ratio: float | None = None
    max_path_speed_ratio: float | None = None
    max_path_acceleration_ratio: float | None = None
    max_torque_rate_ratio: float | None = None

    @property
    def violations(self) -> list[str]:
        """What the plan violates, in words; empty when it passes."""
        found = []
        if self.torque_checked and self.max_torque_ratio > 1.0 + self.tolerance:
            found.append(f"torque reaches {self.max_torque_ratio:.4f} of its limit")
        if self.velocity_checked and self.max_velocity_ratio > 1.0 + self.tolerance:
            found.append(f"velocity reaches {self.max_velocity_ratio:.4f} of its limit")
        for what, ratio in (
            ("joint acceleration", self.max_acceleration_ratio),
            ("path-point speed", self.max_path_speed_ratio),
            ("path-point acceleration", self.max_path_acceleration_ratio),
            ("torque rate", self.max_torque_rate_ratio),
        ):
            if ratio is not None and ratio > 1.0 + self.tolerance:
                found.append(f"{what} reaches {ratio:.4f} of its limit")
        if self.position_checked and self.max_position_excess_rad > 0.0:
            found.append(
                f"{self.worst_position} leaves its position range by "
                f"{self.max_position_excess_rad:.4g} rad (step 2 cannot change the joint path: "
                "change q0, the scheme's parameters, or set limits.position: false)"
            )
        if self.max_path_error_m is not None and self.max_path_error_m > self.path_tolerance_m:
            found.append(
                f"path error {self.max_path_error_m:.3g} m exceeds {self.path_tolerance_m:g} m"
            )
        if (
            self.max_orientation_error_rad is not None
            and self.max_orientation_error_rad > self.orientation_tolerance_rad
        ):
            found.append(
                f"orientation error {self.max_orientation_error_rad:.3g} rad exceeds "
                f"{self.orientation_tolerance_rad:g} rad"
            )
        return found

    @property
    def passed(self) -> bool:
        """Whether the plan meets every limit and the path tolerance."""
        return not self.violations


@dataclass
class PlanResult:
    """Everything a plan produced; fields after step 1 are None if it stopped early.

    Attributes:
        status: Outcome.
        message: One-paragraph explanation when the status is not OK.
        method: Redundancy scheme name.
        params: Scheme parameters as used.
        step1_wall_s, step2_wall_s: Wall time of the two steps [s].
        q0: Start configuration used [rad] (found by the search, or given).
        initial_search: Result of the initial-configuration search, if any.
        regrid: (grid points, t_f [s], worst torque or velocity ratio) of each
            step-2 grid, when the check sent step 2 to finer grids (``topp.regrid``).
        notes: What the planner chose on its own (a fallback damping, a finer grid).
        solution: The collocation solution on its nodes (a collocation plan), which
            `redopt export` samples.
        optimum_s: The path optimum's t_f on the same task [s], when known
            (``check.optimum_s``, ``redopt compare``): the summary gives the gap.
    """

    status: PlanStatus
    method: str
    params: dict[str, Any]
    message: str = ""
    joint_path: JointPath | None = None
    timing: TimeParameterization | None = None
    trajectory: Trajectory | None = None
    check: PlanCheck | None = None
    step1_wall_s: float = 0.0
    step2_wall_s: float = 0.0
    check_wall_s: float = 0.0
    q0: np.ndarray | None = None
    initial_search: Any = None
    collocation: dict[str, Any] | None = None
    solution: Any = None
    regrid: tuple[tuple[int, float, float], ...] = ()
    notes: list[str] = field(default_factory=list)
    optimum_s: float | None = None

    @property
    def duration_s(self) -> float | None:
        """Motion time t_f [s], or None if no motion was found."""
        if self.timing is not None:
            return self.timing.duration
        return None if self.trajectory is None else float(self.trajectory.t[-1])


class SimStatus(StrEnum):
    """Outcome of a torque-control simulation."""

    OK = "ok"
    DIVERGED = "diverged"
    SINGULAR = "singular"
    LIMIT_VIOLATION = "limit_violation"


@dataclass(frozen=True)
class SimCheck:
    """A simulated motion against the robot file's joint limits (see redopt.simulation.check).

    Ratios are to the applied (scaled) limits; a ratio above 1 + tolerance
    fails, and so does a joint beyond its range by more than ``tolerance`` of
    the range's width.

    Attributes:
        max_position_violation_rad: How far the worst joint goes past its range [rad] (0 inside).
        max_velocity_ratio: max_k,i |qd_i| / qd_i,max.
        max_torque_ratio: max_k,i |tau_i| / tau_i,max.
        worst_position, worst_velocity, worst_torque: Which joint, and when.
        final_joint_velocity: qd at the last sample [rad/s].
        position_checked, velocity_checked, torque_checked: Which limits apply.
        tolerance: Relative excess that fails.
    """

    max_position_violation_rad: float
    max_velocity_ratio: float
    max_torque_ratio: float
    worst_position: str
    worst_velocity: str
    worst_torque: str
    final_joint_velocity: list[float]
    position_checked: bool = True
    velocity_checked: bool = True
    torque_checked: bool = True
    tolerance: float = 0.01
    position_allowance_rad: float = 0.0

    @property
    def violations(self) -> list[str]:
        """What the motion violates, in words; empty when it passes."""
        found = []
        if self.position_checked and self.max_position_violation_rad > self.position_allowance_rad:
            excess = self.max_position_violation_rad
            found.append(f"{self.worst_position} leaves its range by {excess:.4g} rad")
        if self.velocity_checked and self.max_velocity_ratio > 1.0 + self.tolerance:
            found.append(
                f"{self.worst_velocity} reaches {self.max_velocity_ratio:.4g} times its "
                "velocity limit"
            )
        if self.torque_checked and self.max_torque_ratio > 1.0 + self.tolerance:
            found.append(
                f"{self.worst_torque} reaches {self.max_torque_ratio:.4g} times its torque limit"
            )
        return found


@dataclass
class SimResult:
    """A simulated torque-controlled motion, sampled at the control instants t_k.

    Attributes:
        status: Outcome; on divergence the data stop at the last finite sample.
        method: Controller name.
        params: Controller and simulation parameters as used.
        message: Why the run stopped early, or "".
        t: Times [s], shape (K,).
        q, qd, qdd: Joint positions [rad], velocities [rad/s], accelerations [rad/s^2].
        tau: Joint torques [Nm] (commanded; with the kinematic integrator, those
            of the plant for qdd).
        x, x_d: Task positions, actual and desired [m], shape (K, m).
        duration_s: The task's t_f [s].
        wall_s: Wall time of the simulation loop [s].
        preview_s: The preview window T_k of each sample [s] when MBP or MBPD
            chose it online (``window: null_space``), else None.
        position_rows: How many leading task coordinates are positions [m]
            (the rest, orientation chart coordinates); None: all.
        orientation_error_rad: The angle between the desired and the reached
            orientation at each sample [rad], from the rotation matrices (an
            orientation task only).
    """

    status: SimStatus
    method: str
    params: dict[str, Any]
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    x: np.ndarray
    x_d: np.ndarray
    duration_s: float
    wall_s: float = 0.0
    message: str = ""
    stopped_at_s: float | None = None
    check: SimCheck | None = None
    preview_s: np.ndarray | None = None
    position_rows: int | None = None
    orientation_error_rad: np.ndarray | None = None

    @property
    def error(self) -> np.ndarray:
        """Cartesian position error norm ||x_d - x|| [m] per sample (position rows)."""
        rows = self.position_rows
        return np.linalg.norm((self.x_d - self.x)[:, :rows], axis=1)

    @property
    def velocity_norm(self) -> np.ndarray:
        """||qd|| [rad/s] per sample."""
        return np.linalg.norm(self.qd, axis=1)

    @property
    def torque_norm(self) -> np.ndarray:
        """||tau|| [Nm] per sample."""
        return np.linalg.norm(self.tau, axis=1)

    def indices(self) -> dict[str, float]:
        """The performance indices of Tables 3.1-3.3 and the stability figures.

        ``mean_torque_norm`` is (1/t) integral ||tau|| dt over the simulated
        span (trapezoidal rule); ``real_time_factor`` is simulated seconds per
        wall second.
        """
        if len(self.t) == 0:
            return dict.fromkeys(
                (
                    "mean_torque_norm",
                    "peak_torque_norm",
                    "final_velocity_norm",
                    "max_velocity_norm",
                    "max_cartesian_error_m",
                    "final_cartesian_error_m",
                    "simulated_s",
                ),
                float("nan"),
            ) | {"wall_s": self.wall_s, "real_time_factor": 0.0}
        span = float(self.t[-1] - self.t[0]) if len(self.t) > 1 else 0.0
        torque, velocity, error = self.torque_norm, self.velocity_norm, self.error
        mean = (
            float(np.sum(0.5 * (torque[1:] + torque[:-1]) * np.diff(self.t)) / span)
            if span > 0
            else float(torque[0])
        )
        return {
            "mean_torque_norm": mean,
            "peak_torque_norm": float(torque.max()),
            "final_velocity_norm": float(velocity[-1]),
            "max_velocity_norm": float(velocity.max()),
            "max_cartesian_error_m": float(error.max()),
            "final_cartesian_error_m": float(error[-1]),
            "simulated_s": span,
            "wall_s": self.wall_s,
            "real_time_factor": span / self.wall_s if self.wall_s > 0 else float("inf"),
        } | (
            {}
            if self.orientation_error_rad is None
            else {"max_orientation_error_rad": float(np.max(self.orientation_error_rad))}
        )
