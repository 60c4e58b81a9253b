"""An ``ok`` plan keeps every limit at every instant: the dense check, tightening, s monotone."""

import dataclasses

import numpy as np
import pytest

from redopt.collocation.along_path import AlongPath
from redopt.collocation.excess import dense_check, slowing_to_limits
from redopt.collocation.path_solution import guess_from_samples
from redopt.collocation.tightening import Tightening
from redopt.config.source import TaskSource
from redopt.planner import plan
from redopt.results import PlanCheck
from redopt.timing import ToppSettings
from redopt.timing.topp import interval_velocity_bounds
from tests.conftest import ROOT, TASK_3R_LINE


@pytest.fixture(scope="module")
def first_mesh():
    """The path optimum of the Table 2.1 line on its first mesh, before it is settled."""
    problem = TaskSource.from_file(TASK_3R_LINE).with_method("collocation").build()
    acc = plan(next(w for w in problem.schemes if w.method == "acc"))
    problem = dataclasses.replace(problem, q0=acc.q0)
    nlp = AlongPath(problem.robot, problem.path, problem.q0, problem.topp, problem.collocation,
                    acc.duration_s)  # fmt: skip
    t = acc.trajectory
    guess = guess_from_samples(t.t, t.q, t.qd, t.qdd, t.s, t.sd, t.sdd, 50)
    return problem, nlp, nlp.solve(guess)


def test_the_old_ten_point_check_passed_an_excess_the_dense_one_finds(first_mesh):
    problem, _, solution = first_mesh
    assert solution.success
    old = dataclasses.replace(problem, check_density=10, limit_tolerance=0.01)
    passed_before, _ = dense_check(old, solution)
    assert passed_before.passed  # the torque between knots is some 0.6 % over its limit
    assert passed_before.max_torque_ratio > 1.003
    verified, excess = dense_check(problem, solution)
    assert problem.check_density == 40 and problem.limit_tolerance == 1e-4
    assert not verified.passed
    assert any(v.startswith("torque") for v in verified.violations)
    assert excess.exceeded and 0 < excess.count < solution.intervals
    assert excess.worst == pytest.approx(verified.max_torque_ratio, rel=1e-12)


def test_tightening_the_bounds_where_they_were_exceeded_brings_them_within(first_mesh):
    problem, nlp, solution = first_mesh
    tightening = Tightening.none(solution.intervals, problem.robot.n)
    for _ in range(4):
        verified, excess = dense_check(problem, solution)
        if verified.max_torque_ratio <= 1.0 + problem.limit_tolerance:
            break
        tightening = excess.tighten(tightening, 2e-5)
        solution = nlp.solve(solution, warm=True, tightening=tightening)
        assert solution.success
    assert verified.max_torque_ratio <= 1.0001
    # Only the exceeded intervals' bounds moved, and by a fraction of a percent.
    assert tightening.tightened
    assert 0.98 < np.min(tightening.torque_middles) < 1.0
    assert np.mean(tightening.torque_middles == 1.0) > 0.5


def test_a_slowed_motion_is_the_same_path_in_stretched_time(first_mesh):
    _, _, solution = first_mesh
    k = 1.01
    slowed = solution.time_scaled(k)
    times = np.linspace(0.0, solution.t_f, 333)
    q, qd, qdd = solution.states(times)
    s, sd, sdd = solution.path_states(times)
    q_k, qd_k, qdd_k = slowed.states(k * times)
    s_k, sd_k, sdd_k = slowed.path_states(k * times)
    assert slowed.t_f == pytest.approx(k * solution.t_f, rel=1e-15)
    np.testing.assert_allclose(q_k, q, atol=1e-12)
    np.testing.assert_allclose(qd_k, qd / k, atol=1e-12)
    np.testing.assert_allclose(qdd_k, qdd / k**2, atol=1e-10)
    np.testing.assert_allclose(np.column_stack([s_k, sd_k, sdd_k]),
                               np.column_stack([s, sd / k, sdd / k**2]), atol=1e-10)  # fmt: skip
    assert slowed.multipliers is None


@pytest.fixture(scope="module")
def ur10_motion():
    """The UR10 line's PGV plan as a motion on 50 knots: gravity carries much of its torque."""
    source = TaskSource.from_file(ROOT / "tasks/thesis/ch2_ur10_line.yaml")
    problem = source.with_method("pgv").build()
    t = plan(problem).trajectory
    return problem, guess_from_samples(t.t, t.q, t.qd, t.qdd, t.s, t.sd, t.sdd, 50)


def test_the_least_slowing_that_keeps_every_limit(ur10_motion):
    problem, motion = ur10_motion
    problem = dataclasses.replace(problem, topp=dataclasses.replace(problem.topp,
                                                                    torque_scale=0.97))  # fmt: skip
    verified, _ = dense_check(problem, motion)
    assert verified.max_torque_ratio > 1.01
    factor = slowing_to_limits(problem, motion)
    # (The motion between these knots leaves the path: only its limits are looked at.)
    within, _ = dense_check(problem, motion.time_scaled(factor * (1 + 1e-9)))
    assert max(within.max_torque_ratio, within.max_velocity_ratio) <= 1.0 + 1e-9
    short, _ = dense_check(problem, motion.time_scaled(1.0 + 0.99 * (factor - 1.0)))
    assert max(short.max_torque_ratio, short.max_velocity_ratio) > 1.0
    # The dynamic torques fall as 1 / k^2, gravity's do not: k is above sqrt(r).
    assert factor > 1.05 * np.sqrt(verified.max_torque_ratio)


def test_no_slowing_helps_where_gravity_alone_exceeds_a_torque_limit(ur10_motion):
    problem, motion = ur10_motion
    robot = problem.robot
    gravity = robot.inverse_dynamics_along(motion.q, 0 * motion.q, 0 * motion.q)
    scale = 0.9 * float(np.max(np.abs(gravity) / problem.topp.torque_limits(robot)))
    weak = dataclasses.replace(problem, topp=dataclasses.replace(problem.topp,
                                                                 torque_scale=scale))  # fmt: skip
    assert slowing_to_limits(weak, motion) is None


def test_a_tightening_on_a_finer_mesh_keeps_its_factors():
    tightening = Tightening.none(2, 1)
    tightening.torque_knots[1, 0] = 0.9
    tightening.torque_middles[0, 0] = 0.8
    finer = tightening.refined()
    np.testing.assert_allclose(finer.torque_knots[:, 0], [1.0, 0.8, 0.9, 1.0, 1.0])
    np.testing.assert_allclose(finer.torque_middles[:, 0], [0.8, 0.8, 1.0, 1.0])


def test_s_leaving_its_range_or_going_back_fails_the_check():
    base = dict(samples=3, max_torque_ratio=0.5, max_velocity_ratio=0.5, max_path_error_m=0.0,
                torque_checked=True, velocity_checked=True)  # fmt: skip
    assert PlanCheck(**base, s_range=(0.0, 1.0), min_s_rate=0.0).passed
    behind = PlanCheck(**base, s_range=(-4.2e-5, 1.0), min_s_rate=0.0)
    assert "leaves [0, 1]" in behind.violations[0]
    back = PlanCheck(**base, s_range=(0.0, 1.0), min_s_rate=-1e-3)
    assert "backwards" in back.violations[0]


def test_every_two_step_plan_bounds_velocity_between_its_grid_points():
    """x = s-dot^2 is linear between grid points: bounding it by the least MVC_v^2 of both
    neighbouring intervals bounds |qd| everywhere, where toppra's own constraint does not."""
    wpv = TaskSource.from_file(TASK_3R_LINE, {"limits.velocity": True}).with_method("wpv")
    result = plan(wpv.build())
    assert result.status == "ok", result.message
    grid, joint_path = result.timing.grid, result.joint_path
    problem = wpv.build()
    limits = ToppSettings(velocity=True).velocity_limits(problem.robot)
    bounds = interval_velocity_bounds(joint_path, grid, limits)
    fine = np.linspace(grid[0], grid[-1], 40 * (len(grid) - 1) + 1)
    with np.errstate(divide="ignore"):
        least = np.min((limits / np.abs(joint_path(fine, 1))) ** 2, axis=1)
    # Each bound is at most the curve anywhere in the two intervals beside it.
    index = np.searchsorted(grid, fine, side="right") - 1
    index = np.clip(index, 0, len(grid) - 2)
    assert np.all(bounds[index] <= least * (1 + 1e-3))
    assert np.all(bounds[index + 1] <= least * (1 + 1e-3))
    assert result.check.max_velocity_ratio <= 1.0001
    assert result.check.samples >= 40 * (len(grid) - 1)


def test_step_2s_last_run_tightens_its_torque_bound_by_an_excess_doubling_did_not_halve():
    """TIAGo's arm on a circle (ACC) is 1.7e-4 over its torque limits on 1000 intervals and
    1.5e-4 on 2000 (by default it doubles on to 16000, about 5 s). With two regrids allowed,
    the last runs on 2000 intervals again with its torque bound that much lower, and passes."""
    path = ROOT / "tests" / "data" / "unshipped" / "tiago_arm_circle.yaml"
    task = TaskSource.from_file(path, {"topp.regrid": 2}).with_method("acc")
    result = plan(task.build())
    assert result.status == "ok", result.message
    assert [grid[0] for grid in result.regrid] == [1001, 2001, 2001], result.regrid
    first, doubled, tightened = (grid[2] for grid in result.regrid)
    assert doubled - 1.0 > 0.5 * (first - 1.0) > 0.0
    assert tightened <= 1.0001 and result.check.max_torque_ratio <= 1.0001
    assert "its torque bound at 1/1.000" in result.notes[0]
