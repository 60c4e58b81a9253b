"""Table 2.1 of the thesis under both readings of Q_gamma, and the sweeps of docs/reproduction.md.

Run: python docs/scripts/table_2_1.py [--converge] [--grid]. Prints, for
each reading of Q_gamma (2.17) -- ``matrix``, the text's exp(gamma logm Q),
and ``entrywise``, the emulation of the thesis's code -- redopt's durations
next to the thesis's with the independent-check figures of each plan, then
t_f against WPV's gamma and against ACC's D and gamma. The task's grid is
8001 TOPP points; --converge refines it until t_f changes by less than 1e-4
(up to 64001 points, about 4 s a plan). With --grid, also a coarse ACC grid
over gamma x D per reading and its five best plans.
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
READINGS = ("matrix", "entrywise")
CONVERGE = ["topp.refine_tolerance=1e-4", "topp.max_gridpoints=64001"]


def run(method: str, overrides: list[str], reading: str, converge: bool = False):
    settings = [*overrides, *(CONVERGE if converge else [])]
    if method in ("wpv", "acc"):
        settings.append(f"planner.{method}.q_gamma={reading}")
    return plan(load_task(TASK, settings, method)[1])


def describe(result) -> str:
    if result.duration_s is None:
        return str(result.status)
    text = f"{result.duration_s:.4f}"
    return text if result.status == "ok" else f"{text} ({result.status})"


def acc_grid(reading: str) -> None:
    gammas = [round(0.1 * i, 1) for i in range(1, 17)]
    dampings = (0, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)
    found = []
    for gamma in gammas:
        for damping in dampings:
            overrides = [f"planner.acc.gamma={gamma}", f"planner.acc.D={damping}"]
            result = run("acc", overrides, reading)
            if result.status == "ok":
                found.append((result.duration_s, gamma, damping))
    total = len(gammas) * len(dampings)
    print(
        f"\nACC grid ({reading}): gamma in 0.1..1.6 step 0.1, D in {dampings}; "
        f"delta2 = 0.1, delta1_max = 100; {len(found)} of {total} plans ok"
    )
    for duration, gamma, damping in sorted(found)[:5]:
        print(f"  t_f = {duration:.4f} s at gamma = {gamma}, D = {damping}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--converge", action="store_true", help="refine the TOPP grid")
    parser.add_argument("--grid", action="store_true", help="also run the coarse ACC grids")
    args = parser.parse_args()
    for reading in READINGS:
        print(f"\n== Q_gamma: {reading}" + (" (converged TOPP grid)" if args.converge else ""))
        print(
            f"{'method':<28} {'thesis':>8} {'redopt':>8} {'diff':>7} {'grid':>6} "
            f"{'tau ratio':>10} {'path err [m]':>12} {'joint length':>12}"
        )
        for label, method, overrides, thesis in TABLE:
            result = run(method, overrides, reading, args.converge)
            check = result.check
            print(
                f"{label:<28} {thesis:>8.4f} {result.duration_s:>8.4f} "
                f"{100 * (result.duration_s / thesis - 1):>+6.2f}% {len(result.timing.grid):>6} "
                f"{check.max_torque_ratio:>10.4f} {check.max_path_error_m:>12.1e} "
                f"{result.joint_path.joint_length():>12.2f}  {result.status}"
            )
        print(f"\nWPV ({reading}): t_f [s] against gamma")
        gammas = (0, 0.25, 0.5, 0.65, 0.7, 0.75, 0.8, 1.0, 1.2, 1.3, 1.4, 1.5, 2.0)
        for gamma in gammas if reading == "matrix" else gammas[1:]:
            result = run("wpv", [f"planner.wpv.gamma={gamma}"], reading)
            length = "-" if result.joint_path is None else f"{result.joint_path.joint_length():.2f}"
            print(f"  gamma = {gamma:<5} t_f = {describe(result):<24} joint length {length} rad")
        print(f"\nACC ({reading}): t_f [s] against D (rows) and gamma (columns)")
        gammas = (0.6, 0.7, 0.8, 0.9, 1.0)
        print("  D      " + "".join(f"gamma={g:<14}" for g in gammas))
        for damping in (0, 0.5, 2, 5, 20, 50, 100, 200, 500, 1000, 2000):
            cells = [
                describe(
                    run("acc", [f"planner.acc.D={damping}", f"planner.acc.gamma={g}"], reading)
                )
                for g in gammas
            ]
            print(f"  {damping:<6} " + "".join(f"{c:<20}" for c in cells))
        if args.grid:
            acc_grid(reading)


if __name__ == "__main__":
    main()
