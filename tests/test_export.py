"""`redopt export`: controller-rate samples, checked independently of the exporter.

Each exported file is read back as a user would (csv, json, yaml), and the
torques are recomputed by Pinocchio's RNEA on the exported samples, on a
model built here from the robot file (a URDF robot's: from the URDF itself),
against the limits read from the robot file.
"""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore
from typer.testing import CliRunner

from redopt import api
from redopt.cli import app
from redopt.config.robots import example_robot_data_folder
from redopt.export import sample_times
from redopt.folders import MANIFEST
from redopt.ros_yaml import yaml_float
from tests.conftest import ROOT, TASK_3R_LINE, fast_few
from tests.independent import independent_robot

runner = CliRunner()
UR10_LINE = ROOT / "tasks" / "thesis" / "ch2_ur10_line.yaml"
PTP_TASK1 = ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml"
XARM_LINE = ROOT / "tasks" / "examples" / "xarm7_line.yaml"


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


class _Plans:
    """Result folders of the Table 2.1 plan, a UR10 plan and a collocation plan, made on use."""

    TASKS = {"line": TASK_3R_LINE, "ur10": UR10_LINE, "ptp": PTP_TASK1}

    def __init__(self, root: Path) -> None:
        self.root, self.folders = root, {}

    def __getitem__(self, name: str) -> Path:
        if name not in self.folders:
            task = self.TASKS[name]
            source = api.read_task(task)
            problem = source.build()
            result = api.plan(problem)
            assert result.status == "ok", result.message
            self.folders[name] = api.write(self.root / name, problem, result, task, source=source)
        return self.folders[name]


@pytest.fixture(scope="module")
def plans(tmp_path_factory):
    return _Plans(tmp_path_factory.mktemp("plans"))


def read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    header = path.read_text().split("\n", 1)[0].split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1)


@pytest.mark.parametrize("name", ["line", "ur10"])
@pytest.mark.parametrize("rate", fast_few([1000.0, 500.0], fast=["1000.0"]))
def test_export_at_a_controller_rate_holds_the_limits(plans, name, rate):
    folder = plans[name]
    summary = json.loads((folder / "summary.json").read_text())
    result = run("export", folder, "--rate", rate)
    assert result.exit_code == 0, result.output
    header, table = read_csv(folder / f"trajectory_{rate:g}hz.csv")
    t = table[:, 0]
    # Exact rate, first sample at 0, last at the end of the motion (t_f rounded up).
    np.testing.assert_allclose(np.diff(t), 1.0 / rate, rtol=0, atol=1e-12)
    assert t[0] == 0.0
    t_f = summary["duration_s"]
    assert t_f <= t[-1] < t_f + 1.0 / rate
    # The model built again from the robot file, not redopt's (tests/independent.py).
    reference = independent_robot(summary["robot_file"])
    names = reference.joints
    count = len(names)
    assert header == ["t"] + [
        f"{kind}.{joint}"
        for kind in ("position", "velocity", "acceleration", "effort")
        for joint in names
    ]
    q, qd, qdd, effort = (table[:, 1 + i * count : 1 + (i + 1) * count] for i in range(4))
    # At rest at both ends.
    assert np.abs(qd[0]).max() < 1e-9 and np.abs(qd[-1]).max() < 1e-9
    # Frozen joints hold their value; the active ones start at the plan's q0.
    active = [names.index(name) for name in reference.active]
    for name, value in reference.held.items():
        index = names.index(name)
        assert np.all(q[:, index] == value) and np.all(qd[:, index] == 0.0)
    np.testing.assert_allclose(q[0, active], summary["q0"], atol=1e-12)
    np.testing.assert_allclose(q[-1, active], summary["q_final"], atol=1e-9)
    # Torques recomputed on the exported samples, against the robot file's limits.
    tau = reference.full_torques(q, qd, qdd)
    np.testing.assert_allclose(tau, effort, rtol=1e-10, atol=1e-9)
    torque_limit = summary["limits"]["torque_scale"] * reference.torque
    velocity_limit = reference.velocity
    torque_ratio = np.max(np.abs(tau[:, active]) / torque_limit)
    assert 0.95 < torque_ratio <= 1.01
    if summary["limits"]["velocity"]:
        assert np.max(np.abs(qd[:, active]) / velocity_limit) <= 1.01
    # Slowing to a whole number of periods never raises a ratio above the plan's.
    assert torque_ratio <= summary["max_torque_ratio"] + 1e-9


def test_ur10_export_uses_the_urdf_joint_names(plans, tmp_path):
    urdf = example_robot_data_folder() / "ur_description" / "urdf" / "ur10_robot.urdf"
    urdf_names = list(pin.buildModelFromUrdf(str(urdf)).names)[1:]
    out = tmp_path / "ur10_ros.yaml"
    result = run("export", plans["ur10"], "--rate", 1000, "--format", "ros", "--out", out)
    assert result.exit_code == 0, result.output
    message = yaml.safe_load(out.read_text())
    assert isinstance(message, dict)
    assert message["joint_names"] == urdf_names
    points = message["points"]
    stamps = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"] for p in points]
    assert np.all(np.diff(stamps) > 0)
    np.testing.assert_allclose(np.diff(stamps), 1e-3, atol=1e-12)
    for point in points:
        for key in ("positions", "velocities", "accelerations", "effort"):
            assert len(point[key]) == 6 and all(isinstance(v, float) for v in point[key])
    assert points[-1]["velocities"] == pytest.approx([0.0] * 6, abs=1e-9)


def test_a_follow_joint_trajectory_goal_holds_the_ros_export_as_its_trajectory(plans):
    folder = plans["ur10"]
    assert run("export", folder, "-r", 500, "-f", "ros").exit_code == 0
    result = run("export", folder, "-r", 500, "-f", "goal")
    assert result.exit_code == 0, result.output
    goal = yaml.safe_load((folder / "trajectory_500hz_goal.yaml").read_text())
    trajectory = yaml.safe_load((folder / "trajectory_500hz_ros.yaml").read_text())
    assert set(goal) == {"trajectory", "path_tolerance", "goal_tolerance", "goal_time_tolerance"}
    assert goal["trajectory"] == trajectory
    assert goal["path_tolerance"] == goal["goal_tolerance"] == []
    assert goal["goal_time_tolerance"] == {"sec": 0, "nanosec": 0}


def test_ros_yaml_of_the_table_2_1_plan(plans):
    result = run("export", plans["line"], "-r", 500, "-f", "ros")
    assert result.exit_code == 0, result.output
    file = plans["line"] / "trajectory_500hz_ros.yaml"
    message = yaml.safe_load(file.read_text())
    assert message["joint_names"] == ["joint1", "joint2", "joint3"]
    nanoseconds = [
        10**9 * p["time_from_start"]["sec"] + p["time_from_start"]["nanosec"]
        for p in message["points"]
    ]
    assert nanoseconds[0] == 0 and set(np.diff(nanoseconds)) == {2_000_000}
    # The file joins the result folder's manifest: redopt replaces it on the next export.
    assert file.name in json.loads((plans["line"] / MANIFEST).read_text())["files"]
    assert run("export", plans["line"], "-r", 500, "-f", "ros").exit_code == 0


def test_a_rosbag2_export_reads_back_with_rosbags_as_the_csv(plans, tmp_path):
    assert run("export", plans["ur10"], "-r", 500, "-f", "csv").exit_code == 0
    result = run("export", plans["ur10"], "-r", 500, "-f", "rosbag2")
    assert result.exit_code == 0, result.output
    bag = plans["ur10"] / "trajectory_500hz_rosbag2"
    header, table = read_csv(plans["ur10"] / "trajectory_500hz.csv")
    names = [column.split(".", 1)[1] for column in header if column.startswith("position.")]
    n = len(names)
    store = get_typestore(Stores.ROS2_JAZZY)  # written with Humble's definitions: the same types
    messages: dict[str, list] = {}
    assert sorted(p.suffix for p in bag.iterdir()) == [".mcap", ".yaml"]
    with Reader(bag) as reader:
        for connection, stamp, raw in reader.messages():
            message = store.deserialize_cdr(raw, connection.msgtype)
            messages.setdefault(connection.topic, []).append((stamp, message))
    [(stamp, trajectory)] = messages["/joint_trajectory"]
    assert stamp == 0 and list(trajectory.joint_names) == names
    times = [p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec for p in trajectory.points]
    np.testing.assert_allclose(times, table[:, 0], atol=1e-12)
    positions = np.array([p.positions for p in trajectory.points])
    # Equal to the CSV's 15 significant digits.
    np.testing.assert_allclose(positions, table[:, 1 : 1 + n], rtol=1e-14, atol=1e-14)
    efforts = np.array([p.effort for p in trajectory.points])
    np.testing.assert_allclose(efforts, table[:, 1 + 3 * n :], rtol=1e-14, atol=1e-12)
    states = messages["/joint_states"]
    assert [s for s, _ in states] == [round(t * 1e9) for t in table[:, 0]]
    np.testing.assert_array_equal(np.array([m.position for _, m in states]), positions)
    # The bag joins the manifest and the next export replaces it; a user's folder is kept.
    files = json.loads((plans["ur10"] / MANIFEST).read_text())["files"]
    assert "trajectory_500hz_rosbag2/metadata.yaml" in files
    assert run("export", plans["ur10"], "-r", 500, "-f", "rosbag2").exit_code == 0
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep")
    refused = run("export", plans["ur10"], "-r", 500, "-f", "rosbag2", "--out", mine)
    assert refused.exit_code == 2 and (mine / "notes.txt").read_text() == "keep"


def test_out_dash_streams_a_text_format_to_stdout_and_writes_no_file(plans, tmp_path):
    before = sorted(p.name for p in plans["line"].iterdir())
    done = subprocess.run(
        [sys.executable, "-m", "redopt", "export", str(plans["line"]), "-r", "250", "--out", "-"],
        capture_output=True, text=True, cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert run("export", plans["line"], "-r", 250, "--out", tmp_path / "file.csv").exit_code == 0
    assert done.stdout == (tmp_path / "file.csv").read_text()  # the same text, byte for byte
    assert "export" in done.stderr  # the table goes to stderr
    assert sorted(p.name for p in plans["line"].iterdir()) == before and not list(
        tmp_path.glob("-")
    )
    for extra, message in ((["-f", "rosbag2"], "writes a folder"), (["--json"], "stdout")):
        refused = run("export", plans["line"], "-r", 250, "--out", "-", *extra)
        assert refused.exit_code == 2 and message in refused.output, refused.output


def test_json_export_matches_the_csv(plans):
    assert run("export", plans["line"], "-r", 250, "-f", "json").exit_code == 0
    assert run("export", plans["line"], "-r", 250).exit_code == 0
    data = json.loads((plans["line"] / "trajectory_250hz.json").read_text())
    _, table = read_csv(plans["line"] / "trajectory_250hz.csv")
    assert data["rate_hz"] == 250 and data["samples"] == len(table)
    np.testing.assert_allclose(np.array(data["positions"]), table[:, 1:4], rtol=1e-14)
    np.testing.assert_allclose(np.array(data["efforts"]), table[:, 10:13], rtol=1e-13)
    assert data["time_scale"] == pytest.approx(data["duration_s"] / data["plan_duration_s"])


@pytest.mark.slow
def test_collocation_export_has_no_path_columns_and_ends_at_rest(plans):
    folder = plans["ptp"]
    header = (folder / "trajectory.csv").read_text().split("\n", 1)[0].split(",")
    assert header[:2] == ["t", "q1"] and "s" not in header and "sd" not in header
    result = run("export", folder, "--rate", 1000)
    assert result.exit_code == 0, result.output
    _, table = read_csv(folder / "trajectory_1000hz.csv")
    summary = json.loads((folder / "summary.json").read_text())
    q, qd = table[:, 1:4], table[:, 4:7]
    assert np.abs(qd[0]).max() < 1e-9 and np.abs(qd[-1]).max() < 1e-6
    _, nodes = read_csv(folder / "nodes.csv")
    np.testing.assert_allclose(q[0], nodes[0, 2:5], atol=1e-12)
    np.testing.assert_allclose(q[-1], nodes[-1, 2:5], atol=1e-9)
    # The goal position is reached: the end effector of the last sample.
    goal = yaml.safe_load(PTP_TASK1.read_text())["goal"]
    reached = independent_robot(summary["robot_file"]).position(q[-1])
    np.testing.assert_allclose(reached, goal["position"], atol=1e-5)
    effort = table[:, 10:13]
    assert np.max(np.abs(effort) / 20.0) <= 1.01


@pytest.mark.slow
def test_urdf_robot_with_a_frozen_joint(tmp_path):
    """xArm 7: the frozen tool joint is listed; RNEA on the URDF gives the efforts."""
    source = api.read_task(XARM_LINE)
    problem = source.build()
    result = api.plan(problem)
    assert result.status == "ok", result.message
    folder = api.write(tmp_path / "xarm", problem, result, XARM_LINE, source=source)
    trajectory, file = api.export_plan(folder, 1000.0, "csv")
    header, table = read_csv(file)
    urdf = example_robot_data_folder() / "xarm_description" / "urdf" / "xarm7.urdf"
    model = pin.buildModelFromUrdf(str(urdf))
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    names = list(model.names)[1:]
    assert header[1:8] == [f"position.{n}" for n in names]
    q, qd, qdd, effort = (table[:, 1 + 7 * i : 8 + 7 * i] for i in range(4))
    assert np.all(q[:, 6] == 0.0) and np.all(qd[:, 6] == 0.0) and np.all(qdd[:, 6] == 0.0)
    data = model.createData()
    tau = np.array([pin.rnea(model, data, *row) for row in zip(q, qd, qdd, strict=True)])
    np.testing.assert_allclose(effort, tau, rtol=1e-9, atol=1e-8)
    scale = json.loads((folder / "summary.json").read_text())["limits"]["torque_scale"]
    assert np.max(np.abs(tau[:, :6]) / (scale * model.effortLimit[:6])) <= 1.01
    assert np.max(np.abs(qd[:, :6]) / model.velocityLimit[:6]) <= 1.01
    assert trajectory.joint_names == names


@pytest.mark.slow
def test_plan_with_rate_writes_the_export(tmp_path):
    out = tmp_path / "acc"
    result = run("plan", TASK_3R_LINE, "--rate", 1000, "--format", "ros", "--out", out)
    assert result.exit_code == 0, result.output
    assert "exported at 1000 Hz: 386 samples" in result.output
    assert (out / "trajectory_1000hz_ros.yaml").is_file()
    listed = json.loads((out / MANIFEST).read_text())["files"]
    assert "trajectory_1000hz_ros.yaml" in listed


def test_sample_times_are_exact_and_end_at_the_motion_end():
    t, plan_t = sample_times(0.3845564556, 1000.0)
    assert len(t) == 386 and t[-1] == pytest.approx(0.385, abs=1e-15)
    assert plan_t[0] == 0.0 and plan_t[-1] == 0.3845564556
    t, plan_t = sample_times(0.25, 1000.0)  # a whole number of periods: not slowed
    assert len(t) == 251 and plan_t[-1] == 0.25
    np.testing.assert_allclose(plan_t, t, atol=1e-15)


def test_yaml_floats_load_as_floats():
    for value in (1e-05, -3e-17, 1e20, 0.5, 2.0, -0.0, 123456.789):
        loaded = yaml.safe_load(yaml_float(value))
        assert isinstance(loaded, float) and loaded == value
    assert math.isinf(yaml.safe_load(yaml_float(float("inf"))))


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--rate", "0"], "--rate 0: expected a controller rate in Hz"),
        (["--rate", "-500"], "above 0"),
        (["--rate", "1000", "--format", "xml"], "--format 'xml': expected one of csv, json, ros"),
    ],
)
def test_bad_options_exit_2(plans, args, message):
    result = run("export", plans["line"], *args)
    assert result.exit_code == 2
    assert message in " ".join(result.output.split())


def test_bad_folders_exit_2_and_write_nothing(tmp_path, plans):
    result = run("export", tmp_path, "--rate", 1000)
    assert result.exit_code == 2 and "not a plan's result folder" in result.output
    # A plan that is not ok is not exported.
    failed = tmp_path / "failed"
    failed.mkdir()
    summary = json.loads((plans["line"] / "summary.json").read_text())
    summary.update(status="limit_violation", message="torque reaches 1.2 of its limit")
    (failed / "summary.json").write_text(json.dumps(summary))
    result = run("export", failed, "--rate", 1000)
    assert result.exit_code == 2 and "status is 'limit_violation'" in result.output
    assert sorted(p.name for p in failed.iterdir()) == ["summary.json"]


def test_a_file_redopt_did_not_write_is_kept(plans, tmp_path):
    mine = tmp_path / "mine.csv"
    mine.write_text("my data\n")
    result = run("export", plans["line"], "--rate", 1000, "--out", mine)
    assert result.exit_code == 2 and "redopt did not write it" in " ".join(result.output.split())
    assert mine.read_text() == "my data\n"
    result = run("export", plans["line"], "--rate", 1000, "--out", mine, "--force")
    assert result.exit_code == 0 and mine.read_text().startswith("t,position.joint1")
