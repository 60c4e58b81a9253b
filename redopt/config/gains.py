"""Gains and a scheme's parameters from a task file, sized to the robot.

A gain is a number (times the identity) or one value per entry; a scheme's
parameters come from its own section (``planner.acc``), with ACC's unset
gains derived from the step ds (docs/files.md, "ACC's defaults"), and a
torque controller's from the control period Ts ("Simulation defaults").
"""

from __future__ import annotations

from typing import Any

import numpy as np

from redopt.catalog import SCHEMES
from redopt.config.source import TaskSource
from redopt.config.task import TaskFile
from redopt.errors import InputError


def diagonal(source: TaskSource, field: str, value: Any, size: int, minimum=None) -> np.ndarray:
    """A diagonal gain: a number for all entries, or one value per entry."""
    vector = np.full(size, float(value)) if np.isscalar(value) else np.array(value, float)
    if vector.shape != (size,):
        raise InputError(
            f"{source.path}: field '{field}' = {value!r}: expected a number or {size} numbers."
        )
    if minimum is not None and np.any(vector < minimum):
        raise InputError(
            f"{source.path}: field '{field}' = {value!r}: expected values >= {minimum:g}."
        )
    return vector


def acc_step_defaults(values: dict, ds: float) -> dict:
    """ACC's unset gains from the step ds [per unit s] (docs/files.md, "ACC's defaults").

    Step 1 integrates q' explicitly, q'_k+1 = q'_k + ds q''_k, so the damping
    alone scales the null-space speed by (1 - ds D) per sample: D = 1/ds
    removes it in one sample (deadbeat; ds D > 2 is unstable), the strongest
    damping the step allows and the one nearest the plain pseudoinverse. The
    task error is damped critically at 0.5/ds: kp = (0.5/ds)^2, kd = 1/ds.
    """
    derived = {
        "D": 1.0 / ds,
        "kp": (0.5 / ds) ** 2,
        "kd": 1.0 / ds,
        "fallback_D": [1.0 / ds],
    }
    return {
        name: derived[name] if values.get(name) is None and name in derived else value
        for name, value in values.items()
    }


#: The task error's closed-loop bandwidth times the control period, w Ts.
BANDWIDTH_PER_STEP = 0.1


def simulation_step_defaults(ts: float) -> dict[str, float]:
    """Chapter 3's unset gains from the control period Ts [s] (docs/files.md).

    The controllers invert their model, so the rates they impose do not
    depend on the arm's inertia: the task error obeys e'' + K_d e' + K_p e =
    0, eq. (3.12), and the target torque tau_D = -D M qd, eq. (3.23), damps
    the joint velocity at the rate D, eq. (3.24), since D multiplies M. Only
    the step bounds the rates. Under the semi-implicit update a velocity mode
    damped at the rate D is scaled by (1 - D Ts) per period: D = 1/Ts removes
    it in one period (deadbeat; D Ts > 2 is unstable), the strongest damping
    the step allows. The task error is damped critically at w = 0.1/Ts, K_p =
    w^2 [1/s^2], K_d = 2 w [1/s]: the discrete loop's poles are then real,
    0.863 and 0.927 per period, next to the continuous exp(-w Ts) = 0.905.

    Returns:
        ``kp``, ``kd``, ``D`` and ``D_next`` (MBPD's D_k+1), as numbers.
    """
    bandwidth = BANDWIDTH_PER_STEP / ts
    return {"kp": bandwidth**2, "kd": 2.0 * bandwidth, "D": 1.0 / ts, "D_next": 1.0 / ts}


def scheme_params(source: TaskSource, task: TaskFile, n: int, m: int):
    """The parameters of the planner's scheme, from its section, sized to the robot."""
    method = task.planner.method
    values = task.planner.scheme(method).model_dump()
    if method == "acc":
        values = acc_step_defaults(values, task.planner.ds)
    sizes = {"D": n, "kp": m, "kd": m}
    for name, size in sizes.items():
        if name in values:
            values[name] = diagonal(source, f"planner.{method}.{name}", values[name], size)
    if "D" in values:
        values["damping"] = values.pop("D")
    if "fallback_D" in values:
        values["fallback_damping"] = tuple(values.pop("fallback_D"))
    return SCHEMES.entries[method].load_params()(**values)
