"""Chapter 3 on the UR10 and the LWR: the set-up figures of docs/reproduction.md.

Run: python docs/scripts/chapter3_setups.py [--part NAME ...]. Parts, as
docs/reproduction.md shows them (all by default):

- ``table-3-1``: Table 3.1's mean torque norms beside ours, on the shipped
  half circle (centred on the base axis) and on the one shipped before 0.8;
- ``gravity``: how much of the UR10's torque holds the arm up;
- ``schemes``: how the four schemes compare on the LWR and the UR10;
- ``starts``: the spectral radius and equilibrium residual of each start;
- ``kinematic``: the same starts under the held-acceleration update (3.13).
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
from chapter3 import oscillation_index
from parts import print_parts

from redopt.config import load_simulation
from redopt.errors import InputError
from redopt.simulation import METHODS, run_simulation

THESIS = Path(__file__).resolve().parents[2] / "tasks" / "thesis"
TASKS = {"ch3_ur10_halfcircle": "UR10", "ch3_lwr_line": "LWR line", "ch3_lwr_circle": "LWR circle"}
#: Table 3.1's mean torque norms [Nm] as issue 27 quotes them (MTN, MTND, MBP, MBPD).
TABLE_3_1 = (63.5, 63.0, 63.2, 63.1)
#: The UR10 half circle shipped before redopt 0.8: off the base axis.
OFF_AXIS = ["path.centre=[0, 0.4, 0.4]",
            "q0.seed=[0.313039, 0.672674, -2.062125, -1.50582, -1.218095]"]  # fmt: skip
KINEMATIC = ["simulation.integrator=kinematic"]


def problem(task: str, overrides: tuple[str, ...] = ()):
    return load_simulation(THESIS / f"{task}.yaml", list(overrides))[1]


@functools.cache
def runs(task: str, overrides: tuple[str, ...] = ()) -> dict:
    """The four schemes' runs of ``task`` (computed once)."""
    simulated = problem(task, overrides)
    return {method: run_simulation(simulated, method) for method in METHODS}


def mean_norms(task: str, overrides: tuple[str, ...] = ()) -> list[float]:
    return [run.indices()["mean_torque_norm"] for run in runs(task, overrides).values()]


def table_3_1_part() -> None:
    shipped = mean_norms("ch3_ur10_halfcircle")
    off_axis = mean_norms("ch3_ur10_halfcircle", tuple(OFF_AXIS))
    print("| | MTN | MTND | MBP | MBPD |")
    print("|---|---|---|---|---|")
    print("| thesis (Table 3.1) | " + " | ".join(f"{v:.1f}" for v in TABLE_3_1) + " |")
    cells = [
        f"{v:.2f} ({100 * (v / t - 1):+.1f} %)" for v, t in zip(shipped, TABLE_3_1, strict=True)
    ]
    print("| ours, on the axis (shipped) | " + " | ".join(cells) + " |")
    print("| ours, off the axis (before 0.8) | " + " | ".join(f"{v:.2f}" for v in off_axis) + " |")
    path = problem("ch3_ur10_halfcircle", tuple(OFF_AXIS)).path
    reach = [np.linalg.norm(path.position(s)[:2]) for s in np.linspace(0, 1, 201)]
    print(f"\nOff the axis, the circle's points lie {min(reach):.2f} to {max(reach):.2f} m "
          "from the base axis.")  # fmt: skip


def gravity_part() -> None:
    simulated = problem("ch3_ur10_halfcircle")
    run = runs("ch3_ur10_halfcircle")["mbpd"]
    along = [np.linalg.norm(simulated.robot.gravity_torque(q)) for q in run.q]
    at_start = np.linalg.norm(simulated.robot.gravity_torque(simulated.q0))
    norms = dict(zip(METHODS, mean_norms("ch3_ur10_halfcircle"), strict=True))
    highest = max(norms, key=norms.get)
    print(f"- gravity torque norm at the start {at_start:.1f} Nm, along MBPD's run "
          f"{min(along):.2f}-{max(along):.2f} Nm;")  # fmt: skip
    print(f"- the four mean torque norms within {max(norms.values()) - min(norms.values()):.2f} "
          f"Nm, {highest.upper()} highest.")  # fmt: skip


def final(task: str, method: str) -> float:
    return runs(task)[method].indices()["final_velocity_norm"]


def schemes_part() -> None:
    line = mean_norms("ch3_lwr_line") + mean_norms("ch3_lwr_circle")
    mtn = runs("ch3_ur10_halfcircle")["mtn"]
    print(f"- LWR: mean torque norms {min(line):.2f} to {max(line):.2f} Nm over both paths;")
    print(f"- LWR circle: final qd norm {final('ch3_lwr_circle', 'mtnd'):.3f} (MTND), "
          f"{final('ch3_lwr_circle', 'mbpd'):.3f} (MBPD), {final('ch3_lwr_circle', 'mtn'):.3f} "
          "(MTN) rad/s;")  # fmt: skip
    print(f"- UR10: final qd norm {final('ch3_ur10_halfcircle', 'mbp'):.3f} (MBP), "
          f"{final('ch3_ur10_halfcircle', 'mbpd'):.3f} (MBPD), "
          f"{final('ch3_ur10_halfcircle', 'mtn'):.2f} (MTN) rad/s; MTN's oscillation index "
          f"{oscillation_index(mtn.t, mtn.velocity_norm):.3f}.")  # fmt: skip


def starts_part() -> None:
    print("| task | spectral radius | residual [Nm] | distance from the seed [rad] |")
    print("|---|---|---|---|")
    for task, label in TASKS.items():
        start = problem(task).start
        residual = "< 1e-12" if start.residual < 1e-12 else f"{start.residual:.1e}"
        print(f"| {label} | {start.spectral_radius:.7f} | {residual} | "
              f"{start.distance_rad:.1e} |")  # fmt: skip


def kinematic_part() -> None:
    for task, label in TASKS.items():
        try:
            problem(task, tuple(KINEMATIC))
            refused = "not refused"
        except InputError as exc:
            refused = "refused: smallest spectral radius " + str(exc).split("radius ")[1].split()[0]
        q0 = "[" + ", ".join(f"{q:.12g}" for q in problem(task).q0) + "]"
        same_start = (*KINEMATIC, f"q0={q0}", "start=q0")
        cells = []
        for method, run in runs(task, same_start).items():
            stop = run.stopped_at_s
            cells.append(
                f"{method.upper()} {run.status}" + ("" if stop is None else f" at {stop:.2f} s")
            )
        print(f"- {label}: {refused}; from the same start {', '.join(cells)}.")


PARTS = {"table-3-1": table_3_1_part, "gravity": gravity_part, "schemes": schemes_part,
         "starts": starts_part, "kinematic": kinematic_part}  # fmt: skip

if __name__ == "__main__":
    print_parts(PARTS, __doc__.splitlines()[0])
