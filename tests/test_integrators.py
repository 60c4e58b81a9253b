"""The held-acceleration updates of Chapter 3, and the rest-equilibrium start."""

import numpy as np
import pytest

import redopt
from redopt.simulation.simulator import advance
from redopt.simulation.start import equilibrium_residual, rest_equilibrium, spectral_radius
from tests.conftest import ROOT


def one_mode_map(w, h, integrator):
    """The update on qdd = -w^2 q (an undamped mode), as a 2 x 2 matrix."""
    columns = []
    for state in (np.array([1.0, 0.0]), np.array([0.0, 1.0])):
        q, qd = advance(state[:1], state[1:], -(w**2) * state[:1], h, integrator)
        columns.append(np.concatenate([q, qd]))
    return np.column_stack(columns)


@pytest.mark.parametrize("w", [5.0, 20.0, 58.2, 150.0])
def test_the_held_acceleration_update_grows_an_undamped_mode_as_the_formula_says(w):
    h = 0.01
    growth = np.max(np.abs(np.linalg.eigvals(one_mode_map(w, h, "kinematic"))))
    assert growth == pytest.approx(np.sqrt(1 + (w * h) ** 2 / 2), rel=1e-12)
    if w * h < 2:  # symplectic Euler keeps it on the unit circle
        stable = np.abs(np.linalg.eigvals(one_mode_map(w, h, "semi_implicit")))
        np.testing.assert_allclose(stable, 1.0, rtol=1e-12)
    assert np.sqrt(1 + (58.2 * h) ** 2 / 2) == pytest.approx(1.0813, abs=1e-4)


def test_the_semi_implicit_update_moves_the_position_with_the_new_velocity():
    q, qd, qdd, h = np.array([1.0, 2.0]), np.array([0.5, -1.0]), np.array([3.0, 4.0]), 0.1
    q_next, qd_next = advance(q, qd, qdd, h, "semi_implicit")
    np.testing.assert_allclose(qd_next, qd + h * qdd)
    np.testing.assert_allclose(q_next, q + h * (qd + h * qdd))
    q_kin, qd_kin = advance(q, qd, qdd, h, "kinematic")
    np.testing.assert_allclose(q_kin, q + h * qd + h**2 / 2 * qdd)
    np.testing.assert_allclose(qd_kin, qd_next)


def test_the_rest_equilibrium_search_finds_a_stable_start_on_the_lwr():
    problem = redopt.load_task(ROOT / "tasks" / "thesis" / "ch3_lwr_line.yaml")
    start = problem.start
    assert start.converged and start.residual < 1e-6 and start.position_error_m < 1e-6
    assert np.linalg.norm(equilibrium_residual(problem.robot, problem.q0)) < 1e-6
    np.testing.assert_allclose(
        problem.robot.forward_kinematics(problem.q0), problem.path.position(0.0), atol=1e-9
    )
    assert start.spectral_radius == pytest.approx(1.0, abs=1e-6)
    # The same equilibrium is unstable under the held-acceleration update (3.13).
    params = problem.params["mtn"]
    assert spectral_radius(problem.robot, params, problem.q0, 0.01, "kinematic") > 1.05
    unstable = rest_equilibrium(
        problem.robot, problem.path.position(0.0), start.seed, params, 0.01, "kinematic", 3
    )
    assert not unstable.converged and "unstable" in unstable.message


def test_the_reshipped_lwr_line_completes_with_all_four_schemes_within_the_limits():
    problem = redopt.load_task(ROOT / "tasks" / "thesis" / "ch3_lwr_line.yaml")
    means = []
    for method, result in redopt.simulate_all(problem).items():
        assert result.status == "ok", (method, result.message)
        assert result.check.max_velocity_ratio < 1 and result.check.max_torque_ratio < 1
        means.append(result.indices()["mean_torque_norm"])
    assert max(means) - min(means) < 1e-3 * max(means)  # as the thesis: all very similar
