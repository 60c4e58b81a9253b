"""Chapter 3 figures: every shipped torque-control task with the four methods.

Run: python docs/scripts/chapter3.py [--markdown paths|limits|sweep]. With
--markdown, one table of docs/reproduction.md's Chapter 3 as it prints it
(the 3R paths; the UR10 and LWR tasks with their limit ratios; the preview
sweep of Fig. 3.4). Otherwise it prints, per task and method, the
status, the indices of Tables 3.1-3.3 (mean and peak torque norm), the
velocity figures, the Cartesian error, and an oscillation index of ||qd||:
the share of its variance above 5 Hz (after removing a 1 s moving average),
which is near 0 for smooth motions and grows with the high-frequency
oscillations the thesis reports for MTN, and the gravity torque norm along
the last run of each task. Then the preview sweep of Fig. 3.4.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from redopt.config import load_simulation
from redopt.simulation import METHODS, run_simulation

ROOT = Path(__file__).resolve().parents[2]
TASKS = ("ch3_3r_short", "ch3_3r_long", "ch3_ur10_halfcircle", "ch3_lwr_line", "ch3_lwr_circle")


def oscillation_index(t: np.ndarray, signal: np.ndarray, cutoff_hz: float = 5.0) -> float:
    """Share of the variance of ``signal`` above ``cutoff_hz``."""
    if len(t) < 16:
        return float("nan")
    step = t[1] - t[0]
    centred = signal - signal.mean()
    spectrum = np.abs(np.fft.rfft(centred)) ** 2
    frequency = np.fft.rfftfreq(len(centred), step)
    total = spectrum[1:].sum()
    return float(spectrum[frequency > cutoff_hz].sum() / total) if total > 0 else 0.0


LABELS = {
    "ch3_3r_short": "short",
    "ch3_3r_long": "long",
    "ch3_ur10_halfcircle": "UR10 half circle",
    "ch3_lwr_line": "LWR line",
    "ch3_lwr_circle": "LWR circle",
}


def markdown(table: str) -> None:
    """One Chapter 3 table of docs/reproduction.md: ``paths``, ``limits`` or ``sweep``."""
    if table == "paths":
        _paths_table()
    elif table == "limits":
        _limits_table()
    else:
        _sweep_table()


def _paths_table() -> None:
    print("| path | method | status | mean torque norm [Nm] | peak torque norm [Nm] | "
          "final qd norm [rad/s] | max qd norm [rad/s] | max error [m] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for task in TASKS[:2]:
        _, problem = load_simulation(ROOT / "tasks" / "thesis" / f"{task}.yaml")
        label = f"{LABELS[task]} ({problem.law.length:.4f} m, {problem.law.duration:.3f} s)"
        for index, method in enumerate(METHODS):
            f = run_simulation(problem, method).indices()
            print(
                f"| {label if index == 0 else ''} | {method.upper()} | ok | "
                f"{f['mean_torque_norm']:.3f} | {f['peak_torque_norm']:.3f} | "
                f"{f['final_velocity_norm']:.4f} | {f['max_velocity_norm']:.3f} | "
                f"{f['max_cartesian_error_m']:.1e} |"
            )


def _limits_table() -> None:
    print("| task | method | status | mean torque norm [Nm] | peak torque norm [Nm] | "
          "final qd norm [rad/s] | max qd norm [rad/s] | max error [m] | max qd_i/qd_max | "
          "max tau_i/tau_max |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|")
    for task in TASKS[2:]:
        _, problem = load_simulation(ROOT / "tasks" / "thesis" / f"{task}.yaml")
        label = f"{LABELS[task]} ({problem.law.duration:.2f} s)"
        for index, method in enumerate(METHODS):
            run = run_simulation(problem, method)
            f, check = run.indices(), run.check
            print(
                f"| {label if index == 0 else ''} | {method.upper()} | {run.status} | "
                f"{f['mean_torque_norm']:.2f} | {f['peak_torque_norm']:.2f} | "
                f"{f['final_velocity_norm']:.3f} | {f['max_velocity_norm']:.3f} | "
                f"{f['max_cartesian_error_m']:.1e} | {check.max_velocity_ratio:.3f} | "
                f"{check.max_torque_ratio:.3f} |"
            )


def _sweep():
    """(T in periods, MBP's indices) of Fig. 3.4's preview sweep on the 3R long path."""
    for steps in (1, 10, 100, 500, 900, 1000):
        path = ROOT / "tasks" / "thesis" / "ch3_3r_preview" / f"T{steps}.yaml"
        _, problem = load_simulation(path)
        yield steps, run_simulation(problem).indices()


def _sweep_table() -> None:
    print("| T | peak torque norm [Nm] | mean torque norm [Nm] | max qd norm [rad/s] | "
          "final qd norm [rad/s] |")  # fmt: skip
    print("|---|---|---|---|---|")
    for steps, f in _sweep():
        print(
            f"| {steps} Ts | {f['peak_torque_norm']:.3f} | {f['mean_torque_norm']:.3f} | "
            f"{f['max_velocity_norm']:.3f} | {f['final_velocity_norm']:.3f} |"
        )


def main() -> None:
    if "--markdown" in sys.argv[1:]:
        markdown(sys.argv[sys.argv.index("--markdown") + 1])
        return
    print(
        f"{'task':<20} {'method':<5} {'status':<9} {'stop [s]':>8} {'mean tau':>9} "
        f"{'peak tau':>9} {'final qd':>9} {'max qd':>8} {'max err [m]':>11} {'osc >5Hz':>8}"
    )
    for task in TASKS:
        _, problem = load_simulation(ROOT / "tasks" / "thesis" / f"{task}.yaml")
        for method in METHODS:
            run = run_simulation(problem, method)
            f = run.indices()
            stop = "-" if run.stopped_at_s is None else f"{run.stopped_at_s:.2f}"
            print(
                f"{task:<20} {method:<5} {run.status!s:<9} {stop:>8} "
                f"{f['mean_torque_norm']:>9.3f} {f['peak_torque_norm']:>9.3f} "
                f"{f['final_velocity_norm']:>9.4f} {f['max_velocity_norm']:>8.3f} "
                f"{f['max_cartesian_error_m']:>11.2e} "
                f"{oscillation_index(run.t, run.velocity_norm):>8.3f}"
            )
        # How much of the torque holds the arm up: ||g(q)|| along the last run.
        gravity = [np.linalg.norm(problem.robot.gravity_torque(q)) for q in run.q]
        print(
            f"{task:<20} gravity torque norm along {method}: {np.mean(gravity):.2f} "
            f"({np.min(gravity):.2f}-{np.max(gravity):.2f}) Nm"
        )
    print("\nFig. 3.4: MBP on the 3R long path")
    print(f"{'T':>6} {'peak tau':>9} {'mean tau':>9} {'max qd':>8} {'final qd':>9}")
    for steps, f in _sweep():
        print(
            f"{steps:>4}Ts {f['peak_torque_norm']:>9.3f} {f['mean_torque_norm']:>9.3f} "
            f"{f['max_velocity_norm']:>8.3f} {f['final_velocity_norm']:>9.4f}"
        )


if __name__ == "__main__":
    main()
