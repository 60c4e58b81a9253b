"""Pinocchio models from standard Denavit-Hartenberg tables.

Convention (standard DH): the transform from frame i-1 to frame i is
T_i = Rz(theta_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i), where joint i turns
about the z axis of frame i-1. Link i is rigidly attached to frame i, and its
centre of mass and inertia are given in frame i.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

END_EFFECTOR_FRAME = "end_effector"


@dataclass(frozen=True)
class DHRow:
    """One row of a standard DH table: a [m], alpha [rad], d [m], offset [rad]."""

    a: float
    alpha: float
    d: float
    offset: float = 0.0

    def fixed_transform(self) -> pin.SE3:
        """Rz(offset) Tz(d) Tx(a) Rx(alpha): frame i in joint i's rotating frame."""
        ca, sa = np.cos(self.alpha), np.sin(self.alpha)
        co, so = np.cos(self.offset), np.sin(self.offset)
        rot_offset = np.array([[co, -so, 0.0], [so, co, 0.0], [0.0, 0.0, 1.0]])
        rot_alpha = np.array([[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]])
        translation = rot_offset @ np.array([self.a, 0.0, self.d])
        return pin.SE3(rot_offset @ rot_alpha, translation)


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


def build_dh_model(
    name: str,
    rows: list[DHRow],
    links: list[LinkInertia],
    joint_names: tuple[str, ...] | list[str] | None = None,
) -> pin.Model:
    """Pinocchio model of a serial chain of revolute joints from a DH table.

    Args:
        name: Model name.
        rows: DH table, one row per joint, base to tip.
        links: Inertia of each link, in its DH frame.
        joint_names: The joints' names (None: ``joint1`` .. ``jointN``).

    Returns:
        A model with the named joints and an operational frame
        :data:`END_EFFECTOR_FRAME` at the origin of the last DH frame.
    """
    if len(rows) != len(links):
        raise ValueError(f"{len(rows)} DH rows but {len(links)} links")
    model = pin.Model()
    model.name = name
    parent, parent_frame = 0, 0
    placement = pin.SE3.Identity()
    for i, (row, link) in enumerate(zip(rows, links, strict=True), start=1):
        joint_name = joint_names[i - 1] if joint_names else f"joint{i}"
        joint_id = model.addJoint(parent, pin.JointModelRZ(), placement, joint_name)
        joint_frame = model.addJointFrame(joint_id, parent_frame)
        link_frame = row.fixed_transform()
        inertia_in_link = pin.Inertia(link.mass, np.asarray(link.com, float), link.inertia)
        model.appendBodyToJoint(joint_id, link_frame.act(inertia_in_link), pin.SE3.Identity())
        parent_frame = model.addBodyFrame(f"link{i}", joint_id, link_frame, joint_frame)
        parent, placement = joint_id, link_frame
    model.addFrame(
        pin.Frame(END_EFFECTOR_FRAME, parent, parent_frame, placement, pin.FrameType.OP_FRAME)
    )
    return model
