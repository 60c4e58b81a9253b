"""Tables 2.2 and 2.3: the point-to-point optimum and the comparison of Fig. 2.3.

Run: python docs/scripts/chapter2_ptp.py [--part NAME ...]. Parts, as
docs/reproduction.md shows them (all by default):

- ``table-2-2``: ``redopt plan`` on the three Table 2.2 tasks (collocation)
  with the winning start's independent verification;
- ``table-2-3``: ``redopt compare`` on the same tasks (the two-step schemes
  on the Cartesian path the optimum traces), Table 2.3's parameters;
- ``entrywise``: the same comparison with the entrywise Q_gamma;
- ``joint-goal``: the comparison on the joint-goal (2.35) example.
"""

from __future__ import annotations

import functools
from pathlib import Path

from parts import duration, print_parts

import redopt
from redopt.errors import InputError

THESIS = Path(__file__).resolve().parents[2] / "tasks" / "thesis"
TASKS = ("ch2_3r_ptp_task1", "ch2_3r_ptp_task2", "ch2_3r_ptp_task3")
METHODS = ("acc", "wpv", "pgv")
#: Table 2.3's parameters of each scheme, as its header names them.
PARAMETERS = {"acc": ("gamma", "delta2", "delta1_max", "D"), "wpv": ("gamma",), "pgv": ("delta",)}


def winner(result) -> dict:
    """The verification of the plan (the fastest start's, slowed if it had to be)."""
    return result.collocation["verification"]


def table_2_2_part() -> None:
    print("| task | thesis t_f [s] | redopt t_f [s] | torque simulated / interpolated "
          "| velocity simulated / interpolated | terminal error [m] "
          "| re-simulation deviation [rad] | TOPP-RA on the optimal path [s] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for number, task in enumerate(TASKS, 1):
        result = comparison(task).collocation  # the plan of `redopt plan TASK`
        check = winner(result)
        topp = check["topp_duration_s"]
        print(f"| {number} | [withheld] | {duration(result)} | {check['max_torque_ratio']:.4f} / "
              f"{check['interpolation_torque_ratio']:.4f} | {check['max_velocity_ratio']:.4f} / "
              f"{check['interpolation_velocity_ratio']:.4f} | {check['terminal_error']:.1e} | "
              f"{check['simulation_deviation_rad']:.1e} | {topp:.4f} "
              f"({100 * (topp / result.duration_s - 1):+.2f} %) |")  # fmt: skip


def parameters(task: str, method: str) -> str:
    section = redopt.read_task(THESIS / f"{task}.yaml").data["planner"][method]
    values = []
    for name in PARAMETERS[method]:
        value = section[name]
        values.append(f"{value:g}I" if name == "D" else f"{value:g}")
    return "{" + ", ".join(values) + "}"


@functools.cache
def comparison(task: str):
    """``redopt compare`` on ``task`` (computed once for every part)."""
    return redopt.compare(redopt.read_task(THESIS / f"{task}.yaml"))


def on_derived_path(task: str, method: str, overrides: dict):
    """A two-step plan on the path ``task``'s optimum traced (None: an input error)."""
    source = comparison(task).derived.with_method(method).with_overrides(overrides)
    try:
        return redopt.plan(source.build())
    except InputError:
        return None


def above(result, best: float) -> str:
    if result.status != "ok":
        return str(result.status)
    return f"{result.duration_s:.4f} ({100 * (result.duration_s / best - 1):+.1f} %)"


def table_2_3_part() -> None:
    print("| task | collocation t_f [s] | ACC {gamma, delta2, delta1_max, D} | WPV {gamma} "
          "| PGV {delta} |")  # fmt: skip
    print("|---|---|---|---|---|")
    for number, task in enumerate(TASKS, 1):
        compared = comparison(task)
        best = compared.collocation.duration_s
        cells = [f"{above(compared.two_step[m], best)} {parameters(task, m)}" for m in METHODS]
        print(f"| {number} | {best:.4f} | {' | '.join(cells)} |")


def entrywise_part() -> None:
    print("| task | ACC | WPV |")
    print("|---|---|---|")
    for number, task in enumerate(TASKS, 1):
        best = comparison(task).collocation.duration_s
        cells = []
        for method in ("acc", "wpv"):
            result = on_derived_path(task, method, {f"planner.{method}.q_gamma": "entrywise"})
            cells.append("input_error" if result is None else above(result, best))
        print(f"| {number} | {' | '.join(cells)} |")


def joint_goal_part() -> None:
    compared = comparison("ch2_3r_ptp_joint_goal")
    best = compared.collocation.duration_s
    cells = ", ".join(f"{m.upper()} {above(compared.two_step[m], best)}" for m in METHODS)
    print(f"Joint goal: collocation {best:.4f} s; {cells}.")


#: Fig. 2.11's sweeps: PGV's delta and WPV's gamma on the joint-goal example's traced path.
SWEEPS = {"pgv": ("delta", [0, 1e-5, 1e-4, 1e-3, 0.01, 0.03, 0.1, 0.32]),
          "wpv": ("gamma", [round(0.1 * i, 1) for i in range(21)])}  # fmt: skip


def fig_2_11_part() -> None:
    derived = comparison("ch2_3r_ptp_joint_goal").derived
    best = comparison("ch2_3r_ptp_joint_goal").collocation.duration_s
    print("| method | parameter | t_f [s] over the sweep | best |")
    print("|---|---|---|---|")
    for method, (name, grid) in SWEEPS.items():
        found = {}
        for value in grid:
            source = derived.with_method(method).with_overrides({f"planner.{method}.{name}": value})
            found[value] = redopt.plan(source.build())
        cells = ", ".join(f"{value:g}: {duration(r)}" for value, r in found.items())
        ok = {v: r.duration_s for v, r in found.items() if r.status == "ok"}
        at = min(ok, key=ok.get)
        print(f"| {method.upper()} | {name} | {cells} | {name} = {at:g}: **{ok[at]:.4f}** "
              f"({100 * (ok[at] / best - 1):+.1f} % above the optimum) |")  # fmt: skip


PARTS = {
    "table-2-2": table_2_2_part,
    "table-2-3": table_2_3_part,
    "entrywise": entrywise_part,
    "joint-goal": joint_goal_part,
    "fig-2-11": fig_2_11_part,
}

if __name__ == "__main__":
    print_parts(PARTS, __doc__.splitlines()[0])
