"""Chapter 3's controllers at their defaults on URDF arms: the tables of docs/examples.md.

Run: python docs/scripts/simulation_defaults.py [--momentum]. Simulates, with
every controller setting at its default (``simulation: {}``), the shipped
timed paths of tasks/examples and the same 0.25 m line at 0.2 m/s (a_max
0.5 m/s^2, panda_track's) on five more arms, two of them not shipped (a UR5
and the left arm of the Talos humanoid's tree URDF, from example-robot-data),
at Ts = 1 ms and 2 ms. Prints arm | task | controller | status | mean and peak ||tau|| | max
qd ratio | max tau ratio | out of range | largest position and orientation
errors. With --momentum, the damped
schemes also run with ``target: momentum`` (eq. 3.23 as written).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

from redopt.api import load_task, simulate

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "tasks" / "examples"

#: Robot files of arms the project does not ship (example-robot-data URDFs).
UNSHIPPED = ROOT / "tests" / "data"

#: The 0.25 m line of issue 27 on each arm: robot, q0, direction.
LINES = {
    "jaco2": ("jaco2", [4.80, 2.92, 1.00, 4.19, 1.44], [1, 0.5, 0.2]),
    "xarm7": ("xarm7", [0, -0.3, 0, 0.6, 0, 0.9], [0, 1, -0.3]),
    "z1": ("z1", [0, 1.5, -1.0, -0.5, 0], [0.3, 1, 0.2]),
    "ur5": (str(UNSHIPPED / "ur5.yaml"), [0, -1.2, 1.5, -1.9, -1.57], [0, 1, 0.3]),
    "talos_arm": (
        str(UNSHIPPED / "talos_left_arm.yaml"),
        [-0.3, 0.4, 0, -1.6, 0.3, 0, 0],
        [0, 1, 0.2],
    ),
}


def _line_task(folder: Path, arm: str) -> Path:
    robot, q0, direction = LINES[arm]
    path = folder / f"{arm}_line_fast.yaml"
    path.write_text(
        f"name: {arm}_line_fast\nrobot: {robot}\nq0: {q0}\n"
        f"path: {{type: line, start: auto, direction: {direction}, length: 0.25}}\n"
        "timing: {v_max: 0.2, a_max: 0.5}\nsimulation: {}\n"
    )
    return path


def _rows(task: Path, label: str, overrides: list[str], methods) -> None:
    problem = load_task(task, overrides)
    for method in methods:
        result = simulate(problem, method)
        norms = np.linalg.norm(result.tau, axis=1)
        check = result.check
        figures = result.indices()
        orientation = figures.get("max_orientation_error_rad")
        print(
            f"| {problem.robot.name} (n = {problem.robot.n}, m = {problem.robot.m}) | {label} | "
            f"{method} | {result.status} | {norms.mean():.2f} / {norms.max():.2f} | "
            f"{check.max_velocity_ratio:.3f} | {check.max_torque_ratio:.3f} | "
            f"{check.max_position_violation_rad:.3g} | {figures['max_cartesian_error_m']:.1e} | "
            f"{'-' if orientation is None else f'{orientation:.1e}'} |"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--momentum", action="store_true", help="also target: momentum")
    args = parser.parse_args()
    print("| arm | task | controller | status | mean / peak torque norm [Nm] | max qd ratio | "
          "max tau ratio | out of range [rad] | max position error [m] | "
          "max orientation error [rad] |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|")
    every = ("mtn", "mtnd", "mbp", "mbpd")
    for task in sorted(EXAMPLES.glob("*_track.yaml")):
        _rows(task, task.stem, [], every)
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        for arm in LINES:
            task = _line_task(folder, arm)
            for ts in (0.001, 0.002):
                label = f"0.25 m line, Ts = {ts * 1000:g} ms"
                _rows(task, label, [f"simulation.ts={ts}"], every if ts == 0.001 else every[1::2])
                if args.momentum:
                    momentum = [f"simulation.{m}.target=momentum" for m in ("mtnd", "mbpd")]
                    _rows(
                        task,
                        label + ", target: momentum",
                        [f"simulation.ts={ts}", *momentum],
                        ("mtnd", "mbpd"),
                    )


if __name__ == "__main__":
    main()
