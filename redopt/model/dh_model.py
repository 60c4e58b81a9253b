"""Pinocchio models from standard Denavit-Hartenberg tables (:mod:`redopt.model.dh`)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from redopt.model.dh import END_EFFECTOR_FRAME, DHRow, LinkInertia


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
        link_frame = pin.SE3(row.fixed_transform())
        inertia_in_link = pin.Inertia(link.mass, np.asarray(link.com, float), link.inertia)
        model.appendBodyToJoint(joint_id, link_frame.act(inertia_in_link), pin.SE3.Identity())
        parent_frame = model.addBodyFrame(f"link{i}", joint_id, link_frame, joint_frame)
        parent, placement = joint_id, link_frame
    model.addFrame(
        pin.Frame(END_EFFECTOR_FRAME, parent, parent_frame, placement, pin.FrameType.OP_FRAME)
    )
    return model
