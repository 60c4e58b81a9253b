"""Chapter 3 on the UR10 and the LWR with assumed rotor inertias (armature).

Run: python docs/scripts/armature_sweep.py. The shipped robot files have no
rotor inertias (none are public). This script writes variants with the same
armature on every joint, a in {0.3, 3} kg m^2, into a temporary
folder, runs the shipped Chapter 3 UR10 and LWR tasks on them with the four
schemes, and prints status, mean torque norm and joint velocity figures.
It is a sensitivity study, not a model: the values are assumed.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import yaml

from redopt.config import load_simulation
from redopt.simulation import METHODS, run_simulation

ROOT = Path(__file__).resolve().parents[2]
CASES = (("lwr4", ("ch3_lwr_line", "ch3_lwr_circle")), ("ur10", ("ch3_ur10_halfcircle",)))
ARMATURES = (0.3, 3.0)


LABELS = {"ch3_lwr_line": "LWR line", "ch3_lwr_circle": "LWR circle",
          "ch3_ur10_halfcircle": "UR10 half circle"}  # fmt: skip
BROKEN = (("q", "range"), ("qd", "velocity"), ("tau", "torque"))


def cell(run) -> str:
    """'ok, max ||qd||', or which limits the run broke ('limits (q)'), or where it stopped."""
    status = str(run.status)
    if run.stopped_at_s is not None:
        status += f" at {run.stopped_at_s:.2f} s"
    if run.status == "limit_violation":
        kinds = [kind for kind, word in BROKEN if any(word in v for v in run.check.violations)]
        status = f"limits ({','.join(kinds)})"
    return f"{status}, {run.indices()['max_velocity_norm']:.2f}"


def main() -> None:
    rows, means = {}, {}
    with tempfile.TemporaryDirectory() as folder:
        for robot, tasks in CASES:
            for armature in ARMATURES:
                data = yaml.safe_load((ROOT / "robots" / f"{robot}.yaml").read_text())
                data["armature"] = armature
                robot_file = Path(folder) / f"{robot}_{armature}.yaml"
                robot_file.write_text(yaml.safe_dump(data))
                for task in tasks:
                    text = yaml.safe_load((ROOT / "tasks" / "thesis" / f"{task}.yaml").read_text())
                    text["robot"] = str(robot_file)
                    task_file = Path(folder) / f"{task}_{armature}.yaml"
                    task_file.write_text(yaml.safe_dump(text))
                    _, problem = load_simulation(task_file)
                    runs = [run_simulation(problem, method) for method in METHODS]
                    rows[(task, armature)] = [cell(run) for run in runs]
                    means.setdefault(task, []).extend(
                        run.indices()["mean_torque_norm"] for run in runs
                    )
    print("| task | a [kg m^2] | " + " | ".join(m.upper() for m in METHODS) + " |")
    print("|---" * (len(METHODS) + 2) + "|")
    for (task, armature), cells in sorted(rows.items(), key=lambda r: list(LABELS).index(r[0][0])):
        label = LABELS[task] if armature == ARMATURES[0] else ""
        print(f"| {label} | {armature:g} | {' | '.join(cells)} |")
    print()
    ranges = [f"{LABELS[task]} {min(v):.1f}-{max(v):.1f} Nm" for task, v in means.items()]
    print("Mean torque norms: " + "; ".join(ranges) + ".")


if __name__ == "__main__":
    main()
