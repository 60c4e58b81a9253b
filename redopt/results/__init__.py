"""Typed results: joint paths and their timing, plans, simulation runs, their checks.

One module per concept (``status``, ``motion``, ``planned``, ``plan``, ``simulation``);
every name is also here, where the rest of redopt imports it from (loaded on first use).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from redopt.lazy import lazy_names

if TYPE_CHECKING:
    from redopt.results.motion import (
        CubicTimeParameterization,
        JointPath,
        TimeParameterization,
        Trajectory,
    )
    from redopt.results.plan import PlanCheck, PlanResult
    from redopt.results.planned import NodeMotion, PathMotion, PlannedMotion, joint_states
    from redopt.results.simulation import SimCheck, SimResult, SimStatus
    from redopt.results.status import IPOPT_OUTCOMES, PlanStatus, plain_fields

#: Each public name and the module that defines it.
_HOMES = {
    "CubicTimeParameterization": "motion",
    "JointPath": "motion",
    "TimeParameterization": "motion",
    "Trajectory": "motion",
    "PlanCheck": "plan",
    "PlanResult": "plan",
    "NodeMotion": "planned",
    "PathMotion": "planned",
    "PlannedMotion": "planned",
    "joint_states": "planned",
    "SimCheck": "simulation",
    "SimResult": "simulation",
    "SimStatus": "simulation",
    "IPOPT_OUTCOMES": "status",
    "PlanStatus": "status",
    "plain_fields": "status",
}

__all__ = [
    "IPOPT_OUTCOMES",
    "CubicTimeParameterization",
    "JointPath",
    "NodeMotion",
    "PathMotion",
    "PlanCheck",
    "PlanResult",
    "PlanStatus",
    "PlannedMotion",
    "SimCheck",
    "SimResult",
    "SimStatus",
    "TimeParameterization",
    "Trajectory",
    "joint_states",
    "plain_fields",
]

__getattr__ = lazy_names(__name__, _HOMES)
