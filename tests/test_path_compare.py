"""Method auto, compare on a path task, and the gap to the path optimum (issue 25)."""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from redopt.cli import app
from redopt.collocation.path_plan import slow_motion
from redopt.config.source import TaskSource
from redopt.planner import plan
from redopt.tuning.tune import with_path_optimum
from tests.conftest import ROOT, TASK_3R_LINE

runner = CliRunner()
Z1_LINE = ROOT / "tasks" / "examples" / "z1_line.yaml"


def cli(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_auto_is_the_path_optimum_seeded_by_the_fastest_schemes():
    source = TaskSource.from_file(TASK_3R_LINE).with_method("auto")
    result = plan(source.build())
    single = {m: plan(source.with_method(m).build()) for m in ("pgv", "wpv", "acc")}
    fastest = min(single, key=lambda m: single[m].duration_s)
    assert result.status == "ok" and result.method == "collocation"
    assert result.two_step_method == fastest == "acc"
    assert result.two_step_s == pytest.approx(single[fastest].duration_s, rel=1e-12)
    # The optimum is below every two-step plan, and only starts within 25 % are solved.
    assert result.duration_s < 0.9 * result.two_step_s
    assert result.notes[0].startswith("two-step plans: PGV 0.5535 s (ok), WPV 0.4352 s (ok)")
    assert "PGV's plan is over 25% slower, not solved" in result.notes[1]


def test_a_task_without_a_method_runs_auto_and_acc_defaults_match_pgv():
    """z1_line sets no planner: auto; ACC's defaults (gamma 0, D 100) plan as fast as PGV."""
    source = TaskSource.from_file(Z1_LINE)
    problem = source.build()
    assert problem.method == "auto" and [p.method for p in problem.schemes] == [
        "pgv",
        "wpv",
        "acc",
    ]
    pgv = plan(source.with_method("pgv").build()).duration_s
    acc = plan(source.with_method("acc").build()).duration_s
    assert acc <= pgv * 1.005
    # With the defaults before 0.8 (gamma = 1, D = 1), ACC took 1.83 s against PGV's 0.134 s.
    weighted = plan(source.with_overrides({"planner.acc.gamma": 1, "planner.acc.D": 1})
                    .with_method("acc").build())  # fmt: skip
    assert weighted.duration_s > 5 * pgv


def test_compare_on_a_path_task_gives_every_gap_and_the_figures(tmp_path):
    out = tmp_path / "compare"
    result = cli("compare", TASK_3R_LINE, "--out", out, "--plot", "--json")
    assert result.exit_code == 0, result.output
    rows = {row["method"]: row for row in json.loads((out / "compare.json").read_text())}
    assert set(rows) == {"collocation", "pgv", "wpv", "acc"}
    optimum = rows["collocation"]["duration_s"]
    for method in ("pgv", "wpv", "acc"):
        row = rows[method]
        assert row["duration_s"] > optimum
        assert row["above_optimum_percent"] == pytest.approx(
            100 * (row["duration_s"] / optimum - 1)
        )
        summary = json.loads((out / method / "summary.json").read_text())
        assert summary["optimum_s"] == pytest.approx(optimum)
        assert summary["gap_percent"] == pytest.approx(row["above_optimum_percent"])
    assert rows["acc"]["above_optimum_percent"] > 10.0
    for figure in ("phase_compare.png", "speed_compare.png", "joint_paths_compare.png"):
        assert (out / figure).stat().st_size > 10_000
    assert not (out / "task.yaml").exists()  # the task's own path: no derived task
    # The optimum's own folder: its s-dot(s), without MVCs (its joint path is free).
    assert (out / "collocation" / "phase_plane.png").stat().st_size > 10_000

    # The plan table shows the gap to a path optimum given with --optimum.
    shown = cli("plan", TASK_3R_LINE, "-m", "wpv", "--optimum", out / "collocation",
                "--out", tmp_path / "wpv")  # fmt: skip
    assert shown.exit_code == 0, shown.output
    assert "above the path optimum [%]" in shown.output
    summary = json.loads((tmp_path / "wpv" / "summary.json").read_text())
    assert summary["gap_percent"] == pytest.approx(rows["wpv"]["above_optimum_percent"])

    # A folder that is not a path optimum is refused, before anything is planned.
    refused = cli("plan", TASK_3R_LINE, "--optimum", out / "pgv", "--out", tmp_path / "x")
    assert refused.exit_code == 2 and "takes a path optimum" in refused.output
    assert not (tmp_path / "x").exists()


def test_tune_against_the_optimum_sets_it_once():
    source = with_path_optimum(TaskSource.from_file(TASK_3R_LINE))
    optimum = dict(source.overrides)["check.optimum_s"]
    assert 0.32 < optimum < 0.3323
    assert with_path_optimum(source) is source  # known: not planned again


def test_a_joint_path_without_timing_becomes_a_slow_start(optimum_problem_pgv):
    joint_path = plan(optimum_problem_pgv).joint_path
    velocity = np.array([2.0, 2.0, 2.0])
    motion = slow_motion(joint_path, velocity)
    assert np.max(np.abs(motion.qd) / velocity) <= 0.5 + 1e-9
    np.testing.assert_allclose(motion.qd[[0, -1]], 0.0, atol=1e-12)
    np.testing.assert_allclose(motion.q[-1], joint_path.q[-1], atol=1e-9)


@pytest.fixture(scope="module")
def optimum_problem_pgv():
    return TaskSource.from_file(TASK_3R_LINE).with_method("pgv").build()


def test_warm_starts_with_one_motion_are_solved_once(optimum_problem_pgv):
    from dataclasses import replace as copy

    from redopt.collocation.path_plan import WarmStart, distinct

    motion = plan(optimum_problem_pgv).trajectory
    nudged = copy(motion, q=motion.q + 0.001)
    other = copy(motion, q=motion.q + np.linspace(0, 0.5, len(motion.t))[:, None])
    starts = [WarmStart("pgv", 0.55, motion), WarmStart("acc", 0.551, nudged),
              WarmStart("wpv", 0.55, other)]  # fmt: skip
    kept, same = distinct(starts)
    assert [start.scheme for start in kept] == ["pgv", "wpv"]
    assert same == {"acc": "pgv"}


@pytest.mark.slow
def test_the_path_optimum_of_an_orientation_task():
    """m = 5: the Z1's gripper on a line with its tool axis turning (tasks/examples)."""
    source = TaskSource.from_file(ROOT / "tasks" / "examples" / "z1_axis_line.yaml")
    optimum = plan(source.with_method("collocation").build())
    pgv = plan(source.with_method("pgv").build())
    assert optimum.status == "ok", optimum.message
    assert optimum.duration_s < pgv.duration_s
    assert optimum.check.max_orientation_error_rad < 1e-4
    assert optimum.check.max_path_error_m < 1e-4


def test_a_grid_over_one_schemes_section_tunes_that_scheme_under_auto():
    from redopt.tuning.tune import _scheme_of_grid

    source = TaskSource.from_file(Z1_LINE)  # no method: auto
    assert _scheme_of_grid(source, ["planner.acc.gamma", "planner.acc.D"]).build().method == "acc"
    assert _scheme_of_grid(source, ["limits.torque_scale"]).build().method == "auto"
    both = ["planner.acc.gamma", "planner.wpv.gamma"]
    assert _scheme_of_grid(source, both).build().method == "auto"
    explicit = TaskSource.from_file(TASK_3R_LINE)  # method: acc in the file
    assert _scheme_of_grid(explicit, ["planner.wpv.gamma"]) is explicit
