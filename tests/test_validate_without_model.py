"""`redopt validate` of a DH robot's path task: the same checks, without Pinocchio.

The DH chain's kinematics are held equal to the Pinocchio robot's; every
shipped task that takes the light route passes both routes; each bad input
below gets the same message from both; and the command imports no Pinocchio.
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from redopt.api.tasks import describe_file, read_task
from redopt.catalog import PATH_TASK
from redopt.config.checks import check_path_task_without_model
from redopt.config.robots import load_dh_chain, load_robot
from redopt.config.task import TaskFile
from redopt.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
DH_ROBOTS = ["planar3r", "planar3r_heavy", "ur10", "lwr4"]


def _robot_file(tmp_path, name, **changes):
    data = yaml.safe_load((ROOT / "robots" / f"{name}.yaml").read_text())
    data.update(changes)
    path = tmp_path / f"{name}_changed.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("name", DH_ROBOTS)
def test_the_dh_chain_has_the_pinocchio_robots_kinematics(name):
    path = ROOT / "robots" / f"{name}.yaml"
    chain, robot = load_dh_chain(path), load_robot(path)
    assert (chain.n, chain.m, chain.name) == (robot.n, robot.m, robot.name)
    assert chain.joint_numbers == robot.joint_numbers
    assert [chain.joint_label(i) for i in range(chain.n)] == [
        robot.joint_label(i) for i in range(robot.n)
    ]
    for field in ("position_lower", "position_upper", "velocity", "torque", "acceleration"):
        np.testing.assert_array_equal(getattr(chain.limits, field), getattr(robot.limits, field))
    rng = np.random.default_rng(7)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, robot.n)
        np.testing.assert_allclose(chain.forward_kinematics(q), robot.forward_kinematics(q),
                                   atol=1e-12)  # fmt: skip
        np.testing.assert_allclose(chain.jacobian(q), robot.jacobian(q), atol=1e-12)


def test_frozen_joints_are_held_in_the_chain_as_in_the_model(tmp_path):
    path = _robot_file(tmp_path, "ur10", frozen={2: 0.4, 6: -1.1})
    chain, robot = load_dh_chain(path), load_robot(path)
    assert chain.n == robot.n == 4 and chain.joint_numbers == [1, 3, 4, 5]
    q = np.array([0.3, -0.7, 1.2, 0.5])
    np.testing.assert_allclose(chain.forward_kinematics(q), robot.forward_kinematics(q), atol=1e-12)
    np.testing.assert_allclose(chain.jacobian(q), robot.jacobian(q), atol=1e-12)


def test_the_jacobian_is_the_derivative_of_the_kinematics():
    chain = load_dh_chain(ROOT / "robots" / "lwr4.yaml")
    q, step = np.linspace(-1.0, 1.2, chain.n), 1e-6
    columns = [
        (chain.forward_kinematics(q + step * e) - chain.forward_kinematics(q - step * e)) / step / 2
        for e in np.eye(chain.n)
    ]
    np.testing.assert_allclose(chain.jacobian(q), np.array(columns).T, atol=1e-8)


def test_a_urdf_robot_has_no_chain():
    assert load_dh_chain(ROOT / "robots" / "xarm7.yaml") is None


def _path_tasks():
    for path in sorted((ROOT / "tasks").rglob("*.yaml")):
        source = read_task(path)
        if source.kind == PATH_TASK:
            yield source


def test_every_shipped_task_that_needs_no_model_passes_both_routes():
    light = 0
    for source in _path_tasks():
        checked = check_path_task_without_model(source)
        if checked is None:
            continue
        task, chain = checked
        assert task.name == source.validated(TaskFile).name
        light += 1
        robot = source.build().robot
        assert (chain.n, chain.m) == (robot.n, robot.m), source.path
    # The thesis's 3R, UR10 and LWR path tasks (and their variants) take it.
    assert light >= 20


def test_tasks_that_need_the_model_do_not_take_the_light_route():
    for name in ("examples/xarm7_line", "thesis/ch2_ur10_line_auto", "examples/xarm7_pose_line"):
        assert check_path_task_without_model(read_task(ROOT / "tasks" / f"{name}.yaml")) is None


def _task_3r(tmp_path, robot=None, **changes):
    data = yaml.safe_load((ROOT / "tasks/thesis/ch2_3r_line.yaml").read_text())
    data["robot"] = str(robot or ROOT / "robots/planar3r.yaml")
    for dotted, value in changes.items():
        section = data
        *parents, key = dotted.split("__")
        for parent in parents:
            section = section.setdefault(parent, {})
        section[key] = value
    path = tmp_path / "task.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _both_messages(path):
    """The InputError of each route (full build, light checks) for one task file."""
    messages = []
    for route in (lambda s: s.build(), check_path_task_without_model):
        with pytest.raises(InputError) as caught:
            route(read_task(path))
        messages.append(str(caught.value))
    return messages


def _idle_robot(tmp_path):
    # A fourth joint at the tip, turning about z: under the xy task it moves nothing.
    data = yaml.safe_load((ROOT / "robots/planar3r.yaml").read_text())
    data["kinematics"]["dh"].append({"a": 0.0, "alpha": 0.0, "d": 0.0})
    data["links"].append({"mass": 0.1, "com": [0, 0, 0], "inertia": {"ixx": 1e-4, "iyy": 1e-4,
                                                                      "izz": 1e-4}})  # fmt: skip
    data["joints"].append({"position": [-3.14, 3.14], "velocity": 10, "torque": 20})
    path = tmp_path / "idle4r.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize(
    ("changes", "expected"),
    [
        ({"q0": [0.7, 0.7]}, "has 2 values but robot 'planar3r' has 3"),
        (
            {
                "q0": [0.7, 0.7],
                "path": {"type": "line", "start": "auto", "direction": [1, 0], "length": 0.5},
            },
            "field 'q0' has 2 values",
        ),
        ({"path__start": [0.005, "(1 + sqrt(2))/2"]}, "5.000 mm away"),
        ({"planner__acc__D": [1, 2]}, "planner.acc.D"),
        ({"planner__acc__kp": [1, 2, 3]}, "planner.acc.kp"),
        ({"planner__method": "auto", "planner__wpv__kp": [1, 2, 3]}, "planner.wpv"),
        ({"path__start": [0, 1.2, 0], "path__end": [0.75, 0.2, 0]}, "3-dimensional"),
        ({"check__density": 5000}, "check samples"),
    ],
)
def test_a_bad_task_gets_the_same_message_from_both_routes(tmp_path, changes, expected):
    full, light = _both_messages(_task_3r(tmp_path, **changes))
    assert full == light
    assert expected in full


def test_an_idle_joint_gets_the_same_message_from_both_routes(tmp_path):
    path = _task_3r(tmp_path, robot=_idle_robot(tmp_path), q0=["pi/4"] * 3 + [0.0])
    full, light = _both_messages(path)
    assert full == light
    assert "joint 4 (joint4) of robot 'planar3r' cannot move the task point" in full
    assert "frozen: {4: 0}" in full


def test_a_frozen_joint_out_of_range_gets_the_same_message(tmp_path):
    robot = _robot_file(tmp_path, "planar3r", frozen={3: 4.0})
    full, light = _both_messages(_task_3r(tmp_path, robot=robot, q0=["pi/4"] * 2))
    assert full == light
    assert "frozen joint 3 ('joint3') is held at 4, outside its range" in full


def test_validate_of_a_dh_task_describes_it_as_before():
    text = describe_file(ROOT / "tasks/thesis/ch2_3r_line.yaml")
    assert text == "valid task file: ch2_3r_line on planar3r (n = 3, m = 2), method acc."
    assert describe_file(ROOT / "robots/ur10.yaml") == (
        "valid robot file: ur10, 5 active joints, task position (m = 3)."
    )


_LOADED = (
    "import sys\n"
    "from redopt.cli import main\n"
    "sys.argv = ['redopt', 'validate', sys.argv[1]]\n"
    "try:\n"
    "    main()\n"
    "except SystemExit as exit_:\n"
    "    assert exit_.code in (0, None), exit_.code\n"
    "heavy = ('pinocchio', 'casadi', 'scipy', 'toppra', 'matplotlib')\n"
    "print(' '.join(name for name in heavy if name in sys.modules))\n"
)


@pytest.mark.parametrize(
    ("task", "loaded"),
    [
        ("tasks/thesis/ch2_3r_line.yaml", ""),
        ("robots/lwr4.yaml", ""),
        ("tasks/examples/xarm7_line.yaml", "pinocchio"),
    ],
)
def test_validate_loads_pinocchio_only_for_a_model(task, loaded):
    result = subprocess.run(
        [sys.executable, "-c", _LOADED, str(ROOT / task)],
        capture_output=True, text=True, check=True, cwd=ROOT,
    )  # fmt: skip
    assert result.stdout.splitlines()[-1].strip() == loaded
