"""An exported motion as a rosbag2 bag (MCAP storage): what ``ros2 bag play`` and Foxglove read.

The bag holds two topics, written with rosbags' ROS 2 Humble message
definitions (unchanged in Jazzy):

* ``/joint_trajectory`` (trajectory_msgs/msg/JointTrajectory): the whole
  motion in one message at t = 0, as a controller's action goal takes it;
* ``/joint_states`` (sensor_msgs/msg/JointState): one message per sample, at
  its time (bag time from 0), positions, velocities and efforts, so that a
  bag player replays the motion at the export's rate and a plot shows it.

rosbags is an optional dependency (``pip install 'redopt[ros]'``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from redopt.errors import InputError
from redopt.export import ExportedTrajectory

TRAJECTORY_TOPIC = "/joint_trajectory"
STATES_TOPIC = "/joint_states"


def _rosbags():
    try:
        from rosbags.rosbag2 import StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore
    except ImportError:
        raise InputError(
            "--format rosbag2 needs the rosbags package: pip install 'redopt[ros]'."
        ) from None
    return Writer, StoragePlugin, get_typestore(Stores.ROS2_HUMBLE)


def write_bag(trajectory: ExportedTrajectory, folder: Path) -> None:
    """Write ``trajectory`` as a rosbag2 bag (MCAP) into the new ``folder``."""
    Writer, StoragePlugin, store = _rosbags()
    types = store.types
    Time, Duration = types["builtin_interfaces/msg/Time"], types["builtin_interfaces/msg/Duration"]
    Header = types["std_msgs/msg/Header"]
    Point = types["trajectory_msgs/msg/JointTrajectoryPoint"]
    Trajectory = types["trajectory_msgs/msg/JointTrajectory"]
    State = types["sensor_msgs/msg/JointState"]
    names = list(trajectory.joint_names)
    nanoseconds = [round(k * 1e9 / trajectory.rate_hz) for k in range(len(trajectory.t))]
    stamps = [divmod(stamp, 1_000_000_000) for stamp in nanoseconds]  # (sec, nanosec)
    points = []
    for k, (seconds, rest) in enumerate(stamps):
        points.append(
            Point(
                positions=np.asarray(trajectory.positions[k], float),
                velocities=np.asarray(trajectory.velocities[k], float),
                accelerations=np.asarray(trajectory.accelerations[k], float),
                effort=np.asarray(trajectory.efforts[k], float),
                time_from_start=Duration(sec=seconds, nanosec=rest),
            )
        )
    origin = Header(stamp=Time(sec=0, nanosec=0), frame_id="")
    with Writer(folder, version=9, storage_plugin=StoragePlugin.MCAP) as bag:
        motion = bag.add_connection(TRAJECTORY_TOPIC, Trajectory.__msgtype__, typestore=store)
        states = bag.add_connection(STATES_TOPIC, State.__msgtype__, typestore=store)
        message = Trajectory(header=origin, joint_names=names, points=points)
        bag.write(motion, 0, store.serialize_cdr(message, Trajectory.__msgtype__))
        for k, (stamp, (seconds, rest)) in enumerate(zip(nanoseconds, stamps, strict=True)):
            state = State(
                header=Header(stamp=Time(sec=seconds, nanosec=rest), frame_id=""),
                name=names,
                position=points[k].positions,
                velocity=points[k].velocities,
                effort=points[k].effort,
            )
            bag.write(states, stamp, store.serialize_cdr(state, State.__msgtype__))
