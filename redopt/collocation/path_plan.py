"""The path optimum: minimum time along a Cartesian path, the joint path free.

Each warm start is a two-step plan (PGV, WPV, ACC) of the same task: its
motion, sampled at the mesh's knots, starts IPOPT on the NLP of
:mod:`redopt.collocation.along_path`. The distinct starts are solved once
each on the first mesh (in worker processes when there are cores to spare),
since they can land in different local optima; the fastest is refined, each
finer mesh warm-started from the last. The NLP bounds the limits at the
knots and the interval middles only, so the last mesh is then settled: the
dense check finds where a limit is exceeded between them, those bounds are
tightened by the excess and the mesh is solved again (warm), until every
limit holds at every check sample (or a path error sends it to a finer
mesh). The fastest verified solution is the plan.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from redopt.collocation.along_path import AlongPath
from redopt.collocation.check import joint_path_by_length
from redopt.collocation.path_solution import PathSolution, guess_from_samples
from redopt.collocation.plan import failure_status, start_jobs
from redopt.collocation.problem import CollocationSettings
from redopt.collocation.settle import REFINE_TOL, Budget, check, refine, settle
from redopt.executor import Backend, run_all
from redopt.results import NodeMotion, PlanCheck, PlanResult, PlanStatus, Trajectory, joint_states

#: Rows of the time-uniform trajectory: 1 kHz, and at least this many.
MIN_ROWS = 1000

#: IPOPT's tolerance on the first mesh, where the starts are ranked: on the
#: LWR line each start reaches t_f within 0.05 % of its optimum in 24
#: iterations instead of 80 at the default 1e-8. The fastest is then solved
#: at the full tolerance on twice the intervals (polishing it on its own
#: mesh from its multipliers took 47 iterations more: the finer mesh costs
#: less than the polish and the refinement together, and the first mesh's
#: t_f is 0.42 % above the finer one's there).
RANKING_TOL = 1e-5


@dataclass(frozen=True)
class WarmStart:
    """A two-step plan that seeds the NLP: its scheme and its time-uniform motion."""

    scheme: str
    duration_s: float
    trajectory: Trajectory


#: A warm start whose two-step t_f is this much above the fastest start's is
#: not solved: on the shipped tasks such starts (xArm 7 circle: WPV at 5.6
#: times ACC's t_f) ended in slower local optima or in the same one.
START_SPREAD = 0.25

#: Two warm starts whose joint positions, at the same share of their motion
#: time, stay this close [rad] (and whose durations agree within 1 %) are one.
SAME_MOTION_RAD = 0.01


def distinct(starts: list[WarmStart]) -> tuple[list[WarmStart], dict[str, str]]:
    """The starts worth solving, fastest first, and why each other one is not.

    ACC at its defaults follows PGV's joint path on most arms: solving both
    would land twice in one basin (the start left out maps to the one it
    repeats); a start far slower than the fastest (``START_SPREAD``) maps to
    ``"slow"``.
    """
    kept: list[WarmStart] = []
    same: dict[str, str] = {}
    phases = np.linspace(0.0, 1.0, 101)
    fastest = min(start.duration_s for start in starts)
    starts = sorted(starts, key=lambda start: start.duration_s)

    def positions(start):
        t = start.trajectory.t
        return np.array([np.interp(phases * t[-1], t, q) for q in start.trajectory.q.T]).T

    for start in starts:
        if start.duration_s > (1.0 + START_SPREAD) * fastest:
            same[start.scheme] = "slow"
            continue
        for other in kept:
            close = np.max(np.abs(positions(start) - positions(other))) < SAME_MOTION_RAD
            if close and abs(start.duration_s / other.duration_s - 1.0) < 0.01:
                same[start.scheme] = other.scheme
                break
        else:
            kept.append(start)
    return kept, same


def slow_motion(joint_path: Any, velocity_limits: np.ndarray, samples: int = 1001) -> Trajectory:
    """A rest-to-rest motion along a joint path whose timing step 2 did not find.

    s(t) = 3 tau^2 - 2 tau^3 (tau = t / T), with T twice what keeps every joint
    within its velocity limit (peak s-dot = 1.5 / T): a start for the NLP, not
    a plan (its torques are not looked at).
    """
    grid = np.linspace(0.0, 1.0, samples)
    slope = np.max(np.abs(joint_path(grid, 1)) / velocity_limits[None, :])
    T = max(3.0 * slope, 0.1)
    t = np.linspace(0.0, T, samples)
    tau = t / T
    s, sd, sdd = 3 * tau**2 - 2 * tau**3, 6 * (tau - tau**2) / T, 6 * (1 - 2 * tau) / T**2
    q, qd, qdd = joint_states(joint_path, s, sd, sdd)
    return Trajectory(t=t, s=s, sd=sd, sdd=sdd, q=q, qd=qd, qdd=qdd, tau=np.zeros_like(q))


#: The NLP the worker processes solve (fork keeps it), and its problem.
_ACTIVE: tuple[AlongPath, Any] | None = None


def _solve_start(
    guess: PathSolution, barrier: float, tol: float
) -> tuple[PathSolution, PlanCheck | None]:
    nlp, problem = _ACTIVE
    solution = nlp.solve(guess, barrier=barrier, tol=tol)
    return solution, check(problem, solution) if solution.success else None


def _record(name: str, solution: PathSolution, verified: PlanCheck | None) -> dict[str, Any]:
    return {
        "start": name,
        "intervals": solution.intervals,
        "status": solution.status,
        "t_f": solution.t_f if solution.success else None,
        "iterations": solution.iterations,
        "wall_s": solution.wall_s,
        "verified": verified is not None and verified.passed,
    }


def plan_along_path(
    problem: Any,
    starts: list[WarmStart],
    settings: CollocationSettings,
    progress: Callable[[str], None] | None = None,
) -> PlanResult:
    """The minimum time along ``problem.path`` from rest at ``problem.q0`` to rest.

    Args:
        problem: A path problem (:class:`~redopt.problem.PlanningProblem`), q0 on the path.
        starts: The two-step plans that seed the NLP (at least one).
        settings: The first mesh (``intervals``), the refinements, IPOPT's options.
        progress: Called with one line per solve.
    """
    global _ACTIVE
    result = PlanResult(
        status=PlanStatus.OK,
        method="collocation",
        params={
            "intervals": [settings.intervals, *settings.refine],
            "warm_starts": [start.scheme for start in starts],
        },
    )
    result.q0 = np.asarray(problem.q0, float)
    begin = time.perf_counter()
    starts, same = distinct(starts)
    time_unit = min(start.duration_s for start in starts)
    nlp = AlongPath(problem.robot, problem.path, problem.q0, problem.topp, settings, time_unit)
    fields = ("t", "q", "qd", "qdd", "s", "sd", "sdd")
    # One start and one barrier leave nothing to rank: that start is solved
    # directly on the first finer mesh, at its tolerance (on the xArm 7
    # circle 28 iterations on 50 intervals and 43 on 100 become 27 on 100).
    finer = settings.refine or (2 * settings.intervals,)
    direct = len(starts) * len(settings.barriers) == 1 and finer[0] <= settings.max_intervals
    first, tol = (finer[0], REFINE_TOL) if direct else (settings.intervals, RANKING_TOL)
    guesses = {
        start.scheme: guess_from_samples(
            *(getattr(start.trajectory, name) for name in fields), first
        )
        for start in starts
    }
    for barrier in settings.barriers:  # before forking: the workers share them
        nlp.build(first, barrier=barrier, tol=tol)
    records: list[dict[str, Any]] = []
    candidates: list[tuple[str, PathSolution, PlanCheck]] = []

    def report(key, outcome):
        (name, barrier), (solution, verified) = key, outcome
        records.append({**_record(name, solution, verified), "mu_init": barrier})
        if verified is not None:
            candidates.append((name, solution, verified))
        if progress is not None:
            progress(
                f"path optimum from the {name.upper()} plan (mu_init {barrier:g}) on "
                f"{solution.intervals} intervals: "
                f"{solution.status}, t_f = {solution.t_f:.4f} s, {solution.iterations} "
                f"iterations, {solution.wall_s:.2f} s"
            )

    def crashed(key, message):
        status = f"solver_failed ({message})"
        records.append({"start": key[0], "mu_init": key[1], "t_f": None, "verified": False,
                        "status": status, "intervals": first})  # fmt: skip

    _ACTIVE = (nlp, problem)
    try:
        work = [((name, barrier), (guess, barrier, tol))
                for barrier in settings.barriers for name, guess in guesses.items()]  # fmt: skip
        jobs = start_jobs(settings, len(work))
        if jobs == 1:
            for key, arguments in work:
                report(key, _solve_start(*arguments))
        else:
            run_all(Backend("local", jobs), _solve_start, work, report, crashed)
    finally:
        _ACTIVE = None
    order = {start.scheme: index for index, start in enumerate(starts)}
    records.sort(key=lambda record: (order[record["start"]], -record["mu_init"]))
    if not candidates:
        result.status = failure_status([record["status"] for record in records])
        hint = (
            " IPOPT found the constraints infeasible: along this path the arm may not hold "
            "itself within its limits in any posture (step 2 of a scheme names where)."
            if result.status == PlanStatus.INFEASIBLE
            else " Try more collocation.intervals, or a larger collocation.max_cpu_s."
        )
        result.message = (
            "Collocation along the path found no solution from any warm start: "
            + "; ".join(f"{r['start']} (mu_init {r['mu_init']:g}): {r['status']}" for r in records)
            + "."
            + hint
        )
        result.step2_wall_s = time.perf_counter() - begin
        result.collocation = {"starts": records, "refinements": []}
        return result
    # The fastest start is refined first (a finer mesh usually removes what
    # its check found between knots); if no mesh of its passes, the fastest
    # verified start is refined too. Any verified mesh of either may win.
    candidates.sort(key=lambda c: c[1].t_f)
    verified = [c for c in candidates if c[2].passed]
    chains = [candidates[0], *(c for c in verified[:1] if c is not candidates[0])]
    refinements: list[dict[str, Any]] = []
    spent = sum(solution.cpu_s for _, solution, _ in candidates)
    for name, solution, _ in chains:
        budget = Budget(settings.budget_cpu_s, spent)
        meshes = tuple(m for m in finer if solution.intervals < m <= settings.max_intervals)
        chain, tightening = refine(nlp, problem, solution, meshes, progress, budget)
        last = chain[-1][0] if chain else solution
        chain += settle(nlp, problem, last, progress, budget, tightening if chain else None)
        spent = budget.spent
        refinements += [_record(name, mesh, mesh_check) for mesh, mesh_check in chain]
        verified += [(name, mesh, mesh_check) for mesh, mesh_check in chain if mesh_check.passed]
        if any(mesh_check.passed for _, mesh_check in chain) or spent >= settings.budget_cpu_s:
            break
    winner, best, best_check = min(verified or candidates, key=lambda c: c[1].t_f)
    # The meshes solved, not only those the task named (a refinement or the
    # settling may add finer ones).
    meshes_solved = {first, *(record["intervals"] for record in refinements)}
    result.params["intervals"] = sorted(meshes_solved)
    result.step2_wall_s = time.perf_counter() - begin
    result.collocation = {
        "starts": records,
        "refinements": refinements,
        "winner": winner,
        "same_motion": same,
        "t_f": best.t_f,
        "intervals": best.intervals,
        "cpu_s": spent,
        "budget_cpu_s": settings.budget_cpu_s,
    }
    fastest: dict[str, float | None] = {}
    for r in records:
        known = fastest.get(r["start"])
        fastest[r["start"]] = r["t_f"] if known is None else min(known, r["t_f"] or known)
    found = ", ".join(f"{name.upper()} {_seconds(t_f)}" for name, t_f in fastest.items())
    repeated = "".join(
        f"; {name.upper()}'s plan is over {START_SPREAD:.0%} slower, not solved"
        if other == "slow"
        else f"; {name.upper()}'s motion is {other.upper()}'s, solved once"
        for name, other in same.items()
    )
    slowed = (
        f", slowed {best.t_f / best.slowed_from_s - 1:.3%} from the NLP's "
        f"{best.slowed_from_s:.4f} s to keep every limit between knots"
        if best.slowed_from_s
        else ""
    )
    result.notes.append(
        f"the path optimum came from the {winner.upper()} plan's motion (from each plan on "
        f"{first} intervals: {found}{repeated}; t_f = {best.t_f:.4f} s on "
        f"{best.intervals} intervals{slowed})"
    )
    _finish(problem, result, best, best_check)
    if result.status != PlanStatus.OK and spent >= settings.budget_cpu_s:
        result.message += (
            f" Its CPU budget, collocation.budget_cpu_s = {settings.budget_cpu_s:g} s, was "
            f"spent ({spent:.1f} s): give it more."
        )
    return result


def _seconds(value: float | None) -> str:
    return "failed" if value is None else f"{value:.4f} s"


def _finish(problem: Any, result: PlanResult, solution: PathSolution, verified: PlanCheck) -> None:
    """The plan's files from the solution: its motion at 1 kHz, its joint path, the check."""
    rows = max(MIN_ROWS, int(np.ceil(solution.t_f * 1000.0)) + 1)
    t = np.linspace(0.0, solution.t_f, rows)
    q, qd, qdd = solution.states(t)
    s, sd, sdd = solution.path_states(t)
    tau = problem.robot.inverse_dynamics_along(q, qd, qdd)
    solution.tau = problem.robot.inverse_dynamics_along(solution.q, solution.qd, solution.qdd)
    result.solution = solution
    result.motion = NodeMotion(solution, problem.robot)
    result.trajectory = Trajectory(t=t, s=s, sd=sd, sdd=sdd, q=q, qd=qd, qdd=qdd, tau=tau)
    # q(s) is no function where the arm moves in its null space at s = 0: the
    # joint path is written by its own length (as for a point-to-point plan).
    result.joint_path = joint_path_by_length(q)
    result.check = verified
    if not verified.passed:
        result.status = PlanStatus.LIMIT_VIOLATION
        result.message = (
            f"The path optimum fails its independent check: {'; '.join(verified.violations)}. "
            "Try more intervals (collocation.intervals, collocation.refine)."
        )
