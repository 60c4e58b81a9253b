"""Speed-up of `redopt tune` with parallel workers.

Run: python benchmarks/tune.py [--grid KEY=SPEC ...]. Runs the same grid on
the Table 2.1 task (ACC, gamma x D by default: 126 plans) with --jobs 1 and
--jobs 2, each in a fresh folder, and prints both wall times and their ratio.
Target: >= 1.6 on a 2-core machine. The compiled functions are built (or
loaded from the disk cache) by a warm-up plan first, so both runs measure
evaluations only.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from redopt.config import load_task
from redopt.planner import plan
from redopt.tuning import Backend, parse_grid_option, tune

ROOT = Path(__file__).resolve().parents[1]
TASK = ROOT / "tasks" / "thesis" / "ch2_3r_line.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--grid",
        action="append",
        default=None,
        help="KEY=SPEC (default: planner.acc.gamma=0:2:0.1 and planner.acc.D=0,0.25,0.5,1,2,5)",
    )
    args = parser.parse_args()
    grid = args.grid or ["planner.acc.gamma=0:2:0.1", "planner.acc.D=0,0.25,0.5,1,2,5"]
    stage = [parse_grid_option(text) for text in grid]
    plan(load_task(TASK, [], "acc")[1])  # warm-up: build or load the functions
    walls = {}
    for jobs in (1, 2):
        with tempfile.TemporaryDirectory() as folder:
            start = time.perf_counter()
            result = tune(TASK, [stage], Path(folder), Backend("local", jobs), "acc")
            walls[jobs] = time.perf_counter() - start
        print(
            f"--jobs {jobs}: {result.evaluated} plans in {walls[jobs]:.2f} s "
            f"({result.evaluated / walls[jobs]:.1f} plans/s), best {result.best['value']:.6f} s"
        )
    print(f"speed-up --jobs 2 / --jobs 1: {walls[1] / walls[2]:.2f}")


if __name__ == "__main__":
    main()
