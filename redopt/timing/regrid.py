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

#: A third-order motion's torque excess up to this ratio is its torque model's.
MODEL_EXCESS = 1.003

#: A tightened bound of the third-order program aims this far below the excess found.
TIGHTENING_MARGIN = 1.0005

#: TOPP-RA's tightened torque bound aims this far below the excess found.
TOPP_TIGHTENING_MARGIN = 1.00002

#: A TOPP-RA torque excess up to this ratio may be tightened away; a larger
#: one is the grid's (between its points), and only a finer grid removes it
#: without slowing the motion by as much.
TOPP_TIGHTENABLE = 1.001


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
    if _tighten_instead(result, topp, points):
        ratio = result.check.max_torque_ratio * TOPP_TIGHTENING_MARGIN
        return dataclasses.replace(topp, torque_tightening=topp.torque_tightening * ratio)
    if points > topp.max_gridpoints:
        return None
    return dataclasses.replace(topp, gridpoints=points, refine_tolerance=None)


def _tighten_instead(result: PlanResult, topp: ToppSettings, points: int) -> bool:
    """Whether step 2's last run should tighten its torque bound rather than double its grid.

    Between grid points an excess shrinks about fourfold per halving, and a
    finer grid also finds a shorter t_f (the 3R line under WPV: 0.6005 s on
    8001 points, 0.6002 s on 16001), so doubling comes first. On the last run
    allowed (``topp.regrid``, ``topp.max_gridpoints``) a torque excess of at
    most :data:`TOPP_TIGHTENABLE` is removed on the same grid instead, by a
    torque bound that much below the limits, when doubling would not remove
    it: a quarter of it would still fail the check, or the last doubling did
    not even halve it (TIAGo's arm on a circle under ACC: 1.7e-4 on 1000
    intervals, 1.5e-4 on 2000). Tightening as soon as a doubling stalls
    moved the 3R tables by up to 0.3 % (Table 2.1's WPV sweep at gamma = 2:
    0.9914 -> 0.9945 s; later doublings do remove those excesses), so it
    waits for the last run.
    """
    check = result.check
    if any(not v.startswith("torque") for v in check.violations):
        return False
    if check.max_torque_ratio > TOPP_TIGHTENABLE:
        return False
    if points > topp.max_gridpoints:
        return True
    if len(result.regrid) + 1 < topp.regrid:
        return False
    excess = check.max_torque_ratio - 1.0
    stalled = bool(result.regrid) and excess > 0.5 * (result.regrid[-1][2] - 1.0)
    return stalled or 0.25 * excess > check.tolerance


def _retimed(check, topp: ToppSettings) -> ToppSettings | None:
    """The third-order motion's settings again, when the check finds an excess.

    The program's smooth model of the torques (B-splines through RNEA's
    values at step 1's samples) departs from the RNEA torques of the motion
    by a few 1e-4: torques and torque rates that far above their limits are
    the model's, and the program's bounds are tightened by the ratio the
    check found (and :data:`TIGHTENING_MARGIN`). Larger torque or velocity
    excesses are between the program's points: twice the time intervals.
    """
    model_sized = check.max_torque_ratio <= MODEL_EXCESS or not check.torque_checked
    if model_sized and not any(v.startswith("velocity") for v in check.violations):
        rate = check.max_torque_rate_ratio or 0.0
        torque = check.max_torque_ratio if check.torque_checked else 0.0
        return dataclasses.replace(
            topp,
            rate_tightening=topp.rate_tightening * max(1.0, rate * TIGHTENING_MARGIN),
            torque_tightening=topp.torque_tightening * max(1.0, torque * TIGHTENING_MARGIN),
        )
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


def regrid_note(regrid: tuple[tuple[int, float, float], ...], topp: ToppSettings) -> str:
    """The plan's note on step 2's runs: ``regrid`` holds each run's :func:`grid_outcome`."""
    first, last = regrid[0], regrid[-1]
    if topp.torque_rate is not None:
        note = (
            f"the first third-order motion reached {first[2]:.4f} of its limits in the "
            f"check; step 2 ran {len(regrid) - 1} more time(s), on {last[0] - 1} "
            f"intervals with the program's torque-rate and torque bounds at "
            f"1/{topp.rate_tightening:.4f} and 1/{topp.torque_tightening:.4f} of the task's"
        )
    else:
        note = (
            f"torques or velocities between the {first[0]} TOPP grid points reached "
            f"{first[2]:.4f} of their limits; step 2 ran again on {last[0]} points"
        )
        if topp.torque_tightening > 1.0:
            note += (
                f", its torque bound at 1/{topp.torque_tightening:.5f} of the limits "
                "(its last run: a small excess removed on the same grid)"
            )
    return f"{note} (worst {last[2]:.4f}; topp.regrid, summary.json topp_regrid)"
