"""The two-step minimum-time planner along a Cartesian path (§2.2-2.3).

Step 1 turns x(s) into a joint path q(s) with a redundancy scheme (PGV, WPV
or ACC); step 2 finds the time-optimal s(t) on it under the joint limits
(TOPP-RA); then every plan is checked independently on a dense resampling.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable

import numpy as np

from redopt.collocation.path_plan import WarmStart, plan_along_path, slow_motion
from redopt.collocation.plan import PointToPointProblem, solve
from redopt.problem import PlanningProblem  # noqa: F401 - part of the planner's API
from redopt.redundancy import (
    SCHEMES,
    PathLostError,
    ResolutionError,
    SingularJacobianError,
)
from redopt.redundancy.initial import find_initial_configuration
from redopt.results import IPOPT_OUTCOMES, PathMotion, PlanResult, PlanStatus
from redopt.timing import InfeasibleParameterization, ToppSettings, parameterize
from redopt.timing.regrid import between_grid_points, finer_grid, grid_outcome, regrid_note
from redopt.timing.torque_rate import TorqueRateFailure
from redopt.verify import check_plan, sample_trajectory

#: Rows of the time-uniform trajectory: at least this many, and 1 kHz at least.
MIN_TRAJECTORY_ROWS = 1000
TRAJECTORY_RATE_HZ = 1000.0


def plan(
    problem: PlanningProblem | PointToPointProblem, progress: Callable[[str], None] | None = None
) -> PlanResult:
    """Plan the minimum-time motion of ``problem``; never raises for expected failures.

    A path problem goes through steps 1 and 2; a point-to-point problem to
    the global solver (:func:`redopt.collocation.plan.solve`).

    Returns:
        A result whose status says whether step 1 or 2 failed, or whether the
        plan failed its independent check; the fields filled are those reached.
    """
    if isinstance(problem, PointToPointProblem):
        return solve(problem, progress)
    if problem.method == "auto":
        return default_plan(problem, progress)
    if problem.collocation is not None:
        return path_optimum(problem, progress)
    # Imported here, not at start-up (validate and --help need neither), and
    # before the clocks start: an import is not step 1's or step 2's time.
    import scipy.interpolate  # noqa: F401 - the joint path's spline

    import redopt.timing.toppra_backend  # noqa: F401 - step 2

    result = _joint_path(problem)
    if result.joint_path is None:
        return result
    topp = problem.topp
    while True:
        start = time.perf_counter()
        try:
            result.timing = parameterize(problem.robot, result.joint_path, topp)
        except InfeasibleParameterization as exc:
            result.status = PlanStatus.INFEASIBLE
            result.message = f"Step 2 failed: {exc}."
            return result
        except TorqueRateFailure as exc:
            result.status = IPOPT_OUTCOMES.get(exc.return_status, PlanStatus.SOLVER_FAILED)
            result.message = (
                f"Step 2 failed: the third-order program of limits.torque_rate did not "
                f"converge ({exc}); try fewer topp.rate_intervals, or a looser bound."
            )
            return result
        finally:
            result.step2_wall_s += time.perf_counter() - start
        if topp.duration is not None:
            shortest = result.timing.duration
            if topp.duration < shortest * (1.0 - 1e-12):
                result.status = PlanStatus.INFEASIBLE
                result.message = (
                    f"Step 2 failed: topp.duration = {topp.duration:g} s is shorter than the "
                    f"minimum time along this joint path, t_f* = {shortest:.6f} s, under the "
                    "applied limits: give a duration of at least that."
                )
                return result
            result.timing = result.timing.slowed_to(topp.duration)
        start = time.perf_counter()
        result.check = _check(problem, result, topp)
        result.check_wall_s += time.perf_counter() - start
        finer = finer_grid(result, topp)
        if finer is None:
            break
        result.regrid += (grid_outcome(result),)
        topp = finer
    if result.regrid:
        result.regrid += (grid_outcome(result),)
        result.notes.append(regrid_note(result.regrid, topp))
    start = time.perf_counter()
    _sample(problem, result)
    result.check_wall_s += time.perf_counter() - start
    if not result.check.passed:
        result.status = PlanStatus.LIMIT_VIOLATION
        hint = ""
        # The grid explains torque and velocity excesses between grid points; a
        # joint out of its range is the joint path's, whatever the grid.
        if topp.torque_rate is not None and between_grid_points(result.check):
            tried = ", ".join(str(points - 1) for points, _, _ in result.regrid)
            hint = (
                " Between the knots of the third-order motion the torques change faster than "
                "its time intervals resolve"
                + (f" ({tried} intervals were tried)" if tried else "")
                + ": try more topp.rate_intervals or topp.regrid."
            )
        elif any(v.startswith(("torque", "velocity")) for v in result.check.violations):
            tried = ", ".join(str(points) for points, _, _ in result.regrid)
            hint = (
                " Between grid points the joint path changes faster than the TOPP grid "
                "resolves"
                + (f" (grids of {tried} points were tried)" if tried else "")
                + ": try more topp.gridpoints or topp.regrid (or a smoother joint path)."
            )
        violations = "; ".join(result.check.violations)
        result.message = f"The plan fails its independent check: {violations}.{hint}"
    return result


def _joint_path(problem: PlanningProblem) -> PlanResult:
    """Step 1: q0 (searched, or moved onto the path's start) and the scheme's joint path q(s).

    Returns:
        A result with ``joint_path`` set, or without it and a status saying why.
    """
    scheme_class = SCHEMES[problem.method]
    scheme = scheme_class(
        problem.robot, problem.params, problem.min_singular_value, problem.joint_ranges
    )
    result = PlanResult(
        status=PlanStatus.OK, method=problem.method, params=problem.params.as_dict()
    )

    q0 = problem.q0
    if problem.initial_search is not None:
        search = find_initial_configuration(
            problem.robot,
            problem.path.position(0.0),
            problem.path.tangent(0.0),
            problem.initial_search,
        )
        result.initial_search = search
        if not search.converged:
            result.status = PlanStatus.START_NOT_FOUND
            result.message = (
                f"The initial-configuration search (field 'q0.auto') from seed "
                f"{np.round(problem.initial_search.seed, 4).tolist()} failed: {search.message}."
            )
            return result
        q0 = search.q0
    else:
        # Configurations printed to two decimals (as in the thesis's tables) miss
        # the path start by millimetres; the loader accepts a gap up to
        # start_tolerance_m, closed here so that step 1 starts on the path.
        q0 = problem.robot.move_to(q0, problem.path.position(0.0))
    result.q0 = q0

    start = time.perf_counter()
    try:
        result.joint_path = scheme.resolve(problem.path, q0, problem.ds)
    except ResolutionError as exc:
        if isinstance(exc, SingularJacobianError):
            result.status = PlanStatus.SINGULAR
        elif isinstance(exc, PathLostError):
            result.status = PlanStatus.PATH_LOST
        else:
            result.status = PlanStatus.DIVERGED
        result.message = f"Step 1 ({problem.method}) stopped: {exc}."
        return result
    finally:
        result.step1_wall_s = time.perf_counter() - start
    compile_s = result.joint_path.info.get("compile_wall_s", 0.0)
    if compile_s > 0.5:
        result.notes.append(
            f"step 1 of {problem.method} for {problem.robot.name} was compiled to C in "
            f"{compile_s:.1f} s, once: later runs load it (REDOPT_COMPILE=off skips it)"
        )
    if result.joint_path.info.get("compiling_in_background"):
        result.notes.append(
            f"step 1 of {problem.method} for {problem.robot.name} ran in CasADi's virtual "
            "machine while a C compiler builds it in the background, at low priority; later "
            "runs load the library (REDOPT_COMPILE=wait compiles first, =off never)"
        )
    fallback = result.joint_path.info.get("damping_fallback")
    if fallback is not None:
        result.notes.append(
            f"ACC lost the path with D = {_compact_damping(fallback['tried'][0]['damping'])}; "
            f"step 1 used D = {_compact_damping(fallback['used'])} "
            "(planner.acc.fallback_D; summary.json step1_info.damping_fallback)"
        )

    return result


def warm_start(problem: PlanningProblem) -> PlanResult:
    """Steps 1 and 2 once, unchecked (``check`` None): a motion that seeds the path optimum.

    The optimum's own dense check is what decides; its starts need neither
    their check nor a finer TOPP grid (on the Table 2.1 line the check of a
    scheme's plan, 328 000 samples, costs three times its steps 1 and 2).
    """
    import redopt.timing.toppra_backend  # noqa: F401 - step 2, before its clock starts

    result = _joint_path(problem)
    if result.joint_path is None:
        return result
    start = time.perf_counter()
    try:
        result.timing = parameterize(problem.robot, result.joint_path, problem.topp)
    except InfeasibleParameterization as exc:
        result.status = PlanStatus.INFEASIBLE
        result.message = f"Step 2 failed: {exc}."
        return result
    finally:
        result.step2_wall_s += time.perf_counter() - start
    _sample(problem, result)
    return result


def _sample(problem: PlanningProblem, result: PlanResult) -> None:
    """The plan's motion, and its trajectory at 1 kHz (at least ``MIN_TRAJECTORY_ROWS``)."""
    rows = max(MIN_TRAJECTORY_ROWS, int(np.ceil(result.timing.duration * TRAJECTORY_RATE_HZ)) + 1)
    result.motion = PathMotion(result.joint_path, result.timing, problem.robot)
    result.trajectory = sample_trajectory(problem.robot, result.joint_path, result.timing, rows)


def path_optimum(
    problem: PlanningProblem,
    progress: Callable[[str], None] | None = None,
    plans: dict[str, PlanResult] | None = None,
) -> PlanResult:
    """The minimum time along the path with the joint path free (``method: collocation``).

    The two-step plans of ``problem.schemes`` (or ``plans``, by scheme, when
    they were made already) seed the NLP
    (:func:`redopt.collocation.path_plan.plan_along_path`); a plan that failed
    its check still seeds it, and so does a joint path that step 2 could not
    time (a slow motion along it).
    """
    start = time.perf_counter()
    starts, failures, q0, first_failure = [], [], None, None
    for warm in problem.schemes:
        two_step = plans[warm.method] if plans is not None else warm_start(warm)
        motion = two_step.trajectory
        if motion is None and two_step.joint_path is not None:
            # Step 2 found no timing on this joint path; the NLP may still
            # find a motion near it (the joints move off it as they must).
            velocity = problem.topp.velocity_limits(problem.robot)
            motion = slow_motion(two_step.joint_path, velocity)
        if motion is None:
            first_failure = first_failure or two_step.status
            failures.append(f"{warm.method}: {two_step.status} ({two_step.message})")
            continue
        q0 = two_step.q0 if q0 is None else q0
        starts.append(WarmStart(warm.method, float(motion.t[-1]), motion))
        if two_step.trajectory is None:
            what = "no timing on its joint path: a slow motion along it seeds the optimum"
            failures.append(f"{warm.method}: {two_step.status}, {what}")
        else:
            what = f"t_f = {two_step.duration_s:.4f} s"
        if progress is not None:
            unchecked = two_step.trajectory is not None and two_step.check is None
            status = "unchecked" if unchecked else two_step.status
            progress(f"warm start {warm.method.upper()}: {status}, {what}")
    step1_wall = time.perf_counter() - start
    if not starts:
        result = PlanResult(status=first_failure, method=problem.method, params={})
        result.message = "No two-step plan gave the path optimum a warm start: " + "; ".join(
            failures
        )
        result.step1_wall_s = step1_wall
        return result
    optimum = dataclasses.replace(problem, q0=q0)
    result = plan_along_path(optimum, starts, problem.collocation, progress)
    result.step1_wall_s = step1_wall
    result.optimum_s = result.duration_s
    result.notes.extend(f"warm start {failure}" for failure in failures)
    return result


def default_plan(
    problem: PlanningProblem, progress: Callable[[str], None] | None = None
) -> PlanResult:
    """``method: auto`` (a path task without a method): the path optimum, else the best two-step.

    The two-step plans of every scheme seed the path optimum
    (:func:`path_optimum`), which is the plan when it passes its check and
    is not slower; otherwise the best two-step plan is, with a note saying
    why. Either way the result records both times (``two_step_s``,
    ``optimum_s``) and which start won.
    """
    plans: dict[str, PlanResult] = {}
    two_step = best_of_schemes(problem, progress, plans)
    if two_step.status == PlanStatus.OK:
        two_step.two_step_s = two_step.duration_s
        two_step.two_step_method = two_step.method
    if problem.collocation is None:
        two_step.notes.append(
            "no path optimum: the task sets "
            + " and ".join(f"{f} ({why})" for f, why in problem.unsupported_by_optimum)
            + ", which it does not support"
        )
        return two_step
    optimum = path_optimum(problem, progress, plans)
    optimum.step1_wall_s += two_step.step1_wall_s
    optimum.step2_wall_s += two_step.step2_wall_s
    optimum.two_step_s, optimum.two_step_method = two_step.two_step_s, two_step.two_step_method
    faster = optimum.status == PlanStatus.OK and (
        two_step.status != PlanStatus.OK or optimum.duration_s <= two_step.duration_s
    )
    if faster:
        optimum.notes.insert(0, two_step.notes[0])
        return optimum
    if optimum.status == PlanStatus.OK:
        why = (
            f"the path optimum's {optimum.duration_s:.4f} s is not below the two-step "
            f"{two_step.duration_s:.4f} s (a local optimum)"
        )
        two_step.optimum_s = optimum.duration_s
    else:
        why = f"the path optimum failed ({optimum.status}: {optimum.message})"
    two_step.collocation = optimum.collocation
    two_step.notes.append(f"kept the best two-step plan: {why}")
    return two_step


def best_of_schemes(
    problem: PlanningProblem,
    progress: Callable[[str], None] | None = None,
    plans: dict[str, PlanResult] | None = None,
) -> PlanResult:
    """Every scheme of ``problem.schemes``; the fastest plan that passes.

    Without a plan that passes, the fastest motion that failed its check is
    kept (its status says so), else the first scheme's failure. ``plans``,
    when given, receives every scheme's plan by name.
    """
    results = []
    for scheme in problem.schemes:
        result = plan(scheme)
        results.append(result)
        if plans is not None:
            plans[scheme.method] = result
        if progress is not None:
            duration = "-" if result.duration_s is None else f"{result.duration_s:.4f} s"
            progress(f"{scheme.method.upper()}: {result.status}, t_f = {duration}")
    passed = [r for r in results if r.status == PlanStatus.OK]
    moving = [r for r in results if r.duration_s is not None]
    best = min(passed or moving or results[:1], key=lambda r: r.duration_s or 0.0)
    outcomes = ", ".join(
        f"{r.method.upper()} {'-' if r.duration_s is None else f'{r.duration_s:.4f} s'} "
        f"({r.status})"
        for r in results
    )
    kept = "the fastest that passed its check" if passed else "none passed its check"
    best.notes.insert(
        0,
        f"two-step plans: {outcomes}; the best is {best.method.upper()} ({kept}; "
        "--method pgv|wpv|acc runs one)",
    )
    best.step1_wall_s = sum(r.step1_wall_s for r in results)
    best.step2_wall_s = sum(r.step2_wall_s for r in results)
    return best


def _compact_damping(damping: list[float]) -> str:
    """A damping diagonal as one number when all its entries agree."""
    return f"{damping[0]:g}" if len(set(damping)) == 1 else str([round(d, 4) for d in damping])


def _check(problem: PlanningProblem, result: PlanResult, topp: ToppSettings):
    """The independent check of the plan so far."""
    return check_plan(
        problem.robot,
        problem.path,
        result.joint_path,
        result.timing,
        topp,
        density=problem.check_density,
        tolerance=problem.limit_tolerance,
        path_tolerance_m=problem.path_tolerance_m,
        orientation_tolerance_rad=problem.orientation_tolerance_rad,
    )
