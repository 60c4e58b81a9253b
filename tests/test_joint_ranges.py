"""Step 1's joint-range term, ACC's damping fallback, on an arm the thesis does not use."""

import casadi as ca
import numpy as np
import pytest

from redopt.api import load_task
from redopt.config.source import TaskSource
from redopt.errors import InputError
from redopt.planner import plan
from redopt.redundancy import JointRanges
from redopt.redundancy.symbolic import joint_range_excess
from redopt.tuning.tune import _without_fallback
from tests.conftest import ROOT, TASK_3R_LINE

XARM_CIRCLE = ROOT / "tasks" / "examples" / "xarm7_circle.yaml"


def test_the_excess_is_the_gradient_of_the_range_criterion():
    """e = grad H with H = 1/2 sum e_i^2, zero inside the buffers, by finite differences."""
    q = ca.SX.sym("q", 3)
    lower, upper = np.array([-1.0, -2.0, 0.0]), np.array([1.0, 2.0, 3.0])
    excess = joint_range_excess(q, lower, upper)
    H = 0.5 * ca.dot(excess, excess)
    functions = ca.Function("h", [q], [H, excess])
    rng = np.random.default_rng(3)
    for _ in range(20):
        point = rng.uniform(-4.0, 4.0, 3)
        e = np.asarray(functions(point)[1]).ravel()
        h = 1e-6
        numeric = [
            (float(functions(point + h * d)[0]) - float(functions(point - h * d)[0])) / (2 * h)
            for d in np.eye(3)
        ]
        assert np.allclose(e, numeric, atol=1e-6)
    assert np.allclose(np.asarray(functions(np.array([0.5, -1.5, 2.0]))[1]).ravel(), 0.0)
    assert np.allclose(
        np.asarray(functions(np.array([1.5, -2.5, -0.5]))[1]).ravel(), [0.5, -0.5, -0.5]
    )


def test_the_buffers_sit_inside_finite_ranges_only():
    problem = load_task(XARM_CIRCLE)
    robot = problem.robot
    lower, upper = JointRanges(buffer=0.1).inner_bounds(robot)
    width = robot.limits.position_upper - robot.limits.position_lower
    assert np.allclose(lower - robot.limits.position_lower, 0.1 * width)
    assert np.allclose(robot.limits.position_upper - upper, 0.1 * width)


def test_the_term_keeps_the_xarm_wrist_in_its_range():
    """WPV's weights turn the xArm's wrist past its range; the term keeps it inside."""
    without = plan(load_task(XARM_CIRCLE, ["planner.joint_ranges.gain=0"], "wpv"))
    assert without.status == "limit_violation"
    assert without.check.min_range_margin_rad < -1.0  # joint 5 about 1.2 rad past -2 pi
    result = plan(load_task(XARM_CIRCLE, [], "wpv"))
    assert result.status == "ok", result.message
    assert result.check.min_range_margin_rad > 0.3
    assert result.check.max_path_error_m < 1e-6
    assert result.joint_path.q.shape[1] == 6


def test_the_term_is_zero_in_the_middle_of_the_ranges():
    """Table 2.1's line: with 5 % buffers no joint enters one, and the joint path is unchanged.

    With the default 10 % buffers (|q| > 0.8 pi), WPV's joint 2, which reaches
    2.69 rad, enters its buffer; the term then holds it a little further from pi.
    """
    common = ["topp.gridpoints=null", "planner.joint_ranges.gain=100"]
    for method in ("pgv", "wpv", "acc"):
        off = plan(load_task(TASK_3R_LINE, ["topp.gridpoints=null"], method))
        on = plan(load_task(TASK_3R_LINE, [*common, "planner.joint_ranges.buffer=0.05"], method))
        assert on.status == off.status == "ok"
        assert np.abs(off.joint_path.q).max() < 0.9 * np.pi
        assert np.array_equal(on.joint_path.q, off.joint_path.q), method
    off = plan(load_task(TASK_3R_LINE, ["topp.gridpoints=null"], "wpv"))
    on = plan(load_task(TASK_3R_LINE, common, "wpv"))
    assert np.abs(off.joint_path.q[:, 1]).max() == pytest.approx(2.6877, abs=1e-3)
    assert np.abs(on.joint_path.q[:, 1]).max() < np.abs(off.joint_path.q[:, 1]).max() - 0.01
    assert on.check.max_path_error_m < 1e-6


def test_gain_times_ds_above_one_is_an_input_error():
    with pytest.raises(InputError, match=r"planner.joint_ranges.gain x planner.ds"):
        load_task(XARM_CIRCLE, ["planner.ds=0.02"])
    load_task(XARM_CIRCLE, ["planner.ds=0.02", "planner.joint_ranges.gain=50"])


def test_acc_falls_back_to_stronger_damping_and_says_so():
    # The defaults before 0.8 (gamma = 1, D = 1): the xArm wrist loses the path.
    weighted = ["planner.acc.gamma=1", "planner.acc.D=1"]
    lost = plan(load_task(XARM_CIRCLE, [*weighted, "planner.acc.fallback_D=[]"], "acc"))
    assert lost.status == "path_lost"
    result = plan(load_task(XARM_CIRCLE, [*weighted, "planner.acc.fallback_D=[10, 100]"], "acc"))
    assert result.status == "ok", result.message
    fallback = result.joint_path.info["damping_fallback"]
    assert fallback["used"] == [10.0] * 6
    assert [t["damping"] for t in fallback["tried"]] == [[1.0] * 6]
    assert "off the path" in fallback["tried"][0]["stopped"]
    assert any("D = 10" in note for note in result.notes)
    # Reported parameters stay the task's; the fallback is in the step-1 info.
    assert result.params["damping"] == [1.0] * 6


def test_tune_grids_run_without_the_fallback(tmp_path):
    source = _without_fallback(TaskSource.from_file(XARM_CIRCLE).with_method("acc"))
    assert source.build().params.fallback_damping == ()
    task = tmp_path / "t.yaml"
    text = XARM_CIRCLE.read_text() + "planner: {acc: {fallback_D: [50]}}\n"
    task.write_text(text.replace("robot: xarm7", f"robot: {ROOT / 'robots' / 'xarm7.yaml'}"))
    kept = _without_fallback(TaskSource.from_file(task).with_method("acc"))
    assert kept.build().params.fallback_damping == (50.0,)
