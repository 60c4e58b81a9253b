"""Plan a point-to-point task by collocation: multi-start, refine, verify."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from redopt.catalog import PLANNERS, POINT_TO_POINT
from redopt.collocation.solver import (
    CollocationSettings,
    Goal,
    PointToPoint,
    Solution,
    StartRecord,
    goal_configuration,
    straight_guess,
    time_guess,
)
from redopt.model import Robot
from redopt.results import JointPath, PlanCheck, PlanResult, PlanStatus, Trajectory
from redopt.timing import InfeasibleParameterization, ToppSettings, parameterize

#: Spread of the random perturbations of q0 that seed the goal configurations [rad].
PERTURBATION = 0.3


@dataclass
class PointToPointProblem:
    """A validated point-to-point task, as plain values.

    Attributes:
        name: Task name.
        robot: The robot (active joints only).
        q0: Start configuration, at rest [rad].
        goal: The goal, a position x_f (2.32) or a configuration q_f (2.35).
        topp: The limits applied (and TOPP's settings for the check on the optimal path).
        collocation: Transcription, intervals, starts, IPOPT options.
        method: The registered name of the solver.
        check_density: Points per interval at which the interpolation is checked.
        limit_tolerance: Relative excess over a limit that fails the check.
        goal_tolerance: Terminal error that fails the check [m or rad].
        source: The task source it was built from (None if built by hand).
    """

    name: str
    robot: Robot
    q0: np.ndarray
    goal: Goal
    topp: ToppSettings
    collocation: CollocationSettings
    method: str
    check_density: int = 10
    limit_tolerance: float = 0.01
    goal_tolerance: float = 1e-3
    source: Any = None
    #: A point-to-point task has no Cartesian path and no path sampling step.
    path = None
    ds = None


@dataclass(frozen=True)
class Tolerances:
    """What a verified solution may not exceed: ratio to the limits and terminal error."""

    limit_ratio: float = 1.01
    terminal: float = 1e-3
    density: int = 10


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
    tolerances: Tolerances = Tolerances()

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


def resample(trajectory: Trajectory, rows: int) -> Trajectory:
    """A trajectory at ``rows`` instants uniform in time (linear interpolation)."""
    t = np.linspace(trajectory.t[0], trajectory.t[-1], rows)

    def columns(values):
        return np.array([np.interp(t, trajectory.t, column) for column in values.T]).T

    return Trajectory(
        t=t,
        s=np.interp(t, trajectory.t, trajectory.s),
        sd=np.interp(t, trajectory.t, trajectory.sd),
        sdd=np.interp(t, trajectory.t, trajectory.sdd),
        q=columns(trajectory.q),
        qd=columns(trajectory.qd),
        qdd=columns(trajectory.qdd),
        tau=columns(trajectory.tau),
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
    tolerances: Tolerances = Tolerances(),
) -> tuple[Verification, Trajectory]:
    """The checks of :class:`Verification`, and the simulated motion."""
    simulated = simulate(robot, solution)
    nodes = np.searchsorted(simulated.t, solution.t - 1e-12)
    times = np.linspace(0.0, solution.t_f, tolerances.density * (len(solution.t) - 1) + 1)
    q, qd, qdd = solution.states(times)
    tau = np.array([robot.inverse_dynamics(*row) for row in zip(q, qd, qdd, strict=True)])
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


def solve(
    problem: PointToPointProblem, progress: Callable[[str], None] | None = None
) -> PlanResult:
    """The minimum-time motion of a point-to-point problem, checked with its tolerances."""
    tolerances = Tolerances(
        1.0 + problem.limit_tolerance, problem.goal_tolerance, problem.check_density
    )
    result = plan_point_to_point(
        problem.robot,
        problem.q0,
        problem.goal,
        problem.topp,
        problem.collocation,
        progress,
        tolerances,
    )
    result.method = problem.method
    return result


def plan_point_to_point(
    robot: Robot,
    q0: np.ndarray,
    goal: Goal,
    limits: ToppSettings,
    settings: CollocationSettings,
    progress: Callable[[str], None] | None = None,
    tolerances: Tolerances = Tolerances(),
) -> PlanResult:
    """Minimum-time motion from rest at q0 to rest at the goal, eq. (2.31).

    Start 0 interpolates toward the goal configuration reached from q0; the
    others toward goal configurations reached from random perturbations of q0.
    Each start is solved on ``settings.intervals`` intervals, then refined.
    """
    problem = PointToPoint(robot, q0, goal, limits, settings)
    rng = np.random.default_rng(settings.seed)
    result = PlanResult(
        status=PlanStatus.INFEASIBLE,
        method=PLANNERS.names(POINT_TO_POINT)[0],
        params={
            "transcription": settings.transcription,
            "intervals": [settings.intervals, *settings.refine],
            "starts": settings.starts,
        },
    )
    result.q0 = np.asarray(q0, float)
    records, best, unverified = [], None, None
    start_time = time.perf_counter()
    for index in range(settings.starts):
        seed = q0 if index == 0 else q0 + rng.normal(scale=PERTURBATION, size=robot.n)
        kind = (
            "interpolation toward the goal from q0"
            if index == 0
            else "interpolation toward the goal from a perturbed q0"
        )
        target = goal_configuration(robot, seed, goal)
        if target is None:
            records.append(StartRecord(index, kind, "goal out of reach", False, None, 0, 0.0))
            continue
        guess = straight_guess(
            robot, q0, target, time_guess(robot, q0, target, limits), settings.intervals + 1
        )
        solution = problem.solve(settings.intervals, guess)
        iterations, wall = solution.iterations, solution.wall_s
        for intervals in settings.refine:
            solution = problem.solve(intervals, solution)
            iterations, wall = iterations + solution.iterations, wall + solution.wall_s
        record = StartRecord(
            index,
            kind,
            solution.status,
            solution.success,
            solution.t_f if solution.success else None,
            iterations,
            wall,
        )
        records.append(record)
        if solution.success:
            verification, motion = verify(robot, solution, goal, limits, tolerances)
            record.verified = verification.passed
            record.verification = verification.as_dict()
            candidate = (solution, verification, motion)
            if verification.passed and (best is None or solution.t_f < best[0].t_f):
                best = candidate
            if not verification.passed and (unverified is None or solution.t_f < unverified[0].t_f):
                unverified = candidate
        if progress is not None:
            progress(
                f"start {index + 1}/{settings.starts}: {solution.status}, "
                f"t_f = {solution.t_f:.4f} s, {iterations} iterations, {wall:.2f} s"
            )
    result.step2_wall_s = time.perf_counter() - start_time
    result.collocation = {"starts": [r.as_dict() for r in records]}
    if best is None and unverified is None:
        result.message = (
            f"Collocation found no solution in {settings.starts} starts: "
            + "; ".join(f"start {r.index}: {r.status}" for r in records)
            + "."
        )
        return result
    solution, verification, motion = best or unverified
    result.status = PlanStatus.OK
    if best is None:
        # The fastest solution that failed its verification is still written.
        result.status = PlanStatus.LIMIT_VIOLATION
        result.message = (
            f"No collocation solution passed its verification (the best, t_f = "
            f"{solution.t_f:.4f} s on {solution.intervals} intervals: simulated with its "
            f"controls, it reaches {verification.max_torque_ratio:.4f} of the torque and "
            f"{verification.max_velocity_ratio:.4f} of the velocity limits, and ends "
            f"{verification.terminal_error:.2e} from the goal; along its interpolation, "
            f"{verification.interpolation_torque_ratio:.4f} and "
            f"{verification.interpolation_velocity_ratio:.4f}). Try more intervals "
            "(collocation.intervals or collocation.refine), collocation.interval_bounds: "
            "true, or the other transcription."
        )
    rows = max(1000, int(np.ceil(solution.t_f * 1000.0)) + 1)
    result.trajectory = resample(motion, rows)
    result.joint_path = joint_path_by_length(motion.q)
    result.collocation.update(
        verification=verification.as_dict(), t_f=solution.t_f, intervals=solution.intervals
    )
    result.check = PlanCheck(
        samples=len(motion.t),
        max_torque_ratio=verification.max_torque_ratio,
        max_velocity_ratio=verification.max_velocity_ratio,
        max_path_error_m=None,
        torque_checked=limits.torque,
        velocity_checked=limits.velocity,
        tolerance=tolerances.limit_ratio - 1.0,
    )
    return result
