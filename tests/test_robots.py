"""The shipped robot models against their reference data."""

import csv
from dataclasses import replace
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from redopt.config import load_robot, load_robot_file
from redopt.config.robots import example_robot_data_folder, resolve_urdf
from redopt.model import build_robot
from tests.conftest import ROOT

ROBOTS = sorted((ROOT / "robots").glob("*.yaml"))
DATA = ROOT / "tests" / "data"


def full_model(name):
    """The shipped robot with no joint frozen."""
    path = ROOT / "robots" / f"{name}.yaml"
    spec = load_robot_file(path)
    return build_robot(replace(spec.to_description(resolve_urdf(spec, path)), frozen={}))


def test_ur10_forward_kinematics_matches_the_example_robot_data_urdf(rng):
    """Joint map thesis -> URDF is the identity; positions agree in the URDF's base_link."""
    urdf = example_robot_data_folder() / "ur_description" / "urdf" / "ur10_robot.urdf"
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    tool = model.getFrameId("tool0")
    ur10 = full_model("ur10")
    for _ in range(200):
        q = rng.uniform(-2 * np.pi, 2 * np.pi, 6)
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(
            ur10.forward_kinematics(q), data.oMf[tool].translation, atol=1e-6
        )


def gaz_samples():
    with (DATA / "lwr4_gaz_samples.csv").open() as handle:
        rows = list(csv.reader(handle))[1:]
    upper = np.triu_indices(7)
    for row in rows:
        values = np.array(row, float)
        B = np.zeros((7, 7))
        B[upper] = values[7:35]
        yield values[:7], B + np.triu(B, 1).T, values[35:]


def test_lwr4_inertia_and_gravity_match_gaz_model():
    """B within 1e-4 relative (Frobenius); g within the fit's stated error (0.614 Nm max)."""
    lwr = full_model("lwr4")
    relative_g = []
    for q, B, g in gaz_samples():
        M = lwr.mass_matrix(q)
        assert np.linalg.norm(M - B) / np.linalg.norm(B) < 1e-4
        gravity = lwr.gravity_torque(q)
        assert np.max(np.abs(gravity - g)) < 0.614
        relative_g.append(np.linalg.norm(gravity - g) / np.linalg.norm(g))
    assert np.median(relative_g) < 0.02  # the fit's aggregate error is 1.4 %


@pytest.mark.parametrize("path", ROBOTS, ids=[p.stem for p in ROBOTS])
def test_mass_matrix_positive_definite_everywhere(path, rng):
    robot = load_robot(path)
    lower = np.maximum(robot.limits.position_lower, -np.pi)
    upper = np.minimum(robot.limits.position_upper, np.pi)
    for _ in range(1000):
        q = rng.uniform(lower, upper)
        M = robot.mass_matrix(q)
        np.testing.assert_allclose(M, M.T, atol=1e-12)
        assert np.linalg.eigvalsh(M)[0] > 0.0


def test_panda_from_example_robot_data():
    panda = load_robot(ROOT / "robots" / "panda.yaml")
    assert panda.n == 6 and panda.m == 3
    np.testing.assert_allclose(panda.limits.torque, [87, 87, 87, 87, 12, 12])
    # The TCP is on joint 7's axis, which is why joint 7 is frozen. The finger
    # joints are off the chain to the TCP: locked even without frozen:.
    full = full_model("panda")
    assert full.locked_names == ["panda_finger_joint1", "panda_finger_joint2"]
    q = np.array([0.1, -0.4, 0.2, -2.0, 0.3, 1.8, 0.0])
    other = q.copy()
    other[6] = 1.0
    np.testing.assert_allclose(
        full.forward_kinematics(q), full.forward_kinematics(other), atol=1e-12
    )


def test_example_robot_data_reference_errors(tmp_path):
    from redopt.errors import InputError

    robot = tmp_path / "robot.yaml"
    robot.write_text(
        Path(ROOT / "robots" / "panda.yaml").read_text().replace("panda.urdf", "nothing.urdf")
    )
    with pytest.raises(InputError, match="no such file in example-robot-data"):
        load_robot(robot)
