"""The spatial planning tasks of §2.4 (Tables 2.4-2.8): every task and method.

Run: python docs/scripts/chapter2_spatial.py. Plans each shipped UR10 and LWR
task with PGV, WPV and ACC (the task file's parameters, and WPV's best gamma
where it differs; none does now), then the Table 2.8 torque sweep, and prints durations
with the independent-check figures.
"""

from __future__ import annotations

from pathlib import Path

from redopt.config import load_task
from redopt.planner import plan

THESIS = Path(__file__).resolve().parents[2] / "tasks" / "thesis"
RUNS = [
    ("ch2_ur10_line", {}),
    ("ch2_ur10_line_q0b", {}),
    ("ch2_ur10_line_q0c", {}),
    ("ch2_ur10_line_auto", {}),
    ("ch2_ur10_circle", {}),
    ("ch2_lwr_line", {}),
    ("ch2_lwr_line_q0b", {}),
    ("ch2_lwr_line_q0c", {}),
    ("ch2_lwr_ellipse", {}),
]


def row(task: str, method: str, overrides: list[str]) -> str:
    result = plan(load_task(THESIS / f"{task}.yaml", overrides, method)[1])
    check = result.check
    if check is None:
        return f"{task:<20} {method:<4} {str(result.status):<16}"
    return (
        f"{task:<20} {method:<4} {str(result.status):<16} {result.duration_s:>8.4f} "
        f"{check.max_torque_ratio:>8.4f} {check.max_velocity_ratio:>8.4f} "
        f"{check.max_path_error_m:>9.1e}  {' '.join(overrides)}"
    )


def main() -> None:
    print(
        f"{'task':<20} {'':<4} {'status':<16} {'t_f [s]':>8} {'tau':>8} {'qd':>8} "
        f"{'path [m]':>9}  overrides"
    )
    for task, extra in RUNS:
        for method in ("pgv", "wpv", "acc"):
            print(row(task, method, extra.get(method, [])))
    print("\nTable 2.8: LWR line, ACC, 95 % velocity limits")
    for share in (35, 45, 55, 65, 75, 85, 95):
        print(row(f"ch2_lwr_torque_sweep/tau{share}", "acc", []))


if __name__ == "__main__":
    main()
