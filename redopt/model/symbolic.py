"""Symbolic (CasADi SX) kinematics and dynamics of a robot's Pinocchio model.

The redundancy schemes run their whole path integration inside CasADi (see
:mod:`redopt.redundancy.scheme`), so they need f(q), J(q) and M(q) as
expressions. These are built here from the same Pinocchio model that step 2
and the checks use, and tested against Pinocchio at random configurations.
Chains of revolute and prismatic joints (along x, y, z or an unaligned axis).
"""

from __future__ import annotations

import hashlib

import casadi as ca
import numpy as np

from redopt.model.robot import Robot

_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}


def _joint_axis(joint) -> tuple[np.ndarray, bool]:
    """The joint's axis in its frame, and whether it is prismatic."""
    name = joint.shortname().removeprefix("JointModel")
    if len(name) == 2 and name[0] in "RP" and name[1] in _AXES:
        return np.array(_AXES[name[1]]), name[0] == "P"
    if name in ("RevoluteUnaligned", "PrismaticUnaligned"):
        return np.asarray(joint.extract().axis, dtype=float), name.startswith("Prismatic")
    raise ValueError(
        f"joint type {name} is not supported: chains of revolute and prismatic joints only"
    )


def _rotation(axis: np.ndarray, angle: ca.SX) -> ca.SX:
    """Rotation by ``angle`` about a unit ``axis`` (Rodrigues)."""
    K = ca.DM([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return ca.DM.eye(3) + ca.sin(angle) * K + (1.0 - ca.cos(angle)) * (K @ K)


def model_fingerprint(robot: Robot) -> str:
    """Hash of everything the symbolic model depends on, to cache compiled functions."""
    model = robot.model
    digest = hashlib.sha1()
    for j in range(1, model.njoints):
        digest.update(model.joints[j].shortname().encode())
        digest.update(np.asarray(model.jointPlacements[j].homogeneous).tobytes())
        digest.update(np.asarray(model.inertias[j].toDynamicParameters()).tobytes())
        digest.update(str(model.parents[j]).encode())
    digest.update(np.asarray(model.armature, float).tobytes())
    digest.update(np.asarray(model.gravity.linear, float).tobytes())
    frame = model.frames[robot.frame_id]
    digest.update(np.asarray(frame.placement.homogeneous).tobytes())
    digest.update(str((frame.parentJoint, robot.rows)).encode())
    if robot.orientation is not None:
        digest.update(robot.orientation.fingerprint())
    digest.update(np.asarray(robot.limits.torque).tobytes())
    return digest.hexdigest()


def _cross(a: ca.SX, b: ca.SX) -> ca.SX:
    return ca.vertcat(
        a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    )


class RecursiveDynamics:
    """Recursive Newton-Euler inverse dynamics in CasADi SX, O(n), from a Pinocchio model.

    Bodies' velocities and accelerations go out from the base, forces come
    back, each in its joint's frame: (linear, angular) pairs, as Pinocchio
    orders them. Gravity enters as the base's acceleration -g. The
    expression is far smaller than the Lagrangian form's (whose Coriolis
    terms come from derivatives of M), which matters where second
    derivatives are taken (IPOPT's Hessians in collocation).
    """

    def __init__(self, robot: Robot) -> None:
        model = robot.model
        self.model = model
        self.joints = []
        for j in range(1, model.njoints):
            axis, prismatic = _joint_axis(model.joints[j])
            placement = model.jointPlacements[j]
            inertia = model.inertias[j]
            self.joints.append(
                (
                    model.parents[j],
                    model.joints[j].idx_v,
                    axis,
                    prismatic,
                    np.asarray(placement.rotation, float),
                    np.asarray(placement.translation, float),
                    float(inertia.mass),
                    np.asarray(inertia.lever, float),
                    np.asarray(inertia.inertia, float),
                )
            )
        self.gravity = np.asarray(model.gravity.linear, float)
        self.armature = np.asarray(model.armature, float)

    def _forward(self, q: ca.SX, qd: ca.SX, qdd: ca.SX, gravity: bool):
        """The forward pass: each joint frame's placement in its parent, velocity and acceleration.

        Returns (frames, velocities, accelerations), by joint number: (R, p) of
        the frame in its parent's, and spatial (linear, angular) pairs in the
        joint's own frame.
        """
        zero = ca.SX.zeros(3)
        base_acceleration = ca.DM(-self.gravity) if gravity else zero
        velocities = {0: (zero, zero)}
        accelerations = {0: (base_acceleration, zero)}
        frames = {}
        for number, joint in enumerate(self.joints, start=1):
            parent, index, axis, prismatic, rotation0, translation = joint[:6]
            axis_dm = ca.DM(axis)
            if prismatic:
                rotation = ca.DM(rotation0)
                offset = ca.DM(translation) + ca.DM(rotation0) @ axis_dm * q[index]
            else:
                rotation = ca.DM(rotation0) @ _rotation(axis, q[index])
                offset = ca.DM(translation)
            frames[number] = (rotation, offset)
            v_parent, w_parent = velocities[parent]
            a_parent, alpha_parent = accelerations[parent]
            # The parent's motion, at this joint's origin, in this joint's frame.
            w = rotation.T @ w_parent
            v = rotation.T @ (v_parent + _cross(w_parent, offset))
            alpha = rotation.T @ alpha_parent
            a = rotation.T @ (a_parent + _cross(alpha_parent, offset))
            if prismatic:
                joint_v, joint_w = axis_dm * qd[index], zero
                joint_a, joint_alpha = axis_dm * qdd[index], zero
            else:
                joint_v, joint_w = zero, axis_dm * qd[index]
                joint_a, joint_alpha = zero, axis_dm * qdd[index]
            v_new, w_new = v + joint_v, w + joint_w
            # a_i = X a_parent + S qdd + v_i x (S qd), with the motion cross product.
            a = a + joint_a + _cross(w_new, joint_v) + _cross(v_new, joint_w)
            alpha = alpha + joint_alpha + _cross(w_new, joint_w)
            velocities[number] = (v_new, w_new)
            accelerations[number] = (a, alpha)
        return frames, velocities, accelerations

    def point_acceleration(
        self, q: ca.SX, qd: ca.SX, qdd: ca.SX, joint: int, point: np.ndarray
    ) -> ca.SX:
        """The acceleration [m/s^2] of a point fixed in a joint's frame, in the base frame.

        J qdd + J' qd of that point, from the forward pass (gravity left out):
        a + alpha x p + w x (v + w x p) in the joint's frame, then rotated.
        """
        frames, velocities, accelerations = self._forward(q, qd, qdd, gravity=False)
        p = ca.DM(np.asarray(point, float))
        (v, w), (a, alpha) = velocities[joint], accelerations[joint]
        local = a + _cross(alpha, p) + _cross(w, v + _cross(w, p))
        rotation, number = ca.DM.eye(3), joint
        chain = []
        while number > 0:
            chain.append(frames[number][0])
            number = self.joints[number - 1][0]
        for step in reversed(chain):
            rotation = rotation @ step
        return rotation @ local

    def __call__(self, q: ca.SX, qd: ca.SX, qdd: ca.SX, gravity: bool = True) -> ca.SX:
        """Tau = M(q) qdd + c(q, qd) + g(q) [Nm] (without g if ``gravity`` is False)."""
        n = len(self.joints)
        frames, velocities, accelerations = self._forward(q, qd, qdd, gravity)
        forces = {}
        for number, joint in enumerate(self.joints, start=1):
            mass, lever, inertia = joint[6:]
            v_new, w_new = velocities[number]
            a, alpha = accelerations[number]
            centre, inertia_dm = ca.DM(lever), ca.DM(inertia)
            momentum = mass * (v_new + _cross(w_new, centre))
            angular = inertia_dm @ w_new + _cross(centre, momentum)
            linear_rate = mass * (a + _cross(alpha, centre))
            force = linear_rate + _cross(w_new, momentum)
            torque = (
                inertia_dm @ alpha
                + _cross(centre, linear_rate)
                + _cross(w_new, angular)
                + _cross(v_new, momentum)
            )
            forces[number] = [force, torque]
        tau = [None] * n
        for number in range(n, 0, -1):
            parent, index, axis, prismatic = self.joints[number - 1][:4]
            force, torque = forces[number]
            axis_dm = ca.DM(axis)
            projected = ca.dot(axis_dm, force if prismatic else torque)
            tau[index] = projected + self.armature[index] * qdd[index]
            if parent > 0:
                rotation, offset = frames[number]
                back = rotation @ force
                forces[parent][0] = forces[parent][0] + back
                forces[parent][1] = forces[parent][1] + rotation @ torque + _cross(offset, back)
        return ca.vertcat(*tau)


class SymbolicRobot:
    """f(q), J(q) and M(q) of a robot as CasADi expressions in a symbol q.

    Attributes:
        q: Joint position symbol, shape (n, 1).
        position: Task coordinates f(q), eq. (1.1), shape (m, 1): the position,
            then the orientation coordinates of an orientation task.
        jacobian: J(q), eq. (1.2), shape (m, n).
        mass_matrix: M(q), eq. (1.32), shape (n, n).
        gravity_torque: g(q), eq. (1.32), shape (n, 1).
        torque_limits: Nominal torque bounds [Nm], shape (n,).
    """

    def __init__(self, robot: Robot) -> None:
        model = robot.model
        n = model.nv
        if model.nq != n:
            raise ValueError("symbolic models need one position per joint (revolute joints)")
        q = ca.SX.sym("q", n)
        rotations: list[ca.SX] = [ca.SX.eye(3)] + [None] * n
        origins: list[ca.SX] = [ca.SX.zeros(3)] + [None] * n
        angular: list[ca.SX] = [ca.SX.zeros(3, n)] + [None] * n
        M = ca.SX.zeros(n, n)
        potential = ca.SX(0.0)
        for j in range(1, model.njoints):
            parent = model.parents[j]
            placement = model.jointPlacements[j]
            axis, prismatic = _joint_axis(model.joints[j])
            index = model.joints[j].idx_v
            frame_rotation = rotations[parent] @ ca.DM(placement.rotation)
            origin = origins[parent] + rotations[parent] @ ca.DM(placement.translation)
            jac_angular = ca.SX(angular[parent])
            if prismatic:  # slides the child along the axis; turns nothing
                rotation = frame_rotation
                origin = origin + frame_rotation @ ca.DM(axis) * q[index]
            else:
                rotation = frame_rotation @ _rotation(axis, q[index])
                jac_angular[:, index] = rotation @ ca.DM(axis)
            rotations[j], origins[j], angular[j] = rotation, origin, jac_angular
            inertia = model.inertias[j]
            centre = origin + rotation @ ca.DM(inertia.lever)
            jac_linear = ca.jacobian(centre, q)
            rotated = rotation @ ca.DM(inertia.inertia) @ rotation.T
            M += inertia.mass * (jac_linear.T @ jac_linear) + jac_angular.T @ rotated @ jac_angular
            potential -= inertia.mass * ca.dot(ca.DM(model.gravity.linear), centre)
        # Reflected rotor inertias (Pinocchio's armature) sit on the diagonal.
        M += ca.diag(ca.DM(np.asarray(model.armature, float)))
        frame = model.frames[robot.frame_id]
        joint = frame.parentJoint
        tip = origins[joint] + rotations[joint] @ ca.DM(frame.placement.translation)
        self.q = q
        self.position = tip[robot.rows]
        if robot.orientation is not None:
            tip_rotation = rotations[joint] @ ca.DM(frame.placement.rotation)
            self.position = ca.vertcat(self.position, robot.orientation.symbolic(tip_rotation))
        self.jacobian = ca.jacobian(self.position, q)
        self.mass_matrix = M
        #: Gravity torques g(q) = dU/dq, eq. (1.32) [Nm].
        self.gravity_torque = ca.gradient(potential, q)
        self.torque_limits = np.asarray(robot.limits.torque, dtype=float)
        self.n, self.m = n, robot.m
        self._robot, self._recursive = robot, None

    def coriolis_matrix(self, velocity: ca.SX) -> ca.SX:
        """S(q, v) from the Christoffel symbols: S v = c(q, v) and M' = S + S^T, eq. (1.34).

        With Mdot = sum_k dM/dq_k v_k and N = d(M v)/dq at fixed v,
        S = (Mdot + N - N^T) / 2; an expression in ``self.q`` and ``velocity``.
        """
        n, M = self.n, self.mass_matrix
        v = ca.SX.sym("v", n)
        rate = ca.reshape(ca.jacobian(ca.vec(M), self.q) @ v, n, n)
        coupling = ca.jacobian(M @ v, self.q)
        return ca.substitute(0.5 * (rate + coupling - coupling.T), v, velocity)

    def at(self, q: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
        """f, J and M at another expression q (e.g. after a step)."""
        values = ca.substitute([self.position, self.jacobian, self.mass_matrix], [self.q], [q])
        return values[0], values[1], values[2]

    def recursive_inverse_dynamics(self, q: ca.SX, velocity: ca.SX, acceleration: ca.SX) -> ca.SX:
        """Tau of eq. (1.32) by recursive Newton-Euler (:class:`RecursiveDynamics`) [Nm]."""
        if self._recursive is None:
            self._recursive = RecursiveDynamics(self._robot)
        return self._recursive(q, velocity, acceleration)

    def inverse_dynamics(self, q: ca.SX, velocity: ca.SX, acceleration: ca.SX) -> ca.SX:
        """Tau = M(q) qdd + c(q, qd) + g(q), eq. (1.32), at expressions q, qd, qdd [Nm].

        From the Lagrangian: c = Mdot qd - (1/2) d(qd^T M qd)/dq, with
        Mdot qd = (dM/dq . qd) qd; the same torques as Newton-Euler.
        """
        v = ca.SX.sym("v", self.n)
        M = self.mass_matrix
        coriolis = ca.jacobian(M @ v, self.q) @ v - 0.5 * ca.gradient(v.T @ M @ v, self.q)
        tau = M @ acceleration + coriolis + self.gravity_torque
        return ca.substitute(ca.substitute(tau, v, velocity), self.q, q)

    def task_point_acceleration(self, q: ca.SX, velocity: ca.SX, acceleration: ca.SX) -> ca.SX:
        """The task point's acceleration J qdd + J' qd [m/s^2], by the recursive forward pass.

        The same as ``J @ qdd + drift`` on the position rows, in a far smaller
        expression (no derivative of J), whose own derivatives stay cheap.
        """
        if self._recursive is None:
            self._recursive = RecursiveDynamics(self._robot)
        model, robot = self._robot.model, self._robot
        frame = model.frames[robot.frame_id]
        point = np.asarray(frame.placement.translation, float)
        return self._recursive.point_acceleration(
            q, velocity, acceleration, frame.parentJoint, point
        )

    def drift(self, q: ca.SX, velocity: ca.SX) -> ca.SX:
        """J'(q, v) v = (dJ/dq . v) v, eqs. (1.29)/(2.18), at expressions q and v."""
        jacobian_times_v = self.jacobian @ velocity
        term = ca.jacobian(jacobian_times_v, self.q) @ velocity
        return ca.substitute(term, self.q, q)


_SYMBOLIC_CACHE: dict[str, SymbolicRobot] = {}


def symbolic_robot(robot: Robot) -> SymbolicRobot:
    """The symbolic model of ``robot``, built once per distinct model.

    Step 1 (redundancy), collocation and the controllers all build their
    CasADi functions from this one model.
    """
    key = model_fingerprint(robot)
    if key not in _SYMBOLIC_CACHE:
        _SYMBOLIC_CACHE[key] = SymbolicRobot(robot)
    return _SYMBOLIC_CACHE[key]
