"""A robot the project does not ship: clear errors, inspection, f(q0) starts, TOPP reasons."""

import numpy as np
import pinocchio as pin
import pytest
import yaml
from typer.testing import CliRunner

import redopt
from redopt.cli import app
from redopt.errors import InputError
from tests.conftest import ROOT, TASK_3R_LINE

runner = CliRunner()
XARM = {
    "name": "xarm7",
    "kinematics": {
        "urdf": {
            "example_robot_data": "xarm_description/urdf/xarm7.urdf",
            "end_effector": "link_eef",
        }
    },
    "task": "position",
    "frozen": {7: 0.0},
}
Q0 = [0.0, -0.3, 0.0, 0.6, 0.0, 0.9]


def write(tmp_path, name, data):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def xarm_task(tmp_path, robot=None, q0=Q0, **path):
    robot_file = write(tmp_path, "xarm7.yaml", robot or XARM)
    route = {"type": "line", "start": "auto", "direction": [0, 1, -0.3], "length": 0.2} | path
    task = {"name": "xarm_line", "robot": str(robot_file), "q0": q0, "path": route}
    return write(tmp_path, "task.yaml", task)


def test_inspect_lists_joints_frames_and_f_of_q(tmp_path):
    robot_file = write(tmp_path, "xarm7.yaml", XARM)
    report = redopt.inspect(robot_file, Q0)
    assert [j.name for j in report.joints] == [f"joint{i}" for i in range(1, 7)]
    assert report.joints[0].kind == "revolute z" and report.joints[1].torque == 50
    assert "link_eef" in report.frames and report.rank == 3
    np.testing.assert_allclose(report.position, [0.356032, 4e-6, 0.313235], atol=1e-6)
    result = runner.invoke(app, ["inspect", str(robot_file), "--q", "0, -0.3, 0, 0.6, 0, 0.9"])
    assert result.exit_code == 0, result.output
    assert "f(q) = [0.356032, 0.000004, 0.313235] m" in result.output
    result = runner.invoke(app, ["inspect", str(robot_file), "--q", "0, 1"])
    assert result.exit_code == 2 and "has 6 active joints" in result.output


def test_a_line_may_start_at_f_of_q0(tmp_path):
    problem = redopt.load_task(xarm_task(tmp_path), method="pgv")
    np.testing.assert_allclose(
        problem.path.position(0.0), problem.robot.forward_kinematics(np.array(Q0)), atol=1e-12
    )
    assert redopt.plan(problem).status == "ok"


def test_a_joint_that_cannot_move_the_task_point_is_named_with_the_line_to_add(tmp_path):
    robot = {key: value for key, value in XARM.items() if key != "frozen"}
    task = xarm_task(tmp_path, robot, [*Q0, 0.0])
    with pytest.raises(InputError, match=r"joint 7 \(joint7\) of robot.*frozen: \{7: 0\}"):
        redopt.load_task(task)


def test_a_wrong_frame_name_lists_the_frames(tmp_path):
    robot = yaml.safe_load(yaml.safe_dump(XARM))
    robot["kinematics"]["urdf"]["end_effector"] = "link_ef"
    with pytest.raises(InputError, match=r"no frame named 'link_ef'.*did you mean 'link_eef'"):
        redopt.load_task(xarm_task(tmp_path, robot))


def test_a_continuous_joint_is_named(tmp_path):
    robot = {
        "name": "pendulum",
        "kinematics": {
            "urdf": {
                "example_robot_data": "double_pendulum_description/urdf/"
                "double_pendulum_continuous.urdf",
                "end_effector": "link2",
            }
        },
        "task": "position",
    }
    result = runner.invoke(app, ["validate", str(write(tmp_path, "pendulum.yaml", robot))])
    assert result.exit_code == 2  # continuous joints are fine, but this URDF has no limits
    assert "joint 1 ('joint1'): the URDF gives no usable velocity or torque limit" in (
        result.output
    )
    robot["joints"] = {name: {"velocity": 5, "torque": 10} for name in ("joint1", "joint2")}
    result = runner.invoke(app, ["inspect", str(write(tmp_path, "pendulum.yaml", robot))])
    assert result.exit_code == 0, result.output
    assert result.output.count("continuous x") == 2 and "nan" not in result.output


def test_a_topp_failure_names_the_place_and_the_joints(tmp_path):
    robot = yaml.safe_load((ROOT / "robots" / "planar3r.yaml").read_text())
    robot["gravity"] = [0, -9.81, 0]  # in the plane of motion
    for joint in robot["joints"]:
        joint["torque"] = 0.5
    robot_file = write(tmp_path, "weak.yaml", robot)
    problem = redopt.load_task(TASK_3R_LINE, {"robot": str(robot_file)}, "pgv")
    result = redopt.plan(problem)
    assert result.status == "infeasible"
    assert "at s = 0.0000 (grid point 0 of 8001)" in result.message
    assert "the torque limits of joint" in result.message and "even at rest" in result.message
    # Each joint named by its number and URDF name.
    assert "(joint2)" in result.message and "(joint3)" in result.message


def test_a_urdf_robot_file_overrides_some_limits_and_frozen_joints_need_none(tmp_path):
    robot = yaml.safe_load(yaml.safe_dump(XARM))
    robot["joints"] = {"joint2": {"velocity": 2.0}, 4: {"torque": 25}}
    report = redopt.inspect(write(tmp_path, "xarm7.yaml", robot), Q0)
    assert [j.velocity for j in report.joints][:2] == [3.14, 2.0]
    assert [j.torque for j in report.joints] == [50, 50, 30, 25, 30, 20]
    robot["joints"] = {"jointX": {"velocity": 2.0}}
    with pytest.raises(InputError, match="no joint named 'jointX'; the joints are joint1"):
        redopt.inspect(write(tmp_path, "bad.yaml", robot))


def test_a_dh_robot_joint_needs_its_limits_unless_frozen(tmp_path):
    robot = yaml.safe_load((ROOT / "robots" / "planar3r.yaml").read_text())
    robot["joints"][2] = {"position": [-1, 1]}
    with pytest.raises(InputError, match="joint 3 needs velocity and torque"):
        redopt.inspect(write(tmp_path, "r.yaml", robot))
    robot["frozen"] = {3: 0.0}
    assert redopt.inspect(write(tmp_path, "r2.yaml", robot)).joints[-1].index == 2


def test_the_check_reports_the_smallest_joint_range_margin(tmp_path):
    problem = redopt.load_task(xarm_task(tmp_path), method="pgv")
    result = redopt.plan(problem)
    limits = problem.robot.limits
    q = result.trajectory.q
    expected = np.min(np.minimum(q - limits.position_lower, limits.position_upper - q))
    # The check's dense samples include the trajectory's range, to the resampling.
    assert result.check.min_range_margin_rad == pytest.approx(expected, abs=1e-3)
    assert result.check.min_range_margin_rad > 0


def test_continuous_joints_become_angles_with_the_same_kinematics_and_dynamics(rng):
    """The Kinova URDF's continuous joints (cos, sin in Pinocchio) as plain angles."""
    import pinocchio as pin

    from redopt.config.robots import example_robot_data_folder
    from redopt.model.build import _urdf_model, with_angles

    original = _urdf_model(example_robot_data_folder() / "kinova_description/robots/kinova.urdf")
    model, replaced = with_angles(original)
    assert replaced == [0, 3, 5] and (original.nq, model.nq, model.nv) == (9, 6, 6)
    assert [f.name for f in model.frames] == [f.name for f in original.frames]
    first, second = original.createData(), model.createData()
    for _ in range(5):
        q, v, a = rng.uniform(-3, 3, 6), rng.standard_normal(6), rng.standard_normal(6)
        q_original = pin.neutral(original)
        for j in range(1, original.njoints):
            joint = original.joints[j]
            angle = q[joint.idx_v]
            if joint.nq == 2:
                q_original[joint.idx_q : joint.idx_q + 2] = np.cos(angle), np.sin(angle)
            else:
                q_original[joint.idx_q] = angle
        pin.framesForwardKinematics(original, first, q_original)
        pin.framesForwardKinematics(model, second, q)
        for a_frame, b_frame in zip(first.oMf, second.oMf, strict=True):
            assert np.allclose(a_frame.homogeneous, b_frame.homogeneous, atol=1e-12)
        assert np.allclose(
            pin.rnea(original, first, q_original, v, a), pin.rnea(model, second, q, v, a)
        )
    assert np.isinf(model.lowerPositionLimit[replaced]).all()
    assert np.isfinite(model.lowerPositionLimit[[1, 2, 4]]).all()


def test_a_continuous_joint_has_no_range_to_keep():
    robot = redopt.api.inspect(ROOT / "robots" / "jaco2.yaml", [4.8, 2.92, 1.0, 4.19, 1.44])
    kinds = [joint.kind for joint in robot.joints]
    assert kinds == ["continuous z", "revolute z", "revolute z", "continuous z", "revolute z"]
    result = runner.invoke(app, ["inspect", str(ROOT / "robots" / "jaco2.yaml")])
    assert result.exit_code == 0 and "none" in result.output
    from redopt.summaries import finite_or_none

    assert finite_or_none([-np.inf, 1.0, np.inf]) == [None, 1.0, None]


def test_a_frame_name_shared_by_a_joint_and_a_link_picks_the_link():
    """The Z1 URDF names a fixed joint and its child link both 'gripperStator'."""
    import pinocchio as pin

    from redopt.config.robots import load_robot

    robot = load_robot(ROOT / "robots" / "z1.yaml")
    frame = robot.model.frames[robot.frame_id]
    assert frame.name == "gripperStator" and frame.type == pin.FrameType.BODY


@pytest.mark.parametrize("method", ["pgv", "wpv", "acc"])
def test_an_arm_with_a_prismatic_joint_plans_within_its_limits(tmp_path, method):
    task = {
        "name": "rprr_line",
        "robot": str(ROOT / "tests" / "data" / "rprr.yaml"),
        "q0": [0.2, 0.3, 0.5, 0.3],
        "path": {"type": "line", "start": "auto", "direction": [-1, 0.5, 0.3], "length": 0.2},
    }
    result = redopt.plan(redopt.load_task(write(tmp_path, "task.yaml", task), [], method))
    assert result.status == "ok", result.message
    q = result.joint_path.q
    assert 0.1 <= q[:, 1].min() and q[:, 1].max() <= 0.6  # the boom's stroke [m]
    assert result.check.max_velocity_ratio <= 1.01 and result.check.max_torque_ratio <= 1.01


BAXTER_LEFT = {
    "name": "baxter_left",
    "kinematics": {
        "urdf": {
            "example_robot_data": "baxter_description/urdf/baxter.urdf",
            "end_effector": "left_gripper",
        }
    },
    "task": "position",
    "frozen": {"left_w2": 0.0},
}


def test_a_tree_urdf_moves_only_the_chain_to_the_end_effector(tmp_path):
    """Baxter, two arms on a torso: the left arm's chain moves, the rest is locked."""
    from redopt.config.robots import load_robot

    robot = load_robot(write(tmp_path, "baxter.yaml", BAXTER_LEFT))
    names = [robot.model.names[j] for j in range(1, robot.model.njoints)]
    assert names == ["left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1"]
    assert "right_s0" in robot.locked_names and "head_pan" in robot.locked_names
    assert "left_w2" not in robot.locked_names  # frozen by name, not locked by redopt
    task = {
        "name": "baxter_line",
        "robot": str(tmp_path / "baxter.yaml"),
        "q0": [0.3, -0.55, 0, 1.284, 0, 0.6],
        "path": {"type": "line", "start": "auto", "direction": [0, 1, 0.3], "length": 0.2},
    }
    task_file = write(tmp_path, "task.yaml", task)
    result = redopt.plan(redopt.load_task(task_file, [], "wpv"))
    assert result.status == "ok", result.message
    # PGV's path ends where gravity alone needs more than left_s1's torque limit (the
    # second active joint, the third of the robot file: a number and the URDF name).
    failed = redopt.plan(redopt.load_task(task_file, [], "pgv"))
    assert failed.status == "infeasible"
    assert "end at rest at s = 1" in failed.message and "joint 3 (left_s1)'s gravity torque" in (
        failed.message
    )


TIAGO = {
    "name": "tiago",
    "kinematics": {
        "urdf": {
            "example_robot_data": "tiago_description/robots/tiago.urdf",
            "end_effector": "arm_tool_link",
        }
    },
    "task": "position",
}


def test_a_base_frame_and_joint_names_pick_the_chain(tmp_path):
    """Tiago: a mobile base (wheels locked), a prismatic torso and an arm."""
    from redopt.config.robots import load_robot

    tiago = {**TIAGO, "kinematics": {"urdf": dict(TIAGO["kinematics"]["urdf"])}}
    tiago["frozen"] = {"arm_7_joint": 0.0}
    robot = load_robot(write(tmp_path, "tiago.yaml", tiago))
    assert robot.model.names[1] == "torso_lift_joint" and robot.n == 7
    assert {"wheel_left_joint", "head_1_joint"} <= set(robot.locked_names)
    tiago["kinematics"]["urdf"]["base"] = "torso_lift_link"  # the torso held too
    robot = load_robot(write(tmp_path, "tiago.yaml", tiago))
    assert robot.model.names[1] == "arm_1_joint" and robot.n == 6
    assert "torso_lift_joint" in robot.locked_names
    tiago["kinematics"]["urdf"]["base"] = "head_1_link"
    with pytest.raises(InputError, match="is not on the chain"):
        load_robot(write(tmp_path, "tiago.yaml", tiago))
    tiago["kinematics"]["urdf"]["base"] = None
    tiago["frozen"] = {"arm_7_jont": 0.0}
    with pytest.raises(InputError, match="did you mean 'arm_7_joint'"):
        load_robot(write(tmp_path, "tiago.yaml", tiago))


def _pinocchio_poses(robot, q):
    placements = []
    for qi in q:
        pin.framesForwardKinematics(robot.model, robot.data, qi)
        placement = robot.data.oMf[robot.frame_id]
        placements.append((placement.translation.copy(), placement.rotation.copy()))
    return np.array([p for p, _ in placements]), np.array([r for _, r in placements])


@pytest.mark.parametrize(
    "spec",
    [path.stem for path in sorted((ROOT / "robots").glob("*.yaml"))]
    + ["rprr", "baxter_left", "tiago"],
)
def test_batched_end_effector_poses_match_pinocchio(tmp_path, spec, rng):
    """The check's batched forward kinematics (redopt.model.chain) at random states."""
    from redopt.config.robots import load_robot
    from redopt.model.chain import ChainKinematics

    if spec == "rprr":
        robot = load_robot(ROOT / "tests" / "data" / "rprr.yaml")
    elif spec == "baxter_left":
        robot = load_robot(write(tmp_path, "r.yaml", BAXTER_LEFT))
    elif spec == "tiago":
        robot = load_robot(write(tmp_path, "r.yaml", TIAGO))
    else:
        robot = load_robot(ROOT / "robots" / f"{spec}.yaml")
    assert ChainKinematics.of(robot.model, robot.frame_id) is not None  # not the fallback
    lower = np.where(np.isfinite(robot.limits.position_lower), robot.limits.position_lower, -4)
    upper = np.where(np.isfinite(robot.limits.position_upper), robot.limits.position_upper, 4)
    q = rng.uniform(lower, upper, size=(200, robot.n))
    positions, rotations = robot.end_effector_poses(q)
    expected_positions, expected_rotations = _pinocchio_poses(robot, q)
    np.testing.assert_allclose(positions, expected_positions, atol=1e-12)
    np.testing.assert_allclose(rotations, expected_rotations, atol=1e-12)
    one_position, one_rotation = robot.end_effector_pose(q[7])
    np.testing.assert_allclose(positions[7], one_position, atol=1e-12)
    np.testing.assert_allclose(rotations[7], one_rotation, atol=1e-12)


def test_a_joint_kind_the_batch_does_not_cover_falls_back_to_pinocchio(planar3r, rng):
    import copy

    from redopt.model.chain import ChainKinematics

    model = pin.Model()
    ball = model.addJoint(0, pin.JointModelSpherical(), pin.SE3.Identity(), "ball")
    frame = model.addFrame(pin.Frame("tip", ball, 0, pin.SE3.Identity(), pin.FrameType.OP_FRAME))
    assert ChainKinematics.of(model, frame) is None
    fallback = copy.copy(planar3r)
    fallback._chain = None  # the row-by-row Pinocchio loop of such a chain
    q = rng.uniform(-3, 3, size=(50, 3))
    batched, looped = planar3r.end_effector_poses(q), fallback.end_effector_poses(q)
    np.testing.assert_allclose(batched[0], looped[0], atol=1e-12)
    np.testing.assert_allclose(batched[1], looped[1], atol=1e-12)
