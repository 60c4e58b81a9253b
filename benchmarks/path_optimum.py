"""Each two-step scheme, method auto and the path optimum on path tasks, with gaps.

Run: python benchmarks/path_optimum.py [TASK ...] [--no-optimum]
(default: the five tasks of issue 25's table). Prints, per task, t_f of PGV,
WPV and ACC at the task's parameters, of method auto, and of the path optimum
(method collocation), each plan's status, every two-step plan's gap to the
optimum in %, and the optimum's wall time (the whole plan, warm starts
included). A failed plan shows its status instead of t_f.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import redopt

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_TASKS = [
    "tasks/thesis/ch2_3r_line.yaml",
    "tasks/thesis/ch2_ur10_line.yaml",
    "tasks/thesis/ch2_lwr_line.yaml",
    "tasks/examples/z1_line.yaml",
    "tasks/examples/xarm7_circle.yaml",
]
METHODS = ("pgv", "wpv", "acc", "auto")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*", default=DEFAULT_TASKS)
    parser.add_argument("--no-optimum", action="store_true", help="the two-step plans only")
    args = parser.parse_args()
    header = [f"{m:>9}" for m in METHODS] + ["optimum", " wall [s]"]
    header += [f"{m} gap" for m in METHODS[:3]] if not args.no_optimum else []
    print(f"{'task':<26} " + " ".join(header))
    for task in args.tasks:
        path = Path(task) if Path(task).is_absolute() else ROOT / task
        durations = {}
        for method in METHODS:
            result = redopt.plan(redopt.load_task(path, method=method))
            durations[method] = result.duration_s if result.status == "ok" else str(result.status)
        cells = [_cell(durations[m]) for m in METHODS]
        if not args.no_optimum:
            start = time.perf_counter()
            optimum = redopt.plan(redopt.load_task(path, method="collocation"))
            wall = time.perf_counter() - start
            best = optimum.duration_s if optimum.status == "ok" else None
            cells += [_cell(best if best else str(optimum.status)), f"{wall:9.1f}"]
            for method in METHODS[:3]:
                value = durations[method]
                gap = (
                    "-"
                    if best is None or isinstance(value, str)
                    else f"{100 * (value / best - 1):+.1f}%"
                )
                cells.append(f"{gap:>8}")
        print(f"{path.stem:<26} " + " ".join(cells), flush=True)


def _cell(value) -> str:
    return f"{value:9.4f}" if isinstance(value, float) else f"{value:>9}"


if __name__ == "__main__":
    main()
