"""A DH robot's task map in numpy, for the checks that need kinematics but no model.

``redopt validate`` checks a task's start point (f(q0) = x(0), eq. (1.1)) and
its idle joints (zero columns of J(q0), eq. (1.2)) before anything else needs
a model. For a DH table these are a product of 4x4 transforms, so they run
without building (or importing) Pinocchio; a URDF robot's checks build its
model. The tests hold :class:`DHChain` equal to the Pinocchio robot's
kinematics at random postures.
"""

from __future__ import annotations

import numpy as np

from redopt.model.description import TASK_ROWS, RobotDescription, check_frozen, check_joint_count


class DHChain:
    """Task coordinates and Jacobian of a DH robot's active joints (revolute, about z).

    The attributes a task's checks read are the :class:`~redopt.model.Robot`'s:
    ``name``, ``n``, ``m``, ``task_name``, ``limits`` (active joints),
    ``joint_numbers`` (1-based, in the robot file), ``source``.

    Args:
        description: A DH robot's description (``dh`` given).

    Raises:
        ValueError: The table is too long, or a frozen joint is not acceptable
            (as :func:`~redopt.model.build_robot` raises it).
    """

    def __init__(self, description: RobotDescription) -> None:
        if description.dh is None:
            raise ValueError("a DH chain needs a DH table")
        rows = description.dh
        check_joint_count(len(rows), "the DH table")
        names = list(description.joint_names or [f"joint{i}" for i in range(1, len(rows) + 1)])
        check_frozen(description.frozen, description.limits, names)
        active = np.array([i not in description.frozen for i in range(len(rows))])
        self.name = description.name
        self.task = self.task_name = description.task
        self.rows = list(TASK_ROWS[description.task])
        self._fixed = [row.fixed_transform() for row in rows]
        self._active = active
        self._held = np.array([description.frozen.get(i, 0.0) for i in range(len(rows))], float)
        self.joint_numbers = [int(i) + 1 for i in np.flatnonzero(active)]
        self.joint_names = [name for name, on in zip(names, active, strict=True) if on]
        self.limits = description.limits.of_joints(active)
        #: The robot file the chain was read from, if any (for messages).
        self.source: str | None = None

    @property
    def n(self) -> int:
        """Number of active joints."""
        return len(self.joint_numbers)

    @property
    def m(self) -> int:
        """Dimension of the task."""
        return len(self.rows)

    def joint_label(self, index: int) -> str:
        """The active joint ``index`` (0-based) in words, as the Robot's: ``joint 3 (name)``."""
        return f"joint {self.joint_numbers[index]} ({self.joint_names[index]})"

    def _frames(self, q: np.ndarray) -> list[np.ndarray]:
        """Frames 0..N of the table at active positions q (frozen joints held) [m]."""
        angles = self._held.copy()
        angles[self._active] = np.asarray(q, float)
        frames = [np.eye(4)]
        for angle, fixed in zip(angles, self._fixed, strict=True):
            c, s = np.cos(angle), np.sin(angle)
            joint = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
            frames.append(frames[-1] @ joint @ fixed)
        return frames

    def forward_kinematics(self, q: np.ndarray) -> np.ndarray:
        """Task coordinates x = f(q), eq. (1.1) [m]."""
        return self._frames(q)[-1][self.rows, 3].copy()

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """Task Jacobian J(q), eq. (1.2), shape (m, n) [m/rad].

        Joint i turns about the z axis of frame i-1: its column is
        z_{i-1} x (p_end - p_{i-1}).
        """
        frames = self._frames(q)
        tip = frames[-1][:3, 3]
        columns = [
            np.cross(frame[:3, 2], tip - frame[:3, 3])
            for frame, on in zip(frames[:-1], self._active, strict=True)
            if on
        ]
        return np.array(columns).T[self.rows]

    def __repr__(self) -> str:
        return f"DHChain({self.name!r}, n={self.n}, m={self.m}, task={self.task_name!r})"
