"""Step 2 beyond the thesis: joint acceleration and path-point speed and acceleration limits."""

import numpy as np
import pytest
from scipy.optimize import linprog

from redopt.api import load_task
from redopt.errors import InputError
from redopt.planner import plan
from redopt.timing.topp import linear_mvc, path_point_rows, rows_mvc
from tests.conftest import ROOT, TASK_3R_LINE, fast_few

BEYOND = ROOT / "tasks" / "beyond"
#: Each shipped task, the summary figure of its new limit.
SHIPPED = {
    "ur10_line_accel": "max_acceleration_ratio",
    "ur10_line_path_speed": "max_path_speed_ratio",
    "ur10_line_path_accel": "max_path_acceleration_ratio",
}


def finite_differences(t, values):
    """Central differences of ``values`` (T, d) over times t (T,)."""
    return np.gradient(values, t, axis=0)


@pytest.fixture(scope="module")
def thesis_line():
    """The thesis's UR10 line at its minimum time (the tasks of tasks/beyond/ extend it)."""
    return plan(load_task(ROOT / "tasks" / "thesis" / "ch2_ur10_line.yaml"))


@pytest.mark.parametrize("name", fast_few(list(SHIPPED), ["ur10_line_path_speed"]))
def test_each_new_limit_binds_on_its_shipped_task_and_holds(name, thesis_line):
    problem = load_task(BEYOND / f"{name}.yaml")
    result = plan(problem)
    assert result.status == "ok", result.message
    ratio = getattr(result.check, SHIPPED[name])
    # Active: the plan runs at the bound (the polygon of the acceleration disk at 0.9952).
    assert 0.99 <= ratio <= 1.01
    assert result.duration_s > thesis_line.duration_s * 1.05
    # Checked again here, from the trajectory alone: positions of the flange centre
    # by forward kinematics, speeds and accelerations by finite differences.
    trajectory = result.trajectory
    robot = problem.robot
    if name == "ur10_line_accel":
        limits = robot.limits.acceleration
        assert np.max(np.abs(trajectory.qdd) / limits) <= 1.01
        velocity_fd = finite_differences(trajectory.t, trajectory.qd)
        assert np.max(np.abs(velocity_fd[1:-1]) / limits) <= 1.02
        return
    x = np.array([robot.forward_kinematics(q) for q in trajectory.q])
    xd = finite_differences(trajectory.t, x)
    if name == "ur10_line_path_speed":
        speed = np.linalg.norm(xd, axis=1)
        assert speed.max() <= 1.5 * 1.01 and speed.max() >= 1.5 * 0.98
    else:
        xdd = finite_differences(trajectory.t, xd)
        # Finite differences smear the jumps of the path acceleration: inner samples.
        assert np.max(np.linalg.norm(xdd[2:-2], axis=1)) <= 10.0 * 1.02


@pytest.mark.parametrize(
    "sweep",
    fast_few(
        [
            ("limits.path_speed", [3.0, 2.0, 1.2, 0.8]),
            ("limits.path_acceleration", [40.0, 20.0, 10.0, 5.0]),
        ],
        ["speed"],
        ids=["speed", "acceleration"],
    ),
)
def test_t_f_grows_as_a_path_limit_tightens(sweep):
    key, values = sweep
    durations = []
    for value in values:
        problem = load_task(TASK_3R_LINE, {key: value, "topp.gridpoints": None}, method="acc")
        result = plan(problem)
        assert result.status == "ok", result.message
        durations.append(result.duration_s)
    assert all(a < b for a, b in zip(durations, durations[1:], strict=False)), durations


@pytest.mark.slow
def test_t_f_grows_as_the_joint_acceleration_limits_tighten():
    durations = []
    for scale in (1.5, 1.0, 0.6, 0.3):
        overrides = {"limits.acceleration": True, "limits.acceleration_scale": scale}
        result = plan(load_task(ROOT / "tasks" / "thesis" / "ch2_ur10_line.yaml", overrides))
        assert result.status == "ok", result.message
        assert result.check.max_acceleration_ratio <= 1.01
        durations.append(result.duration_s)
    assert all(a < b for a, b in zip(durations, durations[1:], strict=False)), durations


def test_linear_mvc_is_the_largest_feasible_speed(rng):
    """The analytic MVC of random rows against a linear program (max x, u free)."""
    for _ in range(40):
        rows = rng.integers(2, 7)
        A = rng.normal(size=(1, rows))
        B = rng.normal(size=(1, rows))
        C = rng.uniform(0.1, 2.0, size=(1, rows))
        curve = linear_mvc(A, B, C)[0]
        lp = linprog(
            c=[0.0, -1.0], A_ub=np.column_stack([A[0], B[0]]), b_ub=C[0],
            bounds=[(None, None), (0.0, 1e6)], method="highs",
        )  # fmt: skip
        expected = np.sqrt(lp.x[1]) if lp.status == 0 else 0.0
        if expected > 999.0:
            assert curve > 999.0  # unbounded here
        else:
            assert curve == pytest.approx(expected, rel=1e-7, abs=1e-9)


def test_path_speed_curve_is_the_bound_over_the_tangent_length():
    xp = np.array([[0.5, 0.0, 0.0], [0.0, 2.0, 0.0]])
    xpp = np.zeros_like(xp)
    settings = type("S", (), {"path_speed": 1.0, "path_acceleration": None})()
    (row,) = path_point_rows(xp, xpp, settings)
    np.testing.assert_allclose(rows_mvc(*row), [2.0, 0.5])


def test_the_acceleration_polygon_lies_inside_the_disk(rng):
    """Whatever (u, x) the polygon allows keeps ||x' u + x'' x|| <= a_max, and nearly at it."""
    settings = type("S", (), {"path_speed": None, "path_acceleration": 4.0})()
    for _ in range(20):
        xp, xpp = rng.normal(size=(1, 3)), rng.normal(size=(1, 3))
        a, b, c, F, h = path_point_rows(xp, xpp, settings)[0]
        worst = 0.0
        for u in np.linspace(-10, 10, 81):
            for x in np.linspace(0.0, 10.0, 41):
                if np.all(F @ (a[0] * u + b[0] * x + c[0]) <= h + 1e-12):
                    worst = max(worst, np.linalg.norm(xp[0] * u + xpp[0] * x))
        assert 3.9 <= worst <= 4.0 + 1e-9


def test_the_path_point_derivatives_match_finite_differences(rng):
    problem = load_task(ROOT / "tasks" / "thesis" / "ch2_ur10_line.yaml")
    robot = problem.robot
    q = problem.q0 + rng.normal(scale=0.2, size=robot.n)
    v, a = rng.normal(size=robot.n), rng.normal(size=robot.n)
    h = 1e-5

    def x(t):
        return robot.forward_kinematics(q + v * t + 0.5 * a * t**2)

    velocity, acceleration = robot.point_motion(q[None], v[None], a[None])
    np.testing.assert_allclose(velocity[0], (x(h) - x(-h)) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(acceleration[0], (x(h) - 2 * x(0) + x(-h)) / h**2, atol=1e-4)


def test_acceleration_limits_need_the_robot_file_s_bounds():
    with pytest.raises(InputError, match="joints 1, 2, 3 of robot 'planar3r' have no accel"):
        load_task(TASK_3R_LINE, {"limits.acceleration": True})


def test_a_goal_task_refuses_the_path_limits():
    task = ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml"
    with pytest.raises(InputError, match="'limits.path_speed' applies to path tasks"):
        load_task(task, {"limits.path_speed": 1.0})


@pytest.mark.slow
def test_phase_plane_has_the_new_curves(tmp_path):
    from redopt import api

    source = api.read_task(BEYOND / "ur10_line_accel.yaml")
    problem = source.build()
    folder = api.write(tmp_path / "p", problem, plan(problem), source=source)
    header = (folder / "phase.csv").read_text().split("\n", 1)[0].split(",")
    assert header == ["s", "sd", "mvc_t", "mvc_v", "mvc_a"]
    phase = np.loadtxt(folder / "phase.csv", delimiter=",", skiprows=1)
    assert np.all(phase[:, 1] <= phase[:, 4] * (1 + 1e-6) + 1e-9)  # s-dot under MVC_a
    assert api.draw(folder) >= 3


def test_a_prescribed_duration_is_met_exactly_within_the_limits(thesis_line):
    problem = load_task(BEYOND / "ur10_line_duration.yaml")
    result = plan(problem)
    assert result.status == "ok", result.message
    assert abs(result.duration_s - 0.6) <= 1e-9
    assert abs(result.trajectory.t[-1] - 0.6) <= 1e-9
    assert result.check.max_torque_ratio <= 1.0 and result.check.max_velocity_ratio <= 1.0
    fastest = thesis_line
    assert result.timing.minimum_duration == pytest.approx(fastest.duration_s, rel=1e-12)
    # The same joint path, every s-dot scaled by t_f* / T.
    np.testing.assert_allclose(result.joint_path.q, fastest.joint_path.q, atol=0)
    np.testing.assert_allclose(result.timing.sd, fastest.timing.sd * fastest.duration_s / 0.6)
    # The velocities scale by 1/c: the largest ratio falls by that factor.
    c = 0.6 / fastest.duration_s
    assert result.check.max_velocity_ratio == pytest.approx(
        fastest.check.max_velocity_ratio / c, rel=2e-3
    )


@pytest.mark.slow
def test_a_duration_below_the_minimum_is_infeasible():
    fastest = plan(load_task(BEYOND / "ur10_line_duration.yaml", {"topp.duration": None}))
    result = plan(load_task(BEYOND / "ur10_line_duration.yaml", {"topp.duration": 0.3}))
    assert fastest.status == "ok" and 0.3 < fastest.duration_s < 0.5
    assert result.status == "infeasible"
    minimum = (
        f"shorter than the minimum time along this joint path, t_f* = {fastest.duration_s:.6f}"
    )
    assert minimum in result.message


def test_a_duration_needs_a_rest_to_rest_motion():
    with pytest.raises(InputError, match="duration needs rest_to_rest: true"):
        load_task(BEYOND / "ur10_line_duration.yaml", {"topp.rest_to_rest": False})
