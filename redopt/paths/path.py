"""Cartesian paths x(s), s in [0, 1], eq. (2.9), and their registry."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

#: Path kinds by the name a task file uses (``path: {type: line, ...}``).
PATHS: dict[str, type[CartesianPath]] = {}


class CartesianPath(ABC):
    """A path x(s) in task space, s in [0, 1], with x'(s) and x''(s).

    Every method accepts a scalar s (returns shape (m,)) or an array of shape
    (N,) (returns shape (N, m)). Units: m, m per unit s, m per unit s^2.
    """

    kind: ClassVar[str]
    #: Other names a task file may use for this kind.
    aliases: ClassVar[tuple[str, ...]] = ()

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        if "kind" in cls.__dict__:
            for name in (cls.kind, *cls.__dict__.get("aliases", ())):
                PATHS[name] = cls

    @property
    @abstractmethod
    def dim(self) -> int:
        """Dimension m of the task space."""

    @property
    def position_rows(self) -> int:
        """How many leading coordinates are positions [m] (all but orientation rows)."""
        return self.dim

    @abstractmethod
    def position(self, s: float | np.ndarray) -> np.ndarray:
        """x(s) [m]."""

    @abstractmethod
    def velocity(self, s: float | np.ndarray) -> np.ndarray:
        """x'(s) = dx/ds [m]."""

    @abstractmethod
    def acceleration(self, s: float | np.ndarray) -> np.ndarray:
        """x''(s) = d^2x/ds^2 [m]."""

    def tangent(self, s: float | np.ndarray) -> np.ndarray:
        """Unit tangent t = x'(s) / ||x'(s)||, as used in eqs. (2.14) and (2.23)."""
        velocity = self.velocity(s)
        return velocity / np.linalg.norm(velocity, axis=-1, keepdims=True)

    def length(self, samples: int = 2001) -> float:
        """Arc length [m], by the trapezoidal rule on ||x'(s)||."""
        s = np.linspace(0.0, 1.0, samples)
        speed = np.linalg.norm(self.velocity(s), axis=-1)
        return float(np.sum(0.5 * (speed[1:] + speed[:-1]) * np.diff(s)))


def _as_column(s: float | np.ndarray) -> tuple[np.ndarray, bool]:
    """S as an (N, 1) array, and whether the caller gave a scalar."""
    array = np.asarray(s, dtype=float)
    return array.reshape(-1, 1), array.ndim == 0


def _shaped(values: np.ndarray, scalar: bool) -> np.ndarray:
    return values[0] if scalar else values
