"""Schema of robot files (``robots/*.yaml``).

A robot file gives the kinematics (a standard DH table, or a URDF file and an
end-effector frame), the inertia of each link, the limits of each joint, the
gravity vector, the kind of task coordinates, and the joints to freeze.

DH convention: the transform from frame i-1 to frame i is
``T_i = Rz(theta_i + offset) Tz(d) Tx(a) Rx(alpha)``; joint i turns about the
z axis of frame i-1; link i's centre of mass and inertia are given in frame i
(the frame at the link's far end). Units: m, rad, kg, kg m^2, rad/s, Nm.

Example::

    name: planar3r
    kinematics:
      dh:
        - {a: 0.5, alpha: 0, d: 0}
        - {a: 0.5, alpha: 0, d: 0}
        - {a: 0.5, alpha: 0, d: 0}
    links:
      - rod: {length: 0.5, mass: 1.0}
      - {mass: 1.0, com: [-0.25, 0, 0], inertia: {ixx: 0, iyy: 0.0208, izz: 0.0208}}
      - rod: {length: 0.5, mass: 1.0}
    joints:               # URDF robots may leave this out to use the URDF's limits
      - {position: [-pi, pi], velocity: 10, torque: 20}
      - ...
    gravity: [0, 0, -9.81]
    task: position_xy
    frozen: {}            # e.g. {6: 0.0}: joint 6 (1-based) held at 0 rad
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Discriminator, Field, Tag, model_validator

from redopt.config.common import (
    Distance,
    FileReference,
    Inertia,
    JointAcceleration,
    JointSpeed,
    JointTorque,
    Length,
    Mass,
    Name,
    Number,
    StrictModel,
)
from redopt.model.description import RobotDescription
from redopt.model.dh import DHRow, LinkInertia
from redopt.model.limits import JointLimits


class DHRowSpec(StrictModel):
    """One standard DH row: a [m], alpha [rad], d [m], offset on theta [rad]."""

    a: Distance
    alpha: Number
    d: Distance
    offset: Number = 0.0


class URDFSpec(StrictModel):
    """A URDF and the end-effector frame whose position is the task.

    The URDF is ``file`` (relative to the robot file) or ``example_robot_data``,
    a path inside the robots folder of the example-robot-data package
    (``pip install example-robot-data``), e.g. ``panda_description/urdf/panda.urdf``.
    A ``file`` with the suffix ``.pinocchio`` is a Pinocchio model saved as
    text (``Model.saveToString``; what ``redopt.robot_from_model`` keeps).
    """

    file: FileReference | None = None
    example_robot_data: FileReference | None = None
    end_effector: str
    #: A frame of the URDF above which no joint moves (default: the root).
    base: str | None = None

    @model_validator(mode="after")
    def _one_source(self) -> URDFSpec:
        if (self.file is None) == (self.example_robot_data is None):
            raise ValueError("give exactly one of 'file' and 'example_robot_data'")
        return self


class KinematicsSpec(StrictModel):
    """Kinematics: exactly one of ``dh`` and ``urdf``."""

    dh: list[DHRowSpec] | None = Field(default=None, min_length=1)
    urdf: URDFSpec | None = None

    @model_validator(mode="after")
    def _one_source(self) -> KinematicsSpec:
        if (self.dh is None) == (self.urdf is None):
            raise ValueError("give exactly one of 'dh' (a DH table) and 'urdf'")
        return self


class RodSpec(StrictModel):
    """Uniform thin rod along the x axis of the DH frame: I = m l^2 / 12."""

    length: Length
    mass: Mass


class InertiaTensorSpec(StrictModel):
    """Inertia tensor about the centre of mass [kg m^2]."""

    ixx: Annotated[Inertia, Field(ge=0)]
    iyy: Annotated[Inertia, Field(ge=0)]
    izz: Annotated[Inertia, Field(ge=0)]
    ixy: Inertia = 0.0
    ixz: Inertia = 0.0
    iyz: Inertia = 0.0

    def matrix(self) -> np.ndarray:
        """The symmetric 3x3 tensor [kg m^2]."""
        return np.array(
            [
                [self.ixx, self.ixy, self.ixz],
                [self.ixy, self.iyy, self.iyz],
                [self.ixz, self.iyz, self.izz],
            ]
        )

    @model_validator(mode="after")
    def _physical(self) -> InertiaTensorSpec:
        eigenvalues = np.linalg.eigvalsh(self.matrix())
        tol = 1e-12 * max(1.0, float(np.max(np.abs(eigenvalues))))
        if eigenvalues[0] < -tol:
            raise ValueError("the inertia tensor is not positive semi-definite")
        a, b, c = eigenvalues
        if a + b < c - tol:
            raise ValueError("the principal moments violate the triangle inequality")
        return self


class LinkSpec(StrictModel):
    """Inertia of one link: a uniform ``rod``, or mass, com and inertia."""

    rod: RodSpec | None = None
    mass: Mass | None = None
    com: list[Distance] | None = Field(default=None, min_length=3, max_length=3)
    inertia: InertiaTensorSpec | None = None

    @model_validator(mode="after")
    def _complete(self) -> LinkSpec:
        explicit = (self.mass, self.com, self.inertia)
        if self.rod is not None:
            if any(value is not None for value in explicit):
                raise ValueError("give either 'rod' or 'mass', 'com' and 'inertia', not both")
        elif any(value is None for value in explicit):
            raise ValueError("give 'rod: {length, mass}', or all of 'mass', 'com' and 'inertia'")
        return self

    def to_inertia(self) -> LinkInertia:
        """Plain inertia in the DH frame."""
        if self.rod is not None:
            return LinkInertia.uniform_rod(self.rod.length, self.rod.mass)
        return LinkInertia(self.mass, np.array(self.com, float), self.inertia.matrix())


class JointSpec(StrictModel):
    """Limits of one joint: position range [rad], velocity [rad/s], torque [Nm].

    A DH robot's joints need ``velocity`` and ``torque`` (but frozen ones);
    the range defaults to [-pi, pi]. A URDF robot's joint takes whatever is
    not given from the URDF.
    """

    position: tuple[Number, Number] | None = None
    velocity: JointSpeed | None = None
    torque: JointTorque | None = None
    #: Bound on |qdd| [rad/s^2] (m/s^2 for a prismatic joint), used with
    #: ``limits.acceleration: true`` in a task; none by default (URDFs give none).
    acceleration: JointAcceleration | None = None
    #: A DH joint's name in exports and tables (default ``joint<i>``), e.g. the
    #: URDF's ``shoulder_pan_joint``; a URDF robot's joints have the URDF's names.
    name: str | None = Field(default=None, min_length=1, pattern=r"^[A-Za-z_][\w./-]*$")

    @model_validator(mode="after")
    def _ordered(self) -> JointSpec:
        if self.position is not None and not self.position[0] < self.position[1]:
            raise ValueError(
                f"position range {list(self.position)} is inverted or empty; "
                "expected [lower, upper] with lower < upper"
            )
        return self


def _joints_kind(value: Any) -> str:
    return "joints by key" if isinstance(value, dict) else "joints list"


#: ``joints``: a list from joint 1 on, or (URDF robots) a mapping by number or name;
#: tags keep errors readable.
Joints = Annotated[
    Annotated[list[JointSpec], Tag("joints list")]
    | Annotated[dict[int | str, JointSpec], Tag("joints by key")],
    Discriminator(_joints_kind),
]


class RobotFile(StrictModel):
    """A robot file."""

    name: Name
    description: str = ""
    kinematics: KinematicsSpec
    links: list[LinkSpec] | None = None
    joints: Joints | None = Field(default=None, min_length=1)
    gravity: tuple[Number, Number, Number] = (0.0, 0.0, -9.81)
    task: Literal["position_xy", "position"]
    frozen: dict[int | str, Number] = Field(default_factory=dict)
    #: Reflected rotor inertia per joint [kg m^2] (gear ratio^2 x motor inertia),
    #: added to M(q)'s diagonal: one number for all joints, or one per joint.
    armature: Number | list[Number] | None = None

    @model_validator(mode="after")
    def _consistent(self) -> RobotFile:
        if self.kinematics.dh is not None:
            if self.links is None or self.joints is None:
                raise ValueError("a DH robot needs 'links' and 'joints' (one per DH row)")
            if len(self.links) != len(self.kinematics.dh):
                raise ValueError(f"{len(self.kinematics.dh)} DH rows but {len(self.links)} links")
            if not isinstance(self.joints, list):
                raise ValueError("a DH robot lists its joints, one per DH row")
            if len(self.joints) != len(self.kinematics.dh):
                raise ValueError(f"{len(self.kinematics.dh)} DH rows but {len(self.joints)} joints")
            for number, joint in enumerate(self.joints, start=1):
                missing = [f for f in ("velocity", "torque") if getattr(joint, f) is None]
                if missing and number not in self.frozen:
                    raise ValueError(
                        f"joint {number} needs {' and '.join(missing)} (only frozen joints "
                        "may leave them out)"
                    )
        elif self.links is not None:
            raise ValueError("a URDF robot takes its inertias from the URDF: remove 'links'")
        if self.kinematics.dh is None:  # a URDF robot: the builder checks the numbers
            specs = self.joints.values() if isinstance(self.joints, dict) else self.joints or []
            if any(spec.name is not None for spec in specs):
                raise ValueError("a URDF robot's joints have the URDF's names: remove 'name'")
            return self
        given = [joint.name for joint in self.joints if joint.name is not None]
        if len(set(given)) != len(given):
            raise ValueError(f"joint names repeat: {given}")
        names = [joint for joint in self.frozen if isinstance(joint, str)]
        if names:
            raise ValueError(
                f"a DH robot's frozen joints are numbers (1-based), not names: {names[0]!r}"
            )
        n_joints = len(self.joints)
        for joint in self.frozen:
            if not 1 <= joint <= n_joints:
                raise ValueError(f"frozen joint {joint} is not in 1..{n_joints}")
        if isinstance(self.armature, list) and len(self.armature) != n_joints:
            raise ValueError(
                f"armature has {len(self.armature)} values for {n_joints} joints: give one "
                "number, or one per joint"
            )
        values = self.armature if isinstance(self.armature, list) else [self.armature or 0.0]
        if any(value < 0 for value in values):
            raise ValueError("armature values must be >= 0 [kg m^2]")
        if len(self.frozen) >= n_joints:
            raise ValueError("every joint is frozen; at least one must move")
        return self

    def _armature(self) -> tuple[float, ...] | None:
        if self.armature is None:
            return None
        if isinstance(self.armature, list):
            return tuple(float(v) for v in self.armature)
        count = len(self.kinematics.dh) if self.kinematics.dh is not None else None
        if count is None:
            raise ValueError("a URDF robot takes armature as one value per joint")
        return (float(self.armature),) * count

    def to_description(self, urdf_path: Path | None = None) -> RobotDescription:
        """Plain description; ``urdf_path`` is the resolved URDF of a URDF robot."""
        limits, overrides = None, {}
        if self.kinematics.dh is not None:
            ranges = [j.position or (-np.pi, np.pi) for j in self.joints]
            # A frozen joint's missing velocity and torque are never used.
            limits = JointLimits(
                position_lower=np.array([r[0] for r in ranges], float),
                position_upper=np.array([r[1] for r in ranges], float),
                velocity=np.array([j.velocity or 1.0 for j in self.joints], float),
                torque=np.array([j.torque or 1.0 for j in self.joints], float),
                acceleration=np.array(
                    [np.inf if j.acceleration is None else j.acceleration for j in self.joints],
                    float,
                ),
            )
        elif self.joints is not None:
            items = (
                enumerate(self.joints, start=1)
                if isinstance(self.joints, list)
                else self.joints.items()
            )
            overrides = {
                key: (
                    None if spec.position is None else tuple(spec.position),
                    spec.velocity,
                    spec.torque,
                    spec.acceleration,
                )
                for key, spec in items
            }
        common = dict(
            name=self.name,
            limits=limits,
            limit_overrides=overrides,
            gravity=np.array(self.gravity, float),
            task=self.task,
            frozen={
                (joint - 1 if isinstance(joint, int) else joint): value
                for joint, value in self.frozen.items()
            },
            armature=self._armature(),
        )
        if self.kinematics.dh is not None:
            return RobotDescription(
                dh=tuple(DHRow(r.a, r.alpha, r.d, r.offset) for r in self.kinematics.dh),
                links=tuple(link.to_inertia() for link in self.links),
                joint_names=tuple(
                    joint.name or f"joint{i}" for i, joint in enumerate(self.joints, start=1)
                ),
                **common,
            )
        urdf = self.kinematics.urdf
        return RobotDescription(
            urdf=urdf_path, end_effector=urdf.end_effector, base=urdf.base, **common
        )
