"""A robot file's model built here, independently of redopt's model code (tests only).

redopt's planner, its check and its exports share one model builder
(:mod:`redopt.model`): a bug there (a DH transform, a swapped URDF limit, a
frozen joint held at the wrong value) would be invisible to a check that
uses the same model. This module reads the robot file with PyYAML and
builds its model again:

- a URDF robot: Pinocchio's URDF parser on the file, every joint kept (the
  frozen ones are held at their values in the configuration), and the limits
  read from the URDF's ``<limit>`` tags with ElementTree, then the robot file's
  ``joints`` entries on top;
- a DH robot: the placements written out here from the table's a, alpha, d
  and offset (T = Rz(offset) Tz(d) Tx(a) Rx(alpha)), and the links' rods or
  tensors.

Supported: what the shipped robots and the tests' robots use (DH tables;
URDFs from a file or example-robot-data, revolute, continuous and prismatic
joints, ``frozen`` by number, ``joints`` by number); anything else raises.
"""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import yaml

from redopt.config.robots import example_robot_data_folder

TASK_ROWS = {"position_xy": [0, 1], "position": [0, 1, 2]}


@dataclass
class IndependentRobot:
    """A robot file's full model, its active joints and their limits.

    Attributes:
        model: Every joint of the file (frozen ones too).
        frame: The end-effector frame's id.
        rows: The task's position rows.
        active: Names of the active joints, in order.
        held: Each frozen joint's name and value [rad or m].
        lower, upper, velocity, torque: The active joints' limits.
    """

    model: pin.Model
    frame: int
    rows: list[int]
    active: list[str]
    held: dict[str, float]
    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    torque: np.ndarray

    def _index(self, name: str) -> int:
        return self.model.getJointId(name)

    def configuration(self, q_active: np.ndarray) -> np.ndarray:
        """The model's configuration: active angles, frozen values (continuous: cos, sin)."""
        angles = dict(zip(self.active, np.asarray(q_active, float), strict=True)) | self.held
        config = pin.neutral(self.model)
        for name, angle in angles.items():
            joint = self.model.joints[self._index(name)]
            if joint.nq == 2:  # continuous: (cos, sin)
                config[joint.idx_q : joint.idx_q + 2] = [math.cos(angle), math.sin(angle)]
            else:
                config[joint.idx_q] = angle
        return config

    @property
    def joints(self) -> list[str]:
        """Every joint's name, in the file's order (frozen ones included)."""
        return list(self.model.names)[1:]

    def full_torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """RNEA at rows of every joint's angle, rate and acceleration (an export's columns)."""
        return dataclasses.replace(self, active=self.joints, held={}).torques(q, qd, qdd)

    def _velocity_vector(self, values: np.ndarray) -> np.ndarray:
        vector = np.zeros(self.model.nv)
        for name, value in zip(self.active, np.asarray(values, float), strict=True):
            vector[self.model.joints[self._index(name)].idx_v] = value
        return vector

    def _active_rows(self) -> list[int]:
        return [self.model.joints[self._index(name)].idx_v for name in self.active]

    def position(self, q: np.ndarray) -> np.ndarray:
        """The task point at active angles q [m]."""
        data = self.model.createData()
        pin.framesForwardKinematics(self.model, data, self.configuration(q))
        return data.oMf[self.frame].translation[self.rows].copy()

    def torques(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """RNEA at the rows of q, qd, qdd (active joints; frozen ones at rest) [Nm]."""
        data = self.model.createData()
        rows = self._active_rows()
        out = []
        for qk, vk, ak in zip(np.atleast_2d(q), np.atleast_2d(qd), np.atleast_2d(qdd), strict=True):
            tau = pin.rnea(self.model, data, self.configuration(qk), self._velocity_vector(vk),
                           self._velocity_vector(ak))  # fmt: skip
            out.append(tau[rows])
        return np.array(out).reshape(np.shape(q))


#: The names a robot file's arithmetic may use ("pi/4", "(1 + sqrt(2))/2").
_MATH = {"pi": math.pi, "e": math.e, "sqrt": math.sqrt, "sin": math.sin, "cos": math.cos,
         "tan": math.tan}  # fmt: skip


def _number(value) -> float:
    if isinstance(value, str):  # the shipped files are trusted: eval without builtins
        return float(eval(value, {"__builtins__": {}}, _MATH))  # noqa: S307
    return float(value)


def _dh_model(data: dict) -> tuple[pin.Model, list[str], list[dict]]:
    model = pin.Model()
    parent, placement = 0, pin.SE3.Identity()
    joints = data["joints"]
    names = []
    for i, (row, link) in enumerate(zip(data["kinematics"]["dh"], data["links"], strict=True)):
        a, alpha = _number(row["a"]), _number(row["alpha"])
        d, offset = _number(row["d"]), _number(row.get("offset", 0.0))
        co, so, ca, sa = math.cos(offset), math.sin(offset), math.cos(alpha), math.sin(alpha)
        # Rz(offset) Tz(d) Tx(a) Rx(alpha), multiplied out.
        rotation = np.array([[co, -so * ca, so * sa], [so, co * ca, -co * sa], [0.0, sa, ca]])
        link_frame = pin.SE3(rotation, np.array([a * co, a * so, d]))
        name = joints[i].get("name") or f"joint{i + 1}"
        names.append(name)
        joint = model.addJoint(parent, pin.JointModelRZ(), placement, name)
        if "rod" in link:
            length, mass = _number(link["rod"]["length"]), _number(link["rod"]["mass"])
            com = np.array([-length / 2, 0.0, 0.0])
            tensor = np.diag([0.0, mass * length**2 / 12, mass * length**2 / 12])
        else:
            mass, com = _number(link["mass"]), np.array([_number(v) for v in link["com"]])
            t = {k: _number(v) for k, v in link["inertia"].items()}
            xy, xz, yz = t.get("ixy", 0.0), t.get("ixz", 0.0), t.get("iyz", 0.0)
            tensor = np.array([[t["ixx"], xy, xz], [xy, t["iyy"], yz], [xz, yz, t["izz"]]])
        model.appendBodyToJoint(joint, link_frame.act(pin.Inertia(mass, com, tensor)),
                                pin.SE3.Identity())  # fmt: skip
        parent, placement = joint, link_frame
    model.addFrame(pin.Frame("tip", parent, 0, placement, pin.FrameType.OP_FRAME))
    limits = [
        {
            "lower": _number(j.get("position", [-math.pi, math.pi])[0]),
            "upper": _number(j.get("position", [-math.pi, math.pi])[1]),
            "velocity": _number(j.get("velocity", 1.0)),
            "torque": _number(j.get("torque", 1.0)),
        }
        for j in joints
    ]
    return model, names, limits


def _urdf_limits(urdf: Path, names: list[str]) -> list[dict]:
    tags = {}
    for joint in ElementTree.parse(urdf).getroot().findall("joint"):  # not transmissions
        limit = joint.find("limit")
        kind = joint.get("type")
        values = {} if limit is None else {k: float(v) for k, v in limit.attrib.items()}
        continuous = kind == "continuous"
        tags[joint.get("name")] = {
            "lower": -math.inf if continuous else values.get("lower", 0.0),
            "upper": math.inf if continuous else values.get("upper", 0.0),
            "velocity": values.get("velocity", 0.0),
            "torque": values.get("effort", 0.0),
        }
    return [tags[name] for name in names]


def independent_robot(robot_file: Path | str) -> IndependentRobot:
    """The model of ``robot_file``, built without redopt's model code."""
    robot_file = Path(robot_file)
    data = yaml.safe_load(robot_file.read_text())
    kinematics = data["kinematics"]
    if "dh" in kinematics:
        model, names, limits = _dh_model(data)
        frame = model.getFrameId("tip")
    else:
        urdf_spec = kinematics["urdf"]
        if "base" in urdf_spec:
            raise NotImplementedError("a URDF base frame")
        if "file" in urdf_spec:
            urdf = (robot_file.parent / urdf_spec["file"]).resolve()
        else:
            urdf = example_robot_data_folder() / urdf_spec["example_robot_data"]
        model = pin.buildModelFromUrdf(str(urdf))
        names = list(model.names)[1:]
        limits = _urdf_limits(urdf, names)
        for key, spec in (
            (data.get("joints") or {}).items()
            if isinstance(data.get("joints"), dict)
            else enumerate(data.get("joints") or [], start=1)
        ):
            if not isinstance(key, int):
                raise NotImplementedError("joints by name")
            entry = limits[key - 1]
            for field, target in (("velocity", "velocity"), ("torque", "torque")):
                if field in spec:
                    entry[target] = _number(spec[field])
            if "position" in spec:
                entry["lower"], entry["upper"] = (_number(v) for v in spec["position"])
        # A link and its fixed joint may share the name: the link (as redopt takes it).
        name = urdf_spec["end_effector"]
        matches = [i for i, f in enumerate(model.frames) if f.name == name]
        bodies = [i for i in matches if model.frames[i].type == pin.FrameType.BODY]
        frame = (bodies or matches)[0]
    model.gravity.linear = np.array([_number(v) for v in data.get("gravity", [0, 0, -9.81])])
    if "armature" in data:
        raise NotImplementedError("armature")
    frozen = {}
    for key, value in (data.get("frozen") or {}).items():
        if not isinstance(key, int):
            raise NotImplementedError("frozen joints by name")
        frozen[names[key - 1]] = _number(value)
    active = [i for i, name in enumerate(names) if name not in frozen]
    return IndependentRobot(
        model=model,
        frame=frame,
        rows=TASK_ROWS[data["task"]],
        active=[names[i] for i in active],
        held=frozen,
        lower=np.array([limits[i]["lower"] for i in active]),
        upper=np.array([limits[i]["upper"] for i in active]),
        velocity=np.array([limits[i]["velocity"] for i in active]),
        torque=np.array([limits[i]["torque"] for i in active]),
    )
