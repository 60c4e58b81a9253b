"""The dense check of a solution along a path, and where between its knots it exceeds a limit.

The NLP bounds torques at the knots and the interval middles, the path
point's speed at the knots and its acceleration at both; between them a
limit can be exceeded by a fraction of a percent. The check samples every
interval at ``check_density`` points, as for every plan; where a sample
exceeds a limit, :class:`Excess` says by how much on each interval, so that
the bounds there can be tightened by as much.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from redopt.collocation.path_solution import PathSolution
from redopt.collocation.tightening import Tightening
from redopt.results import PlanCheck
from redopt.verify import check_motion


@dataclass(frozen=True)
class Excess:
    """The largest ratio to each tightenable limit on each interval (1 where none applies).

    Attributes:
        torque: (intervals, n) max |tau_j| / tau_j,max on each interval.
        speed: (intervals,) max |x-dot| / its bound.
        acceleration: (intervals,) max |x-ddot| / its bound.
    """

    torque: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray

    @property
    def exceeded(self) -> bool:
        """Whether any interval exceeds a limit."""
        return self.worst > 1.0

    @property
    def worst(self) -> float:
        """The largest ratio to any of these limits."""
        return float(max(np.max(self.torque), np.max(self.speed), np.max(self.acceleration)))

    @property
    def count(self) -> int:
        """How many intervals exceed a limit."""
        over = np.any(self.torque > 1.0, axis=1) | (self.speed > 1.0) | (self.acceleration > 1.0)
        return int(np.sum(over))

    def halved(self) -> Excess:
        """The excess each half of every interval is expected to reach on twice the intervals.

        Between the points where the NLP bounds a limit, a smooth torque (or
        speed) departs from its bounded values by O(h^2): a quarter of the
        excess on half the interval length.
        """

        def half(ratio: np.ndarray) -> np.ndarray:
            expected = np.where(ratio > 1.0, 1.0 + 0.25 * (ratio - 1.0), ratio)
            return np.repeat(expected, 2, axis=0)

        return Excess(half(self.torque), half(self.speed), half(self.acceleration))

    def tighten(self, tightening: Tightening, margin: float) -> Tightening:
        """``tightening`` with each exceeded interval's bounds divided by its excess.

        The torque (or speed) between the bounded points scales with the
        bound, so an interval at ratio r gets its bounds times (1 - margin) / r:
        at its knots (shared with the neighbour: the smaller factor holds)
        and its middle.
        """
        torque_knots = tightening.torque_knots.copy()
        torque_middles = tightening.torque_middles.copy()
        factor = np.where(self.torque > 1.0, (1.0 - margin) / self.torque, 1.0)
        torque_middles *= factor
        torque_knots[:-1] = np.minimum(torque_knots[:-1], tightening.torque_knots[:-1] * factor)
        torque_knots[1:] = np.minimum(torque_knots[1:], tightening.torque_knots[1:] * factor)
        speed_knots = tightening.speed_knots.copy()
        speed = np.where(self.speed > 1.0, (1.0 - margin) / self.speed, 1.0)
        speed_knots[:-1] = np.minimum(speed_knots[:-1], tightening.speed_knots[:-1] * speed)
        speed_knots[1:] = np.minimum(speed_knots[1:], tightening.speed_knots[1:] * speed)
        acceleration_knots = tightening.acceleration_knots.copy()
        acceleration = np.where(self.acceleration > 1.0, (1.0 - margin) / self.acceleration, 1.0)
        middles = tightening.acceleration_middles * acceleration
        for part in (slice(None, -1), slice(1, None)):
            acceleration_knots[part] = np.minimum(
                acceleration_knots[part], tightening.acceleration_knots[part] * acceleration
            )
        return Tightening(torque_knots, torque_middles, speed_knots, acceleration_knots, middles)


def dense_check(problem, solution: PathSolution) -> tuple[PlanCheck, Excess]:
    """The independent check at ``check_density`` samples per interval, and its excesses.

    The motion is the solution's own interpolation (linear accelerations
    between knots, integrated exactly); torques are Pinocchio's RNEA on it
    and the path error is forward kinematics against x(s(t)), as for every
    two-step plan (:func:`redopt.verify.check_motion`).
    """
    density, intervals = problem.check_density, solution.intervals
    robot, topp = problem.robot, problem.topp
    q, qd, qdd, s, sd = _samples(problem, solution)
    verified = check_motion(
        robot, problem.path, topp, s, q, qd, qdd,
        tolerance=problem.limit_tolerance, path_tolerance_m=problem.path_tolerance_m,
        orientation_tolerance_rad=problem.orientation_tolerance_rad, sd=sd,
    )  # fmt: skip

    def per_interval(values: np.ndarray) -> np.ndarray:
        # Sample k * density is the knot k: both intervals beside it see it.
        inner = values[:-1].reshape(intervals, density, *values.shape[1:])
        ends = values[density::density][:, None]
        return np.maximum(inner.max(axis=1), ends[:, 0])

    torque = np.ones((intervals, robot.n))
    if topp.torque:
        tau = robot.inverse_dynamics_along(q, qd, qdd)
        torque = per_interval(np.abs(tau) / topp.torque_limits(robot))
    speed, acceleration = np.ones(intervals), np.ones(intervals)
    if topp.path_limited:
        velocity, point_acceleration = robot.point_motion(q, qd, qdd)
        if topp.path_speed is not None:
            speed = per_interval(np.linalg.norm(velocity, axis=1) / topp.path_speed)
        if topp.path_acceleration is not None:
            norm = np.linalg.norm(point_acceleration, axis=1)
            acceleration = per_interval(norm / topp.path_acceleration)
    return verified, Excess(torque, speed, acceleration)


def _samples(problem, solution: PathSolution) -> tuple[np.ndarray, ...]:
    """q, qd, qdd, s, sd at the dense check's samples (``check_density`` per interval)."""
    times = np.linspace(0.0, solution.t_f, problem.check_density * solution.intervals + 1)
    q, qd, qdd = solution.states(times)
    s, sd, _ = solution.path_states(times)
    return q, qd, qdd, s, sd


def slowing_to_limits(problem, solution: PathSolution) -> float | None:
    """The least factor k >= 1 that, slowing the motion k times, keeps every limit at every sample.

    Slowed k times (:meth:`PathSolution.time_scaled`), the joint path and
    s stay; velocities fall as 1 / k, accelerations and the dynamic part of
    the torques as 1 / k^2, and gravity's part stays: at each sample,
    |g + d u| <= tau_max for u = 1 / k^2 holds up to u = (tau_max - sign(d) g) / |d|.
    None when gravity alone exceeds a torque limit somewhere (no slowing helps).
    """
    robot, topp = problem.robot, problem.topp
    q, qd, qdd, _, _ = _samples(problem, solution)
    bounds = [np.ones(1)]  # u = 1: no slowing
    if topp.torque:
        limits = topp.torque_limits(robot)
        gravity = robot.inverse_dynamics_along(q, np.zeros_like(qd), np.zeros_like(qdd))
        dynamic = robot.inverse_dynamics_along(q, qd, qdd) - gravity
        room = limits - np.sign(dynamic) * gravity
        if np.any(np.abs(gravity) > limits):
            return None
        moving = np.abs(dynamic) > 0.0
        bounds.append(room[moving] / np.abs(dynamic[moving]))
    if topp.velocity:
        speed = np.abs(qd) / topp.velocity_limits(robot)
        bounds.append(1.0 / np.maximum(speed**2, 1e-300))
    if topp.acceleration:
        bounds.append(topp.acceleration_limits(robot) / np.maximum(np.abs(qdd), 1e-300))
    if topp.path_limited:
        velocity, acceleration = robot.point_motion(q, qd, qdd)
        if topp.path_speed is not None:
            speed = np.linalg.norm(velocity, axis=1) / topp.path_speed
            bounds.append(1.0 / np.maximum(speed**2, 1e-300))
        if topp.path_acceleration is not None:
            norm = np.linalg.norm(acceleration, axis=1)
            bounds.append(topp.path_acceleration / np.maximum(norm, 1e-300))
    u = min(float(np.min(b)) for b in bounds if b.size)
    return 1.0 / np.sqrt(u) if u > 0.0 else None
