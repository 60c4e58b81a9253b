import numpy as np
import pytest

from redopt.model import DHRow, LinkInertia, RobotDescription, build_robot
from redopt.results import JointPath
from redopt.timing import (
    InfeasibleParameterization,
    ToppSettings,
    dynamics_coefficients,
    parameterize,
    torque_mvc,
)
from redopt.verify import check_plan


def straight_arm_rotation(angle, samples=1001):
    """Joint 1 turns by ``angle`` with the arm straight: no Coriolis or centrifugal torque."""
    s = np.linspace(0, 1, samples)
    q = np.zeros((samples, 3))
    q[:, 0] = angle * s
    return JointPath(s, q)


def test_bang_bang_time_of_a_single_rotation(planar3r):
    """Rest to rest over theta with inertia I and torque bound tau: T = 2 sqrt(theta I / tau)."""
    angle = 1.0
    inertia = 3 * 1.0 * 1.5**2 / 3  # the straight arm about joint 1: m L^2 / 3, L = 1.5 m
    assert planar3r.mass_matrix(np.zeros(3))[0, 0] == pytest.approx(inertia)
    timing = parameterize(
        planar3r, straight_arm_rotation(angle), ToppSettings(torque=True, velocity=False)
    )
    assert timing.duration == pytest.approx(2 * np.sqrt(angle * inertia / 20.0), rel=2e-3)
    # Velocity limits cap s-dot at qd_max / |q'| = 10 / angle.
    capped = parameterize(
        planar3r, straight_arm_rotation(6.0), ToppSettings(torque=True, velocity=True)
    )
    assert np.max(capped.sd) <= 10.0 / 6.0 * (1 + 1e-6)
    assert capped.duration > 6.0 / 10.0


def brute_force_mvc(a, b, g, limits):
    """Largest s-dot with alpha <= beta, by bisection on x = s-dot^2."""

    def feasible(x):
        low, high = -np.inf, np.inf
        for ai, bi, gi, li in zip(a, b, g, limits, strict=True):
            lo, hi = (-li - gi - bi * x) / ai, (li - gi - bi * x) / ai
            low, high = max(low, min(lo, hi)), min(high, max(lo, hi))
        return low <= high

    if not feasible(0.0):
        return 0.0
    lo, hi = 0.0, 1.0
    while feasible(hi):
        hi *= 2
        if hi > 1e12:
            return np.inf
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if feasible(mid) else (lo, mid)
    return np.sqrt(lo)


def test_torque_mvc_matches_brute_force(line_problem, rng):
    _, problem = line_problem
    from redopt.planner import plan

    result = plan(problem)
    grid = result.timing.grid[::50]
    a, b, g = dynamics_coefficients(problem.robot, result.joint_path, grid)
    limits = problem.topp.torque_limits(problem.robot)
    mvc = torque_mvc(a, b, g, limits)
    for k in range(len(grid)):
        assert mvc[k] == pytest.approx(brute_force_mvc(a[k], b[k], g[k], limits), rel=1e-8)
    # The optimal profile stays under the MVC (with the grid's small margin).
    assert np.all(result.timing.sd <= result.timing.mvc_torque * 1.001 + 1e-9)


def test_duration_is_the_sum_over_the_grid(line_problem):
    _, problem = line_problem
    from redopt.planner import plan

    timing = plan(problem).timing
    total = np.sum(2 * np.diff(timing.grid) / (timing.sd[1:] + timing.sd[:-1]))
    assert timing.duration == pytest.approx(total)
    assert timing.sd[0] == 0 and timing.sd[-1] == 0
    # Sampling in time reproduces the grid: s(t_i) = s_i.
    s, sd, _ = timing.sample_in_time(timing.times)
    np.testing.assert_allclose(s, timing.grid, atol=1e-9)
    np.testing.assert_allclose(sd, timing.sd, atol=1e-6)


def test_check_flags_a_parameterization_that_is_too_fast(line_problem):
    _, problem = line_problem
    from dataclasses import replace

    from redopt.planner import plan

    result = plan(problem)
    assert result.check.passed
    faster = replace(result.timing, sd=result.timing.sd * 1.05, sdd=result.timing.sdd * 1.05**2)
    check = check_plan(problem.robot, problem.path, result.joint_path, faster, problem.topp)
    assert check.max_torque_ratio > 1.09
    assert not check.passed and "torque" in check.violations[0]


def test_gravity_beyond_the_torque_limits_is_infeasible(planar3r):
    """Heavy rods in a vertical plane: holding the straight arm needs > 20 Nm at joint 1."""
    rows = tuple(DHRow(0.5, 0.0, 0.0) for _ in range(3))
    links = tuple(LinkInertia.uniform_rod(0.5, 5.0) for _ in range(3))
    vertical = build_robot(
        RobotDescription(
            "vertical3r",
            planar3r.limits,
            np.array([0.0, -9.81, 0.0]),
            "position_xy",
            dh=rows,
            links=links,
        )
    )
    assert abs(vertical.gravity_torque(np.zeros(3))[0]) > 100.0
    with pytest.raises(InfeasibleParameterization):
        parameterize(vertical, straight_arm_rotation(0.5), ToppSettings(velocity=False))
