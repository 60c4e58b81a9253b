"""Tasks and robots given as data (redopt.read_task / load_task / plan / robot_from_urdf)."""

import numpy as np
import pytest
import yaml

import redopt
from redopt.config.robots import example_robot_data_folder
from redopt.config.source import TaskSource
from redopt.errors import InputError

UR5_URDF = example_robot_data_folder() / "ur_description" / "urdf" / "ur5_robot.urdf"
Q0 = np.array([0.0, -1.2, 1.5, -1.9, -1.57])
STEP = np.array([0.0, 0.25, 0.075])


def _waypoints(robot):
    return robot.forward_kinematics(Q0) + np.outer(np.linspace(0.0, 1.0, 5), STEP)


def test_a_task_as_data_plans_as_the_same_task_in_files(tmp_path):
    robot = redopt.robot_from_urdf(UR5_URDF.read_text(), "tool0", frozen={6: 0.0})
    assert robot.n == 5 and robot.name == "ur5"
    points = _waypoints(robot)
    data = {
        "name": "ur5_waypoints",
        "robot": robot,
        "q0": Q0,
        "path": {"type": "spline", "points": points},
        "planner": {"method": "pgv"},
    }
    from_data = redopt.plan(data)
    # The file route: a robot file naming the URDF, a task file with the points.
    (tmp_path / "ur5.yaml").write_text(
        yaml.safe_dump(
            {
                "name": "ur5",
                "kinematics": {"urdf": {"file": str(UR5_URDF), "end_effector": "tool0"}},
                "gravity": [0, 0, -9.81],
                "task": "position",
                "frozen": {6: 0.0},
            }
        )
    )
    (tmp_path / "task.yaml").write_text(
        yaml.safe_dump(
            {
                "name": "ur5_waypoints",
                "robot": "ur5.yaml",
                "q0": Q0.tolist(),
                "path": {"type": "spline", "points": points.tolist()},
                "planner": {"method": "pgv"},
            }
        )
    )
    from_files = redopt.plan(tmp_path / "task.yaml")
    assert from_data.status == from_files.status == "ok"
    assert from_data.duration_s == pytest.approx(from_files.duration_s, rel=1e-12)
    t = np.linspace(0.0, from_files.motion.duration, 1001)
    np.testing.assert_allclose(from_data.motion(t), from_files.motion(t), rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        from_data.motion.torque(t), from_files.motion.torque(t), rtol=1e-12, atol=1e-9
    )


def test_a_robot_as_a_mapping_and_a_data_tasks_errors_name_it(tmp_path):
    robot = redopt.load_robot(
        {
            "name": "ur5_mapping",
            "kinematics": {"urdf": {"file": str(UR5_URDF), "end_effector": "tool0"}},
            "task": "position",
            "frozen": {"wrist_3_joint": 0.0},
        }
    )
    assert robot.n == 5 and robot.source.endswith(".yaml")
    task = {"name": "bad", "robot": robot, "q0": [0.0, 1.0], "path": {"type": "spline",
            "points": _waypoints(robot)}}  # fmt: skip
    with pytest.raises(InputError, match=r"bad \(task data\): field 'q0' has 2 values"):
        redopt.load_task(task, folder=tmp_path)
    with pytest.raises(InputError, match="must be a mapping of task fields"):
        TaskSource.from_data([1])
    with pytest.raises(InputError, match=r"^robot \(data\): field 'task' is missing"):
        redopt.load_robot({"name": "x", "kinematics": {"urdf": {"file": str(UR5_URDF),
                           "end_effector": "tool0"}}})  # fmt: skip
    with pytest.raises(InputError, match="neither a URDF file nor a URDF's text"):
        redopt.robot_from_urdf("no/such.urdf", "tool0")


def test_the_package_lists_its_api():
    names = dir(redopt)
    assert {"plan", "simulate", "load_task", "load_robot", "robot_from_urdf"} <= set(names)
    assert set(redopt.__all__) <= set(names)


def test_a_task_model_from_keywords_plans_as_its_file():
    from redopt.config.files import read_task_data
    from tests.conftest import TASK_3R_LINE

    fields = read_task_data(TASK_3R_LINE)
    task = redopt.Task(**fields)
    from_model = redopt.plan(redopt.load_task(task, method="pgv", folder=TASK_3R_LINE.parent))
    from_file = redopt.plan(redopt.load_task(TASK_3R_LINE, method="pgv"))
    assert from_model.status == from_file.status == "ok"
    assert from_model.duration_s == pytest.approx(from_file.duration_s, rel=1e-12)
    assert redopt.SimulationTask.__name__ == "SimulationTaskFile"


def test_an_unwritable_robot_store_gives_way_to_a_temporary_one(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("REDOPT_CACHE_DIR", str(blocker / "cache"))
    robot = redopt.robot_from_urdf(UR5_URDF.read_text(), "tool0", frozen={6: 0.0})
    assert robot.n == 5 and not robot.source.startswith(str(blocker))


def test_a_robot_from_a_pinocchio_model_plans_and_exports_as_from_its_urdf(tmp_path):
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(UR5_URDF))
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    from_model = redopt.robot_from_model(model, "tool0", frozen={6: 0.0})
    from_urdf = redopt.robot_from_urdf(UR5_URDF, "tool0", frozen={6: 0.0})
    assert from_model.n == from_urdf.n == 5
    np.testing.assert_array_equal(from_model.limits.torque, from_urdf.limits.torque)
    plans = []
    for robot in (from_model, from_urdf):
        task = {"name": "ur5", "robot": robot, "q0": Q0, "planner": {"method": "pgv"},
                "path": {"type": "spline", "points": _waypoints(from_urdf)}}  # fmt: skip
        problem = redopt.load_task(task)
        plans.append((problem, redopt.plan(problem)))
    (_, a), (_, b) = plans
    assert a.status == b.status == "ok"
    assert a.duration_s == pytest.approx(b.duration_s, rel=1e-12)
    folder = redopt.write(tmp_path / "plan", plans[0][0], a)
    trajectory, _ = redopt.export_plan(folder, 500.0, "csv")
    assert trajectory.joint_names[:6] == [str(n) for n in list(model.names)[1:7]]
    with pytest.raises(InputError, match="expected a pinocchio.Model"):
        redopt.robot_from_model("not a model", "tool0")
