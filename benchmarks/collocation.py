"""Collocation solve time and duration per task, trapezoid vs Hermite-Simpson.

Run: python benchmarks/collocation.py [--tasks 1,2,3] [--intervals 25,50,100].
One start per solve (no refinement), from the interpolation toward the goal
configuration reached from q0. Prints t_f, IPOPT iterations, wall time, and
whether the solution passes its verification.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from redopt.collocation import PointToPoint, goal_configuration, straight_guess, time_guess
from redopt.collocation.plan import verify
from redopt.config import load_task

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default="1,2,3")
    parser.add_argument("--intervals", default="25,50,100")
    args = parser.parse_args()
    print(
        f"{'task':<6} {'transcription':<16} {'N':>4} {'status':<22} {'t_f [s]':>8} "
        f"{'iter':>5} {'wall [s]':>9} {'verified':>9} {'TOPP [s]':>9}"
    )
    for task in args.tasks.split(","):
        path = ROOT / "tasks" / "thesis" / f"ch2_3r_ptp_task{task}.yaml"
        _, problem = load_task(path)
        target = goal_configuration(problem.robot, problem.q0, problem.goal)
        for transcription in ("trapezoid", "hermite_simpson"):
            settings = replace(problem.collocation, transcription=transcription)
            ptp = PointToPoint(problem.robot, problem.q0, problem.goal, problem.topp, settings)
            for intervals in (int(n) for n in args.intervals.split(",")):
                guess = straight_guess(
                    problem.robot,
                    problem.q0,
                    target,
                    time_guess(problem.robot, problem.q0, target, problem.topp),
                    intervals + 1,
                )
                solution = ptp.solve(intervals, guess)
                check, _ = verify(problem.robot, solution, problem.goal, problem.topp)
                topp = check.topp_duration_s
                print(
                    f"{task:<6} {transcription:<16} {intervals:>4} {solution.status:<22} "
                    f"{solution.t_f:>8.4f} {solution.iterations:>5} {solution.wall_s:>9.2f} "
                    f"{str(check.passed):>9} {'-' if topp is None else f'{topp:.4f}':>9}"
                )


if __name__ == "__main__":
    main()
