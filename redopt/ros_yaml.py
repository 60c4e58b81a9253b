"""ROS 2 messages as YAML text: a JointTrajectory, and a FollowJointTrajectory goal.

What ``redopt export --format ros`` and ``--format goal`` write: the
exported samples with ROS 2's field names, floats that YAML 1.1 readers
load as floats, and each point's time from the start in whole nanoseconds.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

#: An :class:`redopt.export.ExportedTrajectory` (not imported: export imports this module).
ExportedTrajectory = Any


def yaml_float(value: float) -> str:
    """A float YAML 1.1 readers (PyYAML) load as a float: '1.0e-05', not '1e-05'."""
    text = repr(float(value))
    if "e" in text:
        mantissa, exponent = text.split("e")
        if "." not in mantissa:
            mantissa += ".0"
        text = f"{mantissa}e{exponent}"
    elif text in ("inf", "-inf", "nan"):
        text = {"inf": ".inf", "-inf": "-.inf", "nan": ".nan"}[text]
    return text


def yaml_list(values: np.ndarray) -> str:
    """A flow sequence of :func:`yaml_float` values: ``[0.5, 1.0e-05]``."""
    return "[" + ", ".join(yaml_float(v) for v in values) + "]"


def joint_trajectory_yaml(trajectory: ExportedTrajectory) -> str:
    """trajectory_msgs/msg/JointTrajectory as YAML (ROS 2 field names)."""
    lines = ["# trajectory_msgs/msg/JointTrajectory (ROS 2), written by redopt export"]
    return "\n".join(lines + _origin(trajectory) + _joint_trajectory(trajectory)) + "\n"


def follow_joint_trajectory_goal_yaml(trajectory: ExportedTrajectory) -> str:
    """A control_msgs/action/FollowJointTrajectory goal as YAML (ROS 2 field names).

    The trajectory with no tolerances: a controller's defaults apply
    (``ros2 action send_goal ... control_msgs/action/FollowJointTrajectory "$(cat FILE)"``).
    """
    lines = ["# control_msgs/action/FollowJointTrajectory goal (ROS 2), written by redopt export"]
    lines += _origin(trajectory) + ["trajectory:"]
    lines += ["  " + line for line in _joint_trajectory(trajectory)]
    lines += [
        "path_tolerance: []",
        "goal_tolerance: []",
        "goal_time_tolerance: {sec: 0, nanosec: 0}",
    ]
    return "\n".join(lines) + "\n"


def _origin(trajectory: ExportedTrajectory) -> list[str]:
    return [
        f"# from {trajectory.source}: {len(trajectory.t)} points at {trajectory.rate_hz:g} Hz,",
        f"# t_f = {trajectory.duration_s:.6g} s (the plan's {trajectory.plan_duration_s:.6g} s "
        f"slowed by {trajectory.time_scale:.6g} to a whole number of periods)",
    ]


def _joint_trajectory(trajectory: ExportedTrajectory) -> list[str]:
    """The fields of a trajectory_msgs/msg/JointTrajectory, as YAML lines."""
    names = ", ".join(json.dumps(name) for name in trajectory.joint_names)
    lines = [
        "header:",
        "  stamp: {sec: 0, nanosec: 0}",
        '  frame_id: ""',
        f"joint_names: [{names}]",
        "points:",
    ]
    for k in range(len(trajectory.t)):
        seconds, nanoseconds = divmod(round(k * 1e9 / trajectory.rate_hz), 1_000_000_000)
        lines += [
            f"- positions: {yaml_list(trajectory.positions[k])}",
            f"  velocities: {yaml_list(trajectory.velocities[k])}",
            f"  accelerations: {yaml_list(trajectory.accelerations[k])}",
            f"  effort: {yaml_list(trajectory.efforts[k])}",
            f"  time_from_start: {{sec: {seconds}, nanosec: {nanoseconds}}}",
        ]
    return lines
