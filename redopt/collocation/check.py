"""The checks of a collocation solution, independent of its transcription.

Its controls drive Pinocchio's forward dynamics; the limits and the goal
are checked on that simulated motion and along the transcription's own
interpolation, with the task's ``check`` tolerances.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from redopt.collocation.problem import Goal, Solution
from redopt.model import Robot
from redopt.results import JointPath, Trajectory
from redopt.timing import InfeasibleParameterization, ToppSettings, parameterize


@dataclass(frozen=True)
class Tolerances:
    """What a verified solution may not exceed: ratio to the limits and terminal error."""

    limit_ratio: float = 1.01
    terminal: float = 1e-3
    density: int = 10


#: The tolerances of the ``check`` section's defaults.
DEFAULT_TOLERANCES = Tolerances()


@dataclass
class Verification:
    """Checks of a collocation solution independent of its transcription.

    The solution's controls (linear on each interval for the trapezoid,
    quadratic through the midpoint for Hermite-Simpson) drive Pinocchio's
    forward dynamics (ABA, RK4, 20 steps per interval); the limits and the
    goal are checked on that simulated motion, which is also the motion redopt
    writes out. The limits are checked as well along the transcription's own
    interpolation of the states, 10 points per interval.

    Attributes:
        max_torque_ratio: max |tau_i| / tau_i,max of the controls, dense.
        max_velocity_ratio: max |qd_i| / qd_i,max of the simulated motion.
        terminal_error: ||f(q(t_f)) - x_f|| [m] or ||q(t_f) - q_f|| [rad], simulated.
        terminal_velocity: ||qd(t_f)|| of the simulated motion [rad/s].
        simulation_deviation_rad: max ||q_sim - q|| at the nodes.
        interpolation_torque_ratio, interpolation_velocity_ratio: the same
            ratios with tau from RNEA along the transcription's own
            interpolation of the states, 10 points per interval (how far the
            transcription is from continuous-time feasibility between nodes).
        topp_duration_s: TOPP-RA's minimum time on the optimal joint path
            (the simulated motion's, parameterized by its length).
    """

    max_torque_ratio: float
    max_velocity_ratio: float
    terminal_error: float
    terminal_velocity: float
    simulation_deviation_rad: float
    interpolation_torque_ratio: float
    interpolation_velocity_ratio: float
    topp_duration_s: float | None
    torque_checked: bool
    velocity_checked: bool
    tolerances: Tolerances = DEFAULT_TOLERANCES

    @property
    def passed(self) -> bool:
        """Within the tolerated ratio of the limits (simulated and interpolated), near the goal."""
        torque = max(self.max_torque_ratio, self.interpolation_torque_ratio)
        velocity = max(self.max_velocity_ratio, self.interpolation_velocity_ratio)
        limit = self.tolerances.limit_ratio
        return (
            (not self.torque_checked or torque <= limit)
            and (not self.velocity_checked or velocity <= limit)
            and self.terminal_error <= self.tolerances.terminal
        )

    def as_dict(self) -> dict:
        """JSON-ready figures."""
        figures = {k: v for k, v in self.__dict__.items() if k != "tolerances"}
        return {**figures, "passed": self.passed}


def _terminal_error(robot: Robot, q: np.ndarray, goal: Goal) -> float:
    if goal.position is not None:
        return float(np.linalg.norm(robot.forward_kinematics(q) - goal.position))
    return float(np.linalg.norm(q - goal.q))


def simulate(robot: Robot, solution: Solution, substeps: int = 20) -> Trajectory:
    """The motion that the solution's controls produce: ABA, RK4, ``substeps`` per interval."""
    q, qd = solution.q[0].copy(), solution.qd[0].copy()
    times = [0.0]
    rows_q, rows_qd, rows_qdd, rows_tau = [q.copy()], [qd.copy()], [], []
    for k in range(len(solution.t) - 1):
        h = (solution.t[k + 1] - solution.t[k]) / substeps
        for j in range(substeps):
            t0 = solution.t[k] + j * h
            u0, u1, u2 = solution.torque(np.array([t0, t0 + 0.5 * h, t0 + h]))
            q, qd, qdd = robot.rk4_step(q, qd, h, u0, u1, u2)
            rows_qdd.append(qdd)
            rows_tau.append(u0)
            times.append(t0 + h)
            rows_q.append(q.copy())
            rows_qd.append(qd.copy())
    u_end = solution.tau[-1]
    rows_tau.append(u_end)
    rows_qdd.append(robot.forward_dynamics(q, qd, u_end))
    t = np.array(times)
    return Trajectory(
        t=t,
        s=t / solution.t_f,
        sd=np.full(len(t), 1.0 / solution.t_f),
        sdd=np.zeros(len(t)),
        q=np.array(rows_q),
        qd=np.array(rows_qd),
        qdd=np.array(rows_qdd),
        tau=np.array(rows_tau),
    )


def joint_path_by_length(q: np.ndarray) -> JointPath:
    """The joint path through the nodes, parameterized by normalized joint-space length.

    Rest-to-rest motions have q' = 0 at both ends when parameterized by time;
    by length the tangent never vanishes, which TOPP needs at the ends.
    """
    lengths = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))])
    keep = np.concatenate([[True], np.diff(lengths) > 1e-12])
    return JointPath(lengths[keep] / lengths[-1], q[keep])


def verify(
    robot: Robot,
    solution: Solution,
    goal: Goal,
    limits: ToppSettings,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> tuple[Verification, Trajectory]:
    """The checks of :class:`Verification`, and the simulated motion."""
    simulated = simulate(robot, solution)
    nodes = np.searchsorted(simulated.t, solution.t - 1e-12)
    times = np.linspace(0.0, solution.t_f, tolerances.density * (len(solution.t) - 1) + 1)
    q, qd, qdd = solution.states(times)
    tau = robot.inverse_dynamics_along(q, qd, qdd)
    torque_limits, velocity_limits = limits.torque_limits(robot), limits.velocity_limits(robot)
    try:
        topp = parameterize(robot, joint_path_by_length(simulated.q), limits).duration
    except InfeasibleParameterization:
        topp = None
    verification = Verification(
        max_torque_ratio=float(np.max(np.abs(solution.torque(times)) / torque_limits)),
        max_velocity_ratio=float(np.max(np.abs(simulated.qd) / velocity_limits)),
        terminal_error=_terminal_error(robot, simulated.q[-1], goal),
        terminal_velocity=float(np.linalg.norm(simulated.qd[-1])),
        simulation_deviation_rad=float(
            np.max(np.linalg.norm(simulated.q[nodes] - solution.q, axis=1))
        ),
        interpolation_torque_ratio=float(np.max(np.abs(tau) / torque_limits)),
        interpolation_velocity_ratio=float(np.max(np.abs(qd) / velocity_limits)),
        topp_duration_s=topp,
        torque_checked=limits.torque,
        velocity_checked=limits.velocity,
        tolerances=tolerances,
    )
    return verification, simulated


def slowed(robot: Robot, solution: Solution, factor: float) -> Solution:
    """The same joint path ``factor`` (>= 1) times slower (:meth:`Solution.time_scaled`).

    Rest to rest stays rest to rest, and the goal is the same; the torques
    are RNEA's of the slower motion (their dynamic part falls as 1 / k^2).
    """
    scaled = solution.time_scaled(factor)
    if scaled.qdd is None:
        return scaled
    middle = scaled.middle
    if middle is not None:
        q_m, qd_m, _, qdd_m = middle
        middle = (q_m, qd_m, robot.inverse_dynamics_along(q_m, qd_m, qdd_m), qdd_m)
    tau = robot.inverse_dynamics_along(scaled.q, scaled.qd, scaled.qdd)
    return replace(scaled, tau=tau, middle=middle)


#: Time scalings tried on a solution just over its limits, and the most slowing allowed.
SLOWING_TRIES = 4
MAX_SLOWING = 1.01


def slowed_to_limits(
    robot: Robot,
    solution: Solution,
    goal: Goal,
    limits: ToppSettings,
    tolerances: Tolerances,
    verification: Verification,
) -> tuple[Solution, Verification, Trajectory] | None:
    """The solution slowed just enough that it passes, if at most 1 % slower does it.

    A solution whose motion exceeds a limit between its nodes by a fraction
    of a percent (the NLP bounds the nodes and a few phases) is slowed by
    about the square root of its torque excess (the dynamic part of the
    torques falls as 1 / k^2, the velocities as 1 / k), checked again, and
    slowed further if needed. None when the excess is not so small, or is
    the goal's or gravity's (which no slowing removes).
    """
    if verification.terminal_error > tolerances.terminal:
        return None
    limit = tolerances.limit_ratio
    k = 1.0
    for _ in range(SLOWING_TRIES):
        worst_torque = max(verification.max_torque_ratio, verification.interpolation_torque_ratio)
        worst_velocity = max(
            verification.max_velocity_ratio, verification.interpolation_velocity_ratio
        )
        step = max(
            np.sqrt(worst_torque / limit) if limits.torque else 1.0,
            worst_velocity / limit if limits.velocity else 1.0,
            1.0,
        ) * (1.0 + 1e-6)
        k *= step
        if k > MAX_SLOWING:
            return None
        candidate = slowed(robot, solution, k)
        verification, simulated = verify(robot, candidate, goal, limits, tolerances)
        if verification.passed:
            return candidate, verification, simulated
    return None
