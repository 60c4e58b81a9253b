"""How big one run may be, checked when a task is validated, before any allocation.

A typo such as ``ds: 1e-9`` would otherwise take all the memory before any
message. The budget (docs/files.md, "Size limits") is generous for real
tasks: the thesis's use at most 1e4 path samples and 1e5 simulation steps.
"""

from __future__ import annotations

from pathlib import Path

from redopt.errors import InputError

#: Step-1 path samples, 1/ds (and TOPP grid points).
MAX_PATH_SAMPLES = 10**6
#: Dense samples of the independent check: density x TOPP grid intervals.
MAX_CHECK_SAMPLES = 10**7
#: Simulation steps, t_f / ts (times the integrator's substeps).
MAX_SIMULATION_STEPS = 10**6
#: Points of a tune grid, over all its stages (unless --max-points says more).
MAX_GRID_POINTS = 10**5


def within(path: Path, fields: str, count: float, limit: int, what: str) -> None:
    """An InputError naming ``fields`` if ``count`` (of ``what``) is above ``limit``."""
    if not count <= limit:  # also catches nan
        raise InputError(
            f"{path}: {fields} make {count:.3g} {what}; redopt's budget is at most "
            f"{limit:.0e} (docs/files.md, size limits). Choose coarser values."
        )
