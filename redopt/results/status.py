"""Outcomes of plans and runs, and JSON-ready fields."""

from __future__ import annotations

from dataclasses import asdict
from enum import StrEnum
from typing import Any

import numpy as np


def plain_fields(instance: Any) -> dict[str, Any]:
    """A dataclass's fields as JSON-ready values (arrays as lists)."""
    return {
        key: value.tolist() if isinstance(value, np.ndarray) else value
        for key, value in asdict(instance).items()
    }


class PlanStatus(StrEnum):
    """Outcome of a plan."""

    OK = "ok"
    SINGULAR = "singular"  # the task Jacobian lost rank along the path (step 1)
    PATH_LOST = "path_lost"  # the arm cannot follow the path, e.g. out of reach (step 1)
    DIVERGED = "diverged"  # the joint path of step 1 stopped being finite
    START_NOT_FOUND = "start_not_found"  # the initial-configuration search failed
    INFEASIBLE = "infeasible"  # no parameterization meets the limits (step 2)
    LIMIT_VIOLATION = "limit_violation"  # the plan fails its independent check
    TIME_LIMIT = "time_limit"  # a solver reached its CPU- or wall-time limit (collocation)
    ITERATION_LIMIT = "iteration_limit"  # a solver reached its iteration limit (collocation)
    SOLVER_FAILED = "solver_failed"  # the solver stopped on a numerical error (collocation)


#: IPOPT's return statuses by what they mean for a plan (others: solver_failed).
IPOPT_OUTCOMES = {
    "Maximum_WallTime_Exceeded": PlanStatus.TIME_LIMIT,
    "Maximum_CpuTime_Exceeded": PlanStatus.TIME_LIMIT,
    "Maximum_Iterations_Exceeded": PlanStatus.ITERATION_LIMIT,
    "Diverging_Iterates": PlanStatus.DIVERGED,
    "Infeasible_Problem_Detected": PlanStatus.INFEASIBLE,
    "Restoration_Failed": PlanStatus.INFEASIBLE,
    "goal out of reach": PlanStatus.INFEASIBLE,
}
