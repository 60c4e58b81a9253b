"""Initial-configuration search, eq. (2.29)."""

import json

import numpy as np
import pytest
import yaml

from redopt.config import load_task
from redopt.planner import plan
from tests.conftest import ROOT, TASK_3R_LINE
from tests.test_cli import expect_error, run


def auto_task(tmp_path, seed, **search):
    data = yaml.safe_load(TASK_3R_LINE.read_text())
    data["robot"] = str(ROOT / "robots" / "planar3r.yaml")
    data["q0"] = {"auto": {"seed": seed, **search}}
    path = tmp_path / "auto.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("seed", [["pi/4", "pi/4", "pi/4"], [0.3, 0.9, 0.6]])
def test_search_comes_to_rest_on_the_path_start_and_lowers_k1(tmp_path, seed):
    _, problem = load_task(auto_task(tmp_path, seed))
    result = plan(problem)
    search = result.initial_search
    assert search.converged, search.message
    assert search.final_velocity_norm < 1e-3
    assert search.error_m < 1e-6
    assert search.k1_after < search.k1_before
    x0 = problem.path.position(0.0)
    assert np.linalg.norm(problem.robot.forward_kinematics(search.q0) - x0) < 1e-6
    np.testing.assert_allclose(result.joint_path.q[0], search.q0)
    assert result.status == "ok"


def test_search_result_is_in_the_summary(tmp_path):
    out = tmp_path / "out"
    assert run("plan", auto_task(tmp_path, ["pi/4", "pi/4", "pi/4"]), "-o", out).exit_code == 0
    summary = json.loads((out / "summary.json").read_text())
    found = summary["initial_configuration"]
    assert found["converged"] and found["iterations"] > 0
    assert summary["q0"] == found["q0"]
    assert found["k1_after"] < found["k1_before"]


def test_seed_that_cannot_reach_the_start_is_an_error(tmp_path):
    """x(0) at 1.6 m is out of the 1.5 m reach: the search must say so."""
    data = yaml.safe_load(auto_task(tmp_path, [0.1, 0.1, 0.1], max_time=5).read_text())
    data["path"] = {"type": "line", "start": [1.6, 0.0], "end": [1.0, 0.5]}
    path = tmp_path / "far.yaml"
    path.write_text(yaml.safe_dump(data))
    result = run("plan", path, "-o", tmp_path / "out")
    expect_error(result, 3, "q0.auto", "failed")
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["status"] == "start_not_found"
    assert not summary["initial_configuration"]["converged"]
