"""Small parameter grids for the thesis tasks (until `redopt tune` exists).

Run: python docs/scripts/grid.py TASK METHOD KEY=v1,v2,... [KEY=...] [--top N]
Plans every combination with --set overrides, keeps the plans that pass
their independent check (status ok), and prints the fastest.
"""

from __future__ import annotations

import argparse
import itertools
import time

from redopt.config import load_task
from redopt.planner import plan


def search(task: str, method: str, grid: dict[str, list[str]], extra: list[str] | None = None):
    """(duration, overrides) of every feasible combination, fastest first, and the count."""
    found, total = [], 0
    for values in itertools.product(*grid.values()):
        overrides = [f"{k}={v}" for k, v in zip(grid, values, strict=True)] + list(extra or [])
        total += 1
        result = plan(load_task(task, overrides, method)[1])
        if result.status == "ok":
            found.append((result.duration_s, overrides))
    return sorted(found), total


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("task")
    parser.add_argument("method")
    parser.add_argument("grid", nargs="+", help="KEY=v1,v2,...")
    parser.add_argument("--top", type=int, default=5)
    args = parser.parse_args()
    grid = {}
    for item in args.grid:
        key, _, values = item.partition("=")
        grid[key] = values.split(",")
    start = time.perf_counter()
    found, total = search(args.task, args.method, grid)
    print(
        f"{args.task} {args.method}: {len(found)} of {total} plans ok "
        f"({time.perf_counter() - start:.1f} s)"
    )
    for duration, overrides in found[: args.top]:
        print(f"  t_f = {duration:.4f} s  {' '.join(overrides)}")


if __name__ == "__main__":
    main()
