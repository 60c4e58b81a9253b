"""What a failed run should try next: the one or two settings most likely to fix it.

The schemes of Chapter 3 fail in a few known ways. Without damping (MTN,
MBP) the self-motion is free and gravity or the task drive it until a joint
leaves its limits; the damped schemes (MTND, MBPD) hold it at a speed
proportional to the drive over D, and D is bounded by the step (D Ts <= 1
under the semi-implicit update), so what remains is a smaller step or a
slower path. The advice names the fields and the values to try.
"""

from __future__ import annotations

import numpy as np

from redopt.control import ControlParams
from redopt.model import Robot
from redopt.results import SimResult, SimStatus
from redopt.timing.law import TrapezoidalSpeed

#: Controllers with a null-space damping, and the fields of their dampings.
DAMPED = {"mtnd": ("D",), "mbpd": ("D", "D_next")}


def divergence_detail(robot: Robot, result: SimResult, velocity_limits: np.ndarray) -> str:
    """Which joint was fastest, relative to its limit, at the last sample of a diverged run."""
    if result.status != SimStatus.DIVERGED or len(result.t) == 0:
        return ""
    ratios = np.abs(result.qd[-1]) / velocity_limits
    joint = int(np.argmax(ratios))
    return (
        f" ({robot.joint_label(joint)} was at {abs(result.qd[-1, joint]):.4g} rad/s, "
        f"{ratios[joint]:.3g} times its limit {velocity_limits[joint]:.4g} rad/s)"
    )


def next_steps(
    method: str, params: ControlParams, ts: float, law: TrapezoidalSpeed, result: SimResult
) -> str:
    """One sentence of what to try for a run that did not end ``ok`` ("" if it did)."""
    if result.status == SimStatus.OK:
        return ""
    if result.status == SimStatus.SINGULAR:
        return (
            "try: a start (q0) or a path that keeps the arm away from this singular configuration"
        )
    check = result.check
    only_range = (
        check is not None
        and result.status == SimStatus.LIMIT_VIOLATION
        and check.max_velocity_ratio <= 1.0 + check.tolerance
        and check.max_torque_ratio <= 1.0 + check.tolerance
    )
    tries = []
    if method not in DAMPED:
        tries.append(
            "a controller with null-space damping, --method mbpd or mtnd (D = 1/Ts "
            f"= {1.0 / ts:g} 1/s by default)"
        )
    elif getattr(params, "damping_target", "") == "momentum":
        tries.append(f"simulation.{method}.target: null_space_momentum (damp the self-motion only)")
    elif float(np.min(params.damping)) < 0.5 / ts:
        tries.append(f"simulation.{method}.D: {1.0 / ts:g} (1/Ts, the strongest the step allows)")
    elif only_range:
        tries.append("another start posture (q0): the controllers do not enforce joint ranges")
    else:
        tries.append(
            f"a smaller step, simulation.ts: {ts / 2:g} (D, if left unset, follows as 1/Ts)"
        )
    if method in DAMPED and not only_range:
        tries.append(
            f"a path twice as slow, timing: {{v_max: {law.v_peak / 2:.4g}, a_max: "
            f"{law.a_max / 4:.4g}}} (t_f = {2 * law.duration:.4g} s)"
        )
    return "try: " + "; or ".join(tries)
