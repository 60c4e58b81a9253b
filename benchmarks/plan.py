"""Wall time of step 1 and step 2 for each method on the shipped planning tasks.

Run: python benchmarks/plan.py [--repeat N]. Prints, per task and method, the
median wall time of step 1 (redundancy resolution) and step 2 (TOPP-RA), and
their ratio; the target is step 1 <= 2 x step 2.
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from redopt.config import load_task
from redopt.planner import plan

ROOT = Path(__file__).resolve().parents[1]
CASES = [
    ("tasks/thesis/ch2_3r_line.yaml", "pgv", ["planner.delta=0"]),
    ("tasks/thesis/ch2_3r_line.yaml", "pgv", ["planner.delta=0.005"]),
    ("tasks/thesis/ch2_3r_line.yaml", "wpv", ["planner.gamma=1.3"]),
    ("tasks/thesis/ch2_3r_line.yaml", "acc", []),
]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    print(
        f"{'task':<14} {'method':<6} {'params':<22} {'t_f [s]':>8} {'step1 [s]':>10} "
        f"{'step2 [s]':>10} {'step1/step2':>12}  target <= 2"
    )
    for task, method, overrides in CASES:
        _, problem = load_task(ROOT / task, overrides, method)
        step1, step2 = [], []
        for _ in range(args.repeat):
            result = plan(problem)
            step1.append(result.step1_wall_s)
            step2.append(result.step2_wall_s)
        t1, t2 = statistics.median(step1), statistics.median(step2)
        label = ",".join(o.split(".", 1)[1] for o in overrides) or "task file"
        print(
            f"{problem.name:<14} {method:<6} {label:<22} {result.duration_s:>8.4f} "
            f"{t1:>10.4f} {t2:>10.4f} {t1 / t2:>12.2f}  {'met' if t1 <= 2 * t2 else 'NOT met'}"
        )


if __name__ == "__main__":
    main()
