"""MBP's and MBPD's preview window chosen online against fixed windows: docs/examples.md.

Run: python docs/scripts/windows.py [--part NAME ...]. For the 3R long path
and the UR10 half circle, and for MBP and MBPD, runs the fixed windows (the
thesis's sweep 1, 10, 100, 500, 900, 1000 Ts and 20, 50 Ts), ``window:
null_space`` and ``window: predictive``, and prints as markdown (all parts
by default):

- ``summary``: peak ||tau|| [Nm] / max ||qd|| [rad/s] of the best fixed
  window by peak, of ``predictive`` and of ``null_space``;
- ``fixed``: ``null_space`` against every fixed window;
- ``picked``: the windows ``null_space`` picked.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
from parts import print_parts

from redopt.api import load_task, simulate

ROOT = Path(__file__).resolve().parents[2]
TASKS = {"ch3_3r_long": "ch3_3r_long", "ch3_ur10_halfcircle": "UR10 half circle"}
#: The fixed windows run on each task [Ts] (the 3R's MBPD sweep skips 20, 50 and 900 Ts).
FIXED = {
    ("ch3_3r_long", "mbp"): (1, 10, 100, 500, 900, 1000),
    ("ch3_3r_long", "mbpd"): (1, 10, 100, 500, 1000),
    ("ch3_ur10_halfcircle", "mbp"): (1, 10, 20, 50, 100, 500, 900),
    ("ch3_ur10_halfcircle", "mbpd"): (1, 10, 20, 50, 100, 500),
}


@functools.cache
def problem_and_run(task: str, method: str, window):
    """The problem and run of ``task`` by ``method`` with a fixed window [Ts] or a rule."""
    if isinstance(window, int):
        path = ROOT / "tasks" / "thesis" / f"{task}.yaml"
        problem = load_task(path, [f"simulation.{method}.preview_steps={window}"])
    else:
        kind = "adaptive" if window == "null_space" else "predictive"
        problem = load_task(ROOT / "tasks" / "beyond" / f"{task}_{kind}.yaml")
    return problem, simulate(problem, method)


def run(task: str, method: str, window):
    """The run of ``task`` by ``method`` with a fixed window [Ts] or a rule (computed once)."""
    return problem_and_run(task, method, window)[1]


def figures(result) -> str:
    if result.status in ("diverged", "singular"):
        return "diverges"
    f = result.indices()
    return f"{f['peak_torque_norm']:.3f} / {f['max_velocity_norm']:.3f}"


def peak(result) -> float:
    ok = result.status not in ("diverged", "singular")
    return result.indices()["peak_torque_norm"] if ok else float("inf")


def summary_part() -> None:
    print("| task, scheme | best fixed by peak | `predictive` | `null_space` |")
    print("|---|---|---|---|")
    for (task, method), windows in FIXED.items():
        best = min(windows, key=lambda w: peak(run(task, method, w)))
        predictive, null_space = run(task, method, "predictive"), run(task, method, "null_space")
        final = predictive.indices()["final_velocity_norm"]
        print(f"| {TASKS[task]}, {method.upper()} | {best} Ts: {figures(run(task, method, best))} "
              f"| {figures(predictive)} (final \\|\\|qd\\|\\| {final:.3f}) | "
              f"{figures(null_space)} |")  # fmt: skip


def fixed_part() -> None:
    print("| task, scheme | window: null_space | fixed windows (T in Ts) |")
    print("|---|---|---|")
    for (task, method), windows in FIXED.items():
        cells = "; ".join(f"{w}: {figures(run(task, method, w))}" for w in windows)
        print(f"| {TASKS[task]}, {method.upper()} | {figures(run(task, method, 'null_space'))} "
              f"| {cells} |")  # fmt: skip


def picked_part() -> None:
    for task, method in FIXED:
        problem, result = problem_and_run(task, method, "null_space")
        windows = result.preview_s
        print(f"- {TASKS[task]}, {method.upper()}: {windows.min():.3g}-{windows.max():.3g} s, "
              f"median {np.median(windows):.3g} s "
              f"({np.median(windows) / problem.settings.ts:.3g} Ts);")  # fmt: skip


PARTS = {"summary": summary_part, "fixed": fixed_part, "picked": picked_part}

if __name__ == "__main__":
    print_parts(PARTS, __doc__.splitlines()[0])
