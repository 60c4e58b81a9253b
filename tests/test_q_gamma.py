"""Q_gamma of eq. (2.17), both readings: the matrix power and the entrywise emulation."""

import casadi as ca
import numpy as np
import pytest
import scipy.linalg

import redopt
from redopt.errors import InputError
from redopt.redundancy.symbolic import inertia_weights
from tests.conftest import ROOT, TASK_3R_LINE


def weights(robot, q, gamma, reading):
    M = ca.SX.sym("M", robot.n, robot.n)
    Q_gamma, Q_gamma_inv = inertia_weights(M, robot.limits.torque, gamma, reading=reading)
    function = ca.Function("w", [M], [Q_gamma, Q_gamma_inv])
    return [np.asarray(value) for value in function(robot.mass_matrix(q))]


def direct_q(robot, q):
    A = np.diag(1.0 / robot.limits.torque) @ robot.mass_matrix(q)
    return A.T @ A


@pytest.mark.parametrize("gamma", [0.4, 0.8, 1.3])
def test_both_readings_match_a_direct_computation(planar3r, rng, gamma):
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, planar3r.n)
        Q = direct_q(planar3r, q)
        matrix, matrix_inv = weights(planar3r, q, gamma, "matrix")
        expected = scipy.linalg.fractional_matrix_power(Q, gamma).real
        np.testing.assert_allclose(matrix, expected, rtol=1e-9, atol=1e-14)
        entrywise, entrywise_inv = weights(planar3r, q, gamma, "entrywise")
        np.testing.assert_allclose(entrywise, np.sign(Q) * np.abs(Q) ** gamma, rtol=1e-12)
        np.testing.assert_allclose(entrywise_inv @ entrywise, np.eye(3), atol=1e-8)
        np.testing.assert_allclose(matrix_inv @ matrix, np.eye(3), atol=1e-8)


def test_negative_entries_keep_their_sign_on_a_spatial_robot(rng):
    robot = redopt.load_task(ROOT / "tasks" / "thesis" / "ch2_lwr_line.yaml").robot
    q = rng.uniform(-1.0, 1.0, robot.n)
    Q = direct_q(robot, q)
    assert (Q < 0).any()  # off-diagonal inertia terms of a spatial arm
    entrywise, _ = weights(robot, q, 0.8, "entrywise")
    np.testing.assert_allclose(entrywise, np.sign(Q) * np.abs(Q) ** 0.8, rtol=1e-12)
    np.testing.assert_allclose(entrywise, entrywise.T, rtol=1e-12)


@pytest.mark.parametrize("method", ["wpv", "acc"])
def test_gamma_one_gives_the_same_joint_path_both_ways(method):
    paths = {}
    for reading in ("matrix", "entrywise"):
        overrides = {f"planner.{method}.gamma": 1.0, f"planner.{method}.q_gamma": reading}
        problem = redopt.load_task(TASK_3R_LINE, overrides, method)
        paths[reading] = redopt.plan(problem).joint_path.q
    np.testing.assert_allclose(paths["matrix"], paths["entrywise"], atol=1e-8)


def test_the_readings_differ_and_the_entrywise_one_reproduces_table_2_1():
    durations = {}
    for reading in ("matrix", "entrywise"):
        for method in ("wpv", "acc"):
            problem = redopt.load_task(TASK_3R_LINE, {f"planner.{method}.q_gamma": reading}, method)
            result = redopt.plan(problem)
            assert result.status == "ok", result.message
            durations[reading, method] = result.duration_s
    # Table 2.1: WPV 0.4346 s, ACC 0.3840 s (within 0.5 % on the 8001-point grid).
    assert durations["entrywise", "wpv"] == pytest.approx(0.4346, rel=5e-3)
    assert durations["entrywise", "acc"] == pytest.approx(0.3840, rel=5e-3)
    assert durations["matrix", "wpv"] > 0.59 and durations["matrix", "acc"] > 0.97


def test_gamma_zero_with_the_entrywise_reading_is_an_input_error():
    with pytest.raises(InputError, match="gives the all-ones matrix, which is singular"):
        redopt.load_task(TASK_3R_LINE, {"planner.wpv.gamma": 0}, "wpv")
    redopt.load_task(TASK_3R_LINE, {"planner.wpv.gamma": 0, "planner.wpv.q_gamma": "matrix"})


def test_refinement_doubles_the_grid_until_t_f_converges():
    problem = redopt.load_task(
        TASK_3R_LINE, {"topp.gridpoints": None, "topp.refine_tolerance": 1e-3}, "pgv"
    )
    timing = redopt.plan(problem).timing
    points = [p for p, _ in timing.refinement]
    durations = [t for _, t in timing.refinement]
    assert points[:2] == [1001, 2001] and all(
        b == 2 * a - 1 for a, b in zip(points, points[1:], strict=False)
    )
    assert abs(durations[-1] - durations[-2]) / durations[-1] < 1e-3
    assert all(abs(b - a) / b >= 1e-3 for a, b in zip(durations[:-2], durations[1:-1], strict=True))
    assert len(timing.grid) == points[-1] and timing.duration == durations[-1]
