"""The example arms of tasks/examples at their defaults: the tables of docs/examples.md.

Run: python docs/scripts/examples_table.py [--part paths|goals ...]. Plans
every path task with PGV, WPV and ACC (part ``paths``: arm | task | method
| t_f | smallest joint-range margin | status, with the notes redopt
printed: fallbacks, finer grids), and every point-to-point goal by
collocation (part ``goals``, with the verification's figures). The timed
paths are docs/scripts/simulation_defaults.py's.
"""

from __future__ import annotations

from pathlib import Path

from parts import print_parts

from redopt.api import load_task
from redopt.planner import plan

EXAMPLES = Path(__file__).resolve().parents[2] / "tasks" / "examples"
ARMS = {"xarm7": "xArm 7", "jaco2": "Jaco 2", "z1": "Z1", "panda": "Panda"}


def _arm(name: str) -> str:
    return ARMS.get(name.split("_")[0], name.split("_")[0])


def _number(value, digits: int = 4) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _tiny(value) -> str:
    """An orientation error, with round-off (below 1e-10 rad) shown as such."""
    if value is None:
        return "-"
    return "< 1e-10" if value < 1e-10 else f"{value:.1e}"


def _notes(notes: list[str]) -> list[str]:
    """The planner's notes, without those on the compile cache (they depend on the machine)."""
    return [note.split(" (")[0] for note in notes if "compiled to C" not in note]


def paths() -> None:
    print("| arm | task | n, m | method | t_f [s] | smallest joint-range margin [rad] | "
          "max orientation error [rad] | status | notes |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|")
    tasks = sorted(p for p in EXAMPLES.glob("*.yaml") if not p.stem.endswith(("_track", "_goal")))
    for task in tasks:
        for method in ("pgv", "wpv", "acc"):
            problem = load_task(task, [], method)
            result = plan(problem)
            check = result.check
            orientation = None if check is None else check.max_orientation_error_rad
            print(
                f"| {_arm(task.stem)} | {task.stem} | {problem.robot.n}, {problem.robot.m} | "
                f"{method} | {_number(result.duration_s)} | "
                f"{_number(None if check is None else check.min_range_margin_rad, 3)} | "
                f"{_tiny(orientation)} | {result.status} | "
                f"{'; '.join(_notes(result.notes)) or '-'} |"
            )


def goals() -> None:
    print("| arm | task | t_f [s] | status | intervals | verification |")
    print("|---|---|---|---|---|---|")
    for task in sorted(EXAMPLES.glob("*_goal.yaml")):
        result = plan(load_task(task))
        colloc = result.collocation or {}
        figures = colloc.get("verification", {})
        summary = (
            f"simulated qd {figures.get('max_velocity_ratio', float('nan')):.4f}, "
            f"interpolated qd {figures.get('interpolation_velocity_ratio', float('nan')):.4f}"
        )
        print(
            f"| {_arm(task.stem)} | {task.stem} | {_number(result.duration_s)} | "
            f"{result.status} | {colloc.get('intervals', '-')} | {summary} |"
        )


PARTS = {"paths": paths, "goals": goals}

if __name__ == "__main__":
    print_parts(PARTS, __doc__.splitlines()[0])
