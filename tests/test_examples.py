"""The example arms of tasks/examples (URDFs of example-robot-data) at the defaults.

Every path task plans with each of the three schemes with status ok, every
joint within its range, torques and velocities within 1.01 of the limits
(and orientations within 1e-4 rad); every simulation's statuses agree with
the limits it reports. The plans are checked here again, independently of
the planner's own check: torques by Pinocchio's RNEA along the trajectory, on
the model built again from the robot file (tests/independent.py).
"""

import numpy as np
import pytest

from redopt.api import load_task, simulate_all
from redopt.planner import plan
from tests.conftest import ROOT, fast_few
from tests.independent import independent_robot

EXAMPLES = ROOT / "tasks" / "examples"
PATH_TASKS = sorted(
    p.stem
    for p in EXAMPLES.glob("*.yaml")
    if not p.stem.endswith(("_track", "_goal")) and p.stem != "panda_circle"
)
TRACK_TASKS = sorted(p.stem for p in EXAMPLES.glob("*_track.yaml"))


def test_three_arms_of_three_makers_beyond_the_panda():
    arms = {name.split("_")[0] for name in PATH_TASKS}
    assert {"xarm7", "jaco2", "z1"} <= arms
    for arm in ("xarm7", "jaco2", "z1"):
        kinds = {name.removeprefix(arm + "_") for name in PATH_TASKS if name.startswith(arm)}
        assert "line" in kinds and kinds & {"circle", "arc"}, arm
        assert any(kind.startswith(("pose", "axis")) for kind in kinds), arm
        assert (EXAMPLES / f"{arm}_track.yaml").is_file()
        assert (EXAMPLES / f"{arm}_goal.yaml").is_file()


FAST_CASES = {"jaco2_line-acc", "z1_axis_line-wpv", "xarm7_pose_line-pgv"}
CASES = [(name, method) for name in PATH_TASKS for method in ("pgv", "wpv", "acc")]


@pytest.mark.parametrize("case", fast_few(CASES, FAST_CASES, [f"{n}-{m}" for n, m in CASES]))
def test_example_paths_plan_within_every_limit(case):
    name, method = case
    problem = load_task(EXAMPLES / f"{name}.yaml", [], method)
    result = plan(problem)
    assert result.status == "ok", result.message
    check = result.check
    assert check.max_torque_ratio <= 1.01 and check.max_velocity_ratio <= 1.01
    assert check.max_path_error_m <= 1e-4
    if problem.path.dim > 3:
        assert check.max_orientation_error_rad <= 1e-4
    # The model and limits built again from the robot file, not redopt's.
    reference, trajectory = independent_robot(problem.robot.source), result.trajectory
    assert np.all(trajectory.q >= reference.lower) and np.all(trajectory.q <= reference.upper)
    tau = reference.torques(trajectory.q, trajectory.qd, trajectory.qdd)
    assert np.max(np.abs(tau) / reference.torque) <= 1.01
    assert np.max(np.abs(trajectory.qd) / reference.velocity) <= 1.01


@pytest.mark.slow
@pytest.mark.parametrize("name", TRACK_TASKS)
def test_example_simulations_report_statuses_that_match_their_limits(name):
    problem = load_task(EXAMPLES / f"{name}.yaml")
    outcomes = simulate_all(problem)
    statuses = {method: result.status for method, result in outcomes.items()}
    # The limits recomputed from the logged motion on the model built again from the file.
    reference = independent_robot(problem.robot.source)
    for method, result in outcomes.items():
        tau = reference.torques(result.q, result.qd, result.qdd)
        width = np.min(reference.upper - reference.lower)
        outside = np.maximum(reference.lower - result.q, result.q - reference.upper).max()
        within = (
            outside <= 0.01 * width
            and np.max(np.abs(result.qd) / reference.velocity) <= 1.01
            and np.max(np.abs(tau) / reference.torque) <= 1.01
        )
        assert (result.status == "ok") == within, (method, result.status)
        np.testing.assert_allclose(np.max(np.abs(tau) / reference.torque),
                                   result.check.max_torque_ratio, rtol=1e-9)  # fmt: skip
    # Chapter 3's finding on these arms: only the damped schemes hold the null space.
    assert statuses["mtnd"] == statuses["mbpd"] == "ok", statuses
    assert statuses["mtn"] != "ok" and statuses["mbp"] != "ok", statuses


@pytest.mark.slow
def test_a_goal_example_passes_its_verification():
    """Collocation at its defaults on a 5-joint URDF arm (the others take minutes)."""
    problem = load_task(EXAMPLES / "jaco2_goal.yaml")
    result = plan(problem)
    assert result.status == "ok", result.message
    verification = result.collocation["verification"]
    assert verification["passed"] and verification["terminal_error"] <= 1e-3
    assert verification["max_velocity_ratio"] <= 1.01
    assert verification["interpolation_velocity_ratio"] <= 1.01
    # A global optimum: TOPP-RA on its own joint path is not faster (to 1 %).
    assert verification["topp_duration_s"] >= 0.99 * result.duration_s
