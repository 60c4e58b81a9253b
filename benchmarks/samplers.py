"""TPE and random sampling against the staged grid, on the Table 2.1 ACC search space.

Run: python benchmarks/samplers.py [--seeds 5] [--trials 100] [--jobs 1].
Runs the staged grid of tasks/thesis/ch2_3r_line_tune_acc.yaml once (its
evaluations and best t_f), then `--sampler tpe` and `--sampler random` with
--trials each for every seed, each in a fresh folder, and prints per seed:
the best t_f after the trials, and the first trial (1-based, in grid.csv's
order) within 1 % of the grid's best. Target (issue 16): the median over the
seeds of TPE's first trial within 1 % is at most a third of the grid's
evaluations. --jobs 1 (the default) makes a seed's run reproducible; with
more jobs the trials finish in an order that depends on timing.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import tempfile
import time
from pathlib import Path

from redopt import api

ROOT = Path(__file__).resolve().parents[1]
TASK = ROOT / "tasks" / "thesis" / "ch2_3r_line_tune_acc.yaml"


def run(sampler: str, folder: Path, jobs: int, trials: int | None, seed: int | None):
    source = api.read_task(TASK)
    stages, method, objective = api.tune_block(source)
    source = source.with_method(method)
    start = time.perf_counter()
    result = api.tune(
        source, stages, folder, "local", jobs, None, objective, None, None,
        sampler, trials, None, seed,
    )  # fmt: skip
    wall = time.perf_counter() - start
    with (folder / "grid.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    values = [float(r[objective]) if r["status"] == "ok" else float("inf") for r in rows]
    return result, values, wall


def first_within(values: list[float], target: float) -> int | None:
    for number, value in enumerate(values, start=1):
        if value <= target:
            return number
    return None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--trials", type=int, default=100)
    parser.add_argument("--jobs", type=int, default=1)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as root:
        root = Path(root)
        grid, values, wall = run("grid", root / "grid", 2, None, None)
        evaluations = len(values)
        best = grid.best["value"]
        target = 1.01 * best
        print(f"grid: {len(values)} evaluations in {wall:.1f} s, best t_f = {best:.6f} s")
        print(f"target: within 1 % of it, t_f <= {target:.6f} s\n")
        print("sampler  seed  best t_f [s]  vs grid  first trial within 1 %  wall [s]")
        firsts: dict[str, list[float]] = {}
        for sampler in ("tpe", "random"):
            for seed in range(args.seeds):
                folder = root / f"{sampler}{seed}"
                result, values, wall = run(sampler, folder, args.jobs, args.trials, seed)
                found = result.best["value"] if result.best else float("nan")
                first = first_within(values, target)
                firsts.setdefault(sampler, []).append(first if first else float("inf"))
                print(
                    f"{sampler:7s}  {seed:4d}  {found:12.6f}  {found / best - 1:+7.2%}  "
                    f"{first if first else 'never':>22}  {wall:8.1f}"
                )
        print()
        for sampler, numbers in firsts.items():
            median = statistics.median(numbers)
            print(
                f"{sampler}: median first trial within 1 % = {median:g} of {args.trials} "
                f"({median / evaluations:.2f} of the grid's {evaluations} evaluations)"
            )


if __name__ == "__main__":
    main()
