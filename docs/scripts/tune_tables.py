"""The thesis's grid procedure (§2.4, Fig. 2.11) with ``redopt tune``: docs/reproduction.md.

Run: python docs/scripts/tune_tables.py [--part NAME ...]. Runs the tune
blocks of tasks/thesis/ch2_3r_line_tune_{acc,wpv}.yaml under both readings
of Q_gamma, each in a temporary folder, and prints as markdown (all parts by
default):

- ``acc``: each stage's grid size, best values and t_f, with the best
  re-planned on the task's 8001 TOPP points (the entrywise reading);
- ``wpv``: WPV's best gamma per reading, and the printed gamma's t_f.
"""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

from parts import print_parts

import redopt
from redopt.tuning import stages_from_task

THESIS = Path(__file__).resolve().parents[2] / "tasks" / "thesis"
READINGS = ("entrywise", "matrix")


@functools.cache
def tuned(name: str, reading: str):
    """The stages and tune result of ``name``'s block under ``reading`` (computed once)."""
    path = THESIS / f"{name}.yaml"
    stages, method, _ = stages_from_task(path)
    source = redopt.read_task(path, [f"planner.{method}.q_gamma={reading}"])
    with tempfile.TemporaryDirectory() as folder:
        return stages, redopt.tune(source, stages, Path(folder) / "t")


def values(row: dict) -> str:
    return ", ".join(f"{key.rsplit('.', 1)[1]} = {value:g}" for key, value in row["values"].items())


def replanned(name: str, reading: str, row: dict) -> float:
    """t_f [s] of a best row on the base task's 8001 TOPP points."""
    method = "acc" if "acc" in name else "wpv"
    overrides = [f"planner.{method}.q_gamma={reading}"]
    overrides += [f"{key}={value}" for key, value in row["values"].items()]
    return redopt.plan(redopt.load_task(THESIS / "ch2_3r_line.yaml", overrides, method)).duration_s


def acc_part() -> None:
    print("| reading | stage | evaluations | best | t_f [s] | on 8001 points [s] |")
    print("|---|---|---|---|---|---|")
    for reading in READINGS[:1]:  # the matrix reading's grid: table_2_1.py's grid part
        stages, result = tuned("ch2_3r_line_tune_acc", reading)
        for number, (stage, best) in enumerate(zip(stages, result.stage_best, strict=True), 1):
            count = 1
            for _, grid in stage:
                count *= len(grid)
            fine = replanned("ch2_3r_line_tune_acc", reading, best) if number == 2 else None
            cell = "-" if fine is None else f"{fine:.4f}"
            print(f"| {reading} | {number} | {count} | {values(best)} | {best['value']:.4f} | "
                  f"{cell} |")  # fmt: skip


def wpv_part() -> None:
    for reading in READINGS:
        _, result = tuned("ch2_3r_line_tune_wpv", reading)
        best = result.best
        at_printed = redopt.plan(
            redopt.load_task(
                THESIS / "ch2_3r_line_tune_wpv.yaml", [f"planner.wpv.q_gamma={reading}"], "wpv"
            )
        )
        fine = replanned("ch2_3r_line_tune_wpv", reading, best)
        print(f"- {reading}: best {values(best)}, {best['value']:.4f} s ({fine:.4f} s on 8001 "
              f"points); the printed gamma = 1.3 gives {at_printed.duration_s:.4f} s on this "
              "grid.")  # fmt: skip


PARTS = {"acc": acc_part, "wpv": wpv_part}

if __name__ == "__main__":
    print_parts(PARTS, __doc__.splitlines()[0])
