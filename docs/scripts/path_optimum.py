"""The path optimum beside the two-step rows of Tables 2.1 and 2.4-2.8: docs/reproduction.md.

Run: python docs/scripts/path_optimum.py [--all] [--part NAME ...]. For
each thesis path task below (with --all, every shipped one: about 6
minutes on 2 cores): t_f of PGV, WPV and ACC with the task file's
parameters, t_f of the path optimum (``method: collocation``, the joint
path free), each scheme's gap to it, and which limits are active: the share
of the motion's time during which some joint is within 2 % of its velocity
limit (v) or of its torque limit (tau), at the optimum and in the best
two-step plan. Parts: ``table`` (markdown), ``findings`` (the ranges the
doc's text quotes, computed from the same plans).
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path

import numpy as np
from parts import print_parts

import redopt

THESIS = Path(__file__).resolve().parents[2] / "tasks" / "thesis"
LABELS = {
    "ch2_3r_line": "Table 2.1, 3R line",
    "ch2_ur10_line": "UR10 line, q0(a)",
    "ch2_ur10_line_q0b": "UR10 line, q0(b)",
    "ch2_ur10_line_q0c": "UR10 line, q0(c)",
    "ch2_ur10_line_auto": "UR10 line, searched q0",
    "ch2_ur10_circle": "UR10 circle",
    "ch2_lwr_line": "LWR line, q0(a)",
    "ch2_lwr_line_q0b": "LWR line, q0(b)",
    "ch2_lwr_line_q0c": "LWR line, q0(c)",
    "ch2_lwr_ellipse": "LWR ellipse",
    **{f"ch2_lwr_torque_sweep/tau{s}": f"Table 2.8, torque {s} %" for s in range(35, 100, 10)},
}
#: The rows the doc shows (and the docs test reruns): one per robot and path.
SHOWN = ["ch2_3r_line", "ch2_ur10_line", "ch2_ur10_circle", "ch2_lwr_line"]
#: A limit counts as active within this share of it.
ACTIVE = 0.98


def shares(problem, result) -> dict[str, float]:
    """The share [%] of time some joint is at its velocity (v) or torque (tau) limit."""
    trajectory, topp, robot = result.trajectory, problem.topp, problem.robot
    found = {}
    if topp.velocity:
        ratio = np.max(np.abs(trajectory.qd) / topp.velocity_limits(robot), axis=1)
        found["v"] = 100 * np.mean(ratio >= ACTIVE)
    if topp.torque:
        ratio = np.max(np.abs(trajectory.tau) / topp.torque_limits(robot), axis=1)
        found["tau"] = 100 * np.mean(ratio >= ACTIVE)
    return found


def shown(found: dict[str, float]) -> str:
    return ", ".join(f"{name} {share:.0f} %" for name, share in found.items())


ALL = False


@functools.cache
def rows() -> list[dict]:
    """Each task's plans and optimum (computed once for both parts)."""
    found = []
    for task in LABELS if ALL else SHOWN:
        path = THESIS / f"{task}.yaml"
        plans = {}
        for method in ("pgv", "wpv", "acc"):
            problem = redopt.load_task(path, method=method)
            plans[method] = (problem, redopt.plan(problem))
        problem = redopt.load_task(path, method="collocation")
        optimum = redopt.plan(problem)
        if optimum.status != "ok":
            raise SystemExit(f"{task}: the path optimum is {optimum.status}")
        ok = {m: r.duration_s for m, (_, r) in plans.items() if r.status == "ok"}
        fastest = min(ok, key=ok.get)
        found.append(dict(task=task, plans=plans, optimum=optimum.duration_s, ok=ok,
                          fastest=fastest, best_active=shares(*plans[fastest]),
                          optimum_active=shares(problem, optimum)))  # fmt: skip
    return found


def gap(row: dict, method: str) -> float | None:
    duration = row["ok"].get(method)
    return None if duration is None else 100 * (duration / row["optimum"] - 1)


def table_part() -> None:
    print("| task | PGV [s] | WPV [s] | ACC [s] | path optimum [s] | PGV / WPV / ACC above it "
          "| best two-step: active | optimum: active |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for row in rows():
        cells = [
            f"{r.duration_s:.4f}" if r.status == "ok" else str(r.status)
            for _, r in row["plans"].values()
        ]
        gaps = " / ".join(
            "-" if gap(row, m) is None else f"{gap(row, m):+.1f}" for m in ("pgv", "wpv", "acc")
        )
        print(f"| {LABELS[row['task']]} | {' | '.join(cells)} | **{row['optimum']:.4f}** | "
              f"{gaps} % | {row['fastest'].upper()}: {shown(row['best_active'])} | "
              f"{shown(row['optimum_active'])} |")  # fmt: skip


def span(values) -> str:
    values = [v for v in values if v is not None]
    return f"{min(values):.1f} to {max(values):.1f}"


def findings_part() -> None:
    spatial = [row for row in rows() if row["task"] != "ch2_3r_line"]
    planar = rows()[0]
    print(f"- 3R line: torque limits active {planar['optimum_active']['tau']:.0f} % of the "
          f"optimum's time; the schemes {span(gap(planar, m) for m in ('pgv', 'wpv', 'acc'))} "
          "% above it;")  # fmt: skip
    velocity = span(r["optimum_active"]["v"] for r in spatial)
    torque = span(r["optimum_active"]["tau"] for r in spatial)
    print(f"- spatial rows: velocity limits active {velocity} % of the optimum's time, "
          f"torque limits {torque} %;")  # fmt: skip
    print(f"- the best scheme of each spatial row is {span(gap(r, r['fastest']) for r in spatial)} "
          f"% above the optimum; WPV {span(gap(r, 'wpv') for r in spatial)} %;")  # fmt: skip
    spread = [100 * abs(r["ok"]["wpv"] / r["ok"]["acc"] - 1) for r in spatial]
    print(f"- WPV and ACC differ by {span(spread)} % on the spatial rows.")


PARTS = {"table": table_part, "findings": findings_part}

if __name__ == "__main__":
    ALL = "--all" in sys.argv
    if ALL:
        sys.argv.remove("--all")
    print_parts(PARTS, __doc__.splitlines()[0])
