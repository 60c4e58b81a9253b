"""Chapter 3 at the defaults: gains and damping from the step, the start, the advice.

The physics the rule relies on is tested here, not its numbers: the task
error of the closed loop is critically damped at the rule's bandwidth, the
null-space damping acts on the self-motion alone, and an arm ten times as
heavy moves the same way with ten times the torques.
"""

import dataclasses

import numpy as np
import pytest

from redopt.api import load_task, simulate
from redopt.config import load_robot
from redopt.config.gains import BANDWIDTH_PER_STEP, simulation_step_defaults
from redopt.control import CONTROLLERS, MTNDParams
from redopt.results import SimStatus
from redopt.simulation.start import rest_equilibrium, step_map
from tests.conftest import ROOT


def _task(tmp_path, body: str, name: str = "t.yaml"):
    path = tmp_path / name
    path.write_text(body)
    return path


UR10_LINE = """\
name: ur10_line
robot: ur10
q0: [0.3, -1.2, 1.6, -1.9, -1.5]
path: {type: line, start: auto, direction: [0, 1, 0.3], length: 0.2}
timing: {v_max: 0.2, a_max: 0.5}
simulation: {}
"""


@pytest.fixture(scope="module")
def ur10():
    return load_robot(ROOT / "robots" / "ur10.yaml")


def test_the_default_gains_damp_the_task_error_critically_on_a_linearized_arm(ur10):
    ts = 0.002
    rule = simulation_step_defaults(ts)
    params = MTNDParams(
        kp=np.full(ur10.m, rule["kp"]),
        kd=np.full(ur10.m, rule["kd"]),
        damping=np.full(ur10.n, rule["D"]),
        damping_target="null_space_momentum",
    )
    seed = np.array([0.3, -1.2, 1.6, -1.9, -1.5])
    start = rest_equilibrium(
        ur10, ur10.forward_kinematics(seed), seed, params, ts, "semi_implicit", method="mtnd"
    )
    assert start.residual < 1e-6
    step = step_map(
        ur10, params, ur10.forward_kinematics(start.q0), ts, "semi_implicit", method="mtnd"
    )
    state, h = np.concatenate([start.q0, np.zeros(ur10.n)]), 1e-6
    jacobian = np.column_stack(
        [(step(state + h * e) - step(state - h * e)) / (2 * h) for e in np.eye(2 * ur10.n)]
    )
    poles = np.linalg.eigvals(jacobian)
    # Semi-implicit Euler of e'' = -kd e' - kp e: z^2 - (2 - kd Ts - kp Ts^2) z + 1 - kd Ts.
    w_ts = BANDWIDTH_PER_STEP
    expected = np.roots([1.0, -(2 - 2 * w_ts - w_ts**2), 1 - 2 * w_ts])
    assert np.all(np.isreal(expected)) and np.all((expected > 0) & (expected < 1))
    for pole in expected:  # each task coordinate has both: real, no overshoot
        close = np.abs(poles - pole) < 1e-4
        assert np.count_nonzero(close) == ur10.m, (pole, np.sort_complex(poles))
    # The continuous loop's double pole exp(-w Ts) lies between them.
    assert expected.min() < np.exp(-w_ts) < expected.max()


@pytest.mark.parametrize("target", ["momentum", "null_space_momentum"])
def test_the_damping_target_damps_what_it_says(ur10, target):
    rng = np.random.default_rng(3)
    q = rng.uniform(-2, 2, ur10.n)
    J = ur10.jacobian(q)
    task_projector = np.linalg.pinv(J) @ J
    d = 40.0

    def command(damping, qd):
        params = MTNDParams(
            kp=np.ones(ur10.m),
            kd=np.ones(ur10.m),
            damping=np.full(ur10.n, damping),
            damping_target=target,
        )
        references = np.concatenate([ur10.forward_kinematics(q), np.zeros(3 * ur10.m)])
        return CONTROLLERS["mtnd"](ur10, params).command(q, qd, references).qdd

    for qd in (rng.normal(size=ur10.n), task_projector @ rng.normal(size=ur10.n)):
        change = command(d, qd) - command(0.0, qd)
        if target == "null_space_momentum":
            # eq. (3.24) on the self-motion alone: -d (I - J+ J) qd.
            assert np.allclose(change, -d * (np.eye(ur10.n) - task_projector) @ qd, atol=1e-8)
        else:
            # (3.23) damps the task velocity too, and the task constraint then
            # moves the null space: not -d (I - J+ J) qd.
            assert np.allclose(J @ change, 0.0, atol=1e-8)
            if np.allclose(task_projector @ qd, qd):
                assert np.linalg.norm(change) > 1e-3 * d * np.linalg.norm(qd)


def test_a_ten_times_heavier_arm_moves_the_same_with_ten_times_the_torque(tmp_path):
    problem = load_task(_task(tmp_path, UR10_LINE + "start: q0\n"))
    heavy = problem.robot.with_scaled_inertia(10.0, 1.0)
    light = simulate(problem, "mbpd")
    heavier = simulate(dataclasses.replace(problem, robot=heavy, model=heavy), "mbpd")
    # The rule reads Ts only: the same gains; the controller inverts the model.
    assert np.allclose(heavier.q, light.q, atol=1e-9)
    assert np.allclose(heavier.tau, 10.0 * light.tau, rtol=1e-7, atol=1e-7)


def test_the_defaults_follow_the_step_and_an_explicit_value_wins(tmp_path):
    problem = load_task(_task(tmp_path, UR10_LINE + "start: q0\n"))
    assert problem.settings.integrator == "semi_implicit" and problem.method == "mbpd"
    ts = problem.settings.ts
    assert ts == 0.001
    params = problem.params["mbpd"]
    assert np.allclose(params.kp, (0.1 / ts) ** 2) and np.allclose(params.kd, 0.2 / ts)
    assert np.allclose(params.damping, 1 / ts) and np.allclose(params.damping_next, 1 / ts)
    assert params.damping_target == "null_space_momentum"
    given = load_task(
        _task(tmp_path, UR10_LINE + "start: q0\n", "g.yaml"),
        ["simulation.ts=0.004", "simulation.kp=30", "simulation.mtnd.D=7"],
    )
    assert np.allclose(given.params["mtnd"].kp, 30.0) and np.allclose(
        given.params["mtnd"].damping, 7
    )
    assert np.allclose(given.params["mtnd"].kd, 0.2 / 0.004)


TALOS_LINE = """\
name: talos_line
robot: ROBOT
q0: [-0.3, 0.4, 0, -1.6, 0.3, 0, 0]
path: {type: line, start: auto, direction: [0, 1, 0.2], length: 0.25}
timing: {v_max: 0.2, a_max: 0.5}
simulation: {}
"""


@pytest.mark.parametrize("arm", ["xarm7", "talos"])
def test_6_and_7_joint_urdf_arms_complete_a_timed_line_at_the_defaults(tmp_path, arm):
    if arm == "xarm7":  # a chain URDF, shipped; 6 active joints
        task = ROOT / "tasks" / "examples" / "xarm7_track.yaml"
    else:  # an arm of a humanoid's tree URDF, not shipped; 7 active joints
        robot = ROOT / "tests" / "data" / "talos_left_arm.yaml"
        task = _task(tmp_path, TALOS_LINE.replace("ROBOT", str(robot)))
    problem = load_task(task)
    assert problem.robot.n == {"xarm7": 6, "talos": 7}[arm]
    assert problem.source.data["simulation"] == {}
    for method in ("mtnd", "mbpd"):
        result = simulate(problem, method)
        assert result.status == SimStatus.OK, result.message
        # Recomputed here from the run: every limit of the robot file holds.
        limits = problem.robot.limits
        assert np.all(np.abs(result.qd) <= limits.velocity)
        assert np.all(np.abs(result.tau) <= limits.torque)
        assert np.all((result.q >= limits.position_lower) & (result.q <= limits.position_upper))
        assert np.max(np.linalg.norm(result.x - result.x_d, axis=1)) < 1e-4


def test_the_default_start_is_the_nearest_rest_equilibrium_and_says_so(tmp_path):
    moved = load_task(_task(tmp_path, UR10_LINE))
    kept = load_task(_task(tmp_path, UR10_LINE + "start: q0\n", "k.yaml"))
    q0 = np.array([0.3, -1.2, 1.6, -1.9, -1.5])
    assert np.array_equal(kept.q0, q0) and kept.notes == ()
    shift = np.abs(moved.q0 - q0)
    assert 0 < shift.max() <= 0.5
    assert np.allclose(moved.robot.forward_kinematics(moved.q0), moved.path.position(0.0))
    assert moved.start.equilibrium.residual < 1e-6
    (note,) = moved.notes
    assert "start moved to the rest equilibrium nearest q0" in note
    assert f"{shift.max():.3g} rad" in note and "spectral radius" in note


def test_a_failing_run_names_the_joint_and_what_to_try(tmp_path):
    problem = load_task(_task(tmp_path, UR10_LINE + "start: q0\n"), ["simulation.ts=0.002"])
    undamped = simulate(problem, "mtn")
    assert undamped.status != SimStatus.OK
    assert "try: a controller with null-space damping, --method mbpd" in undamped.message
    assert "(joint" in undamped.message and "rad/s" in undamped.message
    # Beyond the joints' velocity limits at the strongest damping: a smaller step, a
    # slower path, with the values to try.
    tight = load_task(
        _task(tmp_path, UR10_LINE + "start: q0\n", "f.yaml"),
        ["simulation.ts=0.002", "limits.velocity_scale=0.1"],
    )
    result = simulate(tight, "mbpd")
    assert result.status == SimStatus.LIMIT_VIOLATION, result.message
    assert "simulation.ts: 0.001" in result.message
    assert "a path twice as slow, timing: {v_max: 0.1, a_max: 0.125}" in result.message
    names = [tight.robot.model.names[i + 1] for i in range(tight.robot.n)]
    assert any(f"({name}) at t = " in result.message for name in names)
    # A weak damping: D = 1/Ts first.
    weak = load_task(
        _task(tmp_path, UR10_LINE + "start: q0\n", "w.yaml"),
        ["simulation.ts=0.002", "simulation.mbpd.D=5", "simulation.mbpd.D_next=5"],
    )
    result = simulate(weak, "mbpd")
    assert result.status == SimStatus.LIMIT_VIOLATION
    assert "try: simulation.mbpd.D: 500" in result.message
