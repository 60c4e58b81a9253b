"""The spatial planning tasks of §2.4 (Tables 2.4-2.8): every task and method.

Run: python docs/scripts/chapter2_spatial.py [--q-gamma entrywise]. Plans each
shipped UR10 and LWR task with PGV, WPV and ACC (the task file's parameters),
then the Table 2.8 torque sweep, and prints durations with the
independent-check figures. ``--q-gamma entrywise`` runs WPV and ACC with the
entrywise Q_gamma (the thesis's computation, emulated; negative entries of Q
keep their sign) instead of the tasks' matrix power.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from redopt.config import load_task
from redopt.errors import InputError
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
    try:
        result = plan(load_task(THESIS / f"{task}.yaml", overrides, method)[1])
    except InputError as exc:  # e.g. gamma = 0 with the entrywise Q_gamma
        return f"{task:<20} {method:<4} {'input_error':<16} {str(exc).split(': ')[-1][:60]}"
    check = result.check
    if check is None:
        return f"{task:<20} {method:<4} {str(result.status):<16}"
    return (
        f"{task:<20} {method:<4} {str(result.status):<16} {result.duration_s:>8.4f} "
        f"{check.max_torque_ratio:>8.4f} {check.max_velocity_ratio:>8.4f} "
        f"{check.max_path_error_m:>9.1e}  {' '.join(overrides)}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--q-gamma", choices=("matrix", "entrywise"), default="matrix")
    reading = parser.parse_args().q_gamma

    def weighted(method: str) -> list[str]:
        return [f"planner.{method}.q_gamma={reading}"] if method in ("wpv", "acc") else []

    print(
        f"{'task':<20} {'':<4} {'status':<16} {'t_f [s]':>8} {'tau':>8} {'qd':>8} "
        f"{'path [m]':>9}  overrides"
    )
    for task, extra in RUNS:
        for method in ("pgv", "wpv", "acc"):
            print(row(task, method, extra.get(method, []) + weighted(method)))
    print("\nTable 2.8: LWR line, ACC, 95 % velocity limits")
    for share in (35, 45, 55, 65, 75, 85, 95):
        print(row(f"ch2_lwr_torque_sweep/tau{share}", "acc", weighted("acc")))


if __name__ == "__main__":
    main()
