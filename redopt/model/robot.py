"""Robot model: kinematics and dynamics of the active joints, and the task map.

A :class:`Robot` wraps a Pinocchio model (already reduced to the active
joints) and the task coordinates x = f(q) of eq. (1.1): the end-effector
position, or its first two components for planar arms, optionally followed
by orientation coordinates (:mod:`redopt.model.orientation`). Every method
takes and returns plain numpy arrays in SI units.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from redopt.model.chain import ChainKinematics
from redopt.model.description import TASK_ROWS
from redopt.model.limits import AppliedLimits, JointLimits  # noqa: F401 - re-exported
from redopt.model.orientation import OrientationTask

_WORLD_ALIGNED = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def frame_id(model: pin.Model, name: str) -> int:
    """The frame called ``name``, or ``len(model.frames)`` if none is.

    When several frames share the name (a fixed joint and its child link may
    both carry it), the link's (body) frame.
    """
    matches = [i for i, frame in enumerate(model.frames) if frame.name == name]
    if not matches:
        return len(model.frames)
    bodies = [i for i in matches if model.frames[i].type == pin.FrameType.BODY]
    return (bodies or matches)[0]


class Robot:
    """Kinematics, dynamics and task map of a serial manipulator.

    Args:
        name: Robot name.
        model: Pinocchio model of the active joints (frozen joints removed).
        end_effector_frame: Name of the frame whose position is the task.
        task: Kind of task coordinates, a key of :data:`TASK_ROWS`.
        limits: Limits of the active joints.
        orientation: Orientation rows after the position rows (m = 5 or 6), if any.
    """

    def __init__(
        self,
        name: str,
        model: pin.Model,
        end_effector_frame: str,
        task: str,
        limits: JointLimits,
        orientation: OrientationTask | None = None,
    ) -> None:
        if task not in TASK_ROWS:
            raise ValueError(f"unknown task kind {task!r}; expected one of {sorted(TASK_ROWS)}")
        self.name = name
        self.model = model
        self.data = model.createData()
        self.frame_id = frame_id(model, end_effector_frame)
        if self.frame_id >= len(model.frames):
            import difflib

            names = [frame.name for frame in model.frames if frame.name != "universe"]
            close = difflib.get_close_matches(end_effector_frame, names, n=3)
            hint = f" (did you mean {', '.join(map(repr, close))}?)" if close else ""
            shown = ", ".join(names[-12:])
            more = f"{len(names) - 12} more, then " if len(names) > 12 else ""
            raise ValueError(
                f"no frame named {end_effector_frame!r} in the model of {name}{hint}; its frames "
                f"are {more}{shown} (field 'kinematics.urdf.end_effector'; `redopt inspect` "
                "lists them all)"
            )
        self.end_effector_frame = end_effector_frame
        self.task = task
        self.rows = list(TASK_ROWS[task])
        self.limits = limits
        self.orientation = orientation
        if orientation is not None and len(self.rows) != 3:
            raise ValueError("orientation tasks need a spatial position task (task: position)")
        #: The robot file the robot was loaded from, if any (for figures and records).
        self.source: str | None = None
        # A copy without gravity gives the velocity- and acceleration-dependent
        # torques alone, as needed by the time-scaling coefficients of eq. (2.4).
        self._model_no_gravity = model.copy()
        self._model_no_gravity.gravity.setZero()
        self._data_no_gravity = self._model_no_gravity.createData()
        self._chain = ChainKinematics.of(model, self.frame_id)

    @property
    def n(self) -> int:
        """Number of active joints."""
        return self.model.nv

    @property
    def m(self) -> int:
        """Dimension of the task."""
        return len(self.rows) + (0 if self.orientation is None else self.orientation.dim)

    def joint_label(self, index: int) -> str:
        """The active joint ``index`` (0-based) in words: its number and its name.

        The number is the robot file's (the joint's place among the URDF's or
        the DH table's joints, frozen ones counted), as in ``frozen:`` and
        ``redopt inspect``; the name is the URDF's (``joint1``.. for a DH table).
        """
        index = int(index)
        numbers = getattr(self, "joint_numbers", None)
        number = numbers[index] if numbers else index + 1
        return f"joint {number} ({self.model.names[index + 1]})"

    def forward_kinematics(self, q: np.ndarray) -> np.ndarray:
        """Task coordinates x = f(q), eq. (1.1): position [m], then orientation [rad]."""
        pin.framesForwardKinematics(self.model, self.data, q)
        placement = self.data.oMf[self.frame_id]
        position = placement.translation[self.rows].copy()
        if self.orientation is None:
            return position
        return np.concatenate([position, self.orientation.coordinates(placement.rotation)])

    def end_effector_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Position [m] and rotation matrix of the end-effector frame, in the world frame."""
        pin.framesForwardKinematics(self.model, self.data, q)
        placement = self.data.oMf[self.frame_id]
        return placement.translation.copy(), placement.rotation.copy()

    def end_effector_poses(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions (N, 3) [m] and rotations (N, 3, 3) of the end effector at the rows of q.

        All rows at once (:mod:`redopt.model.chain`); a chain with a joint kind
        it does not cover is placed row by row by Pinocchio.
        """
        q = np.atleast_2d(np.asarray(q, dtype=float))
        if self._chain is not None:
            return self._chain.poses(q)
        positions, rotations = np.empty((len(q), 3)), np.empty((len(q), 3, 3))
        model, data, frame = self.model, self.data, self.frame_id
        for i, qi in enumerate(q):
            pin.forwardKinematics(model, data, qi)
            placement = pin.updateFramePlacement(model, data, frame)
            positions[i] = placement.translation
            rotations[i] = placement.rotation
        return positions, rotations

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """Analytic task Jacobian J(q) = df/dq, eq. (1.2), shape (m, n) [m/rad]."""
        return self.kinematics(q)[1]

    def kinematics(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Task coordinates f(q) [m] and Jacobian J(q) [m/rad] in one pass."""
        J6 = pin.computeFrameJacobian(self.model, self.data, q, self.frame_id, _WORLD_ALIGNED)
        placement = self.data.oMf[self.frame_id]
        x = placement.translation[self.rows].copy()
        if self.orientation is None:
            return x, J6[self.rows]
        rotation = placement.rotation
        return (
            np.concatenate([x, self.orientation.coordinates(rotation)]),
            np.vstack([J6[self.rows], self.orientation.jacobian(rotation, J6[3:])]),
        )

    def jacobian_drift(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Velocity-product term J'(q, v) v, eq. (1.29)/(2.18) [m/s^2 or m per s-unit^2].

        This is the task acceleration produced by joint velocity v at zero joint
        acceleration (the classical, not the spatial, acceleration of the point).
        Position tasks only (the torque controllers' tasks).
        """
        if self.orientation is not None:
            raise NotImplementedError("J' v of orientation tasks (only step 1 plans them)")
        pin.forwardKinematics(self.model, self.data, q, v, np.zeros(self.n))
        acc = pin.getFrameClassicalAcceleration(
            self.model, self.data, self.frame_id, _WORLD_ALIGNED
        )
        return acc.linear[self.rows].copy()

    def point_motion(
        self, q: np.ndarray, v: np.ndarray, a: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Velocity J v and classical acceleration J a + J' v of the task point, per row.

        q, v, a have shape (T, n); the results (T, number of position rows) are
        in the base frame [m/s, m/s^2]. With v = q'(s) and a = q''(s) they are the
        path point's derivatives x'(s) and x''(s) along a joint path.
        """
        velocities = np.empty((len(q), len(self.rows)))
        accelerations = np.empty_like(velocities)
        for k, (qk, vk, ak) in enumerate(zip(q, v, a, strict=True)):
            pin.forwardKinematics(self.model, self.data, qk, vk, ak)
            velocity = pin.getFrameVelocity(self.model, self.data, self.frame_id, _WORLD_ALIGNED)
            acceleration = pin.getFrameClassicalAcceleration(
                self.model, self.data, self.frame_id, _WORLD_ALIGNED
            )
            velocities[k] = velocity.linear[self.rows]
            accelerations[k] = acceleration.linear[self.rows]
        return velocities, accelerations

    def move_to(
        self, q: np.ndarray, target: np.ndarray, iterations: int = 10, tolerance: float = 1e-13
    ) -> np.ndarray:
        """Q moved by minimum-norm Gauss-Newton steps toward f(q) = target [rad]."""
        q = np.array(q, dtype=float)
        for _ in range(iterations):
            x, J = self.kinematics(q)
            error = target - x
            if np.linalg.norm(error) < tolerance:
                break
            q = q + np.linalg.lstsq(J, error, rcond=None)[0]
        return q

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """Joint-space inertia matrix M(q), eq. (1.32), shape (n, n) [kg m^2]."""
        # Pinocchio's Python binding returns the symmetrized matrix.
        return pin.crba(self.model, self.data, q).copy()

    def inverse_dynamics(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """Joint torques tau = M(q) a + c(q, v) + g(q), eq. (1.32) [Nm]."""
        return pin.rnea(self.model, self.data, q, v, a).copy()

    def inverse_dynamics_along(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """Joint torques at each row of the states q, v, a (N, n), eq. (1.32) [Nm]."""
        model, data, rnea = self.model, self.data, pin.rnea
        states = (list(np.asarray(x, dtype=float)) for x in (q, v, a))
        rows = zip(*states, strict=True)
        return np.array([rnea(model, data, *row) for row in rows]).reshape(np.shape(q))

    def inverse_dynamics_without_gravity(
        self, q: np.ndarray, v: np.ndarray, a: np.ndarray
    ) -> np.ndarray:
        """Joint torques M(q) a + c(q, v), with the gravity term left out [Nm]."""
        return pin.rnea(self._model_no_gravity, self._data_no_gravity, q, v, a).copy()

    def gravity_torque(self, q: np.ndarray) -> np.ndarray:
        """Gravity torques g(q), eq. (1.32) [Nm]."""
        return pin.computeGeneralizedGravity(self.model, self.data, q).copy()

    def nonlinear_effects(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """n(q, v) = c(q, v) + g(q), eq. (1.32) [Nm]."""
        return pin.nonLinearEffects(self.model, self.data, q, v).copy()

    def coriolis_matrix(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """A factorization S(q, v) with c(q, v) = S v and M' = S + S^T, eq. (1.34)."""
        return pin.computeCoriolisMatrix(self.model, self.data, q, v).copy()

    def forward_dynamics(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """Joint accelerations qdd = M^-1 (tau - n(q, v)) (Pinocchio's ABA) [rad/s^2]."""
        return pin.aba(self.model, self.data, q, v, tau).copy()

    def rk4_step(
        self,
        q: np.ndarray,
        qd: np.ndarray,
        h: float,
        tau_start: np.ndarray,
        tau_middle: np.ndarray | None = None,
        tau_end: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One RK4 step of the forward dynamics (ABA) over h [s].

        The torque is tau_start, tau_middle and tau_end at the step's start,
        middle and end [Nm] (all tau_start when the others are None: a held
        torque). Returns q and qd after the step, and qdd at its start.
        """
        tau_middle = tau_start if tau_middle is None else tau_middle
        tau_end = tau_start if tau_end is None else tau_end
        a1 = self.forward_dynamics(q, qd, tau_start)
        v2 = qd + 0.5 * h * a1
        a2 = self.forward_dynamics(q + 0.5 * h * qd, v2, tau_middle)
        v3 = qd + 0.5 * h * a2
        a3 = self.forward_dynamics(q + 0.5 * h * v2, v3, tau_middle)
        v4 = qd + h * a3
        a4 = self.forward_dynamics(q + h * v3, v4, tau_end)
        q_next = q + h / 6.0 * (qd + 2.0 * v2 + 2.0 * v3 + v4)
        qd_next = qd + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)
        return q_next, qd_next, a1

    def with_scaled_inertia(self, mass_scale: float = 1.0, inertia_scale: float = 1.0) -> Robot:
        """A perturbed copy: link masses x mass_scale, inertias x mass_scale x inertia_scale.

        The rotational inertias are about the links' centres of mass.
        """
        model = self.model.copy()
        for joint in range(1, model.njoints):
            link = model.inertias[joint]
            model.inertias[joint] = pin.Inertia(
                link.mass * mass_scale,
                link.lever.copy(),
                link.inertia * (mass_scale * inertia_scale),
            )
        copy = Robot(
            self.name, model, self.end_effector_frame, self.task, self.limits, self.orientation
        )
        copy.source = self.source
        return copy

    def with_orientation(self, orientation: OrientationTask | None) -> Robot:
        """The same robot with orientation rows after its position rows (m = 5 or 6)."""
        copy = Robot(
            self.name, self.model, self.end_effector_frame, self.task, self.limits, orientation
        )
        copy.source = self.source
        for name, value in vars(self).items():
            if name not in vars(copy):
                setattr(copy, name, value)
        return copy

    @property
    def task_name(self) -> str:
        """The task's name: the position task's, or ``pose`` / ``position+axis``."""
        if self.orientation is None:
            return self.task
        return "pose" if self.orientation.kind == "pose" else "position+axis"

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, n={self.n}, m={self.m}, task={self.task_name!r})"
