"""The simulation check: every branch with a motion built to break one limit, and its recomputation.

The check holds the torques the plant's dynamics give for the logged motion
(Pinocchio's RNEA of the plant's model), not the logged ones; a logged
torque that differs is a defect of the simulator, and a planted bug in the
controller's CasADi model is caught by the check itself.
"""

import numpy as np
import pytest

from redopt.api import load_task
from redopt.config import load_robot
from redopt.control import controller as controller_module
from redopt.results import SimResult, SimStatus
from redopt.simulation.check import SimulationDefect, SimulationLimits, checked
from redopt.simulation.run import run_simulation
from redopt.simulation.tracking import track
from tests.conftest import ROOT

SAMPLES = 5


@pytest.fixture(scope="module")
def arm():
    """The 3R planar arm: horizontal, so a still arm needs no torque."""
    return load_robot(ROOT / "robots" / "planar3r.yaml")


def _motion(robot, q, qd, qdd, tau=None):
    """A logged motion of SAMPLES equal samples, its torque the plant's unless given."""
    q, qd, qdd = (np.tile(np.asarray(v, float), (SAMPLES, 1)) for v in (q, qd, qdd))
    tau = robot.inverse_dynamics_along(q, qd, qdd) if tau is None else np.tile(tau, (SAMPLES, 1))
    x = np.zeros((SAMPLES, robot.m))
    return SimResult(SimStatus.OK, "mtn", {}, np.arange(SAMPLES) * 1e-3, q, qd, qdd, tau, x, x,
                     duration_s=(SAMPLES - 1) * 1e-3)  # fmt: skip


def _violations(robot, result, integrator="kinematic"):
    return checked(robot, result, SimulationLimits(), integrator)


Q_MID = np.array([0.3, 0.5, -0.4])


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_a_torque_beyond_its_limit_fails_on_either_side(arm, sign):
    wanted = np.array([sign * 1.5 * arm.limits.torque[0], 0.0, 0.0])
    qdd = np.linalg.solve(arm.mass_matrix(Q_MID), wanted)
    result = _violations(arm, _motion(arm, Q_MID, np.zeros(3), qdd))
    assert result.status == SimStatus.LIMIT_VIOLATION
    assert result.check.max_torque_ratio == pytest.approx(1.5, rel=1e-12)
    assert result.check.max_velocity_ratio == 0.0
    assert result.check.max_position_violation_rad == 0.0
    assert result.check.violations == [
        "joint 1 (joint1) at t = 0.0000 s (limit 20 Nm) reaches 1.5 times its torque limit"
    ]


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_a_velocity_beyond_its_limit_fails_on_either_side(arm, sign):
    qd = np.array([0.0, sign * 1.5 * arm.limits.velocity[1], 0.0])
    # The acceleration that cancels the velocity's torque: only the velocity is wrong.
    qdd = np.linalg.solve(arm.mass_matrix(Q_MID), -arm.nonlinear_effects(Q_MID, qd))
    result = _violations(arm, _motion(arm, Q_MID, qd, qdd))
    assert result.status == SimStatus.LIMIT_VIOLATION
    assert result.check.max_velocity_ratio == pytest.approx(1.5, rel=1e-12)
    assert result.check.max_torque_ratio < 1e-12
    assert len(result.check.violations) == 1 and "joint 2 (joint2)" in result.check.violations[0]


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_a_joint_beyond_its_range_fails_on_either_side(arm, sign):
    q = Q_MID.copy()
    q[2] = sign * (np.pi + 0.2)
    result = _violations(arm, _motion(arm, q, np.zeros(3), np.zeros(3)))
    assert result.status == SimStatus.LIMIT_VIOLATION
    assert result.check.max_position_violation_rad == pytest.approx(0.2, rel=1e-12)
    assert result.check.max_torque_ratio == 0.0 and result.check.max_velocity_ratio == 0.0
    assert result.check.violations == [
        "joint 3 (joint3) at t = 0.0000 s leaves its range by 0.2 rad"
    ]


def test_a_motion_within_its_limits_passes(arm):
    wanted = np.array([0.99, -0.99, 0.5]) * arm.limits.torque
    qdd = np.linalg.solve(arm.mass_matrix(Q_MID), wanted)
    result = _violations(arm, _motion(arm, Q_MID, np.zeros(3), qdd))
    assert result.status == SimStatus.OK
    assert result.check.max_torque_ratio == pytest.approx(0.99, rel=1e-12)


def test_a_logged_torque_that_is_not_the_plants_is_a_defect(arm):
    qdd = np.array([1.0, -2.0, 0.5])
    right = arm.inverse_dynamics(Q_MID, np.zeros(3), qdd)
    wrong = right + np.array([0.0, 1e-3, 0.0])
    with pytest.raises(SimulationDefect, match=r"joint 2 \(joint2\) at t = 0.0000 s"):
        _violations(arm, _motion(arm, Q_MID, np.zeros(3), qdd, tau=wrong))
    # The dynamic integrator's logged torque is its input: checked as it is.
    held = _violations(arm, _motion(arm, Q_MID, np.zeros(3), qdd, tau=3 * arm.limits.torque),
                       "dynamic")  # fmt: skip
    assert held.check.max_torque_ratio == pytest.approx(3.0)


def test_the_kinematic_update_with_a_mismatched_model_logs_the_plants_torque():
    changes = {"simulation.model_mismatch.mass_scale": 1.3, "simulation.method": "mtnd"}
    problem = load_task(ROOT / "tasks/thesis/ch3_3r_short.yaml", changes)
    assert problem.model is not problem.robot
    result = run_simulation(problem)
    assert result.status == SimStatus.OK
    plant = problem.robot.inverse_dynamics_along(result.q, result.qd, result.qdd)
    controllers = problem.model.inverse_dynamics_along(result.q, result.qd, result.qdd)
    np.testing.assert_allclose(result.tau, plant, rtol=0, atol=1e-12)
    # The controller's model asks for 30 % more of the inertial torque.
    assert np.abs(controllers - plant).max() > 0.1 * np.abs(plant).max()


def test_a_gravity_bug_in_the_controllers_casadi_model_is_caught_by_the_check(
    monkeypatch, tmp_path
):
    monkeypatch.setenv("REDOPT_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("REDOPT_COMPILE", "off")
    monkeypatch.setattr(controller_module, "_COMPILED", {})
    terms = controller_module.SymbolicTerms.__call__

    def with_gravity_off_by_one_percent(self, q, qd):
        right = terms(self, q, qd)
        return controller_module.Terms(right.M, right.S, 1.01 * right.g, right.J, right.x, right.h)

    monkeypatch.setattr(controller_module.SymbolicTerms, "__call__",
                        with_gravity_off_by_one_percent)  # fmt: skip
    problem = load_task(ROOT / "tasks/thesis/ch3_lwr_line.yaml", {"simulation.method": "mtn"})
    with pytest.raises(SimulationDefect, match="the plant's dynamics"):
        run_simulation(problem)


def test_track_never_applies_more_than_the_torque_limits():
    # Holding the LWR still needs its gravity torques; allow half of them.
    robot = load_task(ROOT / "tasks/thesis/ch2_lwr_line.yaml").robot
    q0 = np.array([-1.12, 1.8, -0.55, 1.71, 2.43, 0.29])
    needed = np.abs(robot.gravity_torque(q0))
    limits = np.maximum(0.5 * needed, 1e-3)
    t = np.arange(51) * 1e-3
    q = np.tile(q0, (len(t), 1))
    zero = np.zeros_like(q)
    result = track(robot, robot, t, q, zero, zero, "computed_torque", torque_limits=limits)
    assert result.saturated == 1.0
    assert np.all(np.abs(result.tau) <= limits + 1e-12)
    assert np.abs(result.tau).max(axis=0) == pytest.approx(limits)
    assert result.max_joint_error_rad > 1e-4  # the clipped arm sags
