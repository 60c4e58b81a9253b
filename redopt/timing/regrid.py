"""Step 2 again on a finer grid, when the plan's check finds excesses between grid points.

TOPP-RA enforces the limits at its grid points; between them the torques and
velocities of a fast-changing joint path can exceed them by more than the
check's tolerance. The planner (:mod:`redopt.planner`) then runs step 2
again with the settings these functions give.
"""

from __future__ import annotations

import dataclasses

from redopt.results import PlanResult
from redopt.timing.topp import ToppSettings

#: The most time intervals regridding gives a third-order motion (topp.rate_intervals' bound).
MAX_RATE_INTERVALS = 4000


def between_grid_points(check) -> bool:
    """Whether every violation is a limit excess step 2 enforces (a finer grid reduces it)."""
    violations = check.violations
    enforced = ("torque", "velocity", "joint acceleration", "path-point")  # and "torque rate"
    return bool(violations) and all(v.startswith(enforced) for v in violations)


def finer_grid(result: PlanResult, topp: ToppSettings) -> ToppSettings | None:
    """Step 2's settings on a grid of twice the intervals, if the check asks for it.

    TOPP-RA enforces the limits at its grid points; between them the torques
    and velocities of a fast-changing joint path can exceed them by more than
    the check's tolerance. Halving the intervals shrinks that excess (about
    fourfold), up to ``topp.regrid`` times and ``topp.max_gridpoints`` points.
    """
    if not between_grid_points(result.check) or len(result.regrid) >= topp.regrid:
        return None
    if topp.torque_rate is not None:
        return _retimed(result.check, topp)
    points = 2 * (len(result.timing.grid) - 1) + 1
    if points > topp.max_gridpoints:
        return None
    return dataclasses.replace(topp, gridpoints=points, refine_tolerance=None)


def _retimed(check, topp: ToppSettings) -> ToppSettings | None:
    """The third-order motion's settings again, when the check finds an excess.

    Torques or velocities above their limits are between the program's points:
    twice the time intervals. Torque rates above their bound alone come from
    the program's smooth model of the torques (B-splines through RNEA's values
    at step 1's samples), which the RNEA torques of the motion depart from:
    the program's bound is tightened by the ratio the check found (and 0.2 %).
    """
    if all(v.startswith("torque rate") for v in check.violations):
        tightening = topp.rate_tightening * check.max_torque_rate_ratio * 1.002
        return dataclasses.replace(topp, rate_tightening=tightening)
    if 2 * topp.rate_intervals > MAX_RATE_INTERVALS:
        return None
    return dataclasses.replace(topp, rate_intervals=2 * topp.rate_intervals)


def grid_outcome(result: PlanResult) -> tuple[int, float, float]:
    """(grid points, t_f [s], worst torque or velocity ratio) of the plan so far."""
    check = result.check
    worst = max(
        check.max_torque_ratio if check.torque_checked else 0.0,
        check.max_velocity_ratio if check.velocity_checked else 0.0,
        *(r for r in (check.max_acceleration_ratio, check.max_path_speed_ratio,
                      check.max_path_acceleration_ratio, check.max_torque_rate_ratio)
          if r is not None),
    )  # fmt: skip
    return (len(result.timing.grid), float(result.timing.duration), float(worst))
