"""Torque control (Chapter 3): LQ solutions, the preview matrices, timing laws, runs."""

from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest
from scipy.linalg import null_space

from redopt.config import load_robot, load_simulation
from redopt.control import CONTROLLERS, ControlParams, MBPParams, MTNDParams
from redopt.model.symbolic import SymbolicRobot
from redopt.results import SimStatus
from redopt.simulation import run_simulation
from redopt.timing.law import ArcLengthPath, TimingLawError, TrapezoidalSpeed
from tests.conftest import ROOT

LONG = ROOT / "tasks" / "thesis" / "ch3_3r_long.yaml"
SHORT = ROOT / "tasks" / "thesis" / "ch3_3r_short.yaml"


@pytest.fixture(scope="module")
def heavy():
    return load_robot(ROOT / "robots" / "planar3r_heavy.yaml")


@pytest.fixture(scope="module")
def ur10():
    return load_robot(ROOT / "robots" / "ur10.yaml")


def _params(robot, method, preview=0.05):
    m, n = robot.m, robot.n
    kp, kd = np.full(m, 10.0), np.full(m, 2.0)
    damping = np.linspace(1.0, 3.0, n)
    return {
        "mtn": ControlParams(kp, kd),
        "mtnd": MTNDParams(kp, kd, damping=damping),
        "mbp": MBPParams(kp, kd, preview=preview, omega_k=1.0, omega_next=0.7),
        "mbpd": MBPParams(
            kp,
            kd,
            preview=preview,
            omega_k=0.8,
            omega_next=1.0,
            damping=damping,
            damping_next=2 * damping,
        ),
    }[method]


def _random_state(robot, rng):
    q = rng.uniform(-np.pi, np.pi, robot.n)
    qd = rng.normal(scale=1.0, size=robot.n)
    references = rng.normal(size=4 * robot.m)
    references[: robot.m] += robot.forward_kinematics(q)  # x_d near x
    return q, qd, references


@pytest.mark.parametrize("name", ["planar3r_heavy", "ur10"])
def test_symbolic_coriolis_factorization_matches_pinocchio(name, rng):
    """S v = c(q, v), S + S^T = M', and S equals Pinocchio's computeCoriolisMatrix."""
    import casadi as ca

    robot = load_robot(ROOT / "robots" / f"{name}.yaml")
    sym = SymbolicRobot(robot)
    v = ca.SX.sym("v", robot.n)
    S = ca.Function("S", [sym.q, v], [sym.coriolis_matrix(v)])
    for _ in range(20):
        q, qd = rng.uniform(-np.pi, np.pi, robot.n), rng.normal(size=robot.n)
        value = np.asarray(S(q, qd))
        np.testing.assert_allclose(value, robot.coriolis_matrix(q, qd), atol=1e-9)
        c = robot.nonlinear_effects(q, qd) - robot.gravity_torque(q)
        np.testing.assert_allclose(value @ qd, c, atol=1e-9)
        data = robot.model.createData()
        pin.computeAllTerms(robot.model, data, q, qd)
        M_dot = pin.computeCoriolisMatrix(robot.model, data, q, qd)
        M_dot = M_dot + M_dot.T
        step = 1e-6
        finite = (robot.mass_matrix(q + step * qd) - robot.mass_matrix(q - step * qd)) / (2 * step)
        np.testing.assert_allclose(M_dot, finite, atol=1e-6)


@pytest.mark.parametrize("method", ["mtn", "mtnd", "mbp", "mbpd"])
@pytest.mark.parametrize("robot_name", ["heavy", "ur10"])
def test_lq_solution_meets_the_task_and_is_optimal(method, robot_name, request, rng):
    """A qdd = b to 1e-9, and no null-space perturbation lowers the cost (3.1a)."""
    robot = request.getfixturevalue(robot_name)
    controller = CONTROLLERS[method](robot, _params(robot, method))
    for _ in range(10):
        q, qd, references = _random_state(robot, rng)
        Q, r, A, b = controller.lq_problem(q, qd, references)
        assert np.min(np.linalg.eigvalsh(Q)) > 0  # positive definite (Appendix C)
        command = controller.command(q, qd, references)

        # The full minimizer (both instants for the preview schemes), by KKT.
        k, p = Q.shape[0], A.shape[0]
        kkt = np.block([[Q, A.T], [A, np.zeros((p, p))]])
        full = np.linalg.solve(kkt, np.concatenate([-r, b]))[:k]
        np.testing.assert_allclose(command.qdd, full[: robot.n], rtol=1e-7, atol=1e-7)
        np.testing.assert_allclose(A @ full, b, atol=1e-9 * max(1.0, np.abs(b).max()))

        def cost(a, Q=Q, r=r):
            return 0.5 * a @ Q @ a + r @ a

        basis = null_space(A)
        for direction in basis.T:
            for size in (1e-3, -1e-3, 1e-1):
                assert cost(full + size * direction) >= cost(full) - 1e-9 * abs(cost(full))
        # tau_k = M qdd_k + c + g, eq. (3.1b).
        expected = robot.inverse_dynamics(q, qd, command.qdd)
        np.testing.assert_allclose(command.tau, expected, atol=1e-8)


def test_preview_matrices_are_those_of_eq_3_19_and_3_21(ur10, rng):
    """Q, r, A, b of MBPD against (3.19)/(3.21) typed in from the thesis, with Pinocchio."""
    robot, T = ur10, 0.05
    params = _params(robot, "mbpd", preview=T)
    controller = CONTROLLERS["mbpd"](robot, params)
    wk, wn = params.omega_k, params.omega_next
    Dk, Dn = np.diag(params.damping), np.diag(params.damping_next)
    for _ in range(5):
        q, qd, references = _random_state(robot, rng)
        Q, r, A, b = controller.lq_problem(q, qd, references)
        qp = q + qd * T
        M, S, g = robot.mass_matrix(q), robot.coriolis_matrix(q, qd), robot.gravity_torque(q)
        Mp, gp = robot.mass_matrix(qp), robot.gravity_torque(qp)
        Sp = robot.coriolis_matrix(qp, qd) + Dn @ Mp  # (3.27): S_k+ -> S_k+ + D_k+1 M_k+
        Sk = S + Dk @ M
        expected_Q = np.block(
            [
                [wk * M @ M + wn * T**2 * Sp.T @ Sp, wn * T * Sp.T @ Mp],
                [wn * T * Mp @ Sp, wn * Mp @ Mp],
            ]
        )
        expected_r = np.concatenate(
            [wk * M @ (Sk @ qd + g) + wn * T * Sp.T @ (Sp @ qd + gp), wn * Mp @ (Sp @ qd + gp)]
        )
        np.testing.assert_allclose(Q, expected_Q, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(r, expected_r, rtol=1e-9, atol=1e-9)
        J, Jp = robot.jacobian(q), robot.jacobian(qp)
        expected_A = np.block([[J, np.zeros_like(J)], [Jp - J, Jp]])
        np.testing.assert_allclose(A, expected_A, atol=1e-12)
        m = robot.m
        x_d, xd_d, xdd_d, xdd_next = np.split(references, 4)
        x, xd = robot.forward_kinematics(q), J @ qd
        feedback = xdd_d + params.kd * (xd_d - xd) + params.kp * (x_d - x)
        np.testing.assert_allclose(b[:m], feedback - robot.jacobian_drift(q, qd), atol=1e-9)
        np.testing.assert_allclose(b[m:], xdd_next - (Jp - J) @ qd / T, atol=1e-9)


def test_short_preview_makes_mbp_agree_with_mtn(heavy, rng):
    """T -> 0: MBP's qdd_k tends to MTN's (the preview row decouples)."""
    mtn = CONTROLLERS["mtn"](heavy, _params(heavy, "mtn"))
    gaps = []
    for preview in (1e-3, 1e-5):
        params = replace(_params(heavy, "mbp", preview), omega_next=1.0)
        mbp = CONTROLLERS["mbp"](heavy, params)
        q, qd, references = _random_state(heavy, np.random.default_rng(5))
        a, b = mtn.command(q, qd, references).qdd, mbp.command(q, qd, references).qdd
        gaps.append(np.linalg.norm(a - b) / np.linalg.norm(a))
    assert gaps[1] < 1e-4
    assert gaps[1] < gaps[0]


def test_trapezoidal_law_covers_the_length_in_the_stated_time():
    """sigma(t_f) = l, integral of sigma' = l, and t_f of eq. (3.32)."""
    law = TrapezoidalSpeed.from_limits(1.885, v_max=0.2, a_max=0.2)
    assert law.duration == pytest.approx((1.885 * 0.2 + 0.2**2) / (0.2 * 0.2))
    assert law.duration == pytest.approx(10.425)
    t = np.linspace(0.0, law.duration, 200001)
    sigma, speed, acceleration = law.evaluate(t)
    assert sigma[-1] == pytest.approx(1.885, abs=1e-12)
    assert np.sum(0.5 * (speed[1:] + speed[:-1]) * np.diff(t)) == pytest.approx(1.885, rel=1e-8)
    assert np.max(speed) == pytest.approx(0.2) and np.max(np.abs(acceleration)) == 0.2
    assert speed[0] == 0 and speed[-1] == pytest.approx(0.0, abs=1e-12)
    # Bang-bang when the cruise vanishes: t_f = 2 sqrt(l / a_max), peak sqrt(a_max l).
    bang = TrapezoidalSpeed.from_limits(1.1738, a_max=np.sqrt(2))
    assert bang.duration == pytest.approx(2 * np.sqrt(1.1738 / np.sqrt(2)))
    assert TrapezoidalSpeed.from_limits(1.1738, v_max=5.0, a_max=np.sqrt(2)) == bang
    # The same profile from t_f and one of the limits.
    for given in ({"a_max": 0.2}, {"v_max": 0.2}):
        again = TrapezoidalSpeed.from_limits(1.885, t_f=law.duration, **given)
        assert again.v_peak == pytest.approx(0.2) and again.a_max == pytest.approx(0.2)


@pytest.mark.parametrize(
    "arguments,text",
    [
        ({"a_max": 1.0, "t_f": 0.5}, "too short"),
        ({"v_max": 0.1, "t_f": 1.0}, "cannot cover"),
        ({"v_max": 1.0, "t_f": 3.0}, "cruise shorter"),
        ({"v_max": 1.0}, "give"),
    ],
)
def test_inconsistent_timing_laws_are_errors(arguments, text):
    with pytest.raises(TimingLawError, match=text):
        TrapezoidalSpeed.from_limits(1.0, **arguments)


def test_arc_length_path_has_a_unit_tangent():
    from redopt.paths import Ellipse

    ellipse = Ellipse(
        centre=np.zeros(2), axes=np.eye(2), semi_axes=(0.3, 0.1), start_angle=0.0, sweep=np.pi
    )
    path = ArcLengthPath(ellipse)
    sigma = np.linspace(0.0, path.length, 1001)
    x, tangent, curvature = path.derivatives(sigma)
    np.testing.assert_allclose(np.linalg.norm(tangent, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.sum(tangent * curvature, axis=1), 0.0, atol=1e-9)
    step = np.linalg.norm(np.diff(x, axis=0), axis=1)
    # Chords of equal arcs: equal to the arc to O(curvature^2 arc^2) = 2e-5 here.
    np.testing.assert_allclose(step, path.length / 1000, rtol=1e-4)


@pytest.fixture(scope="module")
def long_runs():
    _, problem = load_simulation(LONG)
    return {method: run_simulation(problem, method) for method in ("mtn", "mtnd", "mbp", "mbpd")}


def test_mtn_whips_on_the_long_path_and_the_others_do_not(long_runs):
    """Fig. 3.3: MTN's velocity grows and its torque peaks near the end."""
    figures = {method: run.indices() for method, run in long_runs.items()}
    mtn = figures.pop("mtn")
    for name, other in figures.items():
        assert mtn["peak_torque_norm"] > 1.5 * other["peak_torque_norm"], name
        assert mtn["final_velocity_norm"] > 1.3 * other["final_velocity_norm"], name
        assert other["max_cartesian_error_m"] <= 1e-3, name
    assert figures["mtnd"]["final_velocity_norm"] < 0.05
    assert figures["mbpd"]["final_velocity_norm"] < 0.05
    assert figures["mbp"]["mean_torque_norm"] < min(
        figures[m]["mean_torque_norm"] for m in ("mtnd", "mbpd")
    )
    run = long_runs["mtn"]
    peak = int(np.argmax(run.torque_norm))
    assert run.t[peak] > 0.8 * run.duration_s  # the peak comes near the end
    # Growing joint velocities: the largest comes in the last fifth, 1.5 times the mid-motion one.
    assert run.t[np.argmax(run.velocity_norm)] > 0.8 * run.duration_s
    middle = np.searchsorted(run.t, 0.5 * run.duration_s)
    assert run.velocity_norm[-1] > 1.5 * run.velocity_norm[middle]
    for run in long_runs.values():
        assert run.status is SimStatus.OK
        assert run.t[-1] == pytest.approx(run.duration_s)
        # Every run is re-checked: the logged torques are the model's inverse dynamics.
        robot = load_robot(ROOT / "robots" / "planar3r_heavy.yaml")
        for k in range(0, len(run.t), 300):
            expected = robot.inverse_dynamics(run.q[k], run.qd[k], run.qdd[k])
            np.testing.assert_allclose(run.tau[k], expected, atol=1e-9)
            np.testing.assert_allclose(robot.forward_kinematics(run.q[k]), run.x[k], atol=1e-12)


def test_the_four_methods_agree_on_the_short_path():
    _, problem = load_simulation(SHORT)
    means = [run_simulation(problem, m).indices()["mean_torque_norm"] for m in CONTROLLERS]
    assert max(means) / min(means) < 1.05


def test_dynamic_integrator_tracks_like_the_kinematic_one():
    """tau_k held over the step, integrated by RK4 with ABA: the same motion to first order."""
    _, kinematic = load_simulation(SHORT)
    _, dynamic = load_simulation(SHORT, ["simulation.integrator=dynamic"])
    a, b = run_simulation(kinematic, "mbpd"), run_simulation(dynamic, "mbpd")
    assert b.status is SimStatus.OK
    assert b.indices()["max_cartesian_error_m"] < 1e-3
    assert b.indices()["mean_torque_norm"] == pytest.approx(
        a.indices()["mean_torque_norm"], rel=0.01
    )
    np.testing.assert_allclose(b.q[-1], a.q[-1], atol=1e-3)


def test_model_mismatch_is_felt_only_through_the_plant():
    _, exact = load_simulation(SHORT, ["simulation.integrator=dynamic"])
    _, perturbed = load_simulation(
        SHORT, ["simulation.integrator=dynamic", "simulation.model_mismatch.mass_scale=1.2"]
    )
    assert perturbed.model is not perturbed.robot
    np.testing.assert_allclose(
        perturbed.model.mass_matrix(perturbed.q0), 1.2 * exact.robot.mass_matrix(exact.q0)
    )
    a, b = run_simulation(exact, "mtnd"), run_simulation(perturbed, "mtnd")
    assert b.status is SimStatus.OK
    # The (weak) task feedback keeps the task, with a larger error than the exact model's.
    assert a.indices()["max_cartesian_error_m"] < b.indices()["max_cartesian_error_m"] < 0.05


def test_divergence_stops_the_run_and_keeps_the_data():
    _, problem = load_simulation(LONG, ["simulation.max_velocity_norm=3"])
    run = run_simulation(problem, "mtn")
    assert run.status is SimStatus.DIVERGED
    assert "max_velocity_norm" in run.message
    assert 0 < run.stopped_at_s < run.duration_s
    assert run.t[-1] < run.stopped_at_s and len(run.t) == len(run.q) == len(run.tau)
    assert np.all(run.velocity_norm <= 3.0)


def test_rank_loss_is_a_status(tmp_path):
    task = tmp_path / "reach.yaml"
    text = LONG.read_text().replace("length: 1.1738", "length: 2.5")
    task.write_text(
        text.replace("robot: planar3r_heavy", f"robot: {ROOT / 'robots' / 'planar3r_heavy.yaml'}")
    )
    # Past the reach of 3 m: J's smallest singular value falls before the velocity explodes.
    _, problem = load_simulation(task, ["simulation.min_singular_value=0.05"])
    run = run_simulation(problem, "mtn")
    assert run.status is SimStatus.SINGULAR
    assert "lost rank" in run.message
