"""MBP's and MBPD's preview window chosen online against fixed windows: docs/examples.md.

Run: python docs/scripts/windows.py. For the 3R long path and the UR10 half
circle, and for MBP and MBPD, prints peak ||tau|| [Nm] / max ||qd|| [rad/s]
of the fixed windows (the thesis's sweep 1, 10, 100, 500, 900, 1000 Ts and
20, 50 Ts), of ``window: null_space`` and of ``window: predictive`` (with
wall times), and the windows null_space picked.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from redopt.api import load_task, simulate

ROOT = Path(__file__).resolve().parents[2]
TASKS = {"ch3_3r_long": "3R long", "ch3_ur10_halfcircle": "UR10 half circle"}
FIXED = (1, 10, 20, 50, 100, 500, 900, 1000)


def _figures(result) -> str:
    if result.status in ("diverged", "singular"):
        return f"{result.status}"
    f = result.indices()
    return f"{f['peak_torque_norm']:.3f} / {f['max_velocity_norm']:.3f}"


def main() -> None:
    for task, label in TASKS.items():
        thesis = ROOT / "tasks" / "thesis" / f"{task}.yaml"
        for method in ("mbp", "mbpd"):
            fixed = {}
            for steps in FIXED:
                problem = load_task(thesis, [f"simulation.{method}.preview_steps={steps}"])
                fixed[steps] = simulate(problem, method)
            cells = "; ".join(f"{steps}: {_figures(r)}" for steps, r in fixed.items())
            print(f"{label}, {method.upper()}: fixed windows (T in Ts): {cells}")
            for rule in ("null_space", "predictive"):
                kind = "adaptive" if rule == "null_space" else "predictive"
                task_file = ROOT / "tasks" / "beyond" / f"{task}_{kind}.yaml"
                problem = load_task(task_file)
                start = time.perf_counter()
                result = simulate(problem, method)
                wall = time.perf_counter() - start
                extra = ""
                if rule == "null_space" and result.preview_s is not None:
                    windows = result.preview_s / problem.settings.ts
                    extra = (
                        f", windows {windows.min():.3g}-{windows.max():.3g} Ts "
                        f"(median {np.median(windows):.3g})"
                    )
                print(
                    f"{label}, {method.upper()}: {rule}: {_figures(result)}, final ||qd|| "
                    f"{result.indices()['final_velocity_norm']:.3f}, {wall:.1f} s{extra}"
                )


if __name__ == "__main__":
    main()
