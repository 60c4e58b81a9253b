"""Orientation tasks (m = 5, 6): coordinates, paths, planning and the independent check."""

import dataclasses

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
import yaml

from redopt.api import load_task
from redopt.config.robots import load_robot
from redopt.errors import InputError
from redopt.model.orientation import OrientationTask, basis_around, orientation_error
from redopt.model.symbolic import SymbolicRobot
from redopt.paths import Line
from redopt.paths.oriented import OrientedPath
from redopt.planner import plan
from redopt.verify import check_plan
from tests.conftest import ROOT, fast_few

EXAMPLES = ROOT / "tasks" / "examples"
POSE_LINE = EXAMPLES / "xarm7_pose_line.yaml"
AXIS_CIRCLE = EXAMPLES / "xarm7_axis_circle.yaml"


@pytest.fixture(scope="module")
def xarm():
    return load_robot(ROOT / "robots" / "xarm7_full.yaml")


def tasks_at(robot, q0):
    _, R0 = robot.end_effector_pose(q0)
    return (
        OrientationTask("pose", R0),
        OrientationTask("axis", basis_around(R0 @ [0.0, 0.0, 1.0])),
        OrientationTask("axis", basis_around([0.0, 0.6, 0.8]), np.array([1.0, 0.0, 0.0])),
    )


def test_coordinates_agree_numeric_symbolic_and_finite_differences(xarm, rng):
    q0 = rng.uniform(-1.0, 1.0, xarm.n)
    for task in tasks_at(xarm, q0):
        robot = xarm.with_orientation(task)
        assert robot.m == 3 + task.dim
        sym = SymbolicRobot(robot)
        function = ca.Function("f", [sym.q], [sym.position, sym.jacobian])
        # q0 itself puts a pose task at the chart's centre, where |v| = 0 exactly.
        for q in (q0, q0 + 0.4 * rng.standard_normal(robot.n)):
            x, J = robot.kinematics(q)
            x_sym, J_sym = (np.asarray(value) for value in function(q))
            assert np.allclose(x, x_sym.ravel(), atol=1e-12)
            assert np.allclose(J, J_sym, atol=1e-12)
            assert np.isfinite(J_sym).all()
            h = 1e-6
            numeric = np.column_stack(
                [
                    (robot.forward_kinematics(q + h * e) - robot.forward_kinematics(q - h * e))
                    / (2 * h)
                    for e in np.eye(robot.n)
                ]
            )
            assert np.allclose(J, numeric, atol=1e-8)


def test_the_pose_coordinates_are_the_rotation_vector(xarm, rng):
    q0 = rng.uniform(-1.0, 1.0, xarm.n)
    pose = tasks_at(xarm, q0)[0]
    for _ in range(10):
        _, R = xarm.end_effector_pose(q0 + 0.5 * rng.standard_normal(xarm.n))
        phi = pose.coordinates(R)
        assert np.allclose(phi, pin.log3(pose.reference.T @ R), atol=1e-12)
        assert orientation_error("pose", pose.reference, R) == pytest.approx(np.linalg.norm(phi))


def test_an_oriented_path_is_linear_in_its_coordinates():
    """A slerp (or great circle) at constant rate: x = s x_end, checked from the rotations."""
    line = Line(np.array([0.3, 0.0, 0.4]), np.array([0.3, 0.2, 0.35]))
    R0 = pin.rpy.rpyToMatrix(0.3, -0.2, 0.5)
    R1 = pin.exp3(np.array([0.2, -0.4, 0.9])) @ R0
    z0, z1 = R0[:, 2], R1[:, 2]
    s = np.linspace(0.0, 1.0, 11)
    for task, end in (
        (OrientationTask("pose", R0), R1),
        (OrientationTask("axis", basis_around(z0)), z1),
    ):
        path = OrientedPath(line, task, end)
        wanted = path.orientation(s)
        assert np.allclose(wanted[0], R0 if task.kind == "pose" else z0)
        assert np.allclose(wanted[-1], end)
        for si, orientation in zip(s, wanted, strict=True):
            R = orientation if task.kind == "pose" else basis_around(orientation)
            assert np.allclose(task.coordinates(R), si * path.end_coordinates, atol=1e-12)
        h = 1e-6
        numeric = (path.position(0.4 + h) - path.position(0.4 - h)) / (2 * h)
        assert np.allclose(path.velocity(0.4), numeric, atol=1e-8)
        assert np.allclose(path.acceleration(0.4)[3:], 0.0)
        assert path.position(s).shape == (11, 3 + task.dim)


def planned(task, method, shape):
    """The plan of ``task``, whose robot has (n, m) = ``shape``, held to 1e-4 rad."""
    problem = load_task(task, [], method)
    assert (problem.robot.n, problem.robot.m) == shape
    result = plan(problem)
    assert result.status == "ok", result.message
    assert result.check.max_orientation_error_rad <= 1e-4
    return problem, result


@pytest.mark.parametrize("method", fast_few(["pgv", "wpv", "acc"], {"acc"}))
def test_a_6d_line_on_a_7_joint_arm_holds_its_orientation(method):
    """The acceptance task: orientation error <= 1e-4 rad along the path, all limits met."""
    problem, result = planned(POSE_LINE, method, (7, 6))
    check = result.check
    assert check.max_path_error_m <= 1e-4
    assert check.min_range_margin_rad > 0.0
    assert check.max_torque_ratio <= 1.01 and check.max_velocity_ratio <= 1.01
    # Recomputed here: the tool turned by 0.5 rad about world z from start to end.
    _, R_start = problem.robot.end_effector_pose(result.joint_path.q[0])
    _, R_end = problem.robot.end_effector_pose(result.joint_path.q[-1])
    assert np.allclose(pin.log3(R_end @ R_start.T), [0.0, 0.0, 0.5], atol=1e-6)


@pytest.mark.parametrize("method", fast_few(["pgv", "wpv", "acc"], {"wpv"}))
def test_a_tool_axis_task_leaves_the_roll_free(method):
    problem, result = planned(AXIS_CIRCLE, method, (6, 5))
    robot, q = problem.robot, result.joint_path.q
    axes = np.array([robot.end_effector_pose(qi)[1][:, 2] for qi in q])
    assert np.abs(axes @ axes[0] - 1.0).max() < 1e-8


def test_the_check_measures_orientation_from_the_rotations():
    """A plan checked against a path that turns 0.52 rad instead of 0.5 fails by about 0.02."""
    problem = load_task(POSE_LINE, [], "pgv")
    result = plan(problem)
    path = problem.path
    turned = pin.exp3(np.array([0.0, 0.0, 0.52])) @ path.start
    other = OrientedPath(path.position_path, path.task, turned)
    check = check_plan(
        problem.robot, other, result.joint_path, result.timing, problem.topp, density=10
    )
    assert check.max_orientation_error_rad == pytest.approx(0.02, abs=1e-6)
    assert any(v.startswith("orientation error") for v in check.violations)


def write_task(tmp_path, changes, base=POSE_LINE):
    data = yaml.safe_load(base.read_text())
    data["robot"] = str(ROOT / "robots" / "xarm7_full.yaml")
    for key, value in changes.items():
        data["path"]["orientation"][key] = value
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(data))
    return task


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"end": {"axis": [0, 0, 1], "angle": 3.0}}, "turns by 3 rad"),
        ({"end": {"axis": [0, 0, 0], "angle": 1.0}}, "rotation axis must be non-zero"),
        ({"task": "axis", "start": [0, 0, 0]}, "start must be a non-zero direction"),
        ({"task": "roll"}, "path.orientation.task"),
    ],
)
def test_bad_orientations_are_input_errors(tmp_path, changes, message):
    with pytest.raises(InputError, match=message):
        load_task(write_task(tmp_path, changes))


@pytest.mark.parametrize(
    ("thesis_task", "message"),
    [
        ("ch2_3r_line", "need a spatial position task"),  # a planar arm's plan
        ("ch3_3r_short", "need a spatial position task"),  # a planar arm's simulation
    ],
)
def test_orientations_need_a_spatial_task(tmp_path, thesis_task, message):
    data = yaml.safe_load((ROOT / "tasks" / "thesis" / f"{thesis_task}.yaml").read_text())
    data["robot"] = "planar3r"
    data["path"]["orientation"] = {"task": "pose"}
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match=message):
        load_task(task)


def test_a_joint_that_only_turns_the_tool_is_not_idle_for_a_pose(xarm):
    """Joint 7 cannot move the TCP, but it turns the tool: a pose task keeps it active."""
    problem = load_task(POSE_LINE)
    assert problem.robot.n == 7
    J = problem.robot.jacobian(problem.q0)
    assert np.linalg.norm(J[:3, 6]) < 1e-9 < np.linalg.norm(J[3:, 6])
    assert dataclasses.is_dataclass(problem.robot.orientation)
