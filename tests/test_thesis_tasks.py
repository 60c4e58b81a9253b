"""The shipped thesis tasks of chapter 2: they load, and their key behaviours hold."""

import numpy as np
import pytest

from redopt.config import load_simulation, load_task, task_kind
from redopt.planner import plan
from tests.conftest import ROOT

TASKS = sorted((ROOT / "tasks").rglob("*.yaml"))


@pytest.mark.parametrize("path", TASKS, ids=[str(p.relative_to(ROOT / "tasks")) for p in TASKS])
def test_shipped_task_loads(path):
    if task_kind(path) == "simulate":
        task, simulation = load_simulation(path)
        assert simulation.robot.n > simulation.robot.m
        assert simulation.law.duration > 0 and simulation.settings.ts < simulation.law.duration
        return
    task, problem = load_task(path)
    assert problem.robot.n > problem.robot.m
    if problem.method == "collocation":
        assert problem.goal is not None and problem.path is None
    elif problem.initial_search is None:
        gap = np.linalg.norm(
            problem.robot.forward_kinematics(problem.q0) - problem.path.position(0.0)
        )
        assert gap <= task.start_tolerance_m


def test_table_2_8_sweep_durations_fall_as_the_torque_share_grows():
    durations = []
    for share in (35, 45, 55, 65, 75, 85, 95):
        path = ROOT / "tasks" / "thesis" / "ch2_lwr_torque_sweep" / f"tau{share}.yaml"
        _, problem = load_task(path)
        assert problem.topp.torque_scale == pytest.approx(share / 100)
        assert problem.topp.velocity_scale == pytest.approx(0.95)
        result = plan(problem)
        assert result.status == "ok", result.message
        assert result.check.max_torque_ratio <= 1.01
        assert result.check.max_velocity_ratio <= 1.01
        durations.append(result.duration_s)
    assert np.all(np.diff(durations) < 0), durations


def test_lwr_line_variants_share_the_path_and_differ_in_q0():
    base = load_task(ROOT / "tasks" / "thesis" / "ch2_lwr_line.yaml")[1]
    for variant in ("q0b", "q0c"):
        other = load_task(ROOT / "tasks" / "thesis" / f"ch2_lwr_line_{variant}.yaml")[1]
        np.testing.assert_allclose(other.path.position(0.5), base.path.position(0.5))
        assert not np.allclose(other.q0, base.q0)


def test_panda_example_plans_with_every_method():
    for method in ("pgv", "wpv", "acc"):
        _, problem = load_task(ROOT / "tasks" / "examples" / "panda_circle.yaml", [], method)
        result = plan(problem)
        assert result.status == "ok", result.message
        assert result.check.max_velocity_ratio <= 1.01
        assert result.check.max_path_error_m < 1e-6
