"""How a collocation NLP is transcribed and solved: the settings a task's ``collocation:`` gives.

Apart from the solvers (and CasADi), so that validating a task builds them cheaply.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class CollocationSettings:
    """How the NLP is transcribed and solved.

    Attributes:
        transcription: A key of ``TRANSCRIPTIONS`` (trapezoid, hermite_simpson).
        intervals: Number of intervals N of the first solve.
        refine: Further N, each solve warm-started from the previous solution.
        starts: Number of initial guesses.
        seed: Seed of the random perturbations of the guesses.
        max_cpu_s: CPU-time limit of one IPOPT solve [s]: a busy machine slows a
            start down but does not make it fail.
        max_wall_s: Wall-clock limit of one IPOPT solve [s] (None: none).
        ipopt: Options passed to IPOPT (e.g. {"tol": 1e-8}).
        auto_refine: When no start passes its verification, how many times the
            fastest is solved again on twice the intervals.
        hessian: ``exact`` (IPOPT's Newton steps on the exact Hessian of the
            Lagrangian), ``limited-memory`` (L-BFGS, 20 pairs), or ``auto``:
            exact up to 4 joints, limited-memory from 5, where the exact
            Hessian's graph grows past millions of instructions (xArm: 9.4
            million, 15-19 s to build, against 5 s for the whole L-BFGS NLP).
        jobs: Worker processes solving starts at once (None: one per core, at
            most one per start).
        max_intervals: Along a path: the finest mesh the dense check may
            send the solution to (a path error, a large excess between knots).
        budget_cpu_s: Along a path: the CPU time [s] of all the path
            optimum's solves together; none starts once it is spent.
        barriers: Along a path: IPOPT's initial barrier parameters mu_init that
            each distinct warm start is solved with on the first mesh.
        interval_bounds: Also bound torque and velocity at each interval's
            middle, along the transcription's own interpolation (trapezoid);
            without it the motion between nodes can exceed the torque bounds
            by several percent next to control switches.
    """

    transcription: str = "hermite_simpson"
    intervals: int = 50
    refine: tuple[int, ...] = ()
    starts: int = 3
    seed: int = 0
    max_cpu_s: float = 60.0
    max_wall_s: float | None = None
    ipopt: dict[str, Any] = field(default_factory=dict)
    interval_bounds: bool = True
    auto_refine: int = 2
    hessian: str = "auto"
    jobs: int | None = None
    max_intervals: int = 400
    budget_cpu_s: float = 60.0
    barriers: tuple[float, ...] = (1e-3,)

    def time_limits(self, along_path: bool = False) -> dict[str, float]:
        """IPOPT's time limits of one solve: CPU time, and wall time if one is set.

        Along a path no solve may take more than the whole budget either.
        """
        cpu = min(self.max_cpu_s, self.budget_cpu_s) if along_path else self.max_cpu_s
        limits = {"max_cpu_time": float(cpu)}
        if self.max_wall_s is not None:
            limits["max_wall_time"] = float(self.max_wall_s)
        return limits

    def time_limit_text(self) -> str:
        """The limits in words, with the fields that set them."""
        text = f"collocation.max_cpu_s = {self.max_cpu_s:g} s of CPU time"
        if self.max_wall_s is not None:
            text += f", collocation.max_wall_s = {self.max_wall_s:g} s"
        return text
