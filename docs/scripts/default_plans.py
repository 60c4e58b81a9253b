"""The default plan of every shipped example path task: the path optimum against the two-step plans.

Run: python docs/scripts/default_plans.py (needs ``pip install '.[robots]'``).
For each path task of tasks/examples/ (no method: the default plan): the
method it returned, its status, the best two-step plan (scheme, t_f), the
default plan's t_f, the two-step plan's excess over it, the dense check's
worst torque and velocity ratios and path error, and the default plan's
excess over the path optimum of a broader search (every warm start,
barrier parameters 0.1, 0.01, 0.001 and 1e-4, 100 intervals refined on 200).
"""

from __future__ import annotations

from pathlib import Path

from parts import broad_search

from redopt.api import load_task, plan

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    print("| task | method | status | best two-step [s] | default [s] | two-step above default "
          "| check: worst torque, velocity ratio, path error [m] | broad search [s] "
          "| default above it |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    for task in sorted((ROOT / "tasks" / "examples").glob("*.yaml")):
        text = task.read_text()
        if "simulation:" in text or "goal:" in text:
            continue
        result = plan(load_task(task))
        check = result.check
        gap = 100 * (result.two_step_s / result.duration_s - 1)
        broad = broad_search(task)
        above = 100 * (result.duration_s / broad.duration_s - 1)
        print(f"| {task.stem} | {result.method} | {result.status} | "
              f"{result.two_step_method.upper()} {result.two_step_s:.4f} | "
              f"{result.duration_s:.4f} | {gap:.1f} % | tau {check.max_torque_ratio:.5f}, "
              f"qd {check.max_velocity_ratio:.5f}, {check.max_path_error_m:.1e} | "
              f"{broad.duration_s:.4f} ({broad.status}) | {above:+.2f} % |")  # fmt: skip


if __name__ == "__main__":
    main()
