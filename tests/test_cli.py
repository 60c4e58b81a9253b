"""The command line on the shipped task, and bad input: messages and exit codes."""

import csv
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from redopt import __version__
from redopt.cli import app
from tests.conftest import ROOT, TASK_3R_LINE, fast_few

runner = CliRunner()
SIM_LONG = ROOT / "tasks" / "thesis" / "ch3_3r_long.yaml"


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_version():
    result = run("--version")
    assert result.exit_code == 0
    assert __version__ in result.output


def test_plan_shipped_task_writes_every_output(tmp_path):
    out = tmp_path / "pgv"
    result = run(
        "plan", TASK_3R_LINE, "--method", "pgv", "--set", "planner.pgv.delta=0", "--out", out
    )
    assert result.exit_code == 0, result.output
    assert "0.608" in result.output
    summary = json.loads((out / "summary.json").read_text())
    for key in (
        "method",
        "params",
        "duration_s",
        "q_final",
        "step1_wall_s",
        "step2_wall_s",
        "max_torque_ratio",
        "max_velocity_ratio",
        "max_path_error_m",
        "status",
        "redopt_version",
    ):
        assert key in summary
    assert summary["status"] == "ok" and summary["method"] == "pgv"
    assert summary["params"] == {"delta": 0.0}
    assert summary["duration_s"] == pytest.approx(0.6082, rel=0.005)
    with (out / "trajectory.csv").open() as handle:
        header = next(csv.reader(handle))
    expected = ["t", "s", "sd", "sdd"] + [
        f"{p}{i}" for p in ("q", "dq", "ddq", "tau") for i in (1, 2, 3)
    ]
    assert header == expected
    table = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    assert len(table) >= 1000
    np.testing.assert_allclose(np.diff(table[:, 0]), np.diff(table[:, 0])[0], rtol=1e-6)
    assert table[-1, 0] == pytest.approx(summary["duration_s"])
    # Torques in the file respect the limits (torque-only task) and velocities start at rest.
    assert np.max(np.abs(table[:, 13:16])) <= 20.0 * 1.01
    np.testing.assert_allclose(table[0, 7:10], 0.0, atol=1e-12)
    joint_path = np.loadtxt(out / "joint_path.csv", delimiter=",", skiprows=1)
    assert joint_path.shape == (1001, 4)
    phase = np.loadtxt(out / "phase.csv", delimiter=",", skiprows=1)
    assert phase.shape[1] == 4 and np.all(phase[:, 1] <= phase[:, 2] * 1.001 + 1e-9)


def test_default_output_folder_is_under_the_task_output(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("plan", TASK_3R_LINE, "-m", "pgv", "-s", "planner.pgv.delta=0")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "results" / "ch2_3r_line" / "pgv" / "summary.json").is_file()


def test_validate_accepts_shipped_files():
    for path in [TASK_3R_LINE, SIM_LONG, *sorted((ROOT / "robots").glob("*.yaml"))]:
        result = run("validate", path)
        assert result.exit_code == 0, result.output
        assert "valid" in result.output


def write_task(tmp_path, change=None, text=None):
    data = yaml.safe_load(TASK_3R_LINE.read_text())
    data["robot"] = str(ROOT / "robots" / "planar3r.yaml")
    if change:
        change(data)
    path = tmp_path / "task.yaml"
    path.write_text(text if text is not None else yaml.safe_dump(data))
    return path


def write_robot(tmp_path, change):
    data = yaml.safe_load((ROOT / "robots" / "planar3r.yaml").read_text())
    change(data)
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def expect_error(result, code, *fragments):
    assert result.exit_code == code, result.output
    assert "Traceback" not in result.output
    text = " ".join(result.output.split())
    for fragment in fragments:
        assert fragment in text, text


def test_malformed_yaml(tmp_path):
    path = write_task(tmp_path, text="name: x\npath: [1, 2\n")
    expect_error(run("plan", path), 2, "task.yaml", "malformed YAML", "line")


def test_unknown_field(tmp_path):
    path = write_task(tmp_path, lambda d: d["planner"].update(delat=0.1))
    expect_error(run("plan", path), 2, "task.yaml", "'planner.delat'", "unknown field")


def test_wrong_type(tmp_path):
    path = write_task(tmp_path, lambda d: d["planner"].update(ds="fast"))
    expect_error(run("plan", path), 2, "'planner.ds'", "'fast'")


def test_bad_override_names_the_command_line(tmp_path):
    expect_error(
        run("plan", TASK_3R_LINE, "--set", "planner.acc.gamma=-1"),
        2,
        "'planner.acc.gamma' = -1 (set on the command line)",
        "expected at least 0",
    )
    expect_error(run("plan", TASK_3R_LINE, "--set", "planner.gamma"), 2, "expected KEY=VALUE")
    expect_error(run("plan", TASK_3R_LINE, "--method", "fast"), 2, "'planner.method' = 'fast'")


def test_negative_mass(tmp_path):
    robot = write_robot(tmp_path, lambda d: d["links"][1]["rod"].update(mass=-1.0))
    path = write_task(tmp_path, lambda d: d.update(robot=str(robot)))
    expect_error(
        run("plan", path),
        2,
        "robot.yaml",
        "'links.1.rod.mass' = -1.0",
        "expected at least 1e-06",
    )


def test_inverted_limits(tmp_path):
    robot = write_robot(tmp_path, lambda d: d["joints"][0].update(position=[1.0, -1.0]))
    expect_error(run("validate", robot), 2, "robot.yaml", "'joints.0'", "inverted")


def test_missing_robot_file(tmp_path):
    path = write_task(tmp_path, lambda d: d.update(robot="nowhere.yaml"))
    expect_error(run("plan", path), 2, "'robot' = 'nowhere.yaml'", "no such robot file", "planar3r")


def test_shipped_robot_by_name(tmp_path):
    path = write_task(tmp_path, lambda d: d.update(robot="planar3r"))
    assert run("validate", path).exit_code == 0


def test_wrong_q0_length(tmp_path):
    path = write_task(tmp_path, lambda d: d.update(q0=[0.1, 0.2]))
    expect_error(run("plan", path), 2, "'q0' has 2 values", "3 active joints")


def test_path_start_away_from_q0(tmp_path):
    path = write_task(tmp_path, lambda d: d["path"].update(start=[0.0, 1.2]))
    expect_error(run("plan", path), 2, "x(0)", "7.107 mm away", "at most 1 mm")


def test_singular_path_exits_3_and_writes_a_complete_folder(tmp_path):
    out = tmp_path / "out"
    result = run("plan", TASK_3R_LINE, "-m", "pgv", "-s", "path.end=[1.5, 1.5]", "-o", out)
    expect_error(result, 3, "s = 0.")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] in ("singular", "path_lost")
    assert summary["duration_s"] is None
    assert not (out / "trajectory.csv").exists()
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no staging folder left behind


def test_topp_failure_exits_3(tmp_path):
    robot = write_robot(tmp_path, lambda d: d.update(gravity=[0, -9.81, 0]))
    path = write_task(
        tmp_path, lambda d: (d.update(robot=str(robot)), d["limits"].update(torque_scale=0.1))
    )
    result = run("plan", path, "-o", tmp_path / "out")
    expect_error(result, 3, "Step 2 failed", "TOPP-RA found no parameterization: at s = ")
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["status"] == "infeasible"


def test_debug_shows_the_traceback(tmp_path):
    path = write_task(tmp_path, lambda d: d.update(q0=[0.1, 0.2]))
    result = runner.invoke(app, ["--debug", "plan", str(path)])
    assert result.exit_code != 0
    assert result.exception is not None


def test_input_error_leaves_no_result_folder(tmp_path):
    out = tmp_path / "never"
    path = write_task(tmp_path, lambda d: d.update(q0=[0.1, 0.2]))
    assert run("plan", path, "-o", out).exit_code == 2
    assert not out.exists()


def test_expressions_in_numbers(tmp_path):
    path = write_task(tmp_path, lambda d: d.update(q0=["pi/4", "2*pi/8", "sqrt(2)*pi/sqrt(32)"]))
    assert run("validate", path).exit_code == 0
    bad = write_task(tmp_path, lambda d: d.update(q0=["pi/4", "import os", 0]))
    expect_error(run("validate", bad), 2, "'q0.1' = 'import os'", "not a number")


def test_module_entry_point():
    import subprocess
    import sys

    completed = subprocess.run(
        [sys.executable, "-m", "redopt", "--version"],
        capture_output=True,
        text=True,
        cwd=Path(ROOT),
        check=False,
    )
    assert completed.returncode == 0 and __version__ in completed.stdout


def test_joint_leaving_its_range_exits_3(tmp_path):
    robot = write_robot(tmp_path, lambda d: d["joints"][2].update(position=[-0.5, 1.0]))
    path = write_task(
        tmp_path, lambda d: (d.update(robot=str(robot)), d["limits"].update(position=True))
    )
    result = run("plan", path, "-m", "pgv", "-s", "planner.pgv.delta=0", "-o", tmp_path / "out")
    expect_error(result, 3, "joint 3", "leaves its position range")
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["status"] == "limit_violation"
    assert summary["max_position_excess_rad"] > 0.1


URDF_3R = """<?xml version="1.0"?>
<robot name="planar3r_urdf">
  <link name="base"/>
{links}
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/><child link="tool"/><origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
</robot>
"""
LINK = """  <link name="link{i}">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="{moment}" iyz="0" izz="{moment}"/>
    </inertial>
  </link>
  <joint name="joint{i}" type="revolute">
    <parent link="{parent}"/><child link="link{i}"/>
    <origin xyz="{offset} 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="20" velocity="10"/>
  </joint>"""


def test_urdf_robot_plans_like_the_dh_robot(tmp_path):
    links = "\n".join(
        LINK.format(
            i=i,
            moment=0.25 / 12,
            parent="base" if i == 1 else f"link{i - 1}",
            offset=0.0 if i == 1 else 0.5,
        )
        for i in (1, 2, 3)
    )
    (tmp_path / "planar3r.urdf").write_text(URDF_3R.format(links=links))
    robot = yaml.safe_load((ROOT / "robots" / "planar3r.yaml").read_text())
    robot.pop("links")
    robot["kinematics"] = {"urdf": {"file": "planar3r.urdf", "end_effector": "tool"}}
    (tmp_path / "robot.yaml").write_text(yaml.safe_dump(robot))
    path = write_task(tmp_path, lambda d: d.update(robot="robot.yaml"))
    for method, expected in (("pgv", 0.5535), ("acc", None)):
        out = tmp_path / method
        assert run("plan", path, "-m", method, "-o", out).exit_code == 0
        duration = json.loads((out / "summary.json").read_text())["duration_s"]
        reference = json.loads(
            (
                run("plan", TASK_3R_LINE, "-m", method, "-o", tmp_path / f"dh_{method}"),
                (tmp_path / f"dh_{method}" / "summary.json").read_text(),
            )[1]
        )["duration_s"]
        assert duration == pytest.approx(reference, rel=1e-6)
        if expected:
            assert duration == pytest.approx(expected, rel=1e-3)
    missing = write_robot(
        tmp_path,
        lambda d: (
            d.pop("links"),
            d.update(kinematics={"urdf": {"file": "nowhere.urdf", "end_effector": "tool"}}),
        ),
    )
    expect_error(
        run("validate", missing), 2, "'kinematics.urdf.file' = 'nowhere.urdf'", "no such file"
    )


def test_task_extends_a_base_task(tmp_path):
    variants = tmp_path / "variants"
    variants.mkdir()
    base = write_task(tmp_path, lambda d: d.update(robot="../../robots/planar3r.yaml"))
    (tmp_path / "robots").mkdir(exist_ok=True)
    data = yaml.safe_load(base.read_text())
    data["robot"] = "robots/planar3r.yaml"
    (tmp_path / "robots" / "planar3r.yaml").write_text(
        (ROOT / "robots" / "planar3r.yaml").read_text()
    )
    base.write_text(yaml.safe_dump(data))
    child = variants / "child.yaml"
    child.write_text(
        "extends: ../task.yaml\nname: child\nplanner: {method: pgv, pgv: {delta: 0}}\n"
    )
    from redopt.config import load_task

    task, problem = load_task(child)
    assert task.name == "child" and problem.method == "pgv"
    assert problem.params.delta == 0.0
    assert task.planner.acc.gamma == 0.8  # kept from the base's planner section
    cycle = tmp_path / "cycle.yaml"
    cycle.write_text("extends: cycle.yaml\n")
    expect_error(run("validate", cycle), 2, "'extends'", "cycle")


def test_each_scheme_parameter_has_one_home():
    from redopt.config import load_task

    assert load_task(TASK_3R_LINE, [], "wpv")[1].params.gamma == 1.3  # planner.wpv.gamma
    assert load_task(TASK_3R_LINE, [], "acc")[1].params.gamma == 0.8  # planner.acc.gamma
    assert load_task(TASK_3R_LINE, ["planner.wpv.gamma=0.7"], "wpv")[1].params.gamma == 0.7
    assert load_task(TASK_3R_LINE, ["planner.wpv.gamma=0.7"], "acc")[1].params.gamma == 0.8
    # The old shared key is an input error that names the new ones.
    expect_error(
        run("plan", TASK_3R_LINE, "-m", "wpv", "-s", "planner.gamma=0.5"),
        2,
        "'planner.gamma' = 0.5 (set on the command line)",
        "'planner.wpv.gamma' or 'planner.acc.gamma'",
    )
    expect_error(run("validate", TASK_3R_LINE), 0)
    result = run("plan", TASK_3R_LINE, "-m", "pgv", "-s", "planner.wpv.delta=1")
    expect_error(result, 2, "'planner.wpv.delta'", "unknown field")


def test_simulate_writes_timeseries_and_summary(tmp_path):
    out = tmp_path / "mtnd"
    result = run("simulate", SIM_LONG, "--method", "mtnd", "--out", out)
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    for key in (
        "method",
        "params",
        "status",
        "mean_torque_norm",
        "peak_torque_norm",
        "final_velocity_norm",
        "max_velocity_norm",
        "max_cartesian_error_m",
        "final_cartesian_error_m",
        "wall_s",
        "real_time_factor",
    ):
        assert key in summary, key
    assert summary["method"] == "mtnd" and summary["status"] == "ok"
    assert summary["params"]["damping"] == [10.0, 10.0, 10.0]
    with (out / "timeseries.csv").open() as handle:
        rows = list(csv.reader(handle))
    header = rows[0]
    assert header[:4] == ["t", "q1", "q2", "q3"]
    assert header[-3:] == ["error", "dq_norm", "tau_norm"]
    assert {"tau3", "x2", "x_d2", "ddq1"} <= set(header)
    assert len(rows) - 1 == 1824  # t = 0, 1 ms, ..., 1.822 s, and t_f = 1.82209 s
    last = dict(zip(header, map(float, rows[-1]), strict=True))
    assert last["t"] == pytest.approx(summary["duration_s"])
    assert last["dq_norm"] == pytest.approx(summary["final_velocity_norm"])


def test_simulate_compare_prints_and_writes_the_four_methods(tmp_path):
    result = run("simulate", SIM_LONG, "--compare", "--out", tmp_path / "all")
    assert result.exit_code == 0, result.output
    rows = json.loads((tmp_path / "all" / "compare.json").read_text())
    assert [row["method"] for row in rows] == ["mtn", "mtnd", "mbp", "mbpd"]
    for method in ("mtn", "mtnd", "mbp", "mbpd"):
        assert method in result.output
        assert (tmp_path / "all" / method / "timeseries.csv").is_file()


def test_simulate_divergence_exits_3_and_keeps_the_data(tmp_path):
    out = tmp_path / "mtn"
    result = run(
        "simulate", SIM_LONG, "-m", "mtn", "--set", "simulation.max_velocity_norm=3", "-o", out
    )
    assert result.exit_code == 3
    assert "diverged" in result.output and "max_velocity_norm" in result.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "diverged" and 0 < summary["stopped_at_s"] < 1.83
    assert (out / "timeseries.csv").is_file()


@pytest.mark.parametrize(
    "args,text",
    [
        (["--compare", "--method", "mtn"], "--compare runs every method"),
        (["--set", "timing.t_f=0.5"], "too short"),
        (["--set", "simulation.mbp.T=0.1", "--set", "simulation.mbp.preview_steps=3"], "not both"),
        (["--set", "simulation.mtnd.D=[1, 2]"], "expected a number or 3 numbers"),
        (["--method", "mpc"], "simulation.method"),
    ],
)
def test_simulate_bad_input_exits_2(tmp_path, args, text):
    result = run("simulate", SIM_LONG, *args, "--out", tmp_path / "x")
    assert result.exit_code == 2, result.output
    assert text in " ".join(result.output.split())
    assert "Traceback" not in result.output
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("sig,code,word", [(signal.SIGINT, 130, "interrupted"),
                                           pytest.param(signal.SIGTERM, 143, "terminated",
                                                        marks=pytest.mark.slow)])  # fmt: skip
def test_an_interrupt_during_a_collocation_solve_stops_the_plan(tmp_path, sig, code, word):
    # CasADi turns an interrupt during IPOPT into a status; redopt raises it again.
    task = ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml"
    # 60 starts of about 0.3 s each: the signal lands inside one of the solves.
    many = ["--set", "collocation.starts=60"]
    process = subprocess.Popen(
        [sys.executable, "-m", "redopt", "plan", str(task), *many, "--out", str(tmp_path / "r")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(3.0)
    process.send_signal(sig)
    _, err = process.communicate(timeout=60)
    assert process.returncode == code, err
    assert f"{word}: no new result was written" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


def test_commands_that_do_not_plan_import_no_solver_or_plotting():
    """--help loads neither CasADi, Pinocchio nor matplotlib; validating a task adds
    Pinocchio (the robot) but neither CasADi, toppra nor matplotlib."""
    code = (
        "import sys, redopt.cli, redopt.entry\n"
        "heavy = ('casadi', 'pinocchio', 'matplotlib', 'toppra', 'scipy.interpolate')\n"
        "print(sorted(m for m in heavy if m in sys.modules))\n"
        "from redopt.api import load_task\n"
        f"load_task({str(TASK_3R_LINE)!r})\n"
        "print(sorted(m for m in heavy if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    parsing, validating = out.stdout.splitlines()
    assert parsing == "[]"
    assert validating == "['pinocchio']"


@pytest.mark.parametrize(
    ("args", "line"),
    [
        (["validate", str(TASK_3R_LINE)], f"{TASK_3R_LINE}: valid task file: ch2_3r_line on"),
        (["--version"], f"redopt {__version__}"),
    ],
)
def test_validate_and_version_print_without_rich_and_without_pinocchio(args, line):
    """The two quickest commands load neither Rich (a tenth of validate's start-up)
    nor, for a DH robot's task, Pinocchio; they exit 0 and print their one line."""
    process = subprocess.run(
        [sys.executable, "-X", "importtime", "-m", "redopt", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert process.returncode == 0, process.stderr[-2000:]
    assert process.stdout.startswith(line) and process.stdout.count("\n") == 1
    imported = {row.rsplit("|", 1)[-1].strip() for row in process.stderr.splitlines()}
    assert "redopt.cli" in imported
    assert not {name for name in imported if name.split(".")[0] in ("rich", "pinocchio")}


@pytest.mark.parametrize(
    ("task", "code"), [(TASK_3R_LINE, 0), (ROOT / "tests" / "data" / "missing.yaml", 2)]
)
@pytest.mark.parametrize("thread", [False, True])
def test_a_finished_run_keeps_its_exit_code_its_exit_handlers_and_its_threads(task, code, thread):
    """The console script skips the interpreter's teardown, not what a normal exit does:
    atexit handlers run, the exit code is the command's, C's buffered output is written,
    a live thread is waited for."""
    script = (
        "import atexit, ctypes, sys, threading, time\n"
        # C's stdout, fully buffered in a pipe (as IPOPT's log would be): flushed too.
        "ctypes.CDLL(None).printf(b'a line from C\\n')\n"
        "atexit.register(lambda: print('exit handler ran', flush=True))\n"
        f"if {thread}:\n"
        "    threading.Thread(target=lambda: (time.sleep(0.3), print('thread done'))).start()\n"
        f"sys.argv = ['redopt', 'validate', {str(task)!r}]\n"
        "from redopt.entry import main\n"
        "main()\n"
    )
    # Python unbuffered (PYTHONUNBUFFERED, -u) would leave C's stdout unbuffered too.
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    process = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, env=environment
    )
    assert process.returncode == code, process.stderr[-2000:]
    lines = process.stdout.splitlines()
    assert "exit handler ran" in lines and "a line from C" in lines  # (C's comes when flushed)
    assert ("thread done" in lines) == thread
    assert (f"{task}: valid task file" in process.stdout) == (code == 0)
    assert ("error:" in process.stderr) == (code != 0) and "Traceback" not in process.stderr


@pytest.mark.parametrize("args", [["-h"], ["plan", "-h"], ["tune", "-h"]])
def test_dash_h_is_help_on_every_command(args):
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    assert "Usage:" in result.output and "--help" in result.output


def test_an_internal_error_exits_70_apart_from_a_regression(monkeypatch):
    import redopt.api

    def broken(path):
        raise ValueError("boom")

    monkeypatch.setattr(redopt.api, "describe_file", broken)
    result = runner.invoke(app, ["validate", str(TASK_3R_LINE)])
    assert result.exit_code == 70, result.output
    text = " ".join(result.output.split())
    assert "internal error: ValueError: boom" in text and "--debug" in text
    assert "Traceback" not in result.output


def test_no_progress_bar_is_drawn_when_stderr_is_not_a_terminal(tmp_path):
    task = tmp_path / "t.yaml"
    task.write_text(f"extends: {TASK_3R_LINE}\nname: t\nplanner: {{method: pgv}}\n")
    result = runner.invoke(app, ["batch", str(task), "--out", str(tmp_path / "out")])
    assert result.exit_code == 0, result.output
    # The bar's count and clock ("batch ━━━ 1/1 0:00:01"); the table is still printed.
    assert "1/1" not in result.output and "0:00:0" not in result.output
    assert "as expected" not in result.output and " ok " in result.output


@pytest.mark.parametrize("shell", ["bash", "zsh", "fish"])
def test_a_completion_script_is_written_for_each_shell(shell):
    result = runner.invoke(app, ["completion", shell])
    assert result.exit_code == 0, result.output
    assert "_REDOPT_COMPLETE" in result.output and "redopt" in result.output
    assert runner.invoke(app, ["completion", "tcsh"]).exit_code == 2


def test_the_shell_gets_the_commands_that_complete_a_word():
    assert _complete("redopt pl", 1) == ["plan", "plot"]


def _complete(words, index):
    env = {**os.environ, "_REDOPT_COMPLETE": "complete_bash", "COMP_WORDS": words,
           "COMP_CWORD": str(index)}  # fmt: skip
    done = subprocess.run(
        [sys.executable, "-m", "redopt"], env=env, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stderr
    return done.stdout.split()


def test_method_names_complete_and_show_in_help():
    assert _complete("redopt plan t.yaml --method ", 4) == [
        "pgv",
        "wpv",
        "acc",
        "auto",
        "collocation",
    ]
    assert _complete("redopt simulate t.yaml -m mb", 4) == ["mbp", "mbpd"]
    result = runner.invoke(app, ["plan", "-h"], env={"COLUMNS": "120"})
    text = " ".join(result.output.split())
    assert "pgv|wpv|acc|auto|collocation" in text and "KEY=VALUE" in text and "DIR" in text
    assert "<str>" not in text and "<list[str]>" not in text
    # Rich would read "[default: ...]" as markup and drop it.
    assert "Result folder [default: <task output>/<method>]" in text


COMMANDS = ["plan", "compare", "simulate", "tune", "batch", "export", "track", "plot", "validate",
            "inspect", "schema", "completion"]  # fmt: skip


@pytest.mark.parametrize("command", COMMANDS)
def test_every_option_has_a_clean_metavar(command):
    result = runner.invoke(app, [command, "-h"], env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.output
    usage = result.output.split("Usage:")[1].splitlines()[0]
    assert "{" not in usage and "}" not in usage, usage
    options = result.output.split("Options")[1]
    # typer's own value types ("<str>", "<int range>", "<bool>") are not shown for options.
    assert not re.search(r"--\S+\s+(-\w\s+)?<", options), options
    assert options.count("[default: csv]") <= 1 and options.count("[default: grid]") <= 1
    if command == "tune":
        assert "'redopt[tune]'" in options  # not eaten as Rich markup


def _redopt(*args, env=None):
    """redopt in its own process: stdout and stderr apart, as a shell sees them."""
    return subprocess.run(
        [sys.executable, "-m", "redopt", *map(str, args)],
        capture_output=True,
        text=True,
        env={**os.environ, **(env or {})},
        timeout=300,
    )


def test_json_prints_the_summary_alone_on_stdout(tmp_path):
    run_ = _redopt("plan", TASK_3R_LINE, "--json", "--out", tmp_path / "acc", "--rate", 500)
    assert run_.returncode == 0, run_.stderr
    summary = json.loads(run_.stdout)  # nothing but the document
    assert summary["status"] == "ok" and summary["duration_s"] == pytest.approx(0.3846, abs=1e-4)
    assert summary["folder"] == str(tmp_path / "acc")
    assert summary["export"]["rate_hz"] == 500 and summary["export"]["samples"] == 194
    on_disk = json.loads((tmp_path / "acc" / "summary.json").read_text())
    assert {k: v for k, v in summary.items() if k in on_disk} == on_disk


def test_json_reports_an_error_as_a_document_too(tmp_path):
    run_ = _redopt("plan", tmp_path / "missing.yaml", "--json")
    assert run_.returncode == 2
    assert json.loads(run_.stdout) == {
        "error": f"{tmp_path / 'missing.yaml'}: no such file.",
        "exit_code": 2,
    }
    assert "error:" in run_.stderr


@pytest.mark.parametrize(
    "args",
    fast_few(
        [
            ["validate", TASK_3R_LINE],
            ["inspect", ROOT / "robots" / "ur10.yaml"],
            ["tune", TASK_3R_LINE, "-m", "pgv", "--grid", "planner.pgv.delta=0,0.005"],
        ],
        ["validate", "inspect"],
        ids=["validate", "inspect", "tune"],
    ),
)
def test_every_command_has_json(args, tmp_path):
    extra = ["--out", tmp_path / "o"] if args[0] == "tune" else []
    result = runner.invoke(app, [str(a) for a in [*args, *extra, "--json"]])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    if args[0] == "validate":
        assert data["valid"] is True and "ch2_3r_line" in data["description"]
    elif args[0] == "inspect":
        assert data["name"] == "ur10" and len(data["joints"]) == 5
        assert data["joints"][0]["name"] == "shoulder_pan_joint"
    else:
        assert data["best"]["values"] == {"planner.pgv.delta": 0.005} and data["evaluated"] == 2


def test_quiet_prints_nothing_but_errors(tmp_path):
    result = run("plan", TASK_3R_LINE, "-q", "--out", tmp_path / "acc")
    assert result.exit_code == 0 and result.stdout == "" and result.stderr == ""
    assert (tmp_path / "acc" / "summary.json").is_file()
    # A plan that fails: the exit code and the error, nothing else.
    result = run(
        "plan", TASK_3R_LINE, "-q", "-m", "pgv", "-s", "path.end=[1.5, 1.5]", "-o", tmp_path / "x"
    )
    assert result.exit_code == 3 and result.stdout == ""
    assert result.stderr.startswith("error:")


@pytest.mark.slow
def test_verbose_lists_the_files_written(tmp_path):
    result = run("plan", TASK_3R_LINE, "-v", "--out", tmp_path / "acc")
    assert result.exit_code == 0, result.output
    for name in ("joint_path.csv", "phase.csv", "summary.json", "trajectory.csv"):
        assert f"{tmp_path / 'acc' / name}  (" in result.output


@pytest.mark.parametrize(
    "command",
    fast_few([["inspect", ROOT / "robots" / "ur10.yaml"], ["plan", TASK_3R_LINE]], ["inspect"],
             ids=["inspect", "plan"]),
)  # fmt: skip
def test_narrow_terminals_fold_cells_instead_of_cutting_them(command, tmp_path):
    extra = ["--out", tmp_path / "o"] if command[0] == "plan" else []
    run_ = _redopt(*command, *extra, env={"COLUMNS": "44"})
    assert run_.returncode == 0, run_.stderr
    assert "…" not in run_.stdout and "..." not in run_.stdout
    table = [line for line in run_.stdout.splitlines() if line[:1] in "┏┃│┡└"]
    assert table and max(len(line) for line in table) <= 44
    joined = "".join(run_.stdout.split())
    assert ("shoulder_pan_joint" if command[0] == "inspect" else "0.3846") in joined.replace(
        "│", ""
    )
