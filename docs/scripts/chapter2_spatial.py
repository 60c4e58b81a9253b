"""The spatial planning tasks of §2.4 (Tables 2.4-2.8): the tables of docs/reproduction.md.

Run: python docs/scripts/chapter2_spatial.py [--part NAME ...]. Plans each
shipped UR10 and LWR task with PGV, WPV and ACC (the task file's
parameters) and prints, as markdown, the parts docs/reproduction.md shows
(all by default):

- ``tables``: t_f of each task and method, with the independent check's
  extremes over all plans;
- ``starts``: ACC's t_f from each initial configuration (Tables 2.4, 2.6);
- ``sweep``: Table 2.8, the LWR line's torque share swept;
- ``entrywise``: WPV and ACC under the entrywise Q_gamma (the thesis's
  computation, emulated; negative entries of Q keep their sign).
"""

from __future__ import annotations

import functools
from pathlib import Path

from parts import duration, print_parts, small

from redopt.config import load_task
from redopt.errors import InputError
from redopt.planner import plan

THESIS = Path(__file__).resolve().parents[2] / "tasks" / "thesis"
TASKS = [
    ("UR10 line, q0(a)", "ch2_ur10_line"),
    ("UR10 circle, q0 searched", "ch2_ur10_circle"),
    ("LWR line, q0(a)", "ch2_lwr_line"),
    ("LWR ellipse", "ch2_lwr_ellipse"),
]
STARTS = [
    ("(a)", "ch2_ur10_line", "ch2_lwr_line"),
    ("(b)", "ch2_ur10_line_q0b", "ch2_lwr_line_q0b"),
    ("(c)", "ch2_ur10_line_q0c", "ch2_lwr_line_q0c"),
    ("search (2.29) from (a)", "ch2_ur10_line_auto", None),
]
SHARES = (35, 45, 55, 65, 75, 85, 95)
METHODS = ("pgv", "wpv", "acc")
#: The task files' parameters of each scheme, as the table names them.
PARAMETERS = {"pgv": ("delta",), "wpv": ("gamma",), "acc": ("gamma", "D", "delta2", "delta1_max")}


@functools.cache
def planned(task: str, method: str, reading: str = "matrix"):
    """The plan of ``task`` by ``method`` (None: an input error), computed once."""
    extra = [f"planner.{method}.q_gamma={reading}"] if method != "pgv" else []
    try:
        return plan(load_task(THESIS / f"{task}.yaml", extra, method)[1])
    except InputError:  # gamma = 0 is not defined entrywise
        return None


def parameters(task: str, method: str) -> str:
    section = getattr(load_task(THESIS / f"{task}.yaml", [], method)[0].planner, method)
    return ", ".join(f"{name} {getattr(section, name):g}" for name in PARAMETERS[method])


def tables_part() -> None:
    print("| task | PGV t_f [s] | WPV t_f [s] | ACC t_f [s] | fastest |")
    print("|---|---|---|---|---|")
    checks = []
    for label, task in TASKS:
        results = {method: planned(task, method) for method in METHODS}
        checks += [r.check for r in results.values()]
        times = {m: r.duration_s for m, r in results.items() if r.status == "ok"}
        fastest = min(times, key=times.get)
        second = sorted(times.values())[1]
        cells = [
            f"{'**' * (m == fastest)}{duration(r)}{'**' * (m == fastest)} ({parameters(task, m)})"
            for m, r in results.items()
        ]
        print(f"| {label} | {' | '.join(cells)} | {fastest.upper()}, "
              f"{100 * (times[fastest] / second - 1):+.2f} % |")  # fmt: skip
    statuses = sorted({str(r.status) for t in TASKS for r in (planned(t[1], m) for m in METHODS)})
    print()
    print(f"Statuses: {', '.join(statuses)}; largest torque ratio "
          f"{max(c.max_torque_ratio for c in checks):.4f}, velocity ratio "
          f"{max(c.max_velocity_ratio for c in checks):.4f}, path error "
          f"{small(max(c.max_path_error_m for c in checks))} m.")  # fmt: skip


def starts_part() -> None:
    print("| start | UR10 line | LWR line |")
    print("|---|---|---|")
    for label, ur10, lwr in STARTS:
        cells = [duration(planned(task, "acc")) if task else "-" for task in (ur10, lwr)]
        print(f"| {label} | {' | '.join(cells)} |")


def sweep_part() -> None:
    print("| torque share [%] | " + " | ".join(str(share) for share in SHARES) + " |")
    print("|---" * (len(SHARES) + 1) + "|")
    cells = [duration(planned(f"ch2_lwr_torque_sweep/tau{share}", "acc")) for share in SHARES]
    print("| t_f [s] | " + " | ".join(cells) + " |")


def entrywise_part() -> None:
    print("| task | WPV | ACC | largest torque ratio |")
    print("|---|---|---|---|")
    for label, task in TASKS + [("Table 2.8, 95 % torque", "ch2_lwr_torque_sweep/tau95")]:
        results = [planned(task, method, "entrywise") for method in ("wpv", "acc")]
        ratios = [r.check.max_torque_ratio for r in results if r is not None and r.check]
        ratio = f"{max(ratios):.2f}" if ratios else "-"
        print(f"| {label} | {' | '.join(duration(r) for r in results)} | {ratio} |")


PARTS = {"tables": tables_part, "starts": starts_part, "sweep": sweep_part,
         "entrywise": entrywise_part}  # fmt: skip


if __name__ == "__main__":
    print_parts(PARTS, __doc__.splitlines()[0])
