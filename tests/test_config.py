"""The loader on its own: files, extends, overrides, references, kinds, task sources."""

import ast
import json
import subprocess
import sys

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from redopt.catalog import CONTROLLERS, PLANNERS, POINT_TO_POINT, SCHEMES, SIMULATION
from redopt.cli import app
from redopt.config.files import kind_of, parse_override, read_task_data, section_of, set_fields
from redopt.config.source import TaskSource
from redopt.errors import InputError
from tests.conftest import ROOT, TASK_3R_LINE

THESIS = ROOT / "tasks" / "thesis"
SIM_SHORT = THESIS / "ch3_3r_short.yaml"


def write(path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(data) if isinstance(data, dict) else data)
    return path


def test_extends_merges_sections_and_replaces_lists(tmp_path):
    write(
        tmp_path / "base.yaml",
        {"name": "b", "q0": [1, 2, 3], "planner": {"method": "acc", "acc": {"gamma": 0.8}}},
    )
    child = write(
        tmp_path / "sub" / "child.yaml",
        {"extends": "../base.yaml", "q0": [4], "planner": {"acc": {"D": 2}}},
    )
    data = read_task_data(child)
    assert "extends" not in data
    assert data["q0"] == [4]  # a list is replaced whole
    assert data["planner"] == {"method": "acc", "acc": {"gamma": 0.8, "D": 2}}


def test_extends_keeps_the_base_references_relative_to_the_base(tmp_path):
    (tmp_path / "base" / "robots").mkdir(parents=True)
    robot = tmp_path / "base" / "robots" / "arm.yaml"
    robot.write_text((ROOT / "robots" / "planar3r.yaml").read_text())
    write(
        tmp_path / "base" / "task.yaml",
        {"name": "b", "robot": "robots/arm.yaml", "path": {"type": "spline", "csv": "p.csv"}},
    )
    child = write(tmp_path / "child.yaml", {"extends": "base/task.yaml", "name": "c"})
    data = read_task_data(child)
    assert data["robot"] == str(robot.resolve())
    assert data["path"]["csv"] == str((tmp_path / "base" / "p.csv").resolve())
    # A shipped robot's name stays a name.
    write(tmp_path / "named.yaml", {"name": "n", "robot": "planar3r"})
    named = write(tmp_path / "named_child.yaml", {"extends": "named.yaml"})
    assert read_task_data(named)["robot"] == "planar3r"


def test_extends_cycles_and_missing_bases_are_input_errors(tmp_path):
    write(tmp_path / "a.yaml", {"extends": "b.yaml"})
    write(tmp_path / "b.yaml", {"extends": "a.yaml"})
    with pytest.raises(InputError, match="cycle"):
        read_task_data(tmp_path / "a.yaml")
    write(tmp_path / "c.yaml", {"extends": "nowhere.yaml"})
    with pytest.raises(InputError, match="no such task file"):
        read_task_data(tmp_path / "c.yaml")


def test_overrides_set_dotted_fields_as_yaml_values():
    assert parse_override("planner.acc.D=[1, 2, 3]") == ("planner.acc.D", [1, 2, 3])
    assert parse_override("q0=") == ("q0", None)
    data = {"planner": {"method": "acc"}, "q0": [0.0]}
    changed = set_fields(data, {"planner.acc.gamma": 0.5, "limits.torque_scale": 0.9})
    assert changed["planner"] == {"method": "acc", "acc": {"gamma": 0.5}}
    assert changed["limits"] == {"torque_scale": 0.9}
    assert data == {"planner": {"method": "acc"}, "q0": [0.0]}  # the input is not changed
    with pytest.raises(InputError, match="expected KEY=VALUE"):
        parse_override("planner.acc.gamma")
    with pytest.raises(InputError, match="'q0' is not a section"):
        set_fields(data, {"q0.x": 1})


def test_kind_of_task_data():
    assert kind_of({"simulation": {}}) == SIMULATION
    assert kind_of({"planner": {"method": "collocation"}}) == POINT_TO_POINT
    assert kind_of({"planner": {"method": "wpv"}}) == "path"
    assert kind_of({}) == "path"  # the default method, acc
    assert section_of({"simulation": {}}) == "simulation"
    assert section_of({"planner": {}}) == "planner"


def test_task_source_records_its_overrides_and_builds_every_kind():
    source = TaskSource.from_file(TASK_3R_LINE, ["planner.wpv.gamma=0.7"]).with_method("wpv")
    assert source.overridden == {"planner.wpv.gamma", "planner.method"}
    assert source.name == "ch2_3r_line" and source.command == "plan"
    problem = source.build()
    assert problem.method == "wpv" and problem.params.gamma == 0.7
    assert problem.source is source
    # Equal data, equal digest, however the values were given.
    same = TaskSource.from_file(TASK_3R_LINE, {"planner.method": "wpv", "planner.wpv.gamma": 0.7})
    assert same.digest() == source.digest()
    assert TaskSource.from_file(TASK_3R_LINE).digest() != source.digest()
    ptp = TaskSource.from_file(THESIS / "ch2_3r_ptp_task2.yaml")
    assert ptp.kind == POINT_TO_POINT and ptp.build().goal.position is not None
    sim = TaskSource.from_file(SIM_SHORT)
    assert sim.kind == SIMULATION and sim.command == "simulate"
    assert sim.with_method("mtnd").build().method == "mtnd"


def test_task_source_written_out_is_the_same_task(tmp_path):
    source = TaskSource.from_file(THESIS / "ch2_ur10_line_q0b.yaml", {"planner.acc.D": 150})
    copy = write(tmp_path / "elsewhere" / "task.yaml", source.to_yaml("# a copy\n"))
    again = TaskSource.from_file(copy)
    assert again.build().params.damping.tolist() == [150.0] * 5
    np.testing.assert_allclose(again.build().q0, source.build().q0)


def test_old_planner_level_keys_name_their_new_home(tmp_path):
    task = write(
        tmp_path / "t.yaml",
        f"extends: {TASK_3R_LINE}\nplanner: {{method: acc, D: 2, delta: 0.1}}\n",
    )
    with pytest.raises(InputError) as error:
        TaskSource.from_file(task).build()
    message = str(error.value)
    assert "field 'planner.D' = 2: a scheme's parameters live in its own section" in message
    assert "write 'planner.acc.D'" in message and "write 'planner.pgv.delta'" in message


def test_registries_name_their_classes():
    for name in SCHEMES:
        assert SCHEMES[name].name == name
    for name in CONTROLLERS:
        assert CONTROLLERS[name].name == name
    assert set(SCHEMES) < set(PLANNERS)
    with pytest.raises(KeyError, match="known: pgv, wpv, acc"):
        SCHEMES["nope"]


def test_cli_modules_import_no_numerical_code():
    allowed = (
        "redopt.api",
        "redopt.catalog",
        "redopt.errors",
        "redopt.cli",
        "redopt.version",
        "redopt",
    )
    for path in (ROOT / "redopt" / "cli").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                module = node.module
                if module.startswith("redopt"):
                    assert module in allowed or module.startswith("redopt.cli."), (path, module)
                    if module == "redopt":
                        assert {alias.name for alias in node.names} <= {"__version__", "api"}
            if isinstance(node, ast.Import):
                assert not any(a.name.startswith("redopt") for a in node.names), path
            # click is typer's own business (newer typer versions vendor it).
            names = [a.name for a in getattr(node, "names", [])] + [getattr(node, "module", "")]
            assert not any(str(n).split(".")[0] == "click" for n in names), path
    # Importing the command line loads none of the numerical libraries.
    code = (
        "import sys, redopt.cli; "
        "print(sorted({'numpy', 'casadi', 'pinocchio', 'toppra', 'scipy'} & set(sys.modules)))"
    )
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert loaded.stdout.strip() == "[]", loaded.stderr


def _tune_and_replay(tmp_path, task, grid, method, command):
    out = tmp_path / "tune"
    runner = CliRunner()
    arguments = ["tune", str(task), "-m", method, "--jobs", "2", "--out", str(out)]
    for key, values in grid.items():
        arguments += ["--grid", f"{key}={values}"]
    result = runner.invoke(app, arguments)
    assert result.exit_code == 0, result.output
    best = json.loads((out / "best.json").read_text())["best"]
    replay = runner.invoke(app, [command, str(out / "best.yaml"), "-o", str(tmp_path / "replay")])
    assert replay.exit_code == 0, replay.output
    summary = json.loads((tmp_path / "replay" / "summary.json").read_text())
    return best, summary


@pytest.mark.parametrize(
    "grid",
    [
        {"planner.wpv.gamma": "0.5,1.3,1.4"},
        pytest.param({"planner.ds": "0.002,0.001"}, marks=pytest.mark.slow),
    ],
    ids=["method section", "shared"],
)
def test_best_yaml_reproduces_the_best_plan(tmp_path, grid):
    best, summary = _tune_and_replay(tmp_path, TASK_3R_LINE, grid, "wpv", "plan")
    assert summary["method"] == "wpv"
    assert summary["duration_s"] == pytest.approx(best["value"], abs=1e-9)
    if "planner.wpv.gamma" in grid:  # the new homes, so the file's 1.3 cannot win
        assert best["values"] == {"planner.wpv.gamma": 1.4}  # entrywise: 1.4 beats 1.3
        assert summary["params"]["gamma"] == 1.4


@pytest.mark.parametrize(
    "grid",
    [{"simulation.mtnd.D": "5,10"}, {"simulation.kp": "5,10"}],
    ids=["method section", "shared"],
)
def test_best_yaml_reproduces_the_best_simulation(tmp_path, grid):
    best, summary = _tune_and_replay(tmp_path, SIM_SHORT, grid, "mtnd", "simulate")
    assert summary["method"] == "mtnd"
    assert summary["mean_torque_norm"] == pytest.approx(best["value"], abs=1e-9)
