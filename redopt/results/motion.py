"""Joint paths and their timing: step 1's q(s), step 2's s(t), sampled trajectories."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np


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
