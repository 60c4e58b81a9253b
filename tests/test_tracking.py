"""A plan executed by a joint controller on the simulated robot, with and without mismatch."""

import numpy as np
import pytest

from redopt.api import load_task
from redopt.export import controller_samples
from redopt.planner import plan
from redopt.results import PathMotion
from redopt.simulation.tracking import track
from tests.conftest import ROOT

LWR_LINE = ROOT / "tasks" / "thesis" / "ch2_lwr_line.yaml"


def desired(problem, result, rate=1000.0):
    """The plan at ``rate`` (as `redopt export` samples it): t, q, qd, qdd."""
    return controller_samples(PathMotion(result.joint_path, result.timing), rate)[:4]


@pytest.fixture(scope="module")
def lwr():
    problem = load_task(LWR_LINE)
    result = plan(problem)
    assert result.status == "ok"
    return problem, result


def test_holding_still_is_exact_with_a_perfect_model():
    problem = load_task(LWR_LINE)
    robot = problem.robot
    t = np.arange(201) * 1e-3
    q = np.tile(problem.q0, (len(t), 1))
    zero = np.zeros_like(q)
    for controller in ("computed_torque", "pd"):
        result = track(robot, robot, t, q, zero, zero, controller)
        assert result.max_joint_error_rad < 1e-12
        assert result.saturated == 0.0


def test_computed_torque_error_grows_with_the_model_mismatch(lwr):
    problem, result = lwr
    robot = problem.robot
    motion = desired(problem, result)
    errors = [
        track(robot, robot.with_scaled_inertia(scale), *motion).max_cartesian_error_m
        for scale in (1.0, 1.1, 1.3)
    ]
    assert errors[0] < 1e-3  # the zero-order hold of a 1 kHz controller only
    assert errors[0] < errors[1] < errors[2], errors


@pytest.mark.slow
def test_a_slower_motion_leaves_room_for_feedback(lwr):
    """At the minimum time the torques sit at their limits: feedback saturates; at 3 t_f not."""
    problem, fastest = lwr
    robot = problem.robot
    slow = load_task(LWR_LINE, {"topp.duration": 3.0 * fastest.duration_s})
    result = plan(slow)
    motion = desired(slow, result)
    for controller in ("computed_torque", "pd"):
        run = track(robot, robot.with_scaled_inertia(1.1), *motion, controller=controller)
        fast = track(robot, robot.with_scaled_inertia(1.1), *desired(problem, fastest), controller)
        assert run.saturated == 0.0 < fast.saturated
        # Both errors are mostly the model's gravity error, which slowing does not remove.
        assert run.max_cartesian_error_m < 5e-3 and fast.max_cartesian_error_m < 5e-3


def test_an_unknown_controller_is_refused(lwr):
    problem, result = lwr
    with pytest.raises(ValueError, match="expected one of computed_torque, pd"):
        track(problem.robot, problem.robot, *desired(problem, result), controller="lqr")


@pytest.mark.slow
def test_the_track_command_writes_its_files(lwr, tmp_path):
    import json

    from typer.testing import CliRunner

    from redopt import api
    from redopt.cli import app
    from redopt.folders import MANIFEST

    problem, result = lwr
    folder = api.write(tmp_path / "acc", problem, result, LWR_LINE)
    run = CliRunner().invoke(app, ["track", str(folder), "--mass-scale", "1.1", "--json"])
    assert run.exit_code == 0, run.output
    figures = json.loads(run.stdout)
    on_disk = json.loads((folder / "tracking.json").read_text())
    assert figures["max_cartesian_error_m"] == on_disk["max_cartesian_error_m"]
    direct = track(problem.robot, problem.robot.with_scaled_inertia(1.1), *desired(problem, result))
    assert on_disk["max_cartesian_error_m"] == pytest.approx(direct.max_cartesian_error_m)
    listed = json.loads((folder / MANIFEST).read_text())["files"]
    assert {"tracking.csv", "tracking.json"} <= set(listed)
    bad = CliRunner().invoke(app, ["track", str(folder), "--controller", "lqr"])
    assert bad.exit_code == 2 and "expected one of computed_torque, pd" in bad.output
