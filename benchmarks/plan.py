"""Wall time of step 1 and step 2 for each method on the shipped planning tasks.

Run: python benchmarks/plan.py [--repeat N]. For each task and method it
prints the wall time of step 1 (redundancy resolution) and step 2 (TOPP-RA),
and their ratio; the target is step 1 <= 2 x step 2. Step 1 runs compiled
CasADi functions, so three figures are given:
- build: the first plan with nothing cached (functions built from scratch),
- disk: the first plan of a process with the functions in the disk cache,
- warm: the median over --repeat plans once they are in memory.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
from pathlib import Path

from redopt import cache, compiled
from redopt.config import load_task
from redopt.planner import plan

ROOT = Path(__file__).resolve().parents[1]
CASES = [
    ("tasks/thesis/ch2_3r_line.yaml", "pgv", ["planner.pgv.delta=0"]),
    ("tasks/thesis/ch2_3r_line.yaml", "pgv", ["planner.pgv.delta=0.005"]),
    ("tasks/thesis/ch2_3r_line.yaml", "wpv", ["planner.wpv.gamma=1.3"]),
    ("tasks/thesis/ch2_3r_line.yaml", "acc", []),
    *(
        (f"tasks/thesis/{task}.yaml", method, [])
        for task in ("ch2_ur10_line", "ch2_ur10_circle", "ch2_lwr_line", "ch2_lwr_ellipse")
        for method in ("pgv", "wpv", "acc")
    ),
]


def first_plan(problem, cache_dir: str):
    os.environ["REDOPT_CACHE_DIR"] = cache_dir
    cache._MEMORY.clear()
    compiled._LOADED.clear()
    return plan(problem)


def main() -> None:
    # The compiled speed from the first plan on: the build waits for the compiler
    # (benchmarks/first_plan.py measures the default, which does not).
    os.environ.setdefault("REDOPT_COMPILE", "wait")
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    disk = tempfile.mkdtemp(prefix="redopt-bench-cache-")
    print(
        f"{'task':<12} {'method':<6} {'params':<14} {'t_f [s]':>8} | {'step 1 [s]: build':>17} "
        f"{'disk':>7} {'warm':>7} | {'step 2 [s]':>10} | {'ratio: build':>12} {'disk':>6} "
        f"{'warm':>6} | warm <= 2"
    )
    for task, method, overrides in CASES:
        _, problem = load_task(ROOT / task, overrides, method)
        built = first_plan(problem, "off")
        first_plan(problem, disk)  # fills the disk cache
        loaded = first_plan(problem, disk)
        step1, step2 = [], []
        for _ in range(args.repeat):
            result = plan(problem)
            step1.append(result.step1_wall_s)
            step2.append(result.step2_wall_s)
        t1, t2 = statistics.median(step1), statistics.median(step2)
        label = ",".join(o.split(".", 1)[1] for o in overrides) or "task file"
        print(
            f"{problem.name:<12} {method:<6} {label:<14} {result.duration_s:>8.4f} | "
            f"{built.step1_wall_s:>17.4f} {loaded.step1_wall_s:>7.4f} {t1:>7.4f} | {t2:>10.4f} | "
            f"{built.step1_wall_s / t2:>12.2f} {loaded.step1_wall_s / t2:>6.2f} {t1 / t2:>6.2f} | "
            f"{'met' if t1 <= 2 * t2 else 'NOT met'}"
        )


if __name__ == "__main__":
    main()
