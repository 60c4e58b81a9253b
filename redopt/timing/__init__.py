"""Step 2: time-optimal parameterization of joint paths (TOPP-RA)."""

from redopt.timing.topp import (
    InfeasibleParameterization,
    ToppSettings,
    dynamics_coefficients,
    parameterize,
    torque_mvc,
    velocity_mvc,
)

__all__ = [
    "InfeasibleParameterization",
    "ToppSettings",
    "dynamics_coefficients",
    "parameterize",
    "torque_mvc",
    "velocity_mvc",
]
