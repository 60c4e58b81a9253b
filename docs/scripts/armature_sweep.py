"""Chapter 3 on the UR10 and the LWR with assumed rotor inertias (armature).

Run: python docs/scripts/armature_sweep.py. The shipped robot files have no
rotor inertias (none are public). This script writes variants with the same
armature on every joint, a in {0.1, 0.3, 1, 3} kg m^2, into a temporary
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
ARMATURES = (0.1, 0.3, 1.0, 3.0)


def main() -> None:
    print(f"{'task':<20} {'a [kg m^2]':>10} {'method':<5} {'status':<22} {'mean tau':>9} "
          f"{'max qd':>8} {'final qd':>9} {'qd/qd_max':>9}")  # fmt: skip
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
                    for method in METHODS:
                        run = run_simulation(problem, method)
                        f = run.indices()
                        status = str(run.status)
                        if run.stopped_at_s is not None:
                            status += f" at {run.stopped_at_s:.2f} s"
                        if run.status == "limit_violation":  # which limits: range, qd, tau
                            broken = run.check.violations
                            status += (
                                " ("
                                + ",".join(
                                    kind
                                    for kind, word in (
                                        ("q", "range"),
                                        ("qd", "velocity"),
                                        ("tau", "torque"),
                                    )
                                    if any(word in text for text in broken)
                                )
                                + ")"
                            )
                        print(
                            f"{task:<20} {armature:>10g} {method:<5} {status:<22} "
                            f"{f['mean_torque_norm']:>9.1f} {f['max_velocity_norm']:>8.2f} "
                            f"{f['final_velocity_norm']:>9.3f} "
                            f"{run.check.max_velocity_ratio:>9.2f}"
                        )


if __name__ == "__main__":
    main()
