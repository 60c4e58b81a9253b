"""Each shipped robot's model, as redopt loads it, equals the one built here independently.

tests/independent.py reads the robot file with PyYAML and builds the model
again (Pinocchio's URDF parser and ElementTree for the limits, or the DH
transforms multiplied out by hand): the joints, their limits and ranges,
the task point's position at random postures (the frames) and the torques
at random states (the inertias, the gravity) must agree.
"""

import numpy as np
import pytest

from redopt.config import load_robot
from tests.conftest import ROOT
from tests.independent import independent_robot

ROBOT_FILES = sorted((ROOT / "robots").glob("*.yaml")) + [
    ROOT / "tests" / "data" / "ur5.yaml",
    ROOT / "tests" / "data" / "rprr.yaml",
]


@pytest.mark.parametrize("path", ROBOT_FILES, ids=lambda p: p.stem)
def test_the_loaded_model_is_the_files(path):
    robot, reference = load_robot(path), independent_robot(path)
    assert robot.n == len(reference.active)
    assert [robot.model.names[i + 1] for i in range(robot.n)] == reference.active
    limits = robot.limits
    np.testing.assert_array_equal(limits.position_lower, reference.lower)
    np.testing.assert_array_equal(limits.position_upper, reference.upper)
    np.testing.assert_array_equal(limits.velocity, reference.velocity)
    np.testing.assert_array_equal(limits.torque, reference.torque)
    rng = np.random.default_rng(11)
    low = np.where(np.isfinite(reference.lower), reference.lower, -np.pi)
    high = np.where(np.isfinite(reference.upper), reference.upper, np.pi)
    for _ in range(10):
        q = rng.uniform(low, high)
        qd, qdd = rng.normal(size=robot.n), rng.normal(size=robot.n)
        np.testing.assert_allclose(robot.forward_kinematics(q), reference.position(q),
                                   rtol=0, atol=1e-12)  # fmt: skip
        tau = reference.torques(q, qd, qdd)
        np.testing.assert_allclose(robot.inverse_dynamics(q, qd, qdd), tau,
                                   rtol=1e-10, atol=1e-10)  # fmt: skip


def test_a_swapped_range_is_seen(tmp_path):
    # The model check would catch a builder that swapped two joints' ranges.
    import yaml

    data = yaml.safe_load((ROOT / "robots" / "lwr4.yaml").read_text())
    data["joints"][0]["position"], data["joints"][1]["position"] = (
        data["joints"][1]["position"],
        data["joints"][0]["position"],
    )
    path = tmp_path / "swapped.yaml"
    path.write_text(yaml.safe_dump(data))
    original = independent_robot(ROOT / "robots" / "lwr4.yaml")
    assert not np.array_equal(load_robot(path).limits.position_upper, original.upper)
    np.testing.assert_array_equal(load_robot(path).limits.position_upper,
                                  independent_robot(path).upper)  # fmt: skip
