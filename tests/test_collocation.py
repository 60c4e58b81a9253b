"""Direct collocation (2.31): known answers and verification."""

from dataclasses import replace

import numpy as np
import pytest

from redopt.collocation import (
    CollocationSettings,
    Goal,
    PointToPoint,
    goal_configuration,
    straight_guess,
    time_guess,
)
from redopt.collocation.plan import plan_point_to_point, verify
from redopt.config import load_robot_file, load_task
from redopt.model import build_robot
from redopt.timing import ToppSettings
from tests.conftest import ROOT

TORQUE_ONLY = ToppSettings(torque=True, velocity=False, position=False)


@pytest.fixture(scope="module")
def single_joint():
    """The 3R arm with joints 2 and 3 frozen straight: one joint, inertia 2.25 kg m^2."""
    spec = load_robot_file(ROOT / "robots" / "planar3r.yaml")
    return build_robot(replace(spec.to_description(None), frozen={1: 0.0, 2: 0.0}))


@pytest.mark.parametrize(
    "transcription,tolerance", [("trapezoid", 5e-3), ("hermite_simpson", 1e-3)]
)
def test_bang_bang_time_of_a_single_joint(single_joint, transcription, tolerance):
    """Rest to rest over d = 1 rad under |tau| <= 20 Nm: t_f = 2 sqrt(d I / tau_max)."""
    assert single_joint.mass_matrix(np.zeros(1))[0, 0] == pytest.approx(2.25)
    settings = CollocationSettings(transcription=transcription, intervals=40, starts=1)
    result = plan_point_to_point(
        single_joint, np.zeros(1), Goal(q=np.ones(1)), TORQUE_ONLY, settings
    )
    assert result.status == "ok", result.message
    assert result.duration_s == pytest.approx(2 * np.sqrt(2.25 / 20), rel=tolerance)
    verification = result.collocation["verification"]
    assert verification["max_torque_ratio"] <= 1.01
    # The joint path is the simulated motion: it ends within 1 mrad of the goal.
    np.testing.assert_allclose(result.joint_path.q[-1], 1.0, atol=1e-3)
    assert verification["terminal_error"] < 1e-3
    assert verification["simulation_deviation_rad"] < 1e-3
    # TOPP on the optimal joint path finds the same time (the thesis's observation).
    assert verification["topp_duration_s"] == pytest.approx(result.duration_s, rel=0.01)
    trajectory = result.trajectory
    assert len(trajectory.t) >= 1000
    np.testing.assert_allclose(trajectory.q[-1], 1.0, atol=1e-3)
    assert np.max(np.abs(trajectory.tau)) <= 20.0 * (1 + 1e-6)


def test_refinement_is_warm_started_and_keeps_the_answer(single_joint):
    settings = CollocationSettings(intervals=20, refine=(60,), starts=1)
    result = plan_point_to_point(
        single_joint, np.zeros(1), Goal(q=np.ones(1)), TORQUE_ONLY, settings
    )
    assert result.status == "ok"
    assert result.collocation["intervals"] == 60
    assert result.duration_s == pytest.approx(2 * np.sqrt(2.25 / 20), rel=2e-3)


def test_cartesian_goal_is_reached(planar3r):
    goal = Goal(position=np.array([-0.4, 0.8]))
    q0 = np.array([3 * np.pi / 8, np.pi / 4, -np.pi / 4])
    target = goal_configuration(planar3r, q0, goal)
    np.testing.assert_allclose(planar3r.forward_kinematics(target), goal.position, atol=1e-9)
    limits = ToppSettings(torque=True, velocity=True, position=False)
    problem = PointToPoint(planar3r, q0, goal, limits, CollocationSettings(intervals=30))
    guess = straight_guess(planar3r, q0, target, time_guess(planar3r, q0, target, limits), 31)
    solution = problem.solve(30, guess)
    assert solution.success
    check, motion = verify(planar3r, solution, goal, limits)
    assert check.simulation_deviation_rad < 0.05
    assert check.terminal_error < 0.05
    assert np.max(np.abs(motion.tau)) <= 20.0 + 1e-9  # the controls respect the bound
    # A global optimum cannot be slower than TOPP on the straight joint path.
    assert solution.t_f <= time_guess(planar3r, q0, target, limits)


def test_unreachable_goal_is_a_status(planar3r):
    result = plan_point_to_point(
        planar3r,
        np.array([0.3, 0.3, 0.3]),
        Goal(position=np.array([2.0, 0.0])),
        ToppSettings(),
        CollocationSettings(intervals=10, starts=2),
    )
    assert result.status == "infeasible"
    assert "goal out of reach" in result.message


def test_comparison_procedure_of_fig_2_3(tmp_path):
    """Collocation, its traced path, then PGV, WPV and ACC on that path from the same q0."""
    import json

    from typer.testing import CliRunner

    from redopt.cli import app

    task = tmp_path / "ptp.yaml"
    task.write_text(
        f"name: ptp\nrobot: {ROOT / 'robots' / 'planar3r.yaml'}\n"
        "q0: ['3*pi/8', 'pi/4', '-pi/4']\ngoal: {position: [-0.4, 0.8]}\n"
        "planner: {method: collocation, acc: {gamma: 0.655, delta2: 1, delta1_max: 210, D: 2}}\n"
        "collocation: {transcription: trapezoid, intervals: 40, refine: [160], starts: 1}\n"
        "limits: {torque: true, velocity: true, position: false}\n"
    )
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["compare", str(task), "-o", str(out)])
    assert result.exit_code == 0, result.output
    rows = {row["method"]: row for row in json.loads((out / "compare.json").read_text())}
    assert set(rows) == {"collocation", "pgv", "wpv", "acc"}
    optimum = rows["collocation"]["duration_s"]
    for method in ("pgv", "wpv", "acc"):
        if rows[method]["duration_s"] is not None:
            # Two-step methods cannot beat the global optimum on its own path (1 %
            # slack: the optimum is verified to 1 % of the limits).
            assert rows[method]["duration_s"] >= 0.99 * optimum
    # The derived path passes through the points the optimum traced.
    points = np.loadtxt(out / "points.csv", delimiter=",", skiprows=1)
    from redopt.config import load_task

    _, derived = load_task(out / "task.yaml", [], "acc")
    np.testing.assert_allclose(derived.path.position(derived.path.knots), points, atol=1e-12)
    np.testing.assert_allclose(derived.q0, [3 * np.pi / 8, np.pi / 4, -np.pi / 4])
    assert (out / "acc" / "summary.json").is_file() and (
        out / "collocation" / "trajectory.csv"
    ).is_file()


@pytest.mark.parametrize("transcription", ["trapezoid", "hermite_simpson"])
def test_interval_bounds_hold_between_nodes(planar3r, transcription):
    """With interval_bounds, torques along the interpolation stay within 1 % of the bounds."""
    goal = Goal(position=np.array([-0.4, 0.8]))
    q0 = np.array([3 * np.pi / 8, np.pi / 4, -np.pi / 4])
    target = goal_configuration(planar3r, q0, goal)
    limits = ToppSettings(torque=True, velocity=True, position=False)
    ratios = {}
    for bounded in (False, True):
        settings = CollocationSettings(
            transcription=transcription, intervals=30, interval_bounds=bounded
        )
        problem = PointToPoint(planar3r, q0, goal, limits, settings)
        guess = straight_guess(planar3r, q0, target, time_guess(planar3r, q0, target, limits), 31)
        solution = problem.solve(30, guess)
        assert solution.success
        check, _ = verify(planar3r, solution, goal, limits)
        ratios[bounded] = max(check.interpolation_torque_ratio, check.max_torque_ratio)
        if bounded:
            # The velocity's Bezier points bound it along the interpolation.
            assert check.interpolation_velocity_ratio <= 1.0 + 1e-6
    assert ratios[True] <= 1.01
    assert ratios[False] > ratios[True]


@pytest.mark.parametrize("transcription", ["trapezoid", "hermite_simpson"])
def test_velocity_bezier_points_bound_the_interpolated_velocity(transcription, rng):
    """The hull of the inner Bezier points and the nodes contains qd along every interval."""
    import casadi as ca

    from redopt.collocation.solver import _velocity_bezier_points
    from redopt.collocation.transcription import integrate_acceleration, interval_coefficients

    n, N, h = 2, 5, 0.1
    X, A = rng.normal(size=(2 * n, N + 1)), rng.normal(size=(n, N + 1))
    Am = rng.normal(size=(n, N)) if transcription == "hermite_simpson" else None
    inner = [np.asarray(ca.DM(p)) for p in _velocity_bezier_points(ca.DM(X), ca.DM(A),
             None if Am is None else ca.DM(Am), h, n)]  # fmt: skip
    for k in range(N):
        sigma = np.linspace(0.0, 1.0, 201)[:, None]
        middle = None if Am is None else Am[:, k]
        coefficients = interval_coefficients(A[:, k], A[:, k + 1], middle)
        _, qd, _ = integrate_acceleration(X[:n, k], X[n:, k], coefficients, h, sigma)
        ends = [X[n:, k], qd[-1]]
        points = np.array(ends + [p[:, k] for p in inner])
        assert np.all(qd <= points.max(axis=0) + 1e-12) and np.all(qd >= points.min(axis=0) - 1e-12)
        # The curve starts at the node's velocity.
        assert np.allclose(qd[0], X[n:, k])


def test_interpolation_matches_the_transcriptions_quadrature():
    """Trapezoid: qd(t_k+1) from the linear acceleration is qd_k+1; Hermite-Simpson:
    the quadratic control's mean over an interval is Simpson's (u_k + 4 u_m + u_k+1)/6."""
    from redopt.collocation.problem import Solution

    rng = np.random.default_rng(3)
    t = np.array([0.0, 0.1, 0.2])
    qdd = rng.normal(size=(3, 2))
    qd = np.zeros((3, 2))
    qd[1:] = np.cumsum(0.05 * (qdd[1:] + qdd[:-1]), axis=0)
    q = rng.normal(size=(3, 2))
    tau = rng.normal(size=(3, 2))
    trapezoid = Solution(0.2, t, q, qd, tau, 2, "", True, 0, 0.0, qdd=qdd)
    _, velocity, _ = trapezoid.states(np.array([0.1 - 1e-12, 0.2]))
    np.testing.assert_allclose(velocity, qd[1:], atol=1e-9)
    middle_tau = rng.normal(size=(2, 2))
    middle = (q[:-1], qd[:-1], middle_tau, qdd[:-1])
    simpson = Solution(0.2, t, q, qd, tau, 2, "", True, 0, 0.0, qdd=qdd, middle=middle)
    times = np.linspace(0.0, 0.1, 20001)[:-1] + 0.1 / 40000
    mean = simpson.torque(times).mean(axis=0)
    np.testing.assert_allclose(mean, (tau[0] + 4 * middle_tau[0] + tau[1]) / 6, atol=1e-6)


def test_an_unverified_solution_is_solved_again_on_finer_grids():
    """Table 2.2 task 1 on 5 intervals fails its verification; 10 and 20 pass it."""
    from redopt.api import load_task
    from redopt.planner import plan

    task = ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml"
    coarse = plan(
        load_task(
            task, ["collocation.intervals=5", "collocation.starts=1", "collocation.auto_refine=0"]
        )
    )
    assert coarse.status == "limit_violation" and coarse.collocation["refinements"] == []
    result = plan(load_task(task, ["collocation.intervals=5", "collocation.starts=1"]))
    assert result.status == "ok", result.message
    steps = result.collocation["refinements"]
    # On 20 intervals the interpolation exceeds the torque limit by 0.1 % between
    # nodes: that mesh's motion slowed by a hair passes (10 intervals': not within 1 %).
    assert [step["intervals"] for step in steps] == [10, 20]
    assert [step["verified"] for step in steps] == [False, False]
    assert [step["slowed"] for step in steps] == [False, True]
    assert result.collocation["intervals"] == 20
    assert steps[-1]["t_f"] == pytest.approx(0.2420, abs=5e-4)  # Table 2.2's t_f, converging
    assert result.duration_s == pytest.approx(steps[-1]["t_f"], rel=1e-2)
    assert result.duration_s > steps[-1]["t_f"]
    assert result.check.max_torque_ratio <= 1.0001
    assert any("collocation.auto_refine" in note for note in result.notes)
    assert any("slowed" in note for note in result.notes)


def test_recursive_dynamics_match_pinocchio_and_the_lagrangian_form(rng):
    """RNEA in SX equals pinocchio.rnea and the Lagrangian form, with a smaller graph."""
    import casadi as ca

    from redopt.config import load_robot
    from redopt.model.symbolic import symbolic_robot

    for path in (ROOT / "robots" / "lwr4.yaml", ROOT / "tests" / "data" / "rprr.yaml"):
        robot = load_robot(path)
        sym, n = symbolic_robot(robot), robot.n
        q, v, a = (ca.SX.sym(name, n) for name in "qva")
        recursive = ca.Function("r", [q, v, a], [sym.recursive_inverse_dynamics(q, v, a)])
        lagrangian = ca.Function("l", [q, v, a], [sym.inverse_dynamics(q, v, a)])
        assert recursive.n_instructions() * 5 < lagrangian.n_instructions()
        for _ in range(10):
            state = [rng.uniform(-1, 1, n) for _ in range(3)]
            state[0] = np.clip(state[0], robot.limits.position_lower, robot.limits.position_upper)
            tau = np.asarray(recursive(*state)).ravel()
            np.testing.assert_allclose(tau, robot.inverse_dynamics(*state), atol=1e-10)
            np.testing.assert_allclose(tau, np.asarray(lagrangian(*state)).ravel(), atol=1e-9)


def _table_2_2_task_2(settings):
    from redopt.config import load_task

    _, problem = load_task(ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task2.yaml")
    return plan_point_to_point(
        problem.robot, problem.q0, problem.goal, problem.topp, settings
    ), problem


def test_starts_in_worker_processes_give_the_serial_answers():
    settings = CollocationSettings(intervals=20, starts=3, auto_refine=0)
    serial, _ = _table_2_2_task_2(replace(settings, jobs=1))
    parallel, _ = _table_2_2_task_2(replace(settings, jobs=2))
    assert parallel.status == serial.status == "ok"
    pairs = zip(serial.collocation["starts"], parallel.collocation["starts"], strict=True)
    for one, other in pairs:
        assert one["index"] == other["index"]
        assert one["iterations"] == other["iterations"]
        assert other["t_f"] == pytest.approx(one["t_f"], abs=1e-12)
    assert parallel.collocation["t_f"] == pytest.approx(serial.collocation["t_f"], abs=1e-12)


def _dies_after_the_first(index, guess):
    """Start 1 solves; the workers of starts 2 and 3 die (picklable: module level)."""
    import os

    from redopt.collocation import plan as collocation_plan

    if os.environ.get("REDOPT_WORKER") and index > 0:
        os._exit(9)
    return collocation_plan.__dict__["_solve_start_unpatched"](index, guess)


def test_a_start_whose_worker_dies_is_a_failed_start(monkeypatch):
    from redopt.collocation import plan as collocation_plan

    monkeypatch.setitem(
        collocation_plan.__dict__, "_solve_start_unpatched", collocation_plan._solve_start
    )
    monkeypatch.setattr(collocation_plan, "_solve_start", _dies_after_the_first)
    result, _ = _table_2_2_task_2(CollocationSettings(intervals=20, starts=3, jobs=2))
    statuses = [start["status"] for start in result.collocation["starts"]]
    assert result.status == "ok" and statuses[0] == "Solve_Succeeded"
    assert all("worker process died" in status for status in statuses[1:]), statuses


def test_start_jobs_stay_in_one_process_where_cores_are_taken(monkeypatch):
    from redopt.collocation.plan import start_jobs

    settings = CollocationSettings(starts=3)
    monkeypatch.delenv("REDOPT_WORKER", raising=False)
    assert start_jobs(replace(settings, jobs=2), 3) == 2
    assert start_jobs(replace(settings, jobs=8), 3) == 3  # at most one per start
    assert start_jobs(settings, 1) == 1
    monkeypatch.setenv("REDOPT_WORKER", "1")  # inside a batch or tune worker
    assert start_jobs(replace(settings, jobs=2), 3) == 1


def test_hessian_is_exact_on_few_joints_and_limited_memory_on_many(planar3r):
    from redopt.config import load_robot

    xarm = load_robot(ROOT / "robots" / "xarm7.yaml")
    goal = Goal(position=np.zeros(3))
    settings = CollocationSettings()
    assert PointToPoint(planar3r, np.zeros(3), Goal(position=np.zeros(2)), ToppSettings(),
                        settings).hessian() == "exact"  # fmt: skip
    assert PointToPoint(xarm, np.zeros(6), goal, ToppSettings(), settings).hessian() == (
        "limited-memory"
    )
    exact = replace(settings, hessian="exact")
    assert PointToPoint(xarm, np.zeros(6), goal, ToppSettings(), exact).hessian() == "exact"


def test_variable_units_are_finite_without_torque_limits(planar3r):
    problem = PointToPoint(
        planar3r, np.zeros(3), Goal(position=np.array([1.0, 1.0])), TORQUE_ONLY,
        CollocationSettings(),
    )  # fmt: skip
    problem.time_unit = 0.25
    t_unit, state_unit, acceleration_unit = problem._scales()
    assert t_unit == 0.25
    assert np.all(np.isfinite(state_unit)) and np.all(state_unit > 0)
    # |M(q0)^-1| tau_max: the accelerations the torque limits allow at q0.
    expected = np.abs(np.linalg.inv(planar3r.mass_matrix(np.zeros(3)))) @ planar3r.limits.torque
    np.testing.assert_allclose(acceleration_unit, expected)
    unlimited = replace(planar3r.limits, torque=np.full(3, np.inf))
    planar3r_unlimited = replace_limits(planar3r, unlimited)
    problem = PointToPoint(planar3r_unlimited, np.zeros(3), problem.goal, TORQUE_ONLY,
                           CollocationSettings())  # fmt: skip
    problem.time_unit = 0.25
    _, _, acceleration_unit = problem._scales()
    np.testing.assert_allclose(acceleration_unit, planar3r.limits.velocity / 0.25)


def replace_limits(robot, limits):
    import copy

    other = copy.copy(robot)
    other.limits = limits
    return other


def test_solver_limits_are_cpu_time_unless_a_wall_limit_is_asked_for():
    # A busy machine slows a start down; only a limit the task sets on the wall
    # clock can make it fail for that.
    task = ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task2.yaml"
    default = load_task(task)[1].collocation
    assert default.time_limits() == {"max_cpu_time": 60.0}
    both = load_task(task, ["collocation.max_cpu_s=30", "collocation.max_wall_s=90"])[1].collocation
    assert both.time_limits() == {"max_cpu_time": 30.0, "max_wall_time": 90.0}
    assert "max_wall_s = 90 s" in both.time_limit_text()
