"""The UR10 line with one more step-2 limit each (tasks/beyond/): the table of docs/examples.md.

Run: python docs/scripts/beyond_limits.py. Plans the thesis's UR10 line
(Table 2.4, ACC) and its four variants, and prints t_f with the new limit's
ratio and the torque and velocity ratios of the independent check.
"""

from __future__ import annotations

from pathlib import Path

from redopt.api import load_task
from redopt.planner import plan

ROOT = Path(__file__).resolve().parents[2]
#: Task, the new limit in words, and the check's field of its ratio (None: a duration).
ROWS = [
    ("ur10_line_accel", "\\|qdd_i\\| <= qdd_max_i", "max_acceleration_ratio"),
    ("ur10_line_path_speed", "\\|\\|x-dot\\|\\| <= 1.5 m/s", "max_path_speed_ratio"),
    ("ur10_line_path_accel", "\\|\\|x-ddot\\|\\| <= 10 m/s^2", "max_path_acceleration_ratio"),
    ("ur10_line_duration", "`topp.duration: 0.6`", None),
]


def main() -> None:
    base = plan(load_task(ROOT / "tasks" / "thesis" / "ch2_ur10_line.yaml"))
    print(f"The thesis's UR10 line (ACC): t_f = {base.duration_s:.4f} s, {base.status}.")
    print()
    print("| task | new limit | t_f [s] | its ratio | torque ratio | velocity ratio | status |")
    print("|---|---|---|---|---|---|---|")
    for task, limit, field in ROWS:
        result = plan(load_task(ROOT / "tasks" / "beyond" / f"{task}.yaml"))
        check = result.check
        if field is None:
            limit += f" (t_f* = {result.timing.minimum_duration:.4f} s)"
            ratio = "-"
        else:
            ratio = f"{getattr(check, field):.4f}"
        print(f"| `{task}` | {limit} | {result.duration_s:.4f} | {ratio} | "
              f"{check.max_torque_ratio:.4f} | {check.max_velocity_ratio:.4f} | "
              f"{result.status} |")  # fmt: skip


if __name__ == "__main__":
    main()
