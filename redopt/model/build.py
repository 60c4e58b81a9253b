"""From a robot description (plain values) to a :class:`Robot`."""

from __future__ import annotations

import dataclasses
import os
import sys
import tempfile
from pathlib import Path

import numpy as np
import pinocchio as pin

from redopt.model.description import RobotDescription, check_frozen, check_joint_count
from redopt.model.dh_model import build_dh_model
from redopt.model.robot import JointLimits, Robot, frame_id
from redopt.model.urdf_check import check_urdf

#: The largest URDF file read [bytes].
MAX_URDF_BYTES = 32 * 2**20


def _urdf_model(path: Path) -> pin.Model:
    """Pinocchio's model of a URDF file; a ValueError with the parser's first error line.

    The URDF parser writes its errors to the process's stderr (file
    descriptor 2): they are captured, so that the user sees one message.
    """
    if not path.is_file():
        raise ValueError(f"{path} is not a regular file")
    if path.stat().st_size > MAX_URDF_BYTES:
        raise ValueError(f"{path} is larger than {MAX_URDF_BYTES // 2**20} MiB")
    with tempfile.TemporaryFile() as captured:
        sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(captured.fileno(), 2)
        try:
            model = pin.buildModelFromUrdf(str(path))
            failure = None
        except (ValueError, RuntimeError) as exc:
            failure = str(exc).strip().rstrip(".")
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        captured.seek(0)
        lines = [line.strip() for line in captured.read().decode(errors="replace").splitlines()]
    if failure is None:
        return model
    errors = [line.removeprefix("Error:").strip() for line in lines if line.startswith("Error:")]
    detail = f" (the URDF parser says: {errors[0][:200]})" if errors else ""
    raise ValueError(f"{path} is not a valid URDF model{detail}")


#: The suffix of a Pinocchio model saved as text (``Model.saveToString``), read as a URDF is.
PINOCCHIO_SUFFIX = ".pinocchio"


def _saved_model(path: Path) -> pin.Model:
    """A Pinocchio model saved by ``Model.saveToString``, within the joint budget."""
    if not path.is_file():
        raise ValueError(f"{path} is not a regular file")
    if path.stat().st_size > MAX_URDF_BYTES:
        raise ValueError(f"{path} is larger than {MAX_URDF_BYTES // 2**20} MiB")
    model = pin.Model()
    try:
        model.loadFromString(path.read_text())
    except (ValueError, RuntimeError, UnicodeDecodeError):
        raise ValueError(f"{path} is not a Pinocchio model saved as text") from None
    check_joint_count(model.njoints - 1, str(path))
    if any(inertia.mass < 0 for inertia in model.inertias):
        raise ValueError(f"{path}: a body of the model has a negative mass")
    return model


#: Pinocchio's continuous joints (an angle stored as cos, sin) and the revolute joint of each.
_CONTINUOUS = {
    "JointModelRUBX": pin.JointModelRX,
    "JointModelRUBY": pin.JointModelRY,
    "JointModelRUBZ": pin.JointModelRZ,
}


def with_angles(model: pin.Model) -> tuple[pin.Model, list[int]]:
    """The model with every continuous joint as a revolute joint without range.

    Pinocchio stores a continuous joint's angle as (cos, sin), two position
    coordinates for one velocity; redopt's joint paths need one angle per
    joint. The rebuilt model has the same joints, bodies and frames, in the
    same order. Returns it and the 0-based indices of the joints replaced.
    """
    replaced = []
    rebuilt = pin.Model()
    rebuilt.name = model.name
    rebuilt.gravity = model.gravity
    for j in range(1, model.njoints):
        joint = model.joints[j]
        name = joint.shortname()
        v = joint.idx_v
        if name in _CONTINUOUS:
            joint_model = _CONTINUOUS[name]()
        elif name == "JointModelRevoluteUnboundedUnaligned":
            joint_model = pin.JointModelRevoluteUnaligned(np.asarray(joint.extract().axis))
        else:
            joint_model = joint
        if joint_model is not joint:
            replaced.append(j - 1)
            lower, upper = np.array([-np.inf]), np.array([np.inf])
        else:
            lower = model.lowerPositionLimit[joint.idx_q : joint.idx_q + joint.nq]
            upper = model.upperPositionLimit[joint.idx_q : joint.idx_q + joint.nq]
        new_id = rebuilt.addJoint(
            model.parents[j],
            joint_model,
            model.jointPlacements[j],
            model.names[j],
            model.effortLimit[v : v + joint.nv],
            model.velocityLimit[v : v + joint.nv],
            lower,
            upper,
        )
        rebuilt.appendBodyToJoint(new_id, model.inertias[j], pin.SE3.Identity())
    for frame in list(model.frames)[1:]:  # frame 0, the universe, is in every model
        rebuilt.addFrame(pin.Frame(frame), False)
    return rebuilt, replaced


def _urdf_limits(model: pin.Model, description: RobotDescription) -> JointLimits:
    """A URDF model's joint limits, with the robot file's ``joints`` entries over them.

    Entries are keyed by 1-based joint number or by joint name. Every active
    joint must end with a finite range and positive velocity and torque limits.
    """
    lower = model.lowerPositionLimit.copy()
    upper = model.upperPositionLimit.copy()
    velocity = model.velocityLimit.copy()
    torque = model.effortLimit.copy()
    names = list(model.names)[1:]
    acceleration = np.full(model.nq, np.inf)
    for key, (position, speed, effort, *rest) in description.limit_overrides.items():
        if isinstance(key, str) and not key.isdigit():
            if key not in names:
                raise ValueError(
                    f"field 'joints': no joint named {key!r}; the joints are {', '.join(names)}"
                )
            index = names.index(key)
        else:
            index = int(key) - 1
            if not 0 <= index < model.nq:
                raise ValueError(f"field 'joints': joint {key} is not in 1..{model.nq}")
        if position is not None:
            lower[index], upper[index] = position
        if speed is not None:
            velocity[index] = speed
        if effort is not None:
            torque[index] = effort
        if rest and rest[0] is not None:
            acceleration[index] = rest[0]
    for index in range(model.nq):
        if index in description.frozen:
            continue  # a frozen joint needs no limits
        missing = []
        unbounded = index in description.continuous and np.isinf(lower[index])
        if not unbounded and not (
            np.isfinite(lower[index]) and np.isfinite(upper[index]) and lower[index] < upper[index]
        ):
            missing.append("position")
        if not (np.isfinite(velocity[index]) and velocity[index] > 0):
            missing.append("velocity")
        if not (np.isfinite(torque[index]) and torque[index] > 0):
            missing.append("torque")
        if missing:
            fields = ", ".join(f"{f}: ..." for f in missing)
            raise ValueError(
                f"joint {index + 1} ('{names[index]}'): the URDF gives no usable "
                f"{' or '.join(missing)} limit; give it in the robot file, e.g. joints: "
                f"{{{names[index]}: {{{fields}}}}}, or freeze the joint"
            )
    return JointLimits(lower, upper, velocity, torque, acceleration)


def _joint_index(model: pin.Model, key: int | str, field: str) -> int:
    """The 0-based index of a joint given by 0-based index or by name."""
    if isinstance(key, str):
        names = list(model.names)[1:]
        if key not in names:
            import difflib

            close = difflib.get_close_matches(key, names, n=3)
            hint = f" (did you mean {', '.join(map(repr, close))}?)" if close else ""
            raise ValueError(f"field '{field}': no joint named {key!r}{hint}")
        return names.index(key)
    return key


def _lock_off_chain(model: pin.Model, description: RobotDescription) -> RobotDescription:
    """Freeze every joint off the chain from the base to the end-effector frame.

    A URDF may be a tree (two arms on a torso, an arm on a mobile base, a hand
    with fingers): the task moves only the joints between the base (the
    root, or the frame ``base``) and the end effector. The others are locked
    at their ``frozen`` value, else at 0 (clipped into their range); frozen
    joints may be given by name. ``locked`` lists those redopt locked itself.
    """
    frozen = {_joint_index(model, k, "frozen"): v for k, v in description.frozen.items()}
    frame = frame_id(model, description.end_effector)
    if frame >= len(model.frames):  # the robot's own error lists the frames
        return dataclasses.replace(description, frozen=frozen)
    chain = set()
    joint = model.frames[frame].parentJoint
    while joint > 0:
        chain.add(joint - 1)
        joint = model.parents[joint]
    if description.base is not None:
        base = _frame_or_error(model, description.base, "kinematics.urdf.base")
        above = set()
        joint = model.frames[base].parentJoint
        while joint > 0:
            above.add(joint - 1)
            joint = model.parents[joint]
        if not above <= chain:
            raise ValueError(
                f"field 'kinematics.urdf.base': frame {description.base!r} is not on the chain "
                f"from the root to {description.end_effector!r}"
            )
        chain -= above
    locked = {}
    for index in range(model.nq):
        if index in chain or index in frozen:
            continue
        lower, upper = model.lowerPositionLimit[index], model.upperPositionLimit[index]
        locked[index] = float(np.clip(0.0, lower, upper)) if lower <= upper else 0.0
    return dataclasses.replace(description, frozen=frozen | locked, locked=tuple(sorted(locked)))


def _frame_or_error(model: pin.Model, name: str, field: str) -> int:
    frame = frame_id(model, name)
    if frame >= len(model.frames):
        raise ValueError(
            f"field '{field}': no frame named {name!r} (`redopt inspect` lists the frames)"
        )
    return frame


def build_robot(description: RobotDescription) -> Robot:
    """Build the Pinocchio model of a description, freeze joints, wrap it.

    Frozen joints are removed with ``pinocchio.buildReducedModel`` at their
    given values, so the returned robot has only the active joints.
    """
    if description.dh is not None:
        check_joint_count(len(description.dh), "the DH table")
        model = build_dh_model(
            description.name, list(description.dh), list(description.links), description.joint_names
        )
    elif description.urdf is not None:
        saved = Path(description.urdf).suffix == PINOCCHIO_SUFFIX
        facts = None
        if not saved and Path(description.urdf).is_file():
            facts = check_urdf(Path(description.urdf))
        loaded = (
            _saved_model(Path(description.urdf)) if saved else _urdf_model(Path(description.urdf))
        )
        model, continuous = with_angles(loaded)
        description = dataclasses.replace(description, continuous=tuple(continuous))
    else:
        raise ValueError("a robot description needs a DH table or a URDF file")
    model.gravity.linear = np.asarray(description.gravity, dtype=float)
    for joint_id in range(1, model.njoints):
        joint = model.joints[joint_id]
        if joint.nq != 1 or joint.nv != 1:
            kind = joint.shortname().removeprefix("JointModel")
            raise ValueError(
                f"joint {joint_id} ('{model.names[joint_id]}') is a {kind} joint, with "
                f"{joint.nq} position coordinates and {joint.nv} velocities: redopt supports "
                "joints of one coordinate (revolute, continuous, prismatic)"
            )
    if model.nq != model.njoints - 1:
        raise ValueError("only serial chains of one-degree-of-freedom joints are supported")

    if description.urdf is not None:
        description = _lock_off_chain(model, description)
    limits = description.limits or _urdf_limits(model, description)
    if len(limits.torque) != model.nq:
        raise ValueError(f"{len(limits.torque)} joint limits for a model of {model.nq} joints")
    active = np.ones(model.nq, dtype=bool)
    full_names = list(model.names)[1:]
    check_frozen(description.frozen, limits, full_names)
    if description.urdf is not None and facts is not None:
        held = set(description.frozen) | set(description.locked)
        for index, name in enumerate(full_names):
            if name in facts.mimic and index not in held:
                raise ValueError(
                    f"joint {index + 1} ('{name}') mimics joint '{facts.mimic[name]}': redopt "
                    "does not model mimic joints (it would plan it as a free joint). Freeze it "
                    f"(frozen: {{{index + 1}: VALUE}}) or remove its <mimic> tag"
                )
    full_model = model
    if description.frozen:
        reference = pin.neutral(model)
        for index, value in description.frozen.items():
            reference[index] = value
            active[index] = False
        locked = [index + 1 for index in sorted(description.frozen)]  # joint 0 is the universe
        model = pin.buildReducedModel(model, locked, reference)
    if description.armature is not None:
        if len(description.armature) != len(active):
            count = len(description.armature)
            raise ValueError(f"{count} armature values for {len(active)} joints")
        # Set on the reduced model, so that frozen joints drop their values.
        full_model.armature = np.asarray(description.armature, float)
        model.armature = np.asarray(description.armature, float)[active]
    robot = Robot(
        description.name,
        model,
        description.end_effector,
        description.task,
        limits.of_joints(active),
    )
    #: The robot file's 1-based number of each active joint (frozen ones are skipped).
    robot.joint_numbers = [int(i) + 1 for i in np.flatnonzero(active)]
    #: 1-based numbers of the joints off the base-to-end-effector chain, locked by redopt.
    robot.locked_joints = [index + 1 for index in description.locked]
    robot.locked_names = [full_names[index] for index in description.locked]
    #: The robot file's whole model (frozen joints included) and its joint names, in order.
    robot.full_model = full_model
    robot.full_joint_names = full_names
    #: The fixed position of each frozen or locked joint [rad or m], by 0-based index.
    robot.frozen_positions = {int(i): float(v) for i, v in sorted(description.frozen.items())}
    return robot
