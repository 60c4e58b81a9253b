"""Redundancy resolution along a path (step 1 of §2.3): base class and registry."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import asdict, dataclass
from typing import Any, ClassVar

import numpy as np

from redopt.model import Robot
from redopt.paths import CartesianPath
from redopt.redundancy.linalg import weighted_pseudoinverse
from redopt.results import JointPath

#: Schemes by the name a task file uses (``planner: {method: acc}``).
SCHEMES: dict[str, type[RedundancyScheme]] = {}


#: Task error at a sample beyond which the arm has lost the path [m].
LOST_PATH_ERROR = 1e-3


class ResolutionError(Exception):
    """Step 1 cannot go on at path sample ``s``."""

    def __init__(self, s: float, message: str) -> None:
        super().__init__(message)
        self.s = s


class SingularJacobianError(ResolutionError):
    """The task Jacobian lost rank at a path sample."""

    def __init__(self, s: float, sigma_min: float, threshold: float) -> None:
        super().__init__(
            s,
            f"the task Jacobian loses rank at s = {s:.4f}: its smallest singular value "
            f"{sigma_min:.3g} is below {threshold:g} (field 'planner.min_singular_value')",
        )
        self.sigma_min = sigma_min


class PathLostError(ResolutionError):
    """The end effector is too far from the path at a sample (out of reach)."""

    def __init__(self, s: float, error: float) -> None:
        super().__init__(
            s,
            f"the end effector is {error * 1e3:.3f} mm off the path at s = {s:.4f} (more than "
            f"{LOST_PATH_ERROR * 1e3:g} mm): the path leaves the reachable workspace there",
        )
        self.error = error


@dataclass(frozen=True)
class SchemeParams:
    """Base of scheme parameters; subclasses add their own fields."""

    def as_dict(self) -> dict[str, Any]:
        return {
            key: (value.tolist() if isinstance(value, np.ndarray) else value)
            for key, value in asdict(self).items()
        }


class RedundancyScheme(ABC):
    """Turns a Cartesian path into a joint path from a start configuration.

    Subclasses set ``name`` (their registry key) and ``Params``, and implement
    :meth:`resolve`.

    Args:
        robot: The robot.
        params: Parameters of the scheme.
        min_singular_value: Smallest singular value of J accepted [m/rad].
    """

    name: ClassVar[str]
    Params: ClassVar[type[SchemeParams]]

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        if "name" in cls.__dict__:
            SCHEMES[cls.name] = cls

    def __init__(self, robot: Robot, params: SchemeParams, min_singular_value: float = 1e-4):
        self.robot = robot
        self.params = params
        self.min_singular_value = min_singular_value

    @abstractmethod
    def resolve(self, path: CartesianPath, q0: np.ndarray, ds: float) -> JointPath:
        """Joint path through the samples s_k = k ds, starting at q0.

        Raises:
            ResolutionError: J loses rank at a sample, or the arm loses the path.
        """

    def _project_onto(self, q: np.ndarray, target: np.ndarray) -> np.ndarray:
        """One Gauss-Newton step q + J#(q) (target - f(q)) back onto the path.

        First-order steps leave a second-order task error that grows with the
        joint step; this removes it at every sample, so that the samples (and
        the spline through them) stay on the Cartesian path.
        """
        x, J = self.robot.kinematics(q)
        return q + weighted_pseudoinverse(J) @ (target - x)

    def _check_sample(self, J: np.ndarray, error: np.ndarray, s: float) -> float:
        """Smallest singular value of J; raises if J is singular or the path is lost."""
        distance = float(np.linalg.norm(error))
        if distance > LOST_PATH_ERROR:
            raise PathLostError(s, distance)
        sigma_min = float(np.sqrt(max(np.linalg.eigvalsh(J @ J.T)[0], 0.0)))
        if sigma_min < self.min_singular_value:
            raise SingularJacobianError(s, sigma_min, self.min_singular_value)
        return sigma_min


def path_grid(ds: float) -> np.ndarray:
    """Samples s_k = k ds on [0, 1], the last one exactly at 1."""
    count = int(round(1.0 / ds))
    if abs(count * ds - 1.0) > 1e-9:
        raise ValueError(f"ds = {ds} does not divide [0, 1] into whole steps")
    return np.linspace(0.0, 1.0, count + 1)
