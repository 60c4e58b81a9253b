"""What a robot is, for a user bringing their own: joints, limits, frames, and f(q).

``redopt inspect ROBOT [--q ...]`` prints this report; it is how a user finds
the end-effector frame's name, the joints to freeze, and f(q0) to start a
path at (``path.start: auto`` takes it from q0 too).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from redopt.model.robot import Robot


@dataclass(frozen=True)
class JointReport:
    """One active joint: its number in the robot file (1-based), name, type and limits."""

    index: int
    name: str
    kind: str
    lower_rad: float
    upper_rad: float
    velocity: float
    torque: float


@dataclass(frozen=True)
class RobotReport:
    """A robot at a configuration q.

    Attributes:
        name: The robot's name.
        task: The task kind (position, position_xy, ...), with m coordinates.
        joints: The active joints.
        frames: Every frame of the model, by name.
        end_effector: The task frame's name.
        q: The configuration inspected [rad] (the middle of the ranges by default).
        position: f(q), the task coordinates [m].
        rotation: The task frame's orientation at q (3 x 3).
        singular_values: Of the task Jacobian J(q) [m/rad].
        idle_joints: Joints whose column of J(q) is zero at q, by the robot file's
            1-based number, with their angle at q.
        locked: Names of the joints of a tree URDF off the chain from the base to
            the end effector, which redopt locked.
    """

    name: str
    task: str
    m: int
    joints: list[JointReport]
    frames: list[str]
    end_effector: str
    q: np.ndarray
    position: np.ndarray
    rotation: np.ndarray
    singular_values: np.ndarray
    idle_joints: dict[int, float]
    locked: list[str] = field(default_factory=list)

    @property
    def rank(self) -> int:
        """The rank of J(q), to 1e-9 of its largest singular value."""
        largest = self.singular_values.max(initial=0.0)
        return int(np.sum(self.singular_values > 1e-9 * max(largest, 1e-300)))


def joint_kind(shortname: str, bounded: bool = True) -> str:
    """Pinocchio's joint type in words: ``JointModelRZ`` -> ``revolute z``.

    A revolute joint without range is a URDF ``continuous`` joint.
    """
    name = shortname.removeprefix("JointModel")
    kinds = {"R": "revolute" if bounded else "continuous", "P": "prismatic"}
    if len(name) == 2 and name[0] in kinds:
        return f"{kinds[name[0]]} {name[1].lower()}"
    if name.startswith(("RevoluteUnaligned", "PrismaticUnaligned")):
        return name.removesuffix("Unaligned").lower() + " (axis not along x, y or z)"
    return name


def inspect_robot(robot: Robot, q: np.ndarray | None = None) -> RobotReport:
    """The report of ``robot`` at ``q`` (default: the middle of each joint's range, 0 if none)."""
    limits = robot.limits
    bounded = np.isfinite(limits.position_lower) & np.isfinite(limits.position_upper)
    if q is None:
        middle = 0.5 * (
            np.where(bounded, limits.position_lower, 0.0)
            + np.where(bounded, limits.position_upper, 0.0)
        )
        q = np.where(bounded, middle, 0.0)  # a continuous joint at 0
    q = np.asarray(q, float)
    model = robot.model
    numbers = getattr(robot, "joint_numbers", list(range(1, robot.n + 1)))
    joints = [
        JointReport(
            index=numbers[i],
            name=model.names[i + 1],
            kind=joint_kind(model.joints[i + 1].shortname(), bounded=bool(bounded[i])),
            lower_rad=float(limits.position_lower[i]),
            upper_rad=float(limits.position_upper[i]),
            velocity=float(limits.velocity[i]),
            torque=float(limits.torque[i]),
        )
        for i in range(robot.n)
    ]
    position, jacobian = robot.kinematics(q)
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    rotation = data.oMf[robot.frame_id].rotation.copy()
    columns = np.linalg.norm(jacobian, axis=0)
    idle = [i for i in range(robot.n) if columns[i] < 1e-9 * max(columns.max(), 1e-300)]
    return RobotReport(
        name=robot.name,
        task=robot.task,
        m=robot.m,
        joints=joints,
        frames=[frame.name for frame in model.frames if frame.name != "universe"],
        end_effector=robot.end_effector_frame,
        q=q,
        position=position,
        rotation=rotation,
        singular_values=np.linalg.svd(jacobian, compute_uv=False),
        idle_joints={numbers[i]: float(q[i]) for i in idle},
        locked=list(getattr(robot, "locked_names", [])),
    )
