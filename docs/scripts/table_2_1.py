"""Table 2.1 of the thesis under both readings of Q_gamma: the tables of docs/reproduction.md.

Run: python docs/scripts/table_2_1.py [--part NAME ...]. Prints, as
markdown, each part that docs/reproduction.md shows (all by default):

- ``main``: redopt's durations next to the thesis's, for each reading of
  Q_gamma (2.17) -- ``matrix``, the text's exp(gamma logm Q), and
  ``entrywise``, the emulation of the thesis's code -- on the task's 8001
  TOPP points, and converged under the entrywise reading (the grid doubled
  until t_f changes by less than 1e-4), with each grid's t_f and the
  independent check's extremes;
- ``wpv``: t_f and joint-path length against WPV's gamma;
- ``acc-entrywise``, ``acc-matrix``: t_f against ACC's D and gamma;
- ``ds``: the matrix reading's t_f against the step-1 step ds;
- ``grid``: the best of coarse grids under the matrix reading (the 1001
  step-1 samples, as the analysis of the matrix reading ran).
"""

from __future__ import annotations

from pathlib import Path

from parts import duration, print_parts, small

from redopt.config import load_task
from redopt.errors import InputError
from redopt.planner import plan

TASK = Path(__file__).resolve().parents[2] / "tasks" / "thesis" / "ch2_3r_line.yaml"
COMMAND = "redopt plan tasks/thesis/ch2_3r_line.yaml"
TABLE = [
    ("PGV (delta = 0)", "pgv", ["planner.pgv.delta=0"], 0.6082),
    ("PGV (delta = 0.005)", "pgv", [], 0.5535),
    ("WPV (gamma = 1.3)", "wpv", [], 0.4346),
    ("ACC (gamma = 0.8, delta2 = 0.1, delta1_max = 100, D = 0.5 I)", "acc", [], 0.3840),
]
READINGS = ("entrywise", "matrix")
CONVERGE = ["topp.refine_tolerance=1e-4", "topp.max_gridpoints=64001"]
#: The 1001 step-1 samples, without the task's finer TOPP grid.
SAMPLES = ["topp.gridpoints=null"]
WPV_GAMMAS = (0, 0.25, 0.5, 0.65, 0.7, 0.75, 0.8, 1.0, 1.2, 1.3, 1.4, 1.5, 2.0)
ACC_GAMMAS = (0.6, 0.7, 0.8, 0.9, 1.0)
ACC_DAMPINGS = (0, 0.5, 2, 5, 20, 100, 1000)
STEPS = (0.002, 0.001, 0.0005)


def run(method: str, overrides: list[str], reading: str | None = None):
    if reading is not None and method in ("wpv", "acc"):
        overrides = [*overrides, f"planner.{method}.q_gamma={reading}"]
    try:
        return plan(load_task(TASK, overrides, method)[1])
    except InputError:  # gamma = 0 is not defined entrywise (exit 2)
        return None


def percent(result, thesis: float) -> str:
    return f"{duration(result)} ({100 * (result.duration_s / thesis - 1):+.2f} %)"


def main_part() -> None:
    print("| method (parameters) | thesis t_f [s] | entrywise, 8001 points | entrywise, converged "
          "| matrix, 8001 points | command |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    refined, checked, statuses = {}, [], set()
    for label, method, overrides, thesis in TABLE:
        cells = []
        for reading in READINGS:
            plain = run(method, overrides, reading)
            cells.append(percent(plain, thesis))
            checked.append(plain.check)
            statuses.add(plain.status)
            if reading == "entrywise":  # the reading that reproduces the thesis, converged
                converged = run(method, overrides + CONVERGE, reading)
                grid = converged.timing.refinement[-1][0]
                cells.append(f"{duration(converged)} ({grid})")
                refined[label] = converged.timing.refinement
                checked.append(converged.check)
                statuses.add(converged.status)
        if method == "pgv":
            cells[2:] = ["same"]
        command = " ".join([COMMAND, "-m", method, *(f"--set {o}" for o in overrides)])
        print(f"| {label} | {thesis:.4f} | {' | '.join(cells)} | `{command}` |")
    print()
    for label, steps in refined.items():
        sequence = ", ".join(f"{t_f:.5f}" for _, t_f in steps)
        name = label if label.startswith("PGV") else label.split(" (")[0]
        print(f"- {name}, entrywise: {sequence} s for {steps[0][0]} to "
              f"{steps[-1][0]} points;")  # fmt: skip
    torques = [check.max_torque_ratio for check in checked]
    errors = [check.max_path_error_m for check in checked]
    print(f"- statuses: {', '.join(sorted(map(str, statuses)))}; max |tau_i|/tau_max "
          f"{min(torques):.4f}-{max(torques):.4f}, "
          f"path errors {small(min(errors))} to {small(max(errors))} m.")  # fmt: skip


def wpv_part() -> None:
    print("| gamma | entrywise t_f [s] | joint path [rad] | matrix t_f [s] | joint path [rad] |")
    print("|---|---|---|---|---|")
    for gamma in WPV_GAMMAS:
        cells = []
        for reading in READINGS:
            result = run("wpv", [f"planner.wpv.gamma={gamma}"], reading)
            path = getattr(result, "joint_path", None)
            cells += [duration(result), "-" if path is None else f"{path.joint_length():.2f}"]
        print(f"| {gamma} | {' | '.join(cells)} |")


def acc_part(reading: str) -> None:
    print("| D | " + " | ".join(f"gamma = {g}" for g in ACC_GAMMAS) + " |")
    print("|---" * (len(ACC_GAMMAS) + 1) + "|")
    for damping in ACC_DAMPINGS:
        cells = [
            duration(run("acc", [f"planner.acc.D={damping}", f"planner.acc.gamma={g}"], reading))
            for g in ACC_GAMMAS
        ]
        print(f"| {damping} | {' | '.join(cells)} |")


def ds_part() -> None:
    print("| ds | " + " | ".join(str(ds) for ds in STEPS) + " | final q of the finest [rad] |")
    print("|---" * (len(STEPS) + 2) + "|")
    for label, method in (("WPV, gamma = 1.3", "wpv"), ("ACC, printed parameters", "acc")):
        results = [run(method, [f"planner.ds={ds}"], "matrix") for ds in STEPS]
        final = ", ".join(f"{q:.3f}" for q in results[-1].joint_path.q[-1])
        print(f"| {label}, matrix | {' | '.join(duration(r) for r in results)} | ({final}) |")


def grid_part() -> None:
    wpv = {g: run("wpv", [f"planner.wpv.gamma={g}", *SAMPLES], "matrix") for g in WPV_GAMMAS}
    gammas = [round(0.1 * i, 1) for i in range(17)]
    dampings = (0, 0.5, 2, 5, 20, 100, 500)
    acc = {
        (g, d): run("acc", [f"planner.acc.gamma={g}", f"planner.acc.D={d}", *SAMPLES], "matrix")
        for g in gammas
        for d in dampings
    }
    pgv = run("pgv", SAMPLES)
    feasible = sorted((r.duration_s, key) for key, r in acc.items() if r.status == "ok")
    best_wpv = min((r.duration_s, g) for g, r in wpv.items() if r.status == "ok")
    (best, (gamma, damping)), others = feasible[0], feasible[1:4]
    print("| method | thesis best t_f [s] | redopt best t_f [s] | at |")
    print("|---|---|---|---|")
    print(f"| PGV | 0.5535 (delta = 0.005) | {pgv.duration_s:.4f} | delta = 0.005 |")
    print(f"| WPV | 0.4346 (gamma = 1.3) | {best_wpv[0]:.4f} | gamma = {best_wpv[1]} |")
    print(f"| ACC | 0.3840 (gamma = 0.8, D = 0.5 I) | **{best:.4f}** | "
          f"gamma = {gamma}, D = {damping} |")  # fmt: skip
    print()
    print(f"ACC grid: {len(acc)} plans, {len(feasible)} ok; next best "
          + ", ".join(f"{t:.4f} s ({g}, {d})" for t, (g, d) in others) + ".")  # fmt: skip
    check = acc[(gamma, damping)].check
    length = acc[(gamma, damping)].joint_path.joint_length()
    print(f"Best ACC plan: max |tau|/tau_max = {check.max_torque_ratio:.4f}, path error "
          f"{small(check.max_path_error_m)} m, {length:.2f} rad of joint motion; ACC "
          f"{100 * (1 - best / pgv.duration_s):.0f} % below PGV and "
          f"{100 * (1 - best / best_wpv[0]):.0f} % below WPV.")  # fmt: skip


PARTS = {
    "main": main_part,
    "wpv": wpv_part,
    "acc-entrywise": lambda: acc_part("entrywise"),
    "acc-matrix": lambda: acc_part("matrix"),
    "ds": ds_part,
    "grid": grid_part,
}


if __name__ == "__main__":
    print_parts(PARTS, __doc__.splitlines()[0])
