"""A plan's motion as a function of time: q(t), q-dot(t), q-ddot(t) and the torques.

One sampler for every consumer: the plan result's ``motion``, ``redopt
export`` and ``redopt track`` (through :mod:`redopt.plan_folder`, which
rebuilds the same objects from a result's files) and the plan check all
evaluate the motion here, exactly to the time law the planner found:

* a two-step plan (:class:`PathMotion`): step 1's joint spline q(s) composed
  with step 2's s(t), TOPP-RA's piecewise-constant s-dd or the cubic law of a
  torque-rate plan, by eq. (2.2);
* a collocation plan (:class:`NodeMotion`): the transcription's own
  acceleration polynomials integrated from its nodes.

Torques are RNEA's on the plan's robot at the sampled states, not a stored
profile.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


def joint_states(
    joint_path: Any, s: np.ndarray, sd: np.ndarray, sdd: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """q, qd = q' s-dot, qdd = q' s-dd + q'' s-dot^2 of a joint path q(s), eq. (2.2)."""
    q, qp, qpp = joint_path(s), joint_path(s, 1), joint_path(s, 2)
    return q, qp * sd[:, None], qp * sdd[:, None] + qpp * (sd**2)[:, None]


class PlannedMotion:
    """The motion as a callable: ``motion(t)`` is q [rad] at t [s] in [0, t_f].

    ``t`` may be a number (the results have shape (n,)) or an array of times
    (shape (T, n)). Times outside [0, t_f] are refused: the plan says nothing
    about them. Subclasses give :attr:`duration` and :meth:`states`.

    Attributes:
        robot: The plan's robot (:class:`redopt.model.Robot`), for :meth:`torque`.
    """

    robot: Any

    @property
    def duration(self) -> float:
        """Motion time t_f [s]."""
        raise NotImplementedError

    def states(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions q [rad], qd [rad/s], qdd [rad/s^2] at ``times`` [s], shape (T, n) each."""
        raise NotImplementedError

    def __call__(self, t: float | np.ndarray) -> np.ndarray:
        """Joint positions q(t) [rad]."""
        return self._evaluate(t, 0)

    def velocity(self, t: float | np.ndarray) -> np.ndarray:
        """Joint velocities q-dot(t) [rad/s]."""
        return self._evaluate(t, 1)

    def acceleration(self, t: float | np.ndarray) -> np.ndarray:
        """Joint accelerations q-ddot(t) [rad/s^2]."""
        return self._evaluate(t, 2)

    def torque(self, t: float | np.ndarray) -> np.ndarray:
        """Joint torques tau(t) [Nm] by RNEA on the robot at (q, q-dot, q-ddot)(t), eq. (1.2)."""
        times, scalar = self._times(t)
        if self.robot is None:
            raise ValueError("this motion has no robot to compute torques with")
        tau = self.robot.inverse_dynamics_along(*self.states(times))
        return tau[0] if scalar else tau

    def _evaluate(self, t: float | np.ndarray, order: int) -> np.ndarray:
        times, scalar = self._times(t)
        values = self.states(times)[order]
        return values[0] if scalar else values

    def _times(self, t: float | np.ndarray) -> tuple[np.ndarray, bool]:
        times = np.asarray(t, dtype=float)
        scalar = times.ndim == 0
        times = np.atleast_1d(times)
        if times.ndim != 1:
            raise ValueError(f"t: expected a time or a 1-D array of times, got shape {times.shape}")
        duration = self.duration
        slack = 1e-12 * max(duration, 1.0)  # t_f itself, computed another way
        outside = ~np.isfinite(times) | (times < -slack) | (times > duration + slack)
        if outside.any():
            raise ValueError(
                f"t = {times[outside][0]!r} s is outside the motion, [0, {duration!r}] s"
            )
        return np.clip(times, 0.0, duration), scalar


@dataclass
class PathMotion(PlannedMotion):
    """A two-step plan: step 2's s(t) on step 1's joint spline q(s), eq. (2.2).

    Attributes:
        joint_path: Step 1's q(s) (:class:`~redopt.results.JointPath`).
        timing: Step 2's s(t) (:class:`~redopt.results.TimeParameterization`).
        robot: The plan's robot, for torques.
    """

    joint_path: Any
    timing: Any
    robot: Any = None

    @property
    def duration(self) -> float:
        return float(self.timing.duration)

    def states(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return joint_states(self.joint_path, *self.timing.sample_in_time(np.asarray(times)))

    def states_along(
        self, s: np.ndarray, sd: np.ndarray, sdd: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, qd, qdd at path states (s, s-dot, s-dd): where s-dd switches, either side's."""
        return joint_states(self.joint_path, s, sd, sdd)


@dataclass
class NodeMotion(PlannedMotion):
    """A collocation plan: its acceleration polynomials integrated from the nodes.

    Attributes:
        solution: The collocation solution (point-to-point or along the path),
            whose ``states`` integrate the transcription's own accelerations.
        robot: The plan's robot, for torques.
    """

    solution: Any
    robot: Any = None

    @property
    def duration(self) -> float:
        return float(self.solution.t[-1])

    def states(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self.solution.states(np.asarray(times))
