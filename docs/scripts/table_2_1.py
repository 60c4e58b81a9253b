"""Table 2.1 of the thesis, and the sweeps recorded in docs/reproduction.md.

Run: python docs/scripts/table_2_1.py [--grid]. Prints redopt's durations
next to the thesis's, the independent-check figures of each plan, then t_f
against WPV's gamma and against ACC's D and gamma. With --grid, also a coarse
ACC grid over gamma x D (204 plans, about 20 s) and its five best plans.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from redopt.config import load_task
from redopt.planner import plan

TASK = Path(__file__).resolve().parents[2] / "tasks" / "thesis" / "ch2_3r_line.yaml"
TABLE = [
    ("PGV (delta = 0)", "pgv", ["planner.pgv.delta=0"], 0.6082),
    ("PGV (delta = 0.005)", "pgv", ["planner.pgv.delta=0.005"], 0.5535),
    ("WPV (gamma = 1.3)", "wpv", ["planner.wpv.gamma=1.3"], 0.4346),
    ("ACC (0.8, 0.1, 100, 0.5 I)", "acc", [], 0.3840),
]


def run(method: str, overrides: list[str]):
    return plan(load_task(TASK, overrides, method)[1])


def describe(result) -> str:
    if result.duration_s is None:
        return str(result.status)
    text = f"{result.duration_s:.4f}"
    return text if result.status == "ok" else f"{text} ({result.status})"


def acc_grid() -> None:
    gammas = [round(0.1 * i, 1) for i in range(17)]
    dampings = (0, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)
    found = []
    for gamma in gammas:
        for damping in dampings:
            result = run("acc", [f"planner.acc.gamma={gamma}", f"planner.acc.D={damping}"])
            if result.status == "ok":
                found.append((result.duration_s, gamma, damping))
    total = len(gammas) * len(dampings)
    print(
        f"\nACC grid: gamma in 0..1.6 step 0.1, D in {dampings}; delta2 = 0.1, "
        f"delta1_max = 100; {len(found)} of {total} plans ok"
    )
    for duration, gamma, damping in sorted(found)[:5]:
        print(f"  t_f = {duration:.4f} s at gamma = {gamma}, D = {damping}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grid", action="store_true", help="also run the coarse ACC grid")
    args = parser.parse_args()
    print(
        f"{'method':<28} {'thesis':>8} {'redopt':>8} {'diff':>7} {'tau ratio':>10} "
        f"{'path err [m]':>12} {'joint length':>12}"
    )
    for label, method, overrides, thesis in TABLE:
        result = run(method, overrides)
        check = result.check
        print(
            f"{label:<28} {thesis:>8.4f} {result.duration_s:>8.4f} "
            f"{100 * (result.duration_s / thesis - 1):>+6.1f}% {check.max_torque_ratio:>10.4f} "
            f"{check.max_path_error_m:>12.1e} {result.joint_path.joint_length():>12.2f}"
        )
    print("\nWPV: t_f [s] against gamma")
    for gamma in (0, 0.25, 0.5, 0.65, 0.7, 0.75, 0.8, 1.0, 1.3, 1.5, 2.0):
        result = run("wpv", [f"planner.wpv.gamma={gamma}"])
        print(
            f"  gamma = {gamma:<5} t_f = {describe(result):<24} "
            f"joint length {result.joint_path.joint_length():.2f} rad"
        )
    print("\nACC: t_f [s] against D (rows) and gamma (columns), delta2 = 0.1, delta1_max = 100")
    gammas = (0.6, 0.8, 1.0)
    print("  D      " + "".join(f"gamma={g:<14}" for g in gammas))
    for damping in (0, 0.5, 2, 5, 20, 50, 100, 200, 500, 1000, 2000):
        cells = [
            describe(run("acc", [f"planner.acc.D={damping}", f"planner.acc.gamma={g}"]))
            for g in gammas
        ]
        print(f"  {damping:<6} " + "".join(f"{c:<20}" for c in cells))
    if args.grid:
        acc_grid()


if __name__ == "__main__":
    main()
