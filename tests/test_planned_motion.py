"""A plan's motion as a callable (PlanResult.motion): the exports' sampler, exact.

Compared with what `redopt export` writes (read back as a user would, from
the CSV), with finite differences of itself, and with torques recomputed
here by Pinocchio's RNEA on a model built from the robot's URDF.
"""

import numpy as np
import pinocchio as pin
import pytest

from redopt import api
from redopt.config.robots import example_robot_data_folder
from redopt.results import NodeMotion, PathMotion
from tests.conftest import ROOT

XARM_LINE = ROOT / "tasks" / "examples" / "xarm7_line.yaml"
PTP_TASK1 = ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml"


def _planned(task, tmp_path_factory, name, *overrides):
    source = api.read_task(task, list(overrides))
    problem = source.build()
    result = api.plan(problem)
    assert result.status == "ok", result.message
    folder = tmp_path_factory.mktemp(name) / "plan"
    api.write(folder, problem, result, task, source=source)
    return result, folder


@pytest.fixture(scope="module")
def xarm(tmp_path_factory):
    return _planned(XARM_LINE, tmp_path_factory, "xarm", "planner.method=pgv")


@pytest.fixture(scope="module")
def ptp(tmp_path_factory):
    return _planned(PTP_TASK1, tmp_path_factory, "ptp")


def _exported(folder, rate):
    _, file = api.export_plan(folder, rate, "csv", out=folder.parent / f"x_{rate:g}.csv")
    header = file.read_text().splitlines()[0].split(",")
    return header, np.loadtxt(file, delimiter=",", skiprows=1, ndmin=2)


@pytest.mark.parametrize("rate", [1000.0, 500.0])
@pytest.mark.parametrize("which", ["xarm", "ptp"])
def test_the_motion_is_what_export_writes_at_a_controller_rate(which, rate, request):
    result, folder = request.getfixturevalue(which)
    header, table = _exported(folder, rate)
    motion = result.motion
    n = motion(0.0).shape[0]
    t = table[:, 0]
    periods = len(t) - 1
    # The export slows the motion by c = K / (t_f rate) to end on a whole period.
    scale = periods / (rate * motion.duration)
    plan_t = motion.duration * np.arange(periods + 1) / periods
    columns = {name: table[:, i] for i, name in enumerate(header)}
    names = [name.split(".", 1)[1] for name in header if name.startswith("position.")]
    active = [name for name in names if np.ptp(columns[f"position.{name}"]) > 0][:n]
    assert len(active) == n
    positions = np.column_stack([columns[f"position.{name}"] for name in active])
    velocities = np.column_stack([columns[f"velocity.{name}"] for name in active])
    accelerations = np.column_stack([columns[f"acceleration.{name}"] for name in active])
    np.testing.assert_allclose(motion(plan_t), positions, rtol=0, atol=1e-12)
    np.testing.assert_allclose(motion.velocity(plan_t) / scale, velocities, rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        motion.acceleration(plan_t) / scale**2, accelerations, rtol=1e-12, atol=1e-12
    )


def test_xarm_torques_match_a_fresh_rnea_and_hold_the_limits(xarm):
    result, _ = xarm
    motion = result.motion
    assert isinstance(motion, PathMotion)
    urdf = example_robot_data_folder() / "xarm_description" / "urdf" / "xarm7.urdf"
    model = pin.buildModelFromUrdf(str(urdf))
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    data = model.createData()
    t = np.linspace(0.0, motion.duration, 1001)
    q, qd, qdd = motion(t), motion.velocity(t), motion.acceleration(t)
    # xarm7.yaml freezes joint 7 at 0: it stands still at 0 in the full model.
    whole = [np.hstack([values, np.zeros((len(t), 1))]) for values in (q, qd, qdd)]
    fresh = np.array([pin.rnea(model, data, *state) for state in zip(*whole, strict=True)])
    tau = motion.torque(t)
    np.testing.assert_allclose(tau, fresh[:, :6], rtol=1e-9, atol=1e-8)
    assert np.max(np.abs(tau) / model.effortLimit[:6]) <= 1.01
    assert np.max(np.abs(qd) / model.velocityLimit[:6]) <= 1.01


def test_velocity_and_acceleration_are_the_derivatives_of_the_motion(xarm, ptp):
    for result, _ in (xarm, ptp):
        motion = result.motion
        # Mid-interval times of the time law: s-dd (a two-step plan) and the
        # collocation's accelerations change their law at the knots.
        knots = motion.timing.times if isinstance(motion, PathMotion) else motion.solution.t
        chosen = np.linspace(0, len(knots) - 2, 7).astype(int)
        t = 0.5 * (knots[chosen] + knots[chosen + 1])
        h = 1e-3 * np.min(np.diff(knots))
        central = (motion(t + h) - motion(t - h)) / (2 * h)
        np.testing.assert_allclose(motion.velocity(t), central, rtol=1e-5, atol=1e-6)
        central = (motion.velocity(t + h) - motion.velocity(t - h)) / (2 * h)
        np.testing.assert_allclose(motion.acceleration(t), central, rtol=1e-3, atol=1e-3)


def test_a_time_gives_one_row_and_the_motion_refuses_times_outside_it(ptp):
    result, _ = ptp
    motion = result.motion
    assert isinstance(motion, NodeMotion)
    t = 0.37 * motion.duration
    assert motion(t).shape == (3,) and motion.torque(t).shape == (3,)
    np.testing.assert_array_equal(motion(t), motion(np.array([t]))[0])
    np.testing.assert_allclose(motion(motion.duration), result.trajectory.q[-1], atol=1e-9)
    np.testing.assert_allclose(motion.velocity(0.0), 0.0, atol=1e-12)
    for bad in (-1e-3, motion.duration * 1.001, float("nan")):
        with pytest.raises(ValueError, match="outside the motion"):
            motion(bad)
    with pytest.raises(ValueError, match="1-D array"):
        motion(np.zeros((2, 2)))
