"""Planner behaviour: limits and their scale, grids, paths from files."""

import numpy as np
import pytest
import yaml

from redopt.config import load_task
from redopt.planner import plan
from tests.conftest import ROOT, TASK_3R_LINE


def test_torque_scale_scales_time_by_its_inverse_square_root():
    """No gravity, torque limits only: tau_max -> c tau_max gives t_f -> t_f / sqrt(c)."""
    base = plan(load_task(TASK_3R_LINE, ["planner.pgv.delta=0"], "pgv")[1])
    scaled_problem = load_task(
        TASK_3R_LINE, ["planner.pgv.delta=0", "limits.torque_scale=0.95"], "pgv"
    )[1]
    scaled = plan(scaled_problem)
    assert scaled.duration_s == pytest.approx(base.duration_s / np.sqrt(0.95), rel=1e-4)
    tau = np.abs(scaled.trajectory.tau).max()
    assert tau == pytest.approx(0.95 * 20.0, rel=0.01)
    assert scaled.check.max_torque_ratio <= 1.01


def test_velocity_limits_bind_and_hold():
    _, problem = load_task(
        TASK_3R_LINE,
        ["planner.pgv.delta=0", "limits.velocity=true", "limits.velocity_scale=0.2"],
        "pgv",
    )
    result = plan(problem)
    free = plan(load_task(TASK_3R_LINE, ["planner.pgv.delta=0"], "pgv")[1])
    assert result.status == "ok"
    assert result.duration_s > free.duration_s
    assert result.check.max_velocity_ratio <= 1.01
    assert result.check.max_velocity_ratio > 0.99  # the velocity bound is reached
    qd = np.abs(result.trajectory.qd).max(axis=0)
    assert np.all(qd <= 0.2 * 10.0 * 1.01)
    np.testing.assert_array_less(result.timing.sd, result.timing.mvc_velocity * (1 + 1e-6) + 1e-9)


def test_gridpoints_setting_changes_the_grid_but_barely_the_time():
    results = {}
    for gridpoints in (501, 2001):
        _, problem = load_task(
            TASK_3R_LINE, ["planner.pgv.delta=0", f"topp.gridpoints={gridpoints}"], "pgv"
        )
        results[gridpoints] = plan(problem)
        assert len(results[gridpoints].timing.grid) == gridpoints
    assert results[501].duration_s == pytest.approx(results[2001].duration_s, rel=2e-3)


def test_spline_path_from_csv(tmp_path):
    """A spline through points on the Table 2.1 line plans like the line itself."""
    b = (1 + np.sqrt(2)) / 2
    s = np.linspace(0, 1, 6)
    points = np.column_stack([0.75 * s, b - s])
    (tmp_path / "points.csv").write_text(
        "x,y\n" + "\n".join(f"{float(x)!r},{float(y)!r}" for x, y in points) + "\n"
    )
    data = yaml.safe_load(TASK_3R_LINE.read_text())
    data["robot"] = str(ROOT / "robots" / "planar3r.yaml")
    data["path"] = {"type": "spline", "csv": "points.csv"}
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(data))
    _, problem = load_task(task, ["planner.pgv.delta=0"], "pgv")
    np.testing.assert_allclose(problem.path.position(s), points, atol=1e-12)
    spline_result = plan(problem)
    line_result = plan(load_task(TASK_3R_LINE, ["planner.pgv.delta=0"], "pgv")[1])
    assert spline_result.duration_s == pytest.approx(line_result.duration_s, rel=1e-6)


def circle_task(tmp_path):
    data = yaml.safe_load(TASK_3R_LINE.read_text())
    data["robot"] = str(ROOT / "robots" / "planar3r.yaml")
    b = (1 + np.sqrt(2)) / 2
    # The text's matrix Q_gamma, on the 1001 step-1 samples (what this test is about).
    data["topp"].pop("gridpoints")
    for method in ("wpv", "acc"):
        data["planner"][method]["q_gamma"] = "matrix"
    data["path"] = {
        "type": "circle",
        "centre": [0.0, float(b - 0.3)],
        "radius": 0.3,
        "start_angle": "pi/2",
        "sweep": "2*pi",
    }
    task = tmp_path / "task.yaml"
    task.write_text(yaml.safe_dump(data))
    return task


def test_circle_task_plans(tmp_path):
    """A full circle in the plane, starting at f(q0)."""
    task = circle_task(tmp_path)
    for method, overrides in (
        ("pgv", []),
        ("wpv", ["planner.wpv.gamma=0.8"]),
        ("acc", ["planner.acc.D=5"]),
    ):
        result = plan(load_task(task, overrides, method)[1])
        assert result.status == "ok", result.message
        assert result.check.max_path_error_m < 1e-4


def test_a_grid_too_coarse_for_the_joint_path_is_flagged(tmp_path):
    """ACC with the Table 2.1 damping on a circle: 1001 grid points miss fast features."""
    task = circle_task(tmp_path)
    # ACC's own path error on this circle is 1.9e-5 m: the grid is what is tested.
    loose = "check.path_tolerance_m=1e-4"
    coarse = plan(load_task(task, ["topp.regrid=0", loose], "acc")[1])
    assert coarse.status == "limit_violation"
    assert "topp.gridpoints" in coarse.message and not coarse.regrid
    fine = plan(load_task(task, ["topp.gridpoints=32001", "topp.regrid=0", loose], "acc")[1])
    assert fine.status == "ok" and fine.check.max_torque_ratio <= 1.0001


def test_the_check_sends_step_2_to_finer_grids(tmp_path):
    """With topp.regrid, the same plan doubles its grid until the check passes."""
    task = circle_task(tmp_path)
    loose = "check.path_tolerance_m=1e-4"  # ACC's own path error here is 1.9e-5 m
    coarse = plan(load_task(task, ["topp.regrid=0", loose], "acc")[1])
    result = plan(load_task(task, [loose], "acc")[1])
    assert result.status == "ok", result.message
    points = [grid[0] for grid in result.regrid]
    assert points[0] == 1001 and points == [1000 * 2**k + 1 for k in range(len(points))]
    assert result.regrid[0][2] == pytest.approx(coarse.check.max_torque_ratio)
    assert result.regrid[-1][2] <= 1.0001 < 1.01 < result.regrid[0][2]
    assert len(result.timing.grid) == points[-1]
    assert any("topp.regrid" in note for note in result.notes)
    # TOPP-RA's t_f converges from above as the grid is refined.
    assert 0.98 * coarse.duration_s < result.duration_s < coarse.duration_s
