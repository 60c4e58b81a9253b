"""Issue 17, item 3: motion time against tracking error as the torque rate is bounded.

Run: python docs/scripts/torque_rate_tradeoff.py [--task TASK] [--bounds 4000 2000 ...]
    [--figure tradeoff.png]

On Table 2.8's set-up (the LWR line, ACC, 95 % of the nominal torque and
velocity limits: tasks/thesis/ch2_lwr_torque_sweep/tau95.yaml), for each bound
on |dtau_i/dt| (none: TOPP-RA's minimum time; then the same bound on every
joint) it plans the line, samples the plan at 1 kHz as `redopt export` does,
and executes it as `redopt track` does: the torque held over each 1 ms period
and clipped to the robot's nominal limits (the plan keeps 5 % of them for
the feedback), the plant integrated by RK4, computed torque and
PD (Kp = 400, Kd = 40) with a controller model that is wrong in one of two
ways: 10 % more mass on every link (--mass-scale 1.1: mostly a gravity
error), or 30 % more rotational inertia (--inertia-scale 1.3: an error only
while the arm accelerates). It prints t_f, the largest torque rate between
consecutive 1 kHz samples (RNEA on the exported samples) and the mean and
largest task-point errors; --figure also draws t_f against the largest
error, one curve per controller and mismatch, each point labelled by its bound.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from redopt.api import load_task
from redopt.export import controller_samples
from redopt.planner import plan
from redopt.results import PathMotion
from redopt.simulation.tracking import track

ROOT = Path(__file__).resolve().parents[2]
TASK = ROOT / "tasks" / "thesis" / "ch2_lwr_torque_sweep" / "tau95.yaml"
MISMATCHES = {"mass x 1.1": (1.1, 1.0), "inertia x 1.3": (1.0, 1.3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default=str(TASK))
    parser.add_argument("--bounds", type=float, nargs="*", default=[4000, 2000, 1000, 500, 250])
    parser.add_argument("--figure", type=Path, help="also draw the trade-off into this file")
    args = parser.parse_args()
    points: dict[str, list[tuple[float, float, str]]] = {}
    names = {value: name for name, value in MISMATCHES.items()}
    columns = [f"{who} {name} mean / max [mm]" for name in MISMATCHES for who in ("CT", "PD")]
    print("| rate bound [Nm/s] | t_f [s] | max \\|dtau/dt\\| at 1 kHz [Nm/s] | "
          + " | ".join(columns) + " | status |")  # fmt: skip
    print("|---" * (4 + len(columns)) + "|")
    for bound in [None, *args.bounds]:
        overrides = {} if bound is None else {"limits.torque_rate": bound}
        problem = load_task(args.task, overrides)
        result = plan(problem)
        label = "none (TOPP-RA)" if bound is None else f"{bound:,.0f}"
        if result.status != "ok":
            print(f"| {label} | - | - | {' | '.join('-' for _ in columns)} | {result.status} |")
            continue
        robot = problem.robot
        t, q, qd, qdd, _ = controller_samples(PathMotion(result.joint_path, result.timing), 1e3)
        tau = robot.inverse_dynamics_along(q, qd, qdd)
        rate = float(np.max(np.abs(np.diff(tau, axis=0)) / np.diff(t)[:, None]))
        cells = []
        for mass, inertia in MISMATCHES.values():
            model = robot.with_scaled_inertia(mass, inertia)
            for controller in ("computed_torque", "pd"):
                run = track(robot, model, t, q, qd, qdd, controller=controller)
                mean, worst = run.mean_cartesian_error_m, run.max_cartesian_error_m
                cells.append(f"{1e3 * mean:.2f} / {1e3 * worst:.2f}")
                who = "CT" if controller == "computed_torque" else "PD"
                key = f"{who}, {names[(mass, inertia)]}"
                points.setdefault(key, []).append((result.duration_s, 1e3 * worst, label))
        print(f"| {label} | {result.duration_s:.4f} | {rate:,.0f} | {' | '.join(cells)} | "
              f"{result.status} |", flush=True)  # fmt: skip
    if args.figure is not None:
        draw(points, args.figure)


def draw(points: dict[str, list[tuple[float, float, str]]], target: Path) -> None:
    """t_f against the largest task-point error, one curve per controller and mismatch."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(7, 4.5))
    for key, rows in points.items():
        durations, errors, labels = zip(*rows, strict=True)
        axes.plot(durations, errors, marker="o", label=key)
        for x, y, text in zip(durations, errors, labels, strict=True):
            axes.annotate(text.split(" ")[0], (x, y), fontsize=7, xytext=(3, 3),
                          textcoords="offset points")  # fmt: skip
    axes.set_xlabel("t_f [s]")
    axes.set_ylabel("max task-point error [mm]")
    axes.set_title("LWR line (Table 2.8 set-up): torque-rate bound [Nm/s] at each point")
    axes.legend(fontsize=8)
    axes.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(target, dpi=120)
    print(f"figure: {target}")


if __name__ == "__main__":
    main()
