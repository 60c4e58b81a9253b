"""A robot's joint limits, and which of them (and what share) a task applies."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np


@dataclass(frozen=True)
class JointLimits:
    """Symmetric limits of the active joints.

    Attributes:
        position_lower: Lower joint positions [rad], shape (n,).
        position_upper: Upper joint positions [rad], shape (n,).
        velocity: Velocity bounds qd_max [rad/s], shape (n,).
        torque: Torque bounds tau_max [Nm], shape (n,).
        acceleration: Acceleration bounds qdd_max [rad/s^2], shape (n,); inf where
            the robot file gives none.
    """

    position_lower: np.ndarray
    position_upper: np.ndarray
    velocity: np.ndarray
    torque: np.ndarray
    acceleration: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.acceleration is None:
            object.__setattr__(self, "acceleration", np.full(len(self.torque), np.inf))

    def of_joints(self, active: np.ndarray) -> JointLimits:
        """The limits of the joints ``active`` selects (a boolean mask or indices)."""
        return JointLimits(
            *(
                np.asarray(values, float)[active]
                for values in (
                    self.position_lower,
                    self.position_upper,
                    self.velocity,
                    self.torque,
                    self.acceleration,
                )
            )
        )


class WithLimits(Protocol):
    """Anything with joint limits (a :class:`~redopt.model.Robot`)."""

    limits: JointLimits


@dataclass(frozen=True)
class AppliedLimits:
    """Which joint limits apply to a motion, and what share of the nominal ones.

    Attributes:
        torque: Torque limits apply.
        velocity: Joint velocity limits apply.
        position: Joint position ranges apply.
        torque_scale: Fraction of the nominal torque limits applied.
        velocity_scale: Fraction of the nominal velocity limits applied.
        acceleration: Joint acceleration limits apply (the robot file's
            ``joints[].acceleration``).
        acceleration_scale: Fraction of the nominal acceleration limits applied.
        path_speed: Bound on the speed of the path point ||x-dot|| [m/s], or None.
        path_acceleration: Bound on the acceleration of the path point ||x-ddot||
            [m/s^2], or None.
        torque_rate: Bounds on |dtau_i/dt| [Nm/s], one for all joints or one per
            joint, or None (:mod:`redopt.timing.torque_rate`).
    """

    torque: bool = True
    velocity: bool = True
    position: bool = True
    torque_scale: float = 1.0
    velocity_scale: float = 1.0
    acceleration: bool = False
    acceleration_scale: float = 1.0
    path_speed: float | None = None
    path_acceleration: float | None = None
    torque_rate: tuple[float, ...] | None = None

    def torque_limits(self, robot: WithLimits) -> np.ndarray:
        """Applied torque bounds [Nm]."""
        return self.torque_scale * robot.limits.torque

    def velocity_limits(self, robot: WithLimits) -> np.ndarray:
        """Applied velocity bounds [rad/s]."""
        return self.velocity_scale * robot.limits.velocity

    def acceleration_limits(self, robot: WithLimits) -> np.ndarray:
        """Applied acceleration bounds [rad/s^2] (inf where the robot file gives none)."""
        return self.acceleration_scale * robot.limits.acceleration

    def torque_rate_limits(self, robot: WithLimits) -> np.ndarray | None:
        """Applied torque-rate bounds [Nm/s], one per active joint (None if none)."""
        if self.torque_rate is None:
            return None
        return np.broadcast_to(np.asarray(self.torque_rate, float), (robot.n,)).copy()

    @property
    def path_limited(self) -> bool:
        """Whether the path point's speed or acceleration is bounded."""
        return self.path_speed is not None or self.path_acceleration is not None
