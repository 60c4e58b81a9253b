"""What a URDF file must be before Pinocchio builds it: a model size budget, sane inertias.

Pinocchio builds whatever it is given: a 200-joint chain took 1.7 GB and
ended in ``std::bad_alloc``; negative masses and inertias that no body can
have build, and then plan nonsense. These checks read the XML alone (fast,
bounded), so a bad file is an input error before anything is built.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from redopt.model.description import joint_budget

#: Links may be up to this many times the joints (fixed frames, sensors).
LINKS_PER_JOINT = 4
#: A negative principal moment down to this [kg m^2] is taken as rounding in the file.
INERTIA_ROUNDING = 1e-6


@dataclass(frozen=True)
class URDFFacts:
    """What the checks found that the model builder needs later."""

    #: Each mimic joint's name, and the joint it follows.
    mimic: dict[str, str]


def _number(text: str | None, what: str) -> float:
    try:
        value = float(text if text is not None else "nan")
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise ValueError(f"{what} is {text!r}, not a finite number")
    return value


def check_urdf(path: Path) -> URDFFacts:
    """Check a URDF file's size and inertias; a ValueError that says what is wrong.

    Raises:
        ValueError: More joints or links than the budget; a link whose mass
            is negative, or whose inertia matrix is not positive
            semi-definite; every link without mass.
    """
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as exc:
        raise ValueError(f"{path} is not a valid URDF model (not XML: {exc})") from None
    joints = root.findall("joint")
    links = root.findall("link")
    budget = joint_budget()
    moving = [j for j in joints if j.get("type") not in ("fixed", None)]
    if len(moving) > budget or len(links) > LINKS_PER_JOINT * budget:
        raise ValueError(
            f"{path} has {len(moving)} moving joints and {len(links)} links; redopt builds models "
            f"of up to {budget} joints and {LINKS_PER_JOINT * budget} links (its planners slow "
            "down with the joints' number cubed). If this is a real robot, set "
            "REDOPT_MAX_JOINTS to a larger budget"
        )
    total_mass = 0.0
    for link in links:
        inertial = link.find("inertial")
        if inertial is None:
            continue
        name = link.get("name", "?")
        mass_tag = inertial.find("mass")
        mass = 0.0 if mass_tag is None else _number(mass_tag.get("value"), f"link {name!r}'s mass")
        if mass < 0.0:
            raise ValueError(
                f"{path}: link {name!r} has mass {mass:g} kg; a mass cannot be negative"
            )
        total_mass += mass
        tensor = inertial.find("inertia")
        if tensor is None:
            continue
        keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
        ixx, ixy, ixz, iyy, iyz, izz = (
            _number(tensor.get(k, "0"), f"link {name!r}'s inertia {k}") for k in keys
        )
        matrix = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        moments = np.linalg.eigvalsh(matrix)
        smallest = float(moments[0])
        # URDF files round their inertias: a moment of -3.5e-8 kg m^2 is rounding, not a sign.
        if smallest < -max(INERTIA_ROUNDING, 1e-3 * float(np.abs(moments).max())):
            raise ValueError(
                f"{path}: link {name!r} has an inertia matrix with a negative principal moment "
                f"({smallest:.3g} kg m^2); no body has one: check the signs of its ixy, ixz, iyz"
            )
    if links and total_mass <= 0.0:
        raise ValueError(
            f"{path}: every link's mass is zero (or missing), so the robot has no dynamics: "
            "torques are all zero and the mass matrix is singular. Give the links their masses "
            "and inertias (a kinematics-only URDF cannot be planned under torque limits)"
        )
    mimic = {}
    for joint in moving:
        tag = joint.find("mimic")
        if tag is not None:
            mimic[joint.get("name", "?")] = tag.get("joint", "?")
    return URDFFacts(mimic=mimic)
