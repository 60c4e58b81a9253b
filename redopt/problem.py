"""A path planning problem as plain values: what the planner takes.

Apart from the planner, so that building one from a task file (validation)
imports none of the planner's numerical code.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from redopt.redundancy.params import JointRanges
from redopt.timing import ToppSettings
from redopt.tolerances import CHECK_DENSITY, LIMIT_TOLERANCE, PATH_TOLERANCE_M

if TYPE_CHECKING:
    import numpy as np

    from redopt.collocation.problem import CollocationSettings
    from redopt.model import Robot
    from redopt.paths import CartesianPath
    from redopt.redundancy.params import InitialSearchSettings, SchemeParams


@dataclass
class PlanningProblem:
    """A validated planning task, as plain values.

    Attributes:
        name: Task name.
        robot: The robot (active joints only).
        path: Cartesian path x(s), s in [0, 1].
        q0: Start configuration [rad], f(q0) = x(0).
        method: Redundancy scheme, a key of ``redopt.redundancy.SCHEMES``.
        params: Parameters of that scheme.
        ds: Step of the path samples.
        topp: What step 2 enforces.
        min_singular_value: Rank threshold on J [m/rad].
        check_density: Dense samples per TOPP grid interval in the check.
        limit_tolerance: Relative excess over a limit that fails the check.
        path_tolerance_m: Path error that fails the check [m].
        orientation_tolerance_rad: Orientation error that fails the check [rad].
        joint_ranges: The joint-range term of step 1 (gain 0 for the thesis's schemes).
        initial_search: Search q0 from a seed with eq. (2.29) first (then ``q0``
            is the seed).
        source: The task source it was built from (None if built by hand).
        collocation: For ``method: collocation``, the path optimum's mesh and
            IPOPT's settings.
        schemes: For ``method: auto`` and ``collocation`` (whose ``params``
            are None), the two-step problems run first: the same task with
            PGV, WPV, ACC, of which auto keeps the best and which seed the
            path optimum.
        optimum_s: The path optimum's t_f [s] (``check.optimum_s``), for the gap.
        unsupported_by_optimum: (field, what it asks) of the task's settings the
            path optimum does not support (``method: auto`` then keeps the best
            two-step plan).
    """

    name: str
    robot: Robot
    path: CartesianPath | None
    q0: np.ndarray
    method: str
    params: SchemeParams
    ds: float = 0.001
    topp: ToppSettings = ToppSettings()
    min_singular_value: float = 1e-4
    check_density: int = CHECK_DENSITY
    limit_tolerance: float = LIMIT_TOLERANCE
    path_tolerance_m: float = PATH_TOLERANCE_M
    orientation_tolerance_rad: float = 1e-4
    joint_ranges: JointRanges = JointRanges()
    initial_search: InitialSearchSettings | None = None
    source: Any = None
    collocation: CollocationSettings | None = None
    schemes: tuple[PlanningProblem, ...] = ()
    optimum_s: float | None = None
    unsupported_by_optimum: tuple[tuple[str, str], ...] = ()
