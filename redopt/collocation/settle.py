"""The path optimum's last steps: finer meshes, and bounds tightened until the check passes.

The NLP of :mod:`redopt.collocation.along_path` bounds the limits at the
knots and the interval middles only. :func:`settle` solves the last mesh
again until every limit holds at every sample of the dense check: a limit
exceeded between those points tightens that interval's bounds by the excess
(warm-started from the solution and its multipliers), a path error beyond
the tolerance (O(h^2) between knots) or a large excess halves the intervals.
Every solve counts against the optimum's CPU budget.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from redopt.collocation.along_path import AlongPath
from redopt.collocation.excess import dense_check, slowing_to_limits
from redopt.collocation.path_solution import PathSolution
from redopt.collocation.tightening import Tightening
from redopt.results import PlanCheck

#: Rounds of tightening and finer meshes that settle the last mesh.
SETTLE_ROUNDS = 4
#: An excess between knots above this ratio asks for a finer mesh, not tighter bounds.
REFINE_ABOVE = 1.02
#: IPOPT's tolerance on the finer meshes. At IPOPT's default 1e-8 the last
#: 0.01 % of t_f costs as many iterations again (LWR line: 43 iterations
#: against 17, t_f 0.47474 against 0.47476 s; Z1 line 51 against 18).
REFINE_TOL = 1e-6
#: A tightened bound aims this far below its limit (relative).
TIGHTENING_MARGIN = 2e-5
#: The most a motion just over a limit between knots is slowed (relative t_f)
#: instead of solved again with its bounds tightened there. A re-solve finds
#: a t_f a few 1e-5 above the untightened one (LWR line: 0.47474 -> 0.47475
#: s) and costs a warm solve (0.6 s there); slowing costs two dense checks.
MAX_SLOWING = 2e-3


def check(problem: Any, solution: PathSolution) -> PlanCheck:
    """The independent check of a solution at ``check_density`` samples per interval."""
    return dense_check(problem, solution)[0]


@dataclass
class Budget:
    """The path optimum's CPU budget [s] (``collocation.budget_cpu_s``) and what is spent."""

    total_s: float
    spent: float = 0.0

    @property
    def left(self) -> bool:
        """Whether another solve may start."""
        return self.spent < self.total_s

    def solve(self, nlp: AlongPath, guess: PathSolution, **options) -> PathSolution:
        """``nlp.solve``, its CPU time counted."""
        solution = nlp.solve(guess, **options)
        self.spent += solution.cpu_s
        return solution


def refine(
    nlp: AlongPath,
    problem: Any,
    solution: PathSolution,
    meshes: tuple[int, ...],
    progress: Callable[[str], None] | None,
    budget: Budget,
) -> tuple[list[tuple[PathSolution, PlanCheck]], Tightening]:
    """The solution solved again on each finer mesh, warm-started from the last.

    The excess the dense check finds between the knots of one mesh predicts
    the next one's (a quarter of it, :meth:`Excess.halved`): each finer mesh
    is solved with its bounds tightened by that much where the last one
    exceeded them, which saves the settling a round on most tasks. Stops at a
    mesh where IPOPT fails (its solution would not be a plan), or when the
    budget is spent.

    Returns:
        Each mesh's solution and check, and the tightening of the last.
    """
    chain = []
    tightening = Tightening.none(solution.intervals, problem.robot.n)
    excess = dense_check(problem, solution)[1]
    for intervals in meshes:
        if not budget.left:
            break
        while solution.intervals < intervals:
            solution, tightening = solution.refined(), tightening.refined()
            excess = excess.halved()
        if excess.exceeded:
            tightening = excess.tighten(tightening, TIGHTENING_MARGIN)
        solution = budget.solve(nlp, solution, warm=True, tightening=tightening, tol=REFINE_TOL)
        if progress is not None:
            progress(
                f"refined on {solution.intervals} intervals: {solution.status}, "
                f"t_f = {solution.t_f:.4f} s, {solution.iterations} iterations, "
                f"{solution.wall_s:.2f} s"
            )
        if not solution.success:
            break
        verified, excess = dense_check(problem, solution)
        chain.append((solution, verified))
    return chain, tightening


def settle(
    nlp: AlongPath,
    problem: Any,
    solution: PathSolution,
    progress: Callable[[str], None] | None,
    budget: Budget,
    tightening: Tightening | None = None,
) -> list[tuple[PathSolution, PlanCheck]]:
    """The solution solved again until its dense check passes: tighter bounds, finer meshes.

    A limit exceeded between the knots and middles (where the NLP bounds it)
    tightens that interval's bounds by the excess found; a path error beyond
    the tolerance (O(h^2) between knots) halves the intervals.
    """
    chain: list[tuple[PathSolution, PlanCheck]] = []
    if tightening is None or len(tightening.torque_middles) != solution.intervals:
        tightening = Tightening.none(solution.intervals, problem.robot.n)
    for _ in range(SETTLE_ROUNDS):
        verified, excess = dense_check(problem, solution)
        if verified.passed or not solution.success or not budget.left:
            break
        path_off = any(v.startswith(("path error", "orientation")) for v in verified.violations)
        coarse = path_off or excess.worst > REFINE_ABOVE
        if coarse and 2 * solution.intervals <= nlp.settings.max_intervals:
            solution, tightening = solution.refined(), tightening.refined()
            why = "path error" if path_off else f"limits reached {excess.worst:.4f} between knots"
            what = f"refined on {solution.intervals} intervals ({why})"
        elif excess.exceeded:
            slowed = _slowed_a_hair(problem, solution)
            if slowed is not None:
                chain.append(slowed)
                if progress is not None:
                    progress(
                        f"slowed by {slowed[0].t_f / solution.t_f - 1:.3%} to keep every limit "
                        f"between knots: t_f = {slowed[0].t_f:.4f} s"
                    )
                break
            tightening = excess.tighten(tightening, TIGHTENING_MARGIN)
            what = f"bounds tightened on {excess.count} intervals"
        else:
            break
        solution = budget.solve(nlp, solution, warm=True, tightening=tightening, tol=REFINE_TOL)
        if progress is not None:
            progress(
                f"{what}: {solution.status}, t_f = {solution.t_f:.4f} s, "
                f"{solution.iterations} iterations, {solution.wall_s:.2f} s"
            )
        if not solution.success:
            break
        chain.append((solution, check(problem, solution)))
    return chain


def _slowed_a_hair(problem: Any, solution: PathSolution) -> tuple[PathSolution, PlanCheck] | None:
    """The solution slowed just enough to keep every limit, if by at most ``MAX_SLOWING``."""
    factor = slowing_to_limits(problem, solution)
    if factor is None or factor - 1.0 > MAX_SLOWING:
        return None
    # Aim a hair below the limits, so that rounding cannot leave one exceeded.
    slowed = solution.time_scaled(factor * (1.0 + 1e-7))
    verified = check(problem, slowed)
    return (slowed, verified) if verified.passed else None
