"""The path optimum against the two-step plans: t_f, CPU, their ratio and the gap.

Run: python benchmarks/optimum.py [TASK ...] [--methods pgv,collocation,auto] [--repeat 3]

Each plan runs in a fresh Python process (the compile cache on disk warm,
nothing in memory) and its CPU time is measured there around
``redopt.plan`` only: user + system, worker processes included, the import
of redopt not. Per task it prints t_f and CPU [s] of each method, the CPU
of collocation and of the default plan (auto) over PGV's, and the gap of
the best two-step plan (the default plan's ``two_step_s``) to the optimum.
Each CPU time is the median of ``--repeat`` rounds, the methods taking
turns in each (on a 2-core machine PGV's figure alone varies from 1.0 to
1.6 s from run to run). Run it twice: the first run may
fill the compile cache.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_TASKS = [
    "tasks/thesis/ch2_ur10_line.yaml",
    "tasks/thesis/ch2_lwr_line.yaml",
    "tasks/examples/xarm7_circle.yaml",
    "tasks/thesis/ch2_3r_line.yaml",
    "tasks/examples/z1_line.yaml",
]

#: The child: one plan, its CPU time (self and reaped children) around it.
CHILD = """
import json, resource, sys
import redopt
task = redopt.load_task(sys.argv[1], method=sys.argv[2])
def cpu():
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime
start = cpu()
result = redopt.plan(task)
spent = cpu() - start
print(json.dumps({"status": str(result.status), "t_f": result.duration_s, "cpu_s": spent,
                  "two_step_s": result.two_step_s, "two_step_method": result.two_step_method}))
"""


def measure(task: Path, method: str) -> dict:
    """One plan of ``task`` by ``method`` in a fresh process."""
    output = subprocess.run(
        [sys.executable, "-c", CHILD, str(task), method],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(output.stdout.strip().splitlines()[-1])


def measure_all(task: Path, methods: list[str], repeat: int) -> dict[str, dict]:
    """Each method's last run, with the median CPU of ``repeat`` rounds.

    The methods take turns within each round, so that a slow spell of the
    machine weighs on all of them alike.
    """
    runs: dict[str, list[dict]] = {method: [] for method in methods}
    for _ in range(repeat):
        for method in methods:
            runs[method].append(measure(task, method))
    return {
        method: {**done[-1], "cpu_s": statistics.median(run["cpu_s"] for run in done)}
        for method, done in runs.items()
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="*", default=DEFAULT_TASKS)
    parser.add_argument("--methods", default="pgv,collocation,auto")
    parser.add_argument("--repeat", type=int, default=3, help="runs per CPU figure (median)")
    args = parser.parse_args()
    methods = args.methods.split(",")
    print(
        "| task | "
        + " | ".join(f"{m} t_f [s] | {m} CPU [s]" for m in methods)
        + " | collocation / PGV CPU | default / PGV CPU | best two-step | gap |"
    )
    print("|---" * (2 + 2 * len(methods) + 3) + "|")
    for name in args.tasks:
        task = Path(name) if Path(name).is_absolute() else ROOT / name
        runs = measure_all(task, methods, args.repeat)
        cells = []
        for method in methods:
            run = runs[method]
            t_f = f"{run['t_f']:.4f}" if run["status"] == "ok" else run["status"]
            cells += [t_f, f"{run['cpu_s']:.1f}"]
        auto = runs.get("auto")
        best, gap = "-", "-"
        if auto is not None and auto.get("two_step_s"):
            best = f"{auto['two_step_method']} {auto['two_step_s']:.4f}"
            gap = f"{100 * (auto['two_step_s'] / auto['t_f'] - 1):.1f} %"
        cells += [_ratio(runs, "collocation"), _ratio(runs, "auto"), best, gap]
        print(f"| {task.stem} | " + " | ".join(cells) + " |", flush=True)


def _ratio(runs: dict, method: str) -> str:
    """A method's CPU over PGV's."""
    if "pgv" not in runs or method not in runs:
        return "-"
    return f"{runs[method]['cpu_s'] / runs['pgv']['cpu_s']:.1f}x"


if __name__ == "__main__":
    main()
