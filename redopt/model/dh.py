"""Standard Denavit-Hartenberg tables: rows, link inertias, and their transforms (numpy).

Convention (standard DH): the transform from frame i-1 to frame i is
T_i = Rz(theta_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i), where joint i turns
about the z axis of frame i-1. Link i is rigidly attached to frame i, and its
centre of mass and inertia are given in frame i.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

END_EFFECTOR_FRAME = "end_effector"


@dataclass(frozen=True)
class DHRow:
    """One row of a standard DH table: a [m], alpha [rad], d [m], offset [rad]."""

    a: float
    alpha: float
    d: float
    offset: float = 0.0

    def fixed_transform(self) -> np.ndarray:
        """Rz(offset) Tz(d) Tx(a) Rx(alpha): frame i in joint i's rotating frame, 4x4."""
        ca, sa = np.cos(self.alpha), np.sin(self.alpha)
        co, so = np.cos(self.offset), np.sin(self.offset)
        rot_offset = np.array([[co, -so, 0.0], [so, co, 0.0], [0.0, 0.0, 1.0]])
        rot_alpha = np.array([[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]])
        transform = np.eye(4)
        transform[:3, :3] = rot_offset @ rot_alpha
        transform[:3, 3] = rot_offset @ np.array([self.a, 0.0, self.d])
        return transform


@dataclass(frozen=True)
class LinkInertia:
    """Inertial parameters of one link, in its DH frame.

    Attributes:
        mass: Mass [kg].
        com: Centre of mass [m], shape (3,).
        inertia: Inertia tensor about the centre of mass [kg m^2], shape (3, 3).
    """

    mass: float
    com: np.ndarray
    inertia: np.ndarray

    @classmethod
    def uniform_rod(cls, length: float, mass: float) -> LinkInertia:
        """Thin uniform rod on the x axis of its DH frame, from -length to 0.

        The standard DH frame i sits at the far end of link i, so the rod of a
        planar link (a_i = length) reaches back to joint i. I = m l^2 / 12.
        """
        moment = mass * length**2 / 12.0
        return cls(mass, np.array([-length / 2.0, 0.0, 0.0]), np.diag([0.0, moment, moment]))
