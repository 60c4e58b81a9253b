"""Orientation tasks: the end effector's orientation as task coordinates (m = 5 or 6).

The thesis writes its schemes for any task x = f(q) in R^m; an orientation is
not a vector, so redopt gives it coordinates in a chart centred on the path's
start orientation, the logarithm map:

- ``pose`` (3 rows): phi = log(R_ref^T R), the rotation vector from the
  reference orientation R_ref to the end effector's R [rad];
- ``axis`` (2 rows): the tool axis z = R a (``a`` in the end-effector frame)
  on the sphere, psi = theta w / |w|, where theta is the angle from the
  reference axis z_ref and w = (u1 . z, u2 . z) its direction, in a basis
  (u1, u2, z_ref) (the azimuthal equidistant chart). The rotation about the
  tool axis is left free: one more degree of redundancy.

Both are x = atan2(|v|, c) / |v| v for a vector v (|v| = sin theta) and c =
cos theta, smooth for theta < pi. A slerp between two orientations (or a
great circle between two axes) at constant rate is a straight line through
the origin in these coordinates, so the paths stay linear in s. The
coordinates are used by step 1 only; the check measures orientation errors
in rad from the rotation matrices themselves.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import casadi as ca

#: Orientation task kinds and the rows each adds to the task.
ORIENTATION_ROWS = {"pose": 3, "axis": 2}

#: Below this |v|^2 the chart uses its series x = v (1 + |v|^2 / 6).
_SMALL = 1e-12


def skew(w: np.ndarray) -> np.ndarray:
    """[w]x, the cross-product matrix: [w]x u = w x u."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def basis_around(z: np.ndarray) -> np.ndarray:
    """An orthonormal basis (columns u1, u2, z) with z the given unit vector."""
    z = np.asarray(z, float) / np.linalg.norm(z)
    helper = np.eye(3)[int(np.argmin(np.abs(z)))]
    u1 = np.cross(helper, z)
    u1 /= np.linalg.norm(u1)
    return np.column_stack([u1, np.cross(z, u1), z])


@dataclass(frozen=True)
class OrientationTask:
    """The orientation rows of a task.

    Attributes:
        kind: ``pose`` or ``axis`` (see the module docstring).
        reference: R_ref for ``pose``; for ``axis`` the basis (u1, u2, z_ref) as columns.
        tool_axis: The tool axis a in the end-effector frame (``axis`` only).
    """

    kind: str
    reference: np.ndarray
    tool_axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))

    def __post_init__(self) -> None:
        if self.kind not in ORIENTATION_ROWS:
            raise ValueError(f"unknown orientation task {self.kind!r}; expected pose or axis")

    @property
    def dim(self) -> int:
        """Rows the orientation adds to the task."""
        return ORIENTATION_ROWS[self.kind]

    def fingerprint(self) -> bytes:
        """Everything the coordinates depend on, for caches."""
        return (
            self.kind.encode()
            + np.asarray(self.reference, float).tobytes()
            + np.asarray(self.tool_axis, float).tobytes()
        )

    def _sine_cosine(self, R: np.ndarray) -> tuple[np.ndarray, float]:
        if self.kind == "pose":
            relative = self.reference.T @ R
            return 0.5 * np.array(_axial(relative)), 0.5 * (np.trace(relative) - 1.0)
        z = R @ self.tool_axis
        return self.reference[:, :2].T @ z, float(self.reference[:, 2] @ z)

    def coordinates(self, R: np.ndarray) -> np.ndarray:
        """The chart coordinates of an end-effector rotation R [rad]."""
        v, c = self._sine_cosine(R)
        return _chart(v, c)

    def jacobian(self, R: np.ndarray, angular_jacobian: np.ndarray) -> np.ndarray:
        """d(coordinates)/dq from R and the world-frame angular Jacobian J_w (3, n)."""
        v, c = self._sine_cosine(R)
        dv = np.zeros((v.size, angular_jacobian.shape[1]))
        dc = np.zeros(angular_jacobian.shape[1])
        for j, w in enumerate(angular_jacobian.T):
            dR = skew(w) @ R  # dR/dq_j
            if self.kind == "pose":
                d_relative = self.reference.T @ dR
                dv[:, j] = 0.5 * np.array(_axial(d_relative))
                dc[j] = 0.5 * np.trace(d_relative)
            else:
                dz = dR @ self.tool_axis
                dv[:, j] = self.reference[:, :2].T @ dz
                dc[j] = self.reference[:, 2] @ dz
        return _chart_jacobian(v, c, dv, dc)

    def symbolic(self, R: ca.SX) -> ca.SX:
        import casadi as ca  # here: loading a task file needs no CasADi

        """The chart coordinates of a symbolic rotation R (CasADi)."""
        reference = ca.DM(self.reference)
        if self.kind == "pose":
            relative = reference.T @ R
            v = 0.5 * ca.vertcat(*_axial(relative))
            c = 0.5 * (ca.trace(relative) - 1.0)
        else:
            z = R @ ca.DM(self.tool_axis)
            v = reference[:, :2].T @ z
            c = ca.dot(reference[:, 2], z)
        squared = ca.dot(v, v)
        safe = ca.sqrt(ca.fmax(squared, _SMALL))
        gain = ca.if_else(squared > _SMALL, ca.atan2(safe, c) / safe, 1.0 + squared / 6.0)
        return gain * v


def _axial(M):
    """The entries of M - M^T below its diagonal: 2 sin(theta) k for a rotation (numpy or SX)."""
    return [M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]]


def _chart(v: np.ndarray, c: float) -> np.ndarray:
    squared = float(v @ v)
    if squared <= _SMALL:
        return v * (1.0 + squared / 6.0)
    r = np.sqrt(squared)
    return np.arctan2(r, c) / r * v


def _chart_jacobian(v: np.ndarray, c: float, dv: np.ndarray, dc: np.ndarray) -> np.ndarray:
    """d/dq of atan2(|v|, c) / |v| v, by the chain rule."""
    squared = float(v @ v)
    if squared <= _SMALL:
        return (1.0 + squared / 6.0) * dv + np.outer(v, v @ dv) / 3.0
    r = np.sqrt(squared)
    theta = np.arctan2(r, c)
    gain = theta / r
    dr = (v @ dv) / r
    dtheta = (c * dr - r * dc) / (r * r + c * c)
    dgain = (dtheta - gain * dr) / r
    return gain * dv + np.outer(v, dgain)


def orientation_error(kind: str, desired: np.ndarray, reached: np.ndarray) -> float:
    """The angle between a desired and a reached orientation [rad].

    ``pose``: the rotation angle of R_d^T R; ``axis``: the angle between the
    two tool axes. Computed from the matrices (or vectors), not the chart.
    """
    if kind == "pose":
        relative = desired.T @ reached
        cosine = np.clip(0.5 * (np.trace(relative) - 1.0), -1.0, 1.0)
        sine = 0.5 * np.linalg.norm(_axial(relative))
        return float(np.arctan2(sine, cosine))
    return float(np.arctan2(np.linalg.norm(np.cross(desired, reached)), desired @ reached))
