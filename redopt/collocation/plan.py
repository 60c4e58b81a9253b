"""Plan a point-to-point task by collocation: multi-start, refine, verify."""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from redopt.catalog import PLANNERS, POINT_TO_POINT
from redopt.collocation.check import (  # noqa: F401 - verify is part of this module's API
    DEFAULT_TOLERANCES,
    Tolerances,
    joint_path_by_length,
    slowed_to_limits,
    verify,
)
from redopt.collocation.guess import goal_configuration, straight_guess, time_guess
from redopt.collocation.problem import CollocationSettings, Goal, Solution, StartRecord
from redopt.collocation.solver import PointToPoint
from redopt.executor import WORKER_ENV, Backend, default_jobs, run_all
from redopt.model import Robot
from redopt.results import IPOPT_OUTCOMES, NodeMotion, PlanCheck, PlanResult, PlanStatus, Trajectory
from redopt.timing import ToppSettings
from redopt.tolerances import CHECK_DENSITY, LIMIT_TOLERANCE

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
    check_density: int = CHECK_DENSITY
    limit_tolerance: float = LIMIT_TOLERANCE
    goal_tolerance: float = 1e-3
    source: Any = None
    #: A point-to-point task has no Cartesian path and no path sampling step.
    path = None
    ds = None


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


#: Which of the starts' outcomes names a failed plan: a limit first (more time
#: or iterations may find a solution), infeasibility only if every start says so.
_FAILURE_ORDER = (
    PlanStatus.TIME_LIMIT,
    PlanStatus.ITERATION_LIMIT,
    PlanStatus.DIVERGED,
    PlanStatus.SOLVER_FAILED,
    PlanStatus.INFEASIBLE,
)


def _excess(verification) -> float:
    """The largest excess over a limit a verification found (relative)."""
    return (
        max(
            verification.max_torque_ratio,
            verification.interpolation_torque_ratio,
            verification.max_velocity_ratio,
            verification.interpolation_velocity_ratio,
        )
        - 1.0
    )


def failure_status(start_statuses: list[str]) -> PlanStatus:
    """The status of a plan none of whose starts found a solution."""
    found = {IPOPT_OUTCOMES.get(status, PlanStatus.SOLVER_FAILED) for status in start_statuses}
    return next((status for status in _FAILURE_ORDER if status in found), PlanStatus.INFEASIBLE)


#: The problem the worker processes of :func:`_solve_starts` solve (fork keeps it).
_ACTIVE: tuple[PointToPoint, Tolerances] | None = None


def _solve_start(index: int, guess: Solution) -> tuple[Solution, int, float, tuple | None]:
    """Start ``index`` on the active problem: solve, refine, verify (in a worker or here)."""
    problem, tolerances = _ACTIVE
    settings = problem.settings
    solution = problem.solve(settings.intervals, guess)
    iterations, wall = solution.iterations, solution.wall_s
    for intervals in settings.refine:
        solution = problem.solve(intervals, solution)
        iterations, wall = iterations + solution.iterations, wall + solution.wall_s
    checked = None
    if solution.success:
        checked = verify(problem.robot, solution, problem.goal, problem.limits, tolerances)
    return solution, iterations, wall, checked


def start_jobs(settings: CollocationSettings, starts: int) -> int:
    """Worker processes for ``starts`` starts: ``settings.jobs``, or one per core.

    One inside a worker process (a batch or tune evaluation already uses
    every core) and in a daemonic process, which may not start children.
    """
    if starts <= 1 or multiprocessing.current_process().daemon or os.environ.get(WORKER_ENV):
        return 1
    return max(1, min(starts, settings.jobs or default_jobs()))


def _solve_starts(problem, starts, tolerances, progress) -> dict[int, tuple]:
    """Every start, in worker processes when there are several cores.

    The NLPs are built here first, so that the forked workers share them. A
    start whose worker dies is reported as ``solver_failed``.
    """
    global _ACTIVE
    settings = problem.settings
    if starts:
        problem.time_unit = float(starts[0][2].t_f)
        for intervals in (settings.intervals, *settings.refine):
            problem.build(intervals)
    outcomes: dict[int, tuple] = {}

    def report(index, outcome):
        outcomes[index] = outcome
        if progress is not None:
            solution, iterations, wall, _ = outcome
            progress(
                f"start {index + 1}/{settings.starts}: {solution.status}, "
                f"t_f = {solution.t_f:.4f} s, {iterations} iterations, {wall:.2f} s"
            )

    def crashed(index, message):
        guess = next(g for i, _, g in starts if i == index)
        failed = Solution(guess.t_f, guess.t, guess.q, guess.qd, guess.tau, settings.intervals,
                          f"solver_failed ({message})", False, 0, 0.0)  # fmt: skip
        report(index, (failed, 0, 0.0, None))

    _ACTIVE = (problem, tolerances)
    try:
        jobs = start_jobs(settings, len(starts))
        if jobs == 1:
            for index, _, guess in starts:
                report(index, _solve_start(index, guess))
        else:
            work = [(index, (index, guess)) for index, _, guess in starts]
            run_all(Backend("local", jobs), _solve_start, work, report, crashed)
    finally:
        _ACTIVE = None
    return outcomes


def plan_point_to_point(
    robot: Robot,
    q0: np.ndarray,
    goal: Goal,
    limits: ToppSettings,
    settings: CollocationSettings,
    progress: Callable[[str], None] | None = None,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> PlanResult:
    """Minimum-time motion from rest at q0 to rest at the goal, eq. (2.31).

    Start 1 interpolates toward the goal configuration reached from q0; the
    others toward goal configurations reached from random perturbations of q0.
    Each start is solved on ``settings.intervals`` intervals, then refined.
    Without a solution the status says why (:func:`failure_status`).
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
    starts = []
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
        starts.append((index, kind, guess))
    outcomes = _solve_starts(problem, starts, tolerances, progress)
    for index, kind, _ in starts:
        solution, iterations, wall, checked = outcomes[index]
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
        if checked is not None:
            verification, simulated = checked
            record.verified = verification.passed
            record.verification = verification.as_dict()
            candidate = (solution, verification, simulated)
            if verification.passed and (best is None or solution.t_f < best[0].t_f):
                best = candidate
            if not verification.passed and (unverified is None or solution.t_f < unverified[0].t_f):
                unverified = candidate
    records.sort(key=lambda r: r.index)

    def slowed_by_a_hair(candidate):
        # Just over a limit between nodes: slowed by a hair, before a finer mesh.
        solution, verification, _ = candidate
        slower = slowed_to_limits(robot, solution, goal, limits, tolerances, verification)
        if slower is not None:
            result.notes.append(
                f"the fastest solution on {solution.intervals} intervals exceeded its limits "
                f"between nodes by {_excess(verification):.2%}; its motion was slowed to "
                f"t_f = {slower[0].t_f:.4f} s (+{slower[0].t_f / solution.t_f - 1:.3%})"
            )
        return slower

    if best is None and unverified is not None:
        best = slowed_by_a_hair(unverified)
    refinements = []
    while best is None and unverified is not None and len(refinements) < settings.auto_refine:
        # The fastest solution broke a limit between nodes or drifted when
        # simulated: the same start on twice the intervals, warm-started.
        previous = unverified[0]
        solution = problem.solve(2 * previous.intervals, previous)
        step = {"intervals": solution.intervals, "status": solution.status, "t_f": None}
        refinements.append(step)
        if progress is not None:
            progress(
                f"refinement on {solution.intervals} intervals: {solution.status}, "
                f"t_f = {solution.t_f:.4f} s, {solution.wall_s:.2f} s"
            )
        if not solution.success:
            break
        verification, simulated = verify(robot, solution, goal, limits, tolerances)
        step.update(t_f=solution.t_f, verified=verification.passed)
        if verification.passed:
            best = (solution, verification, simulated)
        else:
            unverified = (solution, verification, simulated)
            best = slowed_by_a_hair(unverified)
            step["slowed"] = best is not None
    if refinements:
        passed = best is not None
        result.notes.append(
            f"no start passed its verification on {settings.intervals} intervals; the "
            f"fastest was solved again on {', '.join(str(r['intervals']) for r in refinements)}"
            f" intervals ({'it passed' if passed else 'it still fails'}; "
            "collocation.auto_refine, summary.json collocation.refinements)"
        )
    result.step2_wall_s = time.perf_counter() - start_time
    result.collocation = {"starts": [r.as_dict() for r in records], "refinements": refinements}
    if best is None and unverified is None:
        result.status = failure_status([r.status for r in records])
        result.message = (
            f"Collocation found no solution in {settings.starts} starts: "
            + "; ".join(f"start {r.index + 1}: {r.status}" for r in records)
            + "."
        )
        if result.status == PlanStatus.TIME_LIMIT:
            result.message += (
                f" A start reached its time limit ({settings.time_limit_text()}): give it "
                "more time, or fewer intervals."
            )
        return result
    solution, verification, simulated = best or unverified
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
            "(collocation.intervals, collocation.refine or collocation.auto_refine), "
            "collocation.interval_bounds: true, or the other transcription."
        )
    rows = max(1000, int(np.ceil(solution.t_f * 1000.0)) + 1)
    result.solution = solution
    # trajectory.csv is the motion export and track sample: the solution's own
    # polynomials (the open-loop simulation above only checks them).
    result.motion = NodeMotion(solution, problem.robot)
    t = np.linspace(0.0, solution.t_f, rows)
    q, qd, qdd = result.motion.states(t)
    result.trajectory = Trajectory(
        t=t, s=t / solution.t_f, sd=np.full(rows, 1.0 / solution.t_f), sdd=np.zeros(rows),
        q=q, qd=qd, qdd=qdd, tau=problem.robot.inverse_dynamics_along(q, qd, qdd),
    )  # fmt: skip
    result.joint_path = joint_path_by_length(q)
    result.collocation.update(
        verification=verification.as_dict(), t_f=solution.t_f, intervals=solution.intervals
    )
    result.check = PlanCheck(
        samples=len(simulated.t),
        max_torque_ratio=verification.max_torque_ratio,
        max_velocity_ratio=verification.max_velocity_ratio,
        max_path_error_m=None,
        torque_checked=limits.torque,
        velocity_checked=limits.velocity,
        tolerance=tolerances.limit_ratio - 1.0,
    )
    return result
