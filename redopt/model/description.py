"""A robot as validated plain values, before any model is built (no Pinocchio here)."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from redopt.model.dh import END_EFFECTOR_FRAME, DHRow, LinkInertia
from redopt.model.limits import JointLimits

#: The most joints of a URDF redopt builds (raise with REDOPT_MAX_JOINTS for a real robot).
MAX_JOINTS = 64
#: Rows of the frame's linear velocity that make up each kind of task.
TASK_ROWS: dict[str, tuple[int, ...]] = {
    "position_xy": (0, 1),
    "position": (0, 1, 2),
}


@dataclass(frozen=True)
class RobotDescription:
    """Everything needed to build a :class:`Robot`, as validated plain values.

    Exactly one of ``dh`` (with ``links``) and ``urdf`` is given.

    Attributes:
        name: Robot name.
        limits: Limits of all joints, frozen ones included; None takes a URDF's limits.
        limit_overrides: A URDF robot's limits from its robot file, by 1-based joint
            number or name: (range or None, velocity or None, torque or None).
        gravity: Gravity vector in the base frame [m/s^2].
        task: Kind of task coordinates (``position_xy`` or ``position``).
        dh: Standard DH table.
        links: Link inertias in their DH frames.
        urdf: URDF file.
        end_effector: Frame whose position is the task (URDF robots).
        frozen: Joints held fixed, by 0-based index (or URDF joint name), with
            their values [rad or m].
        armature: Reflected rotor inertia of every joint, frozen ones included
            [kg m^2], added to the diagonal of M(q); None for none.
        continuous: 0-based indices of a URDF's continuous joints (set while building):
            their range may be unbounded.
        base: A URDF frame above which no joint moves (None: the root).
        locked: 0-based indices of the joints locked off the chain (set while building).
        joint_names: A DH robot's joint names (None: ``joint1`` ..); a URDF names its own.
    """

    name: str
    limits: JointLimits | None
    gravity: np.ndarray
    task: str
    dh: tuple[DHRow, ...] | None = None
    links: tuple[LinkInertia, ...] | None = None
    urdf: Path | None = None
    end_effector: str = END_EFFECTOR_FRAME
    frozen: dict[int | str, float] = field(default_factory=dict)
    armature: tuple[float, ...] | None = None
    limit_overrides: dict = field(default_factory=dict)
    continuous: tuple[int, ...] = ()
    base: str | None = None
    locked: tuple[int, ...] = ()
    joint_names: tuple[str, ...] | None = None


def check_frozen(frozen: dict, limits: JointLimits, names: list[str]) -> None:
    """A ValueError unless every frozen joint exists, one joint moves, and each is in range.

    Args:
        frozen: Held joints by 0-based index, with their values [rad or m].
        limits: Limits of all joints, frozen ones included.
        names: The names of all joints, in order.
    """
    count = len(names)
    for index in frozen:
        if not 0 <= index < count:
            raise ValueError(f"frozen joint {index + 1} is not in 1..{count}")
    if len(frozen) >= count:
        raise ValueError("every joint is frozen; at least one must move")
    for index, value in frozen.items():
        low, high = limits.position_lower[index], limits.position_upper[index]
        if not low - 1e-9 <= value <= high + 1e-9:
            raise ValueError(
                f"frozen joint {index + 1} ('{names[index]}') is held at {value:g}, outside "
                f"its range [{low:g}, {high:g}]"
            )


def joint_budget() -> int:
    """The joint budget: REDOPT_MAX_JOINTS if set to a positive integer, else MAX_JOINTS."""
    text = os.environ.get("REDOPT_MAX_JOINTS", "")
    return int(text) if text.isdigit() and int(text) > 0 else MAX_JOINTS


def check_joint_count(count: int, what: str) -> None:
    """A ValueError if a model of ``count`` joints is over the budget (a DH table's rows)."""
    budget = joint_budget()
    if count > budget:
        raise ValueError(
            f"{what} has {count} joints; redopt builds models of up to {budget} joints (its "
            "planners slow down with the joints' number cubed). If this is a real robot, set "
            "REDOPT_MAX_JOINTS to a larger budget"
        )
