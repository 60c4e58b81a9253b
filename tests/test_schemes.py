"""Step 1 schemes and the Table 2.1 durations."""

import numpy as np
import pytest

from redopt.config import load_task
from redopt.planner import plan
from tests import reference
from tests.conftest import TASK_3R_LINE


def on_path_error(problem, joint_path):
    reached = np.array([problem.robot.forward_kinematics(q) for q in joint_path.q])
    return np.max(np.linalg.norm(reached - problem.path.position(joint_path.s), axis=1))


@pytest.mark.parametrize(
    "method,overrides",
    [
        ("pgv", ["planner.pgv.delta=0"]),
        ("pgv", ["planner.pgv.delta=0.005"]),
        ("wpv", ["planner.wpv.gamma=1.3"]),
        ("acc", []),
    ],
)
def test_samples_follow_the_path(method, overrides):
    _, problem = load_task(TASK_3R_LINE, overrides, method)
    joint_path = problem_scheme(problem).resolve(problem.path, problem.q0, problem.ds)
    assert len(joint_path.s) == 1001
    np.testing.assert_allclose(joint_path.q[0], problem.q0)
    limit = 1e-7
    assert on_path_error(problem, joint_path) < limit


def problem_scheme(problem):
    from redopt.redundancy import SCHEMES

    return SCHEMES[problem.method](problem.robot, problem.params)


def test_pgv_without_gradient_is_the_pseudoinverse_ode():
    """delta = 0: q' = J# x' (2.11); compare with a fine RK4 integration."""
    _, problem = load_task(TASK_3R_LINE, ["planner.pgv.delta=0"], "pgv")
    joint_path = problem_scheme(problem).resolve(problem.path, problem.q0, problem.ds)
    robot, velocity = problem.robot, problem.path.velocity(0.0)

    def rate(q):
        return np.linalg.pinv(robot.jacobian(q)) @ velocity

    q, h = problem.q0.copy(), 1e-4
    for _ in range(10000):
        k1 = rate(q)
        k2 = rate(q + h / 2 * k1)
        k3 = rate(q + h / 2 * k2)
        k4 = rate(q + h * k3)
        q = q + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(joint_path.q[-1], q, atol=2e-3)


def test_acc_first_sample_satisfies_the_second_order_scheme():
    """The first ACC step against eqs. (2.24)-(2.30), recomputed with numpy and Pinocchio."""
    _, problem = load_task(TASK_3R_LINE, ["planner.acc.q_gamma=matrix"], "acc")
    p, robot, path, q0 = problem.params, problem.robot, problem.path, problem.q0
    joint_path = problem_scheme(problem).resolve(path, q0, problem.ds)
    M, J = robot.mass_matrix(q0), robot.jacobian(q0)
    W = reference.q_gamma(M, robot.limits.torque, p.gamma)
    J_pinv = reference.weighted_pseudoinverse(J, W)
    qp0 = J_pinv @ path.velocity(0.0)  # (2.30) with delta = 0
    np.testing.assert_allclose(joint_path.info["initial_pseudo_velocity"], qp0, atol=1e-10)
    projector = np.eye(3) - J_pinv @ J
    h = 1e-7  # J' q' by differences of J along q'
    drift = (robot.jacobian(q0 + h * qp0) - robot.jacobian(q0 - h * qp0)) / (2 * h) @ qp0
    task = J_pinv @ (path.acceleration(0.0) - drift)
    gradient = projector @ reference.k1_gradient(robot, q0, path.tangent(0.0), p.gamma)
    delta1 = min(p.delta2 * np.linalg.norm(task) / np.linalg.norm(gradient), p.delta1_max)
    qpp0 = task - delta1 * gradient - projector @ (p.damping * qp0)  # e = e' = 0 at s = 0
    # The first step holds q'' constant, q1 = q0 + ds q'0 + ds^2/2 q''0, then
    # one Gauss-Newton step onto x(ds).
    ds = problem.ds
    q1 = q0 + ds * qp0 + 0.5 * ds**2 * qpp0
    q1 += np.linalg.pinv(robot.jacobian(q1)) @ (path.position(ds) - robot.forward_kinematics(q1))
    np.testing.assert_allclose(joint_path.q[1], q1, atol=1e-11)
    assert joint_path.info["k1_end"] < joint_path.info["k1_start"]


@pytest.mark.parametrize("delta,expected,tolerance", [(0.0, 0.6082, 0.005), (0.005, 0.5535, 0.01)])
def test_table_2_1_pgv_durations(delta, expected, tolerance):
    _, problem = load_task(TASK_3R_LINE, [f"planner.pgv.delta={delta}"], "pgv")
    result = plan(problem)
    assert result.status == "ok"
    assert result.duration_s == pytest.approx(expected, rel=tolerance)
    assert result.check.max_torque_ratio <= 1.01
    assert result.check.max_path_error_m <= 1e-4


@pytest.mark.parametrize("method,overrides", [("wpv", ["planner.wpv.gamma=1.3"]), ("acc", [])])
def test_wpv_and_acc_plans_pass_their_checks(method, overrides):
    _, problem = load_task(TASK_3R_LINE, overrides, method)
    result = plan(problem)
    assert result.status == "ok", result.message
    assert result.check.max_torque_ratio <= 1.01
    assert result.check.max_path_error_m <= 1e-4
    # Torque limits only (Table 2.1): at least one joint saturates along the path.
    tau = result.trajectory.tau / problem.topp.torque_limits(problem.robot)
    assert np.median(np.max(np.abs(tau), axis=1)) > 0.95


@pytest.mark.parametrize("method", ["pgv", "wpv", "acc"])
def test_path_out_of_reach_is_a_status(method):
    """A line that leaves the workspace (reach 1.5 m): step 1 stops with a status."""
    _, problem = load_task(TASK_3R_LINE, ["path.end=[1.5, 1.5]"], method)
    result = plan(problem)
    assert result.status in ("singular", "path_lost")
    assert "s = 0." in result.message
    assert result.timing is None


def test_rank_loss_is_reported_as_singular():
    _, problem = load_task(TASK_3R_LINE, ["planner.min_singular_value=10"], "pgv")
    result = plan(problem)
    assert result.status == "singular"
    assert "loses rank at s = 0.0000" in result.message
