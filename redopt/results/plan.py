"""A plan and its independent check."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from redopt.results.motion import JointPath, TimeParameterization, Trajectory
from redopt.results.planned import PlannedMotion
from redopt.results.status import PlanStatus
from redopt.tolerances import LIMIT_TOLERANCE, PATH_TOLERANCE_M


@dataclass
class PlanCheck:
    """Independent check of a plan on a dense resampling (see :mod:`redopt.verify`).

    Ratios are to the applied (scaled) limits; a ratio above 1 + tolerance fails.
    Joint ranges are checked as given (``max_position_excess_rad`` is how far the
    worst joint goes past its range, beyond ``tolerance`` of the range's width).
    A point-to-point plan has no path: its ``max_path_error_m`` is None.
    ``min_range_margin_rad`` is the smallest distance of any joint to an end of
    its range over the dense samples (negative outside the range).
    ``max_orientation_error_rad`` is the largest angle between the desired and
    the reached orientation (None without an orientation task). The joint
    acceleration and path-point ratios are None where those limits do not apply.
    ``s_range`` is the smallest and largest path parameter of the samples, and
    ``min_s_rate`` the smallest s-dot [1/s] among them: s stays in [0, 1]
    and never goes back (s-dot >= 0) in a plan that passes.
    """

    samples: int
    max_torque_ratio: float
    max_velocity_ratio: float
    max_path_error_m: float | None
    torque_checked: bool
    velocity_checked: bool
    tolerance: float = LIMIT_TOLERANCE
    path_tolerance_m: float = PATH_TOLERANCE_M
    max_position_excess_rad: float = 0.0
    position_checked: bool = False
    worst_position: str = ""
    min_range_margin_rad: float | None = None
    max_orientation_error_rad: float | None = None
    orientation_tolerance_rad: float = 1e-4
    acceleration_checked: bool = False
    max_acceleration_ratio: float | None = None
    max_path_speed_ratio: float | None = None
    max_path_acceleration_ratio: float | None = None
    max_torque_rate_ratio: float | None = None
    s_range: tuple[float, float] | None = None
    min_s_rate: float | None = None

    #: How far s may leave [0, 1] or go back, from rounding alone.
    S_ROUNDING: ClassVar[float] = 1e-9

    @property
    def violations(self) -> list[str]:
        """What the plan violates, in words; empty when it passes."""
        found = []
        if self.torque_checked and self.max_torque_ratio > 1.0 + self.tolerance:
            found.append(f"torque reaches {self.max_torque_ratio:.4f} of its limit")
        if self.velocity_checked and self.max_velocity_ratio > 1.0 + self.tolerance:
            found.append(f"velocity reaches {self.max_velocity_ratio:.4f} of its limit")
        for what, ratio in (
            ("joint acceleration", self.max_acceleration_ratio),
            ("path-point speed", self.max_path_speed_ratio),
            ("path-point acceleration", self.max_path_acceleration_ratio),
            ("torque rate", self.max_torque_rate_ratio),
        ):
            if ratio is not None and ratio > 1.0 + self.tolerance:
                found.append(f"{what} reaches {ratio:.4f} of its limit")
        if self.s_range is not None and (
            self.s_range[0] < -self.S_ROUNDING or self.s_range[1] > 1.0 + self.S_ROUNDING
        ):
            found.append(
                f"the path parameter s leaves [0, 1] (from {self.s_range[0]:.3g} to "
                f"{self.s_range[1]:.9g}): the end effector passes an end of the path"
            )
        if self.min_s_rate is not None and self.min_s_rate < -self.S_ROUNDING:
            found.append(
                f"s-dot reaches {self.min_s_rate:.3g} 1/s: the end effector moves backwards "
                "along the path"
            )
        if self.position_checked and self.max_position_excess_rad > 0.0:
            found.append(
                f"{self.worst_position} leaves its position range by "
                f"{self.max_position_excess_rad:.4g} rad (step 2 cannot change the joint path: "
                "change q0, the scheme's parameters, or set limits.position: false)"
            )
        if self.max_path_error_m is not None and self.max_path_error_m > self.path_tolerance_m:
            found.append(
                f"path error {self.max_path_error_m:.3g} m exceeds {self.path_tolerance_m:g} m"
            )
        if (
            self.max_orientation_error_rad is not None
            and self.max_orientation_error_rad > self.orientation_tolerance_rad
        ):
            found.append(
                f"orientation error {self.max_orientation_error_rad:.3g} rad exceeds "
                f"{self.orientation_tolerance_rad:g} rad"
            )
        return found

    @property
    def passed(self) -> bool:
        """Whether the plan meets every limit and the path tolerance."""
        return not self.violations


@dataclass
class PlanResult:
    """Everything a plan produced; fields after step 1 are None if it stopped early.

    Attributes:
        status: Outcome.
        message: One-paragraph explanation when the status is not OK.
        method: Redundancy scheme name.
        params: Scheme parameters as used.
        step1_wall_s, step2_wall_s: Wall time of the two steps [s].
        q0: Start configuration used [rad] (found by the search, or given).
        initial_search: Result of the initial-configuration search, if any.
        regrid: (grid points, t_f [s], worst torque or velocity ratio) of each
            step-2 grid, when the check sent step 2 to finer grids (``topp.regrid``).
        notes: What the planner chose on its own (a fallback damping, a finer grid).
        solution: The collocation solution on its nodes (a collocation plan), which
            `redopt export` samples.
        motion: The motion as a function of time (:class:`~redopt.results.PlannedMotion`):
            ``motion(t)``, ``.velocity(t)``, ``.acceleration(t)``, ``.torque(t)``;
            None if no motion was found.
        optimum_s: The path optimum's t_f on the same task [s], when known
            (``check.optimum_s``, ``redopt compare``): the summary gives the gap.
        two_step_s, two_step_method: The best two-step plan's t_f [s] and scheme,
            when the plan (``method: auto``) ran them all.
    """

    status: PlanStatus
    method: str
    params: dict[str, Any]
    message: str = ""
    joint_path: JointPath | None = None
    timing: TimeParameterization | None = None
    trajectory: Trajectory | None = None
    check: PlanCheck | None = None
    step1_wall_s: float = 0.0
    step2_wall_s: float = 0.0
    check_wall_s: float = 0.0
    q0: np.ndarray | None = None
    initial_search: Any = None
    collocation: dict[str, Any] | None = None
    solution: Any = None
    motion: PlannedMotion | None = None
    regrid: tuple[tuple[int, float, float], ...] = ()
    notes: list[str] = field(default_factory=list)
    optimum_s: float | None = None
    two_step_s: float | None = None
    two_step_method: str | None = None

    @property
    def duration_s(self) -> float | None:
        """Motion time t_f [s], or None if no motion was found."""
        if self.timing is not None:
            return self.timing.duration
        return None if self.trajectory is None else float(self.trajectory.t[-1])
