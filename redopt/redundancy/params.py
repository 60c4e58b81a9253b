"""Parameters of step 1's schemes and of the q0 search, as plain values.

Apart from the schemes, so that loading and validating a task file (which
builds these) imports no CasADi.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from redopt.results import plain_fields

if TYPE_CHECKING:
    from redopt.model import Robot


@dataclass(frozen=True)
class SchemeParams:
    """Base of scheme parameters; subclasses add their own fields."""

    def as_dict(self) -> dict[str, Any]:
        return plain_fields(self)


@dataclass(frozen=True)
class JointRanges:
    """The joint-range term of step 1 (redopt's, not the thesis's; off with gain 0).

    Inside a buffer at each end of a joint's range, the null-space motion gets
    a term that pushes the joint back: with e = grad H of
    :func:`~redopt.redundancy.symbolic.joint_range_excess`, first-order
    schemes add -gain (I - J+ J) e to q', ACC adds -(I - J+ J) (gain^2 e +
    2 gain e') to q'' (critically damped). The projector is the plain one in
    every scheme: it is symmetric, so the term lowers H (a weighted one need
    not). Outside the buffers the schemes are the thesis's.

    Attributes:
        gain: Rate lambda of the push [per unit s]; 0 turns the term off.
        buffer: Width of each buffer, as a fraction of the joint's range.
    """

    gain: float = 100.0
    buffer: float = 0.1

    def inner_bounds(self, robot: Robot) -> tuple[np.ndarray, np.ndarray]:
        """Where the buffers begin [rad]; unbounded joints get none."""
        lower = np.asarray(robot.limits.position_lower, float)
        upper = np.asarray(robot.limits.position_upper, float)
        bounded = np.isfinite(lower) & np.isfinite(upper)
        width = np.where(bounded, self.buffer * (upper - lower), 0.0)
        far = 1e12  # stands in for an infinite bound, which CasADi's fmax would carry as nan
        return (
            np.where(bounded, lower + width, -far),
            np.where(bounded, upper - width, far),
        )


@dataclass(frozen=True)
class PGVParams(SchemeParams):
    """Parameters of PGV.

    Attributes:
        delta: Gradient gain delta >= 0 of eq. (2.12), per path sample: each step
            moves -delta (I - J# J) grad k(q_k), so the gain per unit s is
            delta / ds. This is the thesis's convention (Table 2.1).
    """

    delta: float = 0.0


@dataclass(frozen=True)
class WPVParams(SchemeParams):
    """Parameters of WPV.

    Attributes:
        gamma: Exponent gamma >= 0 of Q_gamma = exp(gamma ln Q), eq. (2.17);
            0 is the plain pseudoinverse (2.11), 1 the weight Q of eq. (2.16).
        q_gamma: How Q_gamma is computed: ``matrix`` (the text of 2.17) or
            ``entrywise`` (the thesis's code, emulated); see
            :data:`redopt.redundancy.symbolic.Q_GAMMA_READINGS`.
    """

    gamma: float = 1.0
    q_gamma: str = "matrix"


@dataclass(frozen=True)
class ACCParams(SchemeParams):
    """Parameters of ACC. Gains act on derivatives with respect to s in [0, 1].

    Attributes:
        gamma: Exponent of the weight Q_gamma, eq. (2.17).
        q_gamma: How Q_gamma is computed: ``matrix`` or ``entrywise`` (see WPVParams).
        delta2: Ratio bound delta2 in [0, 1] of eq. (2.25).
        delta1_max: Upper bound on the gradient gain delta1, eq. (2.25).
        damping: Diagonal of the null-space damping D of eq. (2.24), shape (n,).
        kp: Diagonal of K_p of eq. (2.27), shape (m,) [per unit s^2].
        kd: Diagonal of K_d of eq. (2.27), shape (m,) [per unit s].
        initial_delta: Gain delta of eq. (2.30) for the initial pseudo-velocity q'(0),
            per path sample as for PGV (a gain of initial_delta / ds per unit s).
        fallback_damping: Stronger dampings D = d I tried in turn when step 1
            loses the path or diverges with ``damping`` (those above its
            largest entry only); empty for none. The joint path's info says
            which one was used.
    """

    gamma: float = 0.0
    q_gamma: str = "matrix"
    delta2: float = 0.1
    delta1_max: float = 100.0
    damping: np.ndarray = field(default_factory=lambda: np.array([100.0]))
    kp: np.ndarray = field(default_factory=lambda: np.array([2.5e5]))
    kd: np.ndarray = field(default_factory=lambda: np.array([1.0e3]))
    initial_delta: float = 0.0
    fallback_damping: tuple[float, ...] = (1000.0,)


@dataclass(frozen=True)
class InitialSearchSettings:
    """Parameters of the search (time domain).

    Attributes:
        seed: Start of the search [rad], shape (n,).
        gamma: Exponent of the weight Q_gamma, eq. (2.17).
        q_gamma: How Q_gamma is computed (``matrix`` or ``entrywise``).
        delta1: Gain on grad k1 [rad/s^2 per unit of grad k1].
        damping: Null-space damping D [1/s], shape (n,).
        kp: Task stiffness K_p [1/s^2], shape (m,).
        kd: Task damping K_d [1/s], shape (m,).
        epsilon: The search stops when ||qd|| stays below this for ``settle_time`` [rad/s].
        dt: Integration step [s].
        max_time: Longest simulated search [s].
        tolerance_m: Largest accepted task error at the end [m].
        settle_time: How long ||qd|| must stay below epsilon [s]; a single dip
            below it is a turning point of an oscillation, not a rest.
    """

    seed: np.ndarray
    gamma: float = 1.0
    q_gamma: str = "matrix"
    delta1: float = 100.0
    damping: np.ndarray = field(default_factory=lambda: np.array([1.0]))
    kp: np.ndarray = field(default_factory=lambda: np.array([100.0]))
    kd: np.ndarray = field(default_factory=lambda: np.array([20.0]))
    epsilon: float = 1e-3
    dt: float = 5e-3
    max_time: float = 100.0
    tolerance_m: float = 1e-6
    settle_time: float = 0.05
