"""Torque control of orientation tasks (m = 5, 6): the timing along the position, the run."""

import numpy as np
import pinocchio as pin
import pytest

from redopt.api import load_task, simulate
from redopt.results import SimStatus
from redopt.timing.law import ArcLengthPath
from tests.conftest import ROOT

POSE_TRACK = ROOT / "tasks" / "examples" / "xarm7_pose_track.yaml"


@pytest.fixture(scope="module")
def pose():
    # A shorter piece of the shipped path keeps the run to a second.
    return load_task(POSE_TRACK, ["path.length=0.05", "timing.v_max=0.05", "timing.a_max=0.2"])


def test_the_arc_length_is_the_positions_and_its_derivatives_match_finite_differences(pose):
    path = ArcLengthPath(pose.path)
    assert path.length == pytest.approx(0.05, rel=1e-9)
    sigma, h = np.linspace(0.005, 0.045, 9), 1e-5
    x, first, second = path.derivatives(sigma)
    ahead, behind = path.derivatives(sigma + h)[0], path.derivatives(sigma - h)[0]
    assert np.allclose(first, (ahead - behind) / (2 * h), atol=1e-7)
    assert np.allclose(second, (ahead - 2 * x + behind) / h**2, atol=1e-3)
    # The position moves at unit speed; the orientation at its rate per metre.
    assert np.allclose(np.linalg.norm(first[:, :3], axis=1), 1.0)
    assert np.allclose(first[:, 3:], pose.path.end_coordinates / 0.05)


def test_a_pose_path_on_a_7_joint_arm_is_tracked_by_the_damped_schemes(pose):
    assert (pose.robot.n, pose.robot.m) == (7, 6)
    for method in ("mtnd", "mbpd"):
        result = simulate(pose, method)
        assert result.status == SimStatus.OK, result.message
        figures = result.indices()
        assert figures["max_cartesian_error_m"] < 1e-4
        assert figures["max_orientation_error_rad"] < 1e-4
    # The reported error is the angle between rotation matrices: recomputed
    # here by Pinocchio on the robot file's model, at the last sample.
    robot, q = pose.robot, result.q[-1]
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    reached = data.oMf[robot.frame_id].rotation
    wanted = pose.path.orientation(np.array([1.0]))[0]
    angle = np.linalg.norm(pin.log3(wanted.T @ reached))
    assert angle == pytest.approx(result.orientation_error_rad[-1], abs=1e-9)
    # ... and the path did turn the tool: 0.5 rad from the start orientation.
    assert np.linalg.norm(pin.log3(pose.path.start.T @ wanted)) == pytest.approx(0.5)
