"""Torque-rate bounds: the third-order step 2 (redopt.timing.torque_rate)."""

import dataclasses

import numpy as np
import pytest

from redopt.api import load_task
from redopt.errors import InputError
from redopt.export import controller_samples
from redopt.planner import plan
from redopt.results import CubicTimeParameterization, PathMotion
from tests.conftest import ROOT, TASK_3R_LINE

#: The 3R line on a coarser TOPP grid and mesh than the task's: quick, same shape.
QUICK = {"topp.gridpoints": 1001, "topp.rate_intervals": 80}


def rate_plan(rate, **more):
    problem = load_task(TASK_3R_LINE, {**QUICK, "limits.torque_rate": rate, **more}, method="acc")
    return problem, plan(problem)


@pytest.fixture(scope="module")
def bounded():
    return rate_plan(500.0)


def random_cubic(rng, knots=12):
    """A third-order motion through random knots (s increasing, rest at the ends)."""
    times = np.cumsum(np.concatenate([[0.0], rng.uniform(0.05, 0.2, knots - 1)]))
    jerk = rng.normal(size=knots - 1)
    sdd = np.concatenate([[0.0], np.cumsum(jerk * np.diff(times))])
    sd = np.concatenate([[1.0], 1.0 + np.cumsum((sdd[:-1] + sdd[1:]) / 2 * np.diff(times))])
    h = np.diff(times)
    steps = sd[:-1] * h + h**2 * (2 * sdd[:-1] + sdd[1:]) / 6
    s = np.concatenate([[0.0], np.cumsum(steps)])
    zeros = np.zeros(knots)
    return CubicTimeParameterization.from_knots(times, s, sd, sdd, zeros, zeros)


def test_a_cubic_motion_passes_its_knots_continuously(rng):
    timing = random_cubic(rng)
    s, sd, sdd = timing.sample_in_time(timing.knot_times)
    np.testing.assert_allclose(s, timing.grid, atol=1e-12)
    np.testing.assert_allclose(sd, timing.sd, atol=1e-12)
    np.testing.assert_allclose(sdd, timing.knot_sdd, atol=1e-12)
    # Just before and after every inner knot: s, s-dot, s-dd all continuous.
    eps = 1e-9
    before = timing.sample_in_time(timing.knot_times[1:-1] - eps)
    after = timing.sample_in_time(timing.knot_times[1:-1] + eps)
    for left, right in zip(before, after, strict=True):
        np.testing.assert_allclose(left, right, atol=1e-7)
    # s-dot is the derivative of s, s-dd that of s-dot (central differences).
    t = np.linspace(0.01, timing.duration - 0.01, 200)
    h = 1e-6
    np.testing.assert_allclose(
        timing.sample_in_time(t)[1],
        (timing.sample_in_time(t + h)[0] - timing.sample_in_time(t - h)[0]) / (2 * h),
        rtol=1e-6,
    )
    np.testing.assert_allclose(
        timing.sample_in_time(t)[2],
        (timing.sample_in_time(t + h)[1] - timing.sample_in_time(t - h)[1]) / (2 * h),
        rtol=1e-5,
        atol=1e-6,
    )


def test_locate_inverts_s_of_t_and_slowing_scales_the_motion(rng):
    timing = random_cubic(rng)
    t = np.sort(rng.uniform(0.0, timing.duration, 50))
    s, sd, sdd = timing.sample_in_time(t)
    sd_back, sdd_back, t_back = timing.locate(s)
    np.testing.assert_allclose(t_back, t, atol=1e-9)
    np.testing.assert_allclose(sd_back, sd, atol=1e-8)
    slow = timing.slowed_to(2.5 * timing.duration)
    assert slow.duration == pytest.approx(2.5 * timing.duration, rel=1e-14)
    s2, sd2, sdd2 = slow.sample_in_time(2.5 * t)
    np.testing.assert_allclose(s2, s, atol=1e-12)
    np.testing.assert_allclose(sd2, sd / 2.5, atol=1e-12)
    np.testing.assert_allclose(sdd2, sdd / 2.5**2, atol=1e-12)


def test_the_bounded_motion_holds_its_rate_at_a_controller_s_rate(bounded):
    """Torques by RNEA at 1 kHz, and their finite differences, against the bound."""
    problem, result = bounded
    assert result.status == "ok", result.message
    assert result.check.max_torque_rate_ratio <= 1.01
    assert result.check.max_torque_ratio <= 1.01
    robot = problem.robot
    t, q, qd, qdd, _ = controller_samples(PathMotion(result.joint_path, result.timing), 1000.0)
    tau = robot.inverse_dynamics_along(q, qd, qdd)
    rates = np.abs(np.diff(tau, axis=0)) / np.diff(t)[:, None]
    assert rates.max() <= 500.0 * 1.01
    # The bound binds: the motion runs at it somewhere.
    assert rates.max() >= 500.0 * 0.95
    # The torques leave and reach the static torques: no step at either end.
    np.testing.assert_allclose(tau[0], robot.gravity_torque(q[0]), atol=1.0)
    np.testing.assert_allclose(tau[-1], robot.gravity_torque(q[-1]), atol=1.0)
    assert result.timing.minimum_duration < result.duration_s


def test_the_minimum_time_motion_breaks_the_bound_that_the_bounded_one_keeps(bounded):
    """Without the bound, TOPP-RA's torques jump: at 1 kHz their rate is far above 500 Nm/s."""
    problem, _ = bounded
    free = plan(
        dataclasses.replace(problem, topp=dataclasses.replace(problem.topp, torque_rate=None))
    )
    t, q, qd, qdd, _ = controller_samples(PathMotion(free.joint_path, free.timing), 1000.0)
    tau = problem.robot.inverse_dynamics_along(q, qd, qdd)
    assert (np.abs(np.diff(tau, axis=0)) / np.diff(t)[:, None]).max() > 5 * 500.0


@pytest.mark.slow
def test_t_f_grows_as_the_torque_rate_bound_tightens():
    durations = []
    for rate in (4000.0, 2000.0, 1000.0, 500.0):
        _, result = rate_plan(rate)
        assert result.status == "ok", result.message
        assert result.check.max_torque_rate_ratio <= 1.01
        durations.append(result.duration_s)
    assert all(a < b for a, b in zip(durations, durations[1:], strict=False)), durations


def test_a_plan_folder_of_a_cubic_motion_exports_the_same_motion(bounded, tmp_path):
    from redopt.api import export_plan, write

    problem, result = bounded
    write(tmp_path / "plan", problem, result)
    phase = (tmp_path / "plan" / "phase.csv").read_text().split("\n", 1)[0].split(",")
    assert phase[-2:] == ["t", "sdd"]
    exported = export_plan(tmp_path / "plan", 1000.0, "csv")[0]
    assert exported.plan_duration_s == pytest.approx(result.duration_s, rel=1e-12)
    direct = controller_samples(PathMotion(result.joint_path, result.timing), 1000.0)
    np.testing.assert_allclose(exported.t, direct[0], atol=1e-12)


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"limits.torque_rate": [500.0, 500.0]}, "has 2 values but robot 'planar3r' has 3"),
        (
            {"limits.torque_rate": 500.0, "topp.rest_to_rest": False, "topp.sd_end": 0.5},
            "needs topp.rest_to_rest: true",
        ),
        (
            {"limits.torque_rate": 500.0, "limits.path_speed": 1.0},
            "cannot be combined with limits.path_speed",
        ),
        ({"limits.torque_rate": 0.0}, "torque_rate"),
    ],
)
def test_a_torque_rate_bound_is_checked_on_load(overrides, message):
    with pytest.raises(InputError, match=message):
        load_task(TASK_3R_LINE, overrides)


def test_a_goal_task_refuses_a_torque_rate_bound():
    task = ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml"
    with pytest.raises(InputError, match="'limits.torque_rate' applies to path tasks"):
        load_task(task, {"limits.torque_rate": 500.0})
