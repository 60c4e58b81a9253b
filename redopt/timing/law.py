"""Timing laws along a path by arc length, and the desired task trajectory (§3.4).

A rest-to-rest trapezoidal speed profile sigma(t) on [0, l], eqs. (3.30)-(3.33):
accelerate at a_max, cruise at v_max, decelerate at a_max. When the cruise
vanishes (l <= v_max^2 / a_max) the profile is bang-bang with peak speed
sqrt(a_max l). The desired x_d(t), x_d'(t), x_d''(t) follow from (3.29) with
the path parameterized by arc length.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from redopt.paths import CartesianPath


class TimingLawError(ValueError):
    """The timing law's data are inconsistent (e.g. t_f too short for a_max)."""


@dataclass(frozen=True)
class TrapezoidalSpeed:
    """Rest-to-rest trapezoidal speed along a length l, eqs. (3.31)-(3.33).

    Attributes:
        length: Path length l [m].
        v_peak: Cruise (or, bang-bang, peak) speed [m/s].
        a_max: Acceleration and deceleration magnitude [m/s^2].
    """

    length: float
    v_peak: float
    a_max: float

    @classmethod
    def from_limits(
        cls,
        length: float,
        v_max: float | None = None,
        a_max: float | None = None,
        t_f: float | None = None,
    ) -> TrapezoidalSpeed:
        """The profile from two of (v_max, a_max, t_f), or from a_max alone (bang-bang).

        Raises:
            TimingLawError: The data admit no rest-to-rest trapezoid.
        """
        if length <= 0:
            raise TimingLawError(f"the path length must be positive, got {length}")
        given = {"v_max": v_max, "a_max": a_max, "t_f": t_f}
        given = {k: v for k, v in given.items() if v is not None}
        if any(value <= 0 for value in given.values()):
            raise TimingLawError(f"v_max, a_max and t_f must be positive, got {given}")
        if t_f is None:
            if a_max is None:
                raise TimingLawError("give a_max (with v_max or t_f, or alone for bang-bang)")
            peak = np.sqrt(a_max * length)
            return cls(length, peak if v_max is None else min(v_max, peak), a_max)
        if a_max is not None and v_max is None:
            # t_f = l / v + v / a: the smaller root keeps the ramps inside t_f.
            discriminant = (a_max * t_f) ** 2 - 4.0 * a_max * length
            if discriminant < 0:
                shortest = 2.0 * np.sqrt(length / a_max)
                raise TimingLawError(
                    f"t_f = {t_f} s is too short for a_max = {a_max} m/s^2 over "
                    f"{length:.4g} m: the bang-bang time is {shortest:.4g} s"
                )
            return cls(length, 0.5 * (a_max * t_f - np.sqrt(discriminant)), a_max)
        if v_max is not None and a_max is None:
            if v_max * t_f <= length:
                raise TimingLawError(
                    f"v_max = {v_max} m/s cannot cover {length:.4g} m in t_f = {t_f} s"
                )
            if v_max * t_f > 2.0 * length:
                raise TimingLawError(
                    f"v_max = {v_max} m/s and t_f = {t_f} s would need a cruise shorter "
                    f"than zero over {length:.4g} m (v_max t_f <= 2 l is needed)"
                )
            return cls(length, v_max, v_max**2 / (v_max * t_f - length))
        raise TimingLawError("give two of v_max, a_max and t_f, or a_max alone")

    @property
    def ramp_time(self) -> float:
        """t_s = v_peak / a_max [s], eq. (3.32)."""
        return self.v_peak / self.a_max

    @property
    def duration(self) -> float:
        """t_f = (l a_max + v_peak^2) / (a_max v_peak) [s], eq. (3.32)."""
        return self.length / self.v_peak + self.v_peak / self.a_max

    def evaluate(self, t: float | np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Sigma [m], sigma' [m/s], sigma'' [m/s^2] at times t, eqs. (3.31), (3.33)."""
        t = np.clip(np.asarray(t, float), 0.0, self.duration)
        t_s, t_f, a, v = self.ramp_time, self.duration, self.a_max, self.v_peak
        rising, falling = t < t_s, t > t_f - t_s
        sigma = np.where(
            rising,
            0.5 * a * t**2,
            np.where(falling, self.length - 0.5 * a * (t_f - t) ** 2, v * t - 0.5 * v**2 / a),
        )
        speed = np.where(rising, a * t, np.where(falling, a * (t_f - t), v))
        acceleration = np.where(rising, a, np.where(falling, -a, 0.0))
        return sigma, speed, acceleration


class ArcLengthPath:
    """A path re-parameterized by its arc length sigma in [0, l].

    Lines and circles are already proportional to arc length in s; other
    paths (ellipses, splines) are inverted numerically on a fine table. The
    arc length is the position's (``path.position_rows``): orientation rows
    follow the position, at the rate they change per metre.

    Args:
        path: The path x(s), s in [0, 1].
        samples: Size of the s -> sigma table.
    """

    def __init__(self, path: CartesianPath, samples: int = 20001) -> None:
        self.path = path
        s = np.linspace(0.0, 1.0, samples)
        self._rows = path.position_rows
        speed = np.linalg.norm(path.velocity(s)[:, : self._rows], axis=-1)
        if np.min(speed) <= 0:
            raise TimingLawError("the path has a point with x'(s) = 0: no arc length parameter")
        self._s = s
        self._sigma = np.concatenate(
            [[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(s))]
        )
        self.length = float(self._sigma[-1])

    def parameter(self, sigma: float | np.ndarray) -> np.ndarray:
        """The path parameter s at arc length sigma [m]."""
        return np.interp(sigma, self._sigma, self._s)

    def derivatives(self, sigma: float | np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """x, dx/dsigma and d^2x/dsigma^2 [1/m] at arc lengths sigma.

        dx/dsigma = x' / |p'| and d^2x/dsigma^2 = (x'' - x' (p' . p'') / |p'|^2) / |p'|^2,
        p the position rows (the unit tangent and the curvature for a position path).
        Shapes (m,) for a scalar sigma, (N, m) for an array.
        """
        s = self.parameter(sigma)
        x, d1, d2 = self.path.position(s), self.path.velocity(s), self.path.acceleration(s)
        p1, p2 = d1[..., : self._rows], d2[..., : self._rows]
        speed_squared = np.sum(p1 * p1, axis=-1, keepdims=True)
        along = np.sum(p1 * p2, axis=-1, keepdims=True) / speed_squared
        return x, d1 / np.sqrt(speed_squared), (d2 - along * d1) / speed_squared


@dataclass(frozen=True)
class Reference:
    """Desired task position [m], velocity [m/s] and acceleration [m/s^2] at one time."""

    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


class DesiredTrajectory:
    """x_d(t) on a path with a timing law, eqs. (3.28)-(3.29).

    Args:
        path: The path by arc length.
        law: The timing law sigma(t) over the path's length.
    """

    def __init__(self, path: ArcLengthPath, law: TrapezoidalSpeed) -> None:
        self.path, self.law = path, law

    @property
    def duration(self) -> float:
        """t_f [s]."""
        return self.law.duration

    def sample(self, t: float | np.ndarray) -> Reference:
        """x_d, x_d' = x_sigma sigma', x_d'' = x_sigma sigma'' + x_sigma,sigma sigma'^2.

        For an array of times, each field has shape (N, m).
        """
        sigma, speed, acceleration = self.law.evaluate(t)
        x, tangent, curvature = self.path.derivatives(sigma)
        speed, acceleration = np.asarray(speed)[..., None], np.asarray(acceleration)[..., None]
        return Reference(x, tangent * speed, tangent * acceleration + curvature * speed**2)
