"""The preview window of MBP and MBPD chosen online (redopt.control.window)."""

import dataclasses

import numpy as np
import pytest

import redopt.control.window as window
from redopt.config import load_simulation
from redopt.errors import InputError
from redopt.simulation import run_simulation
from redopt.timing.law import ArcLengthPath, DesiredTrajectory
from tests.conftest import ROOT

ADAPTIVE = ROOT / "tasks" / "beyond" / "ch3_3r_long_adaptive.yaml"


@pytest.fixture(scope="module")
def problem():
    return load_simulation(ADAPTIVE)[1]


def controller(problem, method):
    from redopt.control import CONTROLLERS

    return CONTROLLERS[method](problem.model, problem.params[method])


def desired_of(problem):
    return DesiredTrajectory(ArcLengthPath(problem.path), problem.law)


def reference_row(problem, t):
    r = desired_of(problem).sample(np.array([t]))
    return np.hstack([r.position[0], r.velocity[0], r.acceleration[0], r.acceleration[0]])


def test_the_window_is_one_over_the_null_space_rate_within_its_bounds(problem, rng):
    mbp = controller(problem, "mbp")
    rule = mbp.window_rule(desired_of(problem), problem.settings)
    row = reference_row(problem, 0.3)
    for _ in range(5):
        q = problem.q0 + rng.normal(scale=0.05, size=problem.robot.n)
        qd = rng.normal(scale=0.3, size=problem.robot.n)
        rate = rule.null_space_rate(q, qd, row)
        T = rule(0.3, q, qd, row)
        assert problem.settings.ts <= T <= problem.law.duration
        if problem.settings.ts < 1.0 / rate < problem.law.duration:
            assert T == pytest.approx(1.0 / rate, rel=1e-12)
        # The finite differences have converged: a 10x larger step, the same rate.
        step, window.STEP = window.STEP, 1e-5
        try:
            assert rule.null_space_rate(q, qd, row) == pytest.approx(rate, rel=1e-3)
        finally:
            window.STEP = step


def test_mbpd_linearizes_the_damped_scheme(problem):
    """MBPD's rule looks at MTND (D = 10 1/s): its null-space rate is faster than MTN's."""
    row = reference_row(problem, 0.3)
    qd = np.zeros(problem.robot.n)
    desired, settings = desired_of(problem), problem.settings
    mbp_rule = controller(problem, "mbp").window_rule(desired, settings)
    mbp_rate = mbp_rule.null_space_rate(problem.q0, qd, row)
    mbpd_rule = controller(problem, "mbpd").window_rule(desired, settings)
    assert type(mbpd_rule.scheme).__name__ == "MTND"
    assert mbpd_rule.null_space_rate(problem.q0, qd, row) > 5.0 * mbp_rate


def test_adaptive_mbp_runs_and_records_its_window(problem):
    adaptive = run_simulation(problem, "mbp")
    assert adaptive.status == "ok"
    T = adaptive.preview_s
    assert T is not None and len(T) == len(adaptive.t)
    assert T.min() >= problem.settings.ts and T.max() <= problem.law.duration
    # It lands in the long-window regime of this path (the sweep's best fixed
    # windows are 100-1000 Ts) without being told, and its torque peak is lower
    # than that of the 500 Ts window, the sweep's lowest.
    assert 100 * problem.settings.ts < np.median(T) < 1000 * problem.settings.ts
    fixed_params = dataclasses.replace(problem.params["mbp"], window="fixed", preview=0.5)
    fixed = run_simulation(
        dataclasses.replace(problem, params={**problem.params, "mbp": fixed_params}), "mbp"
    )
    assert fixed.preview_s is None
    peak = adaptive.indices()["peak_torque_norm"]
    assert peak < fixed.indices()["peak_torque_norm"]


def test_a_fixed_window_and_the_rule_are_exclusive(tmp_path):
    task = tmp_path / "task.yaml"
    base = (ROOT / "tasks" / "thesis" / "ch3_3r_long.yaml").as_posix()
    task.write_text(f"extends: {base}\nsimulation: {{mbp: {{window: null_space}}}}\n")
    with pytest.raises(InputError, match="window: null_space chooses T at each step"):
        load_simulation(task)


@pytest.mark.slow
def test_on_the_ur10_half_circle_the_rule_picks_short_windows_and_completes():
    """Where long fixed windows diverge (500 Ts), the rule stays in the short regime."""
    _, problem = load_simulation(ROOT / "tasks" / "beyond" / "ch3_ur10_halfcircle_adaptive.yaml")
    thesis = ROOT / "tasks" / "thesis" / "ch3_ur10_halfcircle.yaml"
    mtn = run_simulation(problem, "mtn").indices()["max_velocity_norm"]
    for method in ("mbp", "mbpd"):
        run = run_simulation(problem, method)
        assert run.status == "ok", run.message
        assert np.max(run.preview_s) < 10 * problem.settings.ts
        _, shortest = load_simulation(thesis, [f"simulation.{method}.preview_steps=1"])
        one_step = run_simulation(shortest, method).indices()["max_velocity_norm"]
        # Below MTN's and the sweep's shortest window's (1 Ts).
        assert run.indices()["max_velocity_norm"] < min(mtn, one_step)


@pytest.mark.parametrize(
    "task",
    ["ch3_3r_long_adaptive", pytest.param("ch3_ur10_halfcircle_adaptive", marks=pytest.mark.slow)],
)
def test_the_predictive_window_is_no_worse_than_its_best_fixed_candidate(task):
    """With the exact model its predictions hold: peak and max ||qd|| at most the best fixed's."""
    _, base = load_simulation(ROOT / "tasks" / "beyond" / f"{task}.yaml")
    params = dataclasses.replace(base.params["mbp"], window="predictive")
    problem = dataclasses.replace(base, params={**base.params, "mbp": params})
    chosen = run_simulation(problem, "mbp")
    assert chosen.status == "ok", chosen.message
    windows = set(np.round(chosen.preview_s / problem.settings.ts).astype(int).tolist())
    assert windows <= set(params.window_steps)
    fixed = {}
    for steps in params.window_steps:
        T = steps * problem.settings.ts
        if T > problem.law.duration:
            continue
        one = dataclasses.replace(params, window="fixed", preview=T)
        run = run_simulation(
            dataclasses.replace(problem, params={**base.params, "mbp": one}), "mbp"
        )
        if run.status == "ok":
            fixed[steps] = run.indices()
    best = min(fixed.values(), key=lambda f: (f["peak_torque_norm"], f["max_velocity_norm"]))
    figures = chosen.indices()
    assert figures["peak_torque_norm"] <= best["peak_torque_norm"] * (1 + 1e-9)
    assert figures["max_velocity_norm"] <= best["max_velocity_norm"] * (1 + 1e-9)
