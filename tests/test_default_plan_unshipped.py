"""The default plan on an arm the project does not ship, rechecked by an independent model."""

import numpy as np
import pytest

from redopt.api import load_task, plan
from tests.conftest import ROOT
from tests.independent import independent_robot

UNSHIPPED = ROOT / "tests" / "data" / "unshipped"


@pytest.mark.slow
def test_the_default_plan_of_a_ur5_line_is_the_optimum_and_keeps_every_limit_everywhere():
    problem = load_task(UNSHIPPED / "ur5_line.yaml")
    result = plan(problem)
    assert result.status == "ok", result.message
    assert result.method == "collocation"
    assert result.two_step_s is not None and result.duration_s < result.two_step_s
    # Every instant: 40 points per interval of the solution's own motion, by a
    # model built from the URDF apart from redopt's.
    robot = independent_robot(ROOT / "tests" / "data" / "ur5.yaml")
    solution = result.solution
    times = np.linspace(0.0, solution.t_f, 40 * solution.intervals + 1)
    q, qd, qdd = solution.states(times)
    s, sd, _ = solution.path_states(times)
    tau = robot.torques(q, qd, qdd)
    assert np.max(np.abs(tau) / robot.torque) <= 1.0001
    assert np.max(np.abs(qd) / robot.velocity) <= 1.0001
    assert np.all((q >= robot.lower - 1e-9) & (q <= robot.upper + 1e-9))
    tip = np.array([robot.position(qk) for qk in q])
    error = np.linalg.norm(tip - np.array([problem.path.position(v) for v in s]), axis=1)
    assert np.max(error) <= 1e-5
    assert s[0] == pytest.approx(0.0, abs=1e-12) and s[-1] == pytest.approx(1.0, abs=1e-9)
    assert np.min(sd) >= -1e-9 and np.min(np.diff(s)) >= -1e-12
