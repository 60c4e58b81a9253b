"""The default plan (the path optimum) on arms the project does not ship.

Run: python docs/scripts/unshipped_optimum.py (needs ``pip install '.[robots]'``).
For each task of tests/data/unshipped/ (URDF arms of example-robot-data):
the best two-step plan (scheme, t_f), the default plan's t_f and status,
the two-step plan's excess over it, and the path optimum of a broader
search (every warm start, barrier parameters 0.1, 0.01, 0.001 and 1e-4,
collocation.intervals 100 refined on 200): the default plan's excess over
it. CPU times are in benchmarks/optimum.py.
"""

from __future__ import annotations

from pathlib import Path

from parts import broad_search, duration

from redopt.api import load_task, plan

ROOT = Path(__file__).resolve().parents[2]
TASKS = sorted((ROOT / "tests" / "data" / "unshipped").glob("*.yaml"))


def main() -> None:
    print("| arm | task | n, m | best two-step [s] | default [s] | two-step above default "
          "| broad search [s] | default above it |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for task in TASKS:
        problem = load_task(task)
        default = plan(problem)
        finer = broad_search(task)
        two_step = (
            f"{default.two_step_method.upper()} {default.two_step_s:.4f}"
            if default.two_step_s is not None
            else "none (step 2 infeasible)"
        )
        gap = (
            f"{100 * (default.two_step_s / default.duration_s - 1):.1f} %"
            if default.two_step_s is not None and default.status == "ok"
            else "-"
        )
        excess = (
            f"{100 * (default.duration_s / finer.duration_s - 1):+.2f} %"
            if default.status == "ok" and finer.status == "ok"
            else "-"
        )
        arm = f"{problem.robot.name} | {task.stem} | {problem.robot.n}, {problem.robot.m}"
        print(f"| {arm} | {two_step} | {duration(default)} | {gap} | {duration(finer)} | "
              f"{excess} |")  # fmt: skip


if __name__ == "__main__":
    main()
