"""Typed results: joint paths and their timing, plans, simulation runs, their checks.

One module per concept (``status``, ``motion``, ``planned``, ``plan``, ``simulation``);
every name is also here, where the rest of redopt imports it from.
"""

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
