"""A torque-control run and its check against the robot's limits."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Any

import numpy as np


class SimStatus(StrEnum):
    """Outcome of a torque-control simulation."""

    OK = "ok"
    DIVERGED = "diverged"
    SINGULAR = "singular"
    LIMIT_VIOLATION = "limit_violation"


@dataclass(frozen=True)
class SimCheck:
    """A simulated motion against the robot file's joint limits (see redopt.simulation.check).

    Ratios are to the applied (scaled) limits; a ratio above 1 + tolerance
    fails, and so does a joint beyond its range by more than ``tolerance`` of
    the range's width.

    Attributes:
        max_position_violation_rad: How far the worst joint goes past its range [rad] (0 inside).
        max_velocity_ratio: max_k,i |qd_i| / qd_i,max.
        max_torque_ratio: max_k,i |tau_i| / tau_i,max.
        worst_position, worst_velocity, worst_torque: Which joint, and when.
        final_joint_velocity: qd at the last sample [rad/s].
        position_checked, velocity_checked, torque_checked: Which limits apply.
        tolerance: Relative excess that fails.
    """

    max_position_violation_rad: float
    max_velocity_ratio: float
    max_torque_ratio: float
    worst_position: str
    worst_velocity: str
    worst_torque: str
    final_joint_velocity: list[float]
    position_checked: bool = True
    velocity_checked: bool = True
    torque_checked: bool = True
    tolerance: float = 0.01
    position_allowance_rad: float = 0.0

    @property
    def violations(self) -> list[str]:
        """What the motion violates, in words; empty when it passes."""
        found = []
        if self.position_checked and self.max_position_violation_rad > self.position_allowance_rad:
            excess = self.max_position_violation_rad
            found.append(f"{self.worst_position} leaves its range by {excess:.4g} rad")
        if self.velocity_checked and self.max_velocity_ratio > 1.0 + self.tolerance:
            found.append(
                f"{self.worst_velocity} reaches {self.max_velocity_ratio:.4g} times its "
                "velocity limit"
            )
        if self.torque_checked and self.max_torque_ratio > 1.0 + self.tolerance:
            found.append(
                f"{self.worst_torque} reaches {self.max_torque_ratio:.4g} times its torque limit"
            )
        return found


@dataclass
class SimResult:
    """A simulated torque-controlled motion, sampled at the control instants t_k.

    Attributes:
        status: Outcome; on divergence the data stop at the last finite sample.
        method: Controller name.
        params: Controller and simulation parameters as used.
        message: Why the run stopped early, or "".
        t: Times [s], shape (K,).
        q, qd, qdd: Joint positions [rad], velocities [rad/s], accelerations [rad/s^2].
        tau: Joint torques [Nm] (commanded; with the kinematic integrator, those
            of the plant for qdd).
        x, x_d: Task positions, actual and desired [m], shape (K, m).
        duration_s: The task's t_f [s].
        wall_s: Wall time of the simulation loop [s].
        preview_s: The preview window T_k of each sample [s] when MBP or MBPD
            chose it online (``window: null_space``), else None.
        position_rows: How many leading task coordinates are positions [m]
            (the rest, orientation chart coordinates); None: all.
        orientation_error_rad: The angle between the desired and the reached
            orientation at each sample [rad], from the rotation matrices (an
            orientation task only).
    """

    status: SimStatus
    method: str
    params: dict[str, Any]
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    x: np.ndarray
    x_d: np.ndarray
    duration_s: float
    wall_s: float = 0.0
    message: str = ""
    stopped_at_s: float | None = None
    check: SimCheck | None = None
    preview_s: np.ndarray | None = None
    position_rows: int | None = None
    orientation_error_rad: np.ndarray | None = None

    @property
    def error(self) -> np.ndarray:
        """Cartesian position error norm ||x_d - x|| [m] per sample (position rows)."""
        rows = self.position_rows
        return np.linalg.norm((self.x_d - self.x)[:, :rows], axis=1)

    @property
    def velocity_norm(self) -> np.ndarray:
        """||qd|| [rad/s] per sample."""
        return np.linalg.norm(self.qd, axis=1)

    @property
    def torque_norm(self) -> np.ndarray:
        """||tau|| [Nm] per sample."""
        return np.linalg.norm(self.tau, axis=1)

    def indices(self) -> dict[str, float]:
        """The performance indices of Tables 3.1-3.3 and the stability figures.

        ``mean_torque_norm`` is (1/t) integral ||tau|| dt over the simulated
        span (trapezoidal rule); ``real_time_factor`` is simulated seconds per
        wall second.
        """
        if len(self.t) == 0:
            return dict.fromkeys(
                (
                    "mean_torque_norm",
                    "peak_torque_norm",
                    "final_velocity_norm",
                    "max_velocity_norm",
                    "max_cartesian_error_m",
                    "final_cartesian_error_m",
                    "simulated_s",
                ),
                float("nan"),
            ) | {"wall_s": self.wall_s, "real_time_factor": 0.0}
        span = float(self.t[-1] - self.t[0]) if len(self.t) > 1 else 0.0
        torque, velocity, error = self.torque_norm, self.velocity_norm, self.error
        mean = (
            float(np.sum(0.5 * (torque[1:] + torque[:-1]) * np.diff(self.t)) / span)
            if span > 0
            else float(torque[0])
        )
        return {
            "mean_torque_norm": mean,
            "peak_torque_norm": float(torque.max()),
            "final_velocity_norm": float(velocity[-1]),
            "max_velocity_norm": float(velocity.max()),
            "max_cartesian_error_m": float(error.max()),
            "final_cartesian_error_m": float(error[-1]),
            "simulated_s": span,
            "wall_s": self.wall_s,
            "real_time_factor": span / self.wall_s if self.wall_s > 0 else float("inf"),
        } | (
            {}
            if self.orientation_error_rad is None
            else {"max_orientation_error_rad": float(np.max(self.orientation_error_rad))}
        )
