"""The path optimum (method collocation on a path task): transcription, known answers, checks."""

from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from redopt.collocation.along_path import AlongPath
from redopt.collocation.path_plan import WarmStart, check, plan_along_path
from redopt.collocation.path_solution import PathSolution, guess_from_samples
from redopt.collocation.problem import CollocationSettings
from redopt.config import load_robot_file
from redopt.config.source import TaskSource
from redopt.errors import InputError
from redopt.model import build_robot
from redopt.paths import Line
from redopt.planner import plan
from redopt.problem import PlanningProblem
from redopt.timing import ToppSettings
from tests.conftest import ROOT, TASK_3R_LINE

TORQUE_ONLY = ToppSettings(torque=True, velocity=False, position=False, gridpoints=4001)


@pytest.fixture(scope="module")
def optimum_problem():
    return TaskSource.from_file(TASK_3R_LINE).with_method("collocation").build()


@pytest.fixture(scope="module")
def optimum(optimum_problem):
    return plan(optimum_problem)


def test_a_path_task_with_collocation_is_seeded_by_the_three_schemes(optimum_problem):
    assert isinstance(optimum_problem, PlanningProblem)
    assert optimum_problem.params is None
    assert [w.method for w in optimum_problem.schemes] == ["pgv", "wpv", "acc"]
    assert optimum_problem.collocation.intervals == 50
    # Finer meshes only where the dense check asks for them (settle.py).
    assert optimum_problem.collocation.refine == ()
    assert optimum_problem.collocation.max_intervals == 400


def test_the_optimum_beats_every_two_step_plan_and_holds_every_limit(optimum, optimum_problem):
    assert optimum.status == "ok", optimum.message
    two_step = [plan(warm).duration_s for warm in optimum_problem.schemes]
    # Table 2.1's best two-step plan (ACC) is 0.3846 s; the optimum along the
    # same line is more than 10 % faster.
    assert optimum.duration_s < 0.9 * min(two_step)
    assert optimum.check.passed
    assert optimum.check.max_torque_ratio <= 1.0001
    assert optimum.check.max_path_error_m <= 1e-5
    assert optimum.collocation["winner"] in ("pgv", "wpv", "acc")
    assert any("path optimum came from" in note for note in optimum.notes)


def test_the_optimum_rechecked_by_pinocchio_alone(optimum, optimum_problem):
    """Torques and the path from Pinocchio's own RNEA and kinematics, at 40 points per interval."""
    solution, robot = optimum.solution, optimum_problem.robot
    model = robot.model
    data = model.createData()
    times = np.linspace(0.0, solution.t_f, 40 * solution.intervals + 1)
    q, qd, qdd = solution.states(times)
    s = solution.path_states(times)[0]
    limits = load_robot_file(ROOT / "robots" / "planar3r.yaml").joints
    torque_max = np.array([joint.torque for joint in limits])
    worst, error = 0.0, 0.0
    for k in range(len(times)):
        tau = pin.rnea(model, data, q[k], qd[k], qdd[k])
        worst = max(worst, float(np.max(np.abs(tau) / torque_max)))
        pin.framesForwardKinematics(model, data, q[k])
        tip = data.oMf[robot.frame_id].translation[:2]
        error = max(error, float(np.linalg.norm(tip - optimum_problem.path.position(s[k]))))
    assert worst <= 1.0001
    assert error <= 1e-5
    # At rest at both ends, s from 0 to 1 and never backwards, between knots too.
    np.testing.assert_allclose(qd[[0, -1]], 0.0, atol=1e-9)
    assert s[0] == pytest.approx(0.0, abs=1e-12) and s[-1] == pytest.approx(1.0, abs=1e-9)
    assert np.min(np.diff(s)) >= -1e-12
    assert np.min(solution.path_states(times)[1]) >= -1e-9


def test_the_arm_first_moves_in_its_null_space(optimum):
    """At the optimum the joints turn while the end effector has barely left (issue 25)."""
    trajectory = optimum.trajectory
    early = trajectory.t <= 0.03
    joint_motion = np.max(np.abs(trajectory.q[early][-1] - trajectory.q[0]))
    assert joint_motion > 0.05
    assert trajectory.s[early][-1] < 0.05


def test_interval_defects_vanish_on_the_exactly_integrated_motion(optimum_problem, rng):
    """The per-interval defects are zero on the motion scipy integrates from the knots."""
    robot, n, h = optimum_problem.robot, 3, 0.01
    nlp = AlongPath(robot, optimum_problem.path, np.zeros(n), TORQUE_ONLY,
                    CollocationSettings(), time_unit=0.3)  # fmt: skip
    a0, a1 = rng.normal(size=n + 1), rng.normal(size=n + 1)
    start = rng.normal(size=2 * (n + 1))  # q, qd and s, sd

    def right(t, y):
        acceleration = a0 + (a1 - a0) * t / h
        return np.concatenate([y[n + 1 :], acceleration])

    y0 = np.concatenate([start[:n], [start[n]], start[n + 1 : 2 * n + 1], [start[-1]]])
    end = solve_ivp(right, (0, h), y0, rtol=1e-12, atol=1e-12).y[:, -1]

    def knot(q, qd, a, s, sd, sdd):
        return np.concatenate([q, qd, a, [s, sd, sdd]])

    z0 = knot(y0[:n], y0[n + 1 : 2 * n + 1], a0[:n], y0[n], y0[-1], a0[n])
    z1 = knot(end[:n], end[n + 1 : 2 * n + 1], a1[:n], end[n], end[-1], a1[n])
    defects = nlp.interval(z0, z1, h)[: 2 * n + 2]
    np.testing.assert_allclose(defects, 0.0, atol=1e-10)


def test_knot_constraints_match_pinocchio_and_their_jacobian_finite_differences(
    optimum_problem, rng
):
    robot, path = optimum_problem.robot, optimum_problem.path
    limits = ToppSettings(torque=True, velocity=False, position=False)
    nlp = AlongPath(robot, path, np.zeros(3), limits, CollocationSettings(), time_unit=0.3)
    z = rng.normal(size=nlp.width)
    z[9] = 0.4  # s
    values = nlp.knot(z)
    q, qd, a = z[:3], z[3:6], z[6:9]
    np.testing.assert_allclose(values[:2], robot.forward_kinematics(q) - path.position(0.4))
    torque = pin.rnea(robot.model, robot.model.createData(), q, qd, a)
    np.testing.assert_allclose(values[2:5], torque / limits.torque_limits(robot), rtol=1e-9)
    jacobian = nlp.knot_jacobian(z)
    step = 1e-6
    numeric = np.array([
        (nlp.knot(z + step * e) - nlp.knot(z - step * e)) / (2 * step) for e in np.eye(nlp.width)
    ]).T  # fmt: skip
    np.testing.assert_allclose(jacobian, numeric, atol=1e-6)


def test_refined_solution_is_the_same_motion(optimum):
    solution = optimum.solution
    finer = solution.refined()
    assert finer.intervals == 2 * solution.intervals
    times = np.linspace(0.0, solution.t_f, 777)
    for mine, theirs in zip(solution.states(times), finer.states(times), strict=True):
        np.testing.assert_allclose(mine, theirs, atol=1e-9)
    np.testing.assert_allclose(solution.path_states(times)[0], finer.path_states(times)[0])


@pytest.fixture(scope="module")
def two_joints():
    """The 3R arm with joint 3 frozen straight: two joints on a planar path, no redundancy."""
    spec = load_robot_file(ROOT / "robots" / "planar3r.yaml")
    return build_robot(replace(spec.to_description(None), frozen={2: 0.0}))


def test_without_redundancy_the_optimum_is_toppras_time(two_joints):
    """n = m: one joint path, so the optimum along the path is TOPP-RA's time on it."""
    from redopt.redundancy.params import PGVParams

    q0 = np.array([0.3, 1.2])
    start = two_joints.forward_kinematics(q0)
    path = Line(start, start + np.array([-0.5, 0.3]))
    problem = PlanningProblem("two", two_joints, path, q0, "pgv", PGVParams(delta=0.0),
                              topp=TORQUE_ONLY)  # fmt: skip
    two_step = plan(problem)
    assert two_step.status == "ok", two_step.message
    settings = CollocationSettings(intervals=50, refine=(100, 200), hessian="exact")
    start_plan = WarmStart("pgv", two_step.duration_s, two_step.trajectory)
    optimum = plan_along_path(problem, [start_plan], settings)
    assert optimum.status == "ok", optimum.message
    assert optimum.duration_s == pytest.approx(two_step.duration_s, rel=5e-3)
    assert optimum.duration_s >= two_step.duration_s * (1 - 1e-3)


@pytest.mark.parametrize("scheme", ["pgv", "wpv", "acc"])
def test_each_scheme_alone_seeds_an_optimum_faster_than_its_plan(optimum_problem, scheme):
    warm = next(w for w in optimum_problem.schemes if w.method == scheme)
    two_step = plan(warm)
    settings = replace(optimum_problem.collocation, jobs=1)
    start_plan = WarmStart(scheme, two_step.duration_s, two_step.trajectory)
    result = plan_along_path(replace(optimum_problem, q0=two_step.q0), [start_plan], settings)
    assert result.status == "ok", result.message
    assert result.duration_s < two_step.duration_s
    assert {r["start"] for r in result.collocation["starts"]} == {scheme}
    assert check(optimum_problem, result.solution).passed


def test_a_guess_from_samples_interpolates_at_the_knots():
    t = np.linspace(0.0, 1.0, 11)
    q = np.column_stack([t, t**2])
    guess = guess_from_samples(t, q, q, q, t, t, t, intervals=4)
    assert isinstance(guess, PathSolution)
    np.testing.assert_allclose(guess.t, [0, 0.25, 0.5, 0.75, 1.0])
    np.testing.assert_allclose(guess.q[:, 0], guess.t)


@pytest.mark.parametrize(
    "override,field",
    [
        ({"collocation.starts": 2}, "collocation.starts"),
        ({"collocation.transcription": "trapezoid"}, "collocation.transcription"),
        ({"limits.torque_rate": 100}, "limits.torque_rate"),
        ({"topp.duration": 2.0}, "topp.duration"),
        ({"collocation.refine": [120]}, "collocation.refine"),
    ],
)
def test_what_the_path_optimum_does_not_take_is_an_input_error(override, field):
    source = TaskSource.from_file(TASK_3R_LINE, override).with_method("collocation")
    with pytest.raises(InputError, match=field.replace(".", r"\.")):
        source.build()


def test_the_assembled_derivatives_are_casadis_own(optimum_problem, rng):
    """The Jacobian and the Lagrangian's Hessian from the pieces equal CasADi's AD of the NLP."""
    import casadi as ca

    limits = ToppSettings(torque=True, velocity=True, position=True)
    nlp = AlongPath(optimum_problem.robot, optimum_problem.path, np.zeros(3), limits,
                    CollocationSettings(), time_unit=0.3)  # fmt: skip
    built = nlp._nlp(4)
    mine = built.solver.get_function("nlp_hess_l")
    w = ca.MX.sym("w", len(built.scale))
    constraints = nlp.constraints(4)
    g = constraints(w)
    lam = ca.MX.sym("lam", g.numel())
    reference = ca.Function("reference", [w, lam], [ca.triu(ca.hessian(ca.dot(lam, g), w)[0])])
    x = rng.normal(size=len(built.scale))
    multipliers = rng.normal(size=g.numel())
    expected = np.asarray(ca.densify(reference(x, multipliers)))
    got = np.asarray(ca.densify(mine(x, [], 1.0, multipliers)))
    assert np.max(np.abs(expected)) > 1.0
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9)
    values, jacobian = built.solver.get_function("nlp_jac_g")(x, [])
    np.testing.assert_allclose(np.asarray(values).ravel(), np.asarray(constraints(x)).ravel())
    reference_jacobian = ca.Function("reference_jacobian", [w], [ca.jacobian(g, w)])
    np.testing.assert_allclose(
        np.asarray(ca.densify(jacobian)), np.asarray(ca.densify(reference_jacobian(x))),
        rtol=1e-9, atol=1e-9,
    )  # fmt: skip


def test_a_spline_through_the_line_has_the_lines_optimum(tmp_path, optimum_problem):
    """A path without a closed form (a spline, through CasADi's B-spline interpolant).

    Both from the PGV plan alone: the NLP has several local optima, and which
    one a start reaches may change with the path's expression.
    """
    import yaml

    from redopt.collocation.path_expression import path_expression

    b = (1 + np.sqrt(2)) / 2
    s = np.linspace(0, 1, 6)
    data = yaml.safe_load(TASK_3R_LINE.read_text())
    data["robot"] = str(ROOT / "robots" / "planar3r.yaml")
    data["path"] = {"type": "spline", "points": np.column_stack([0.75 * s, b - s]).tolist()}
    (tmp_path / "task.yaml").write_text(yaml.safe_dump(data))
    problem = TaskSource.from_file(tmp_path / "task.yaml").with_method("collocation").build()
    import casadi as ca

    symbol = ca.SX.sym("s")
    x, x_s, _ = (ca.Function("f", [symbol], [e]) for e in path_expression(problem.path, symbol))
    for value in (0.0, 0.37, 1.0):
        np.testing.assert_allclose(np.asarray(x(value)).ravel(), problem.path.position(value),
                                   atol=1e-9)  # fmt: skip
        np.testing.assert_allclose(np.asarray(x_s(value)).ravel(), problem.path.velocity(value),
                                   atol=1e-6)  # fmt: skip

    def from_pgv(problem):
        two_step = plan(next(w for w in problem.schemes if w.method == "pgv"))
        start = WarmStart("pgv", two_step.duration_s, two_step.trajectory)
        settings = replace(problem.collocation, jobs=1)
        return plan_along_path(replace(problem, q0=two_step.q0), [start], settings)

    spline, line = from_pgv(problem), from_pgv(optimum_problem)
    assert spline.status == "ok" and line.status == "ok", spline.message
    assert spline.duration_s == pytest.approx(line.duration_s, rel=1e-3)


def test_each_barrier_parameter_may_find_another_optimum_and_the_fastest_is_kept():
    """The UR10 line: from mu_init 0.1 IPOPT ends in a basin 5 % slower than from 1e-3."""
    source = TaskSource.from_file(ROOT / "tasks/thesis/ch2_ur10_line.yaml")

    def optimum(barriers):
        override = {} if barriers is None else {"collocation.barriers": barriers}
        problem = TaskSource.from_file(source.path, override).with_method("collocation").build()
        return plan(problem)

    default, large, both = optimum(None), optimum([0.1]), optimum([0.1, 1e-3])
    assert default.status == large.status == both.status == "ok"
    assert default.collocation["starts"][0]["mu_init"] == 1e-3
    assert default.duration_s < 0.97 * large.duration_s
    assert {r["mu_init"] for r in both.collocation["starts"]} == {0.1, 1e-3}
    assert both.duration_s == pytest.approx(default.duration_s, rel=1e-3)
    for result in (default, large, both):
        winner = result.solution
        note = next(n for n in result.notes if "path optimum came from" in n)
        assert ("slowed" in note) == (winner.slowed_from_s is not None)
        if winner.slowed_from_s is not None:  # by a hair, and said so
            assert 1.0 < result.duration_s / winner.slowed_from_s <= 1.002


def test_barrier_parameters_are_the_path_optimums_only():
    task = ROOT / "tasks/thesis/ch2_3r_ptp_task1.yaml"
    with pytest.raises(InputError, match=r"collocation\.barriers"):
        TaskSource.from_file(task, {"collocation.barriers": [0.01]}).build()
    with pytest.raises(InputError, match=r"barriers"):
        TaskSource.from_file(TASK_3R_LINE, {"collocation.barriers": [0.0]}).build()
