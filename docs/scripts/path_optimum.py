"""The path optimum beside every two-step row of Tables 2.1 and 2.4-2.8.

Run: python docs/scripts/path_optimum.py [TASK ...] (default: every task
below, about 6 minutes on 2 cores). For each shipped thesis path task:
t_f of PGV, WPV and ACC with the task file's parameters, t_f of the path
optimum (``method: collocation``, the joint path free), each scheme's gap to
it, and which limits are active: the share of the motion's time during
which some joint is within 2 % of its velocity limit (v) or of its torque
limit (tau), at the optimum and in the best two-step plan.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import redopt

THESIS = Path(__file__).resolve().parents[2] / "tasks" / "thesis"
TASKS = [
    "ch2_3r_line",
    "ch2_ur10_line",
    "ch2_ur10_line_q0b",
    "ch2_ur10_line_q0c",
    "ch2_ur10_line_auto",
    "ch2_ur10_circle",
    "ch2_lwr_line",
    "ch2_lwr_line_q0b",
    "ch2_lwr_line_q0c",
    "ch2_lwr_ellipse",
    *(f"ch2_lwr_torque_sweep/tau{share}" for share in range(35, 100, 10)),
]
#: A limit counts as active within this share of it.
ACTIVE = 0.98


def active_shares(problem, result) -> str:
    """'v NN% tau NN%': the share of time some joint is at its velocity or torque limit."""
    trajectory, topp, robot = result.trajectory, problem.topp, problem.robot
    velocity = np.max(np.abs(trajectory.qd) / topp.velocity_limits(robot), axis=1)
    torque = np.max(np.abs(trajectory.tau) / topp.torque_limits(robot), axis=1)
    shares = []
    if topp.velocity:
        shares.append(f"v {100 * np.mean(velocity >= ACTIVE):3.0f}%")
    if topp.torque:
        shares.append(f"tau {100 * np.mean(torque >= ACTIVE):3.0f}%")
    return " ".join(shares)


def main() -> None:
    tasks = sys.argv[1:] or TASKS
    print(
        f"{'task':<30} {'PGV':>7} {'WPV':>7} {'ACC':>7} {'optimum':>8} {'PGV gap':>8} "
        f"{'WPV gap':>8} {'ACC gap':>8}  best two-step active | optimum active | seed"
    )
    for task in tasks:
        path = THESIS / f"{task}.yaml"
        plans = {}
        for method in ("pgv", "wpv", "acc"):
            problem = redopt.load_task(path, method=method)
            plans[method] = (problem, redopt.plan(problem))
        problem = redopt.load_task(path, method="collocation")
        optimum = redopt.plan(problem)
        best = optimum.duration_s if optimum.status == "ok" else None
        cells, gaps = [], []
        for _, result in plans.values():
            ok = result.status == "ok"
            cells.append(f"{result.duration_s:7.4f}" if ok else f"{str(result.status)[:7]:>7}")
            gap = 100 * (result.duration_s / best - 1) if ok and best else None
            gaps.append(f"{gap:+7.1f}%" if gap is not None else f"{'-':>8}")
        passed = [m for m, (_, r) in plans.items() if r.status == "ok"]
        fastest = min(passed, key=lambda m: plans[m][1].duration_s) if passed else None
        two_step = f"{fastest}: {active_shares(*plans[fastest])}" if fastest else "-"
        shown = f"{best:8.4f}" if best else f"{str(optimum.status)[:8]:>8}"
        at_optimum = active_shares(problem, optimum) if best else "-"
        seed = (optimum.collocation or {}).get("winner", "-")
        print(
            f"{task:<30} {' '.join(cells)} {shown} {' '.join(gaps)}  {two_step} | "
            f"{at_optimum} | {seed}",
            flush=True,
        )


if __name__ == "__main__":
    main()
