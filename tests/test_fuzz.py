"""Fuzzing: no input makes redopt fail with an internal error, a traceback or a warning.

Hypothesis sets one field of a task, simulation, robot or result file (every
field the schemas know, found from the pydantic models) or one option of a
command to a bad value: nan, inf, huge, tiny, negative, the wrong type,
empty, very long. Every outcome must be redopt's own: exit 0, 2 or 3 with a
message, never 70 (internal error) or 1, never a traceback, never a library
warning. The slow set runs it (.ci/run).
"""

import copy
import json
import shutil
import subprocess
import sys
import types
import typing
import warnings
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydantic import BaseModel
from typer.main import get_command
from typer.testing import CliRunner

from redopt.cli import app
from redopt.config.robot import RobotFile
from redopt.config.simulation import SimulationTaskFile
from redopt.config.source import TaskSource
from redopt.config.task import TaskFile
from tests.conftest import ROOT, TASK_3R_LINE

pytestmark = pytest.mark.slow
runner = CliRunner()

#: Values no field should take, and that must never crash redopt.
BAD_VALUES = [
    float("nan"),
    float("inf"),
    float("-inf"),
    1e308,
    -1e308,
    1e-308,
    0,
    -1,
    2**63,
    "",
    "x" * 5000,
    "x" * 300,
    "nan",
    [],
    [float("nan")],
    [1e308] * 3,
    {},
    {"a": 1},
    True,
    None,
    "../../etc/passwd",
]
#: Option values on the command line (text, as a shell passes them).
BAD_OPTION_VALUES = ["nan", "inf", "-inf", "1e308", "-1", "0", "1e-308", "", "abc", "x" * 5000,
                     "x" * 300, "1,2,nan", "/nonexistent/a/b/c", "-",
                     "99999999999999999999"]  # fmt: skip

SETTINGS = settings(
    max_examples=80,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
    derandomize=True,
)


def _models(annotation) -> list[type[BaseModel]]:
    """The pydantic models inside a field's annotation (unions, lists, dicts)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    found = []
    for argument in typing.get_args(annotation):
        found += _models(argument)
    if isinstance(annotation, types.UnionType):
        for argument in annotation.__args__:
            found += _models(argument)
    return found


def field_paths(model: type[BaseModel], prefix: str = "", depth: int = 0) -> list[str]:
    """Every dotted field path of a file model (a list's items as index 0)."""
    paths = []
    for name, info in model.model_fields.items():
        key = info.alias or name
        path = f"{prefix}{key}"
        paths.append(path)
        origin = typing.get_origin(info.annotation)
        inner = _models(info.annotation)
        if depth < 4:
            for sub in dict.fromkeys(inner):
                listed = origin is list or any(
                    typing.get_origin(a) is list for a in typing.get_args(info.annotation)
                )
                paths += field_paths(sub, f"{path}.0." if listed else f"{path}.", depth + 1)
    return sorted(set(paths))


def set_path(data: dict, path: str, value) -> dict:
    """A copy of ``data`` with the dotted ``path`` set (numbers index lists).

    A part of the path that the data holds as another kind of value (a list
    where the path names a field) is replaced by a section.
    """
    result = copy.deepcopy(data)
    parent, key = None, None
    node = result
    for part in path.split("."):
        if part.isdigit():
            if not isinstance(node, list) or not node:
                node = [{}]
                parent[key] = node
            parent, key = node, 0
        else:
            if not isinstance(node, dict):
                node = {}
                parent[key] = node
            parent, key = node, part
        node = parent[key] if (isinstance(parent, list) or key in parent) else None
    parent[key] = value
    return result


def check_clean(result, caught: list, what: str) -> None:
    text = result.output
    assert result.exit_code in (0, 2, 3), f"{what}: exit {result.exit_code}\n{text[-3000:]}"
    assert "Traceback" not in text and "internal error" not in text, f"{what}\n{text[-3000:]}"
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"{what}: {result.exception!r}") from result.exception
    messages = [str(w.message) for w in caught if "redopt" in (w.filename or "")]
    assert not messages, f"{what}: warnings {messages}"


def invoke(*args) -> tuple:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = runner.invoke(app, [str(a) for a in args])
    return result, caught


#: Files whose fields are fuzzed: (kind, file, model).
BASES = [
    ("task", TASK_3R_LINE, TaskFile),
    ("goal task", ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml", TaskFile),
    ("orientation task", ROOT / "tasks" / "examples" / "xarm7_pose_line.yaml", TaskFile),
    ("simulation", ROOT / "tasks" / "thesis" / "ch3_3r_short.yaml", SimulationTaskFile),
]
ROBOTS = [
    ("DH robot", ROOT / "robots" / "planar3r.yaml"),
    ("URDF robot", ROOT / "robots" / "jaco2.yaml"),
]


def _fuzz_fields(tmp_path, data: dict, paths: list[str], kind: str, name: str) -> None:
    """Validate ``data`` with one of its fields ``paths`` set to each bad value Hypothesis draws."""
    assert len(paths) > 20

    @SETTINGS
    @given(path=st.sampled_from(paths), value=st.sampled_from(BAD_VALUES))
    def one(path, value):
        target = tmp_path / name
        target.write_text(yaml.safe_dump(set_path(data, path, value), sort_keys=False))
        check_clean(*invoke("validate", target), f"{kind} {path}={value!r:.60}")

    one()


@pytest.mark.parametrize("kind,file,model", BASES, ids=[b[0] for b in BASES])
def test_no_task_field_value_breaks_redopt(tmp_path, kind, file, model):
    _fuzz_fields(tmp_path, TaskSource.from_file(file).data, field_paths(model), kind, "t.yaml")


@pytest.mark.parametrize("kind,file", ROBOTS, ids=[r[0] for r in ROBOTS])
def test_no_robot_field_value_breaks_redopt(tmp_path, kind, file):
    data = yaml.safe_load(file.read_text())
    _fuzz_fields(tmp_path, data, field_paths(RobotFile), kind, "robot.yaml")


@pytest.fixture(scope="module")
def plan_result(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz") / "pgv"
    result, _ = invoke("plan", TASK_3R_LINE, "-m", "pgv", "--out", folder, "-q")
    assert result.exit_code == 0, result.output
    return folder


def _unrecorded_copy(source: Path, target: Path) -> None:
    """A copy of a plan folder whose manifest lists its files without records (before 0.8)."""
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(source, target)
    manifest = target / ".redopt-result.json"
    listed = json.loads(manifest.read_text())["files"]
    manifest.write_text(json.dumps({"files": listed}))


#: Result folders whose files are fuzzed: the run that makes one, its tables, its readers.
#: (Drawing a simulation's figures takes 2 s: it gets fewer examples.)
RESULTS = {
    "plan": (["plan", TASK_3R_LINE, "-m", "pgv"], ["joint_path.csv", "phase.csv",
             "trajectory.csv"], ["export", "track", "plot"], 60),
    "collocation": (["plan", ROOT / "tasks" / "thesis" / "ch2_3r_ptp_task1.yaml"],
                    ["nodes.csv", "trajectory.csv"], ["export", "plot"], 40),
    "simulation": (["simulate", ROOT / "tasks" / "thesis" / "ch3_3r_short.yaml"],
                   ["timeseries.csv"], ["plot"], 25),
}  # fmt: skip


@pytest.mark.parametrize("kind", sorted(RESULTS))
def test_no_result_file_value_breaks_the_readers(tmp_path, kind):
    make, table_names, commands, examples = RESULTS[kind]
    made = tmp_path / "made"
    result, _ = invoke(*make, "--out", made, "-q")
    assert result.exit_code == 0, result.output
    summary = json.loads((made / "summary.json").read_text())
    keys = sorted(summary)
    tables = {name: (made / name).read_text().splitlines() for name in table_names}
    copy_folder = tmp_path / "r"

    @settings(SETTINGS, max_examples=examples)
    @given(
        where=st.one_of(
            st.tuples(st.just("summary.json"), st.sampled_from(keys)),
            st.tuples(st.sampled_from(sorted(tables)), st.integers(0, 40)),
        ),
        value=st.sampled_from(BAD_VALUES),
        command=st.sampled_from(commands),
    )
    def one(where, value, command):
        _unrecorded_copy(made, copy_folder)
        name, key = where
        if name == "summary.json":
            data = {**summary, key: value}
            (copy_folder / name).write_text(json.dumps(data))
        else:
            lines = list(tables[name])
            row = min(1 + key, len(lines) - 1)
            cells = lines[row].split(",")
            cells[key % len(cells)] = str(value)
            lines[row] = ",".join(cells)
            (copy_folder / name).write_text("\n".join(lines) + "\n")
        args = {"export": ["--rate", "100"], "track": [], "plot": []}[command]
        check_clean(*invoke(command, copy_folder, *args), f"{command} {name}:{key}={value!r:.60}")

    one()


def _command_options() -> list[tuple[str, str]]:
    group = get_command(app)
    found = []
    for name, command in group.commands.items():
        for param in command.params:
            if (
                param.param_type_name == "option"
                and not param.is_flag
                and param.opts[0] != "--help"
            ):
                found.append((name, param.opts[0]))
    return found


#: A valid call of each command, to which one fuzzed option is added.
def _base_call(command: str, plan_folder: Path, out: Path) -> list[str]:
    task = str(TASK_3R_LINE)
    return {
        "plan": ["plan", task, "-m", "pgv", "--out", str(out / "p")],
        "compare": ["compare", task, "--out", str(out / "c")],
        "simulate": ["simulate", str(ROOT / "tasks" / "thesis" / "ch3_3r_short.yaml"),
                     "--out", str(out / "s")],
        "tune": ["tune", task, "-m", "pgv", "--grid", "planner.pgv.delta=0:0.01:0.005",
                 "--out", str(out / "t")],
        "batch": ["batch", task, "--out", str(out / "b")],
        "export": ["export", str(plan_folder), "--rate", "100", "--out", str(out / "e.csv")],
        "track": ["track", str(plan_folder)],
        "plot": ["plot", str(plan_folder)],
        "validate": ["validate", task],
        "inspect": ["inspect", "planar3r"],
        "schema": ["schema", "task", "--out", str(out / "s.json")],
        "completion": ["completion", "bash"],
    }[command]  # fmt: skip


def test_no_option_value_breaks_a_command(tmp_path, plan_result):
    options = _command_options()
    assert {c for c, _ in options} >= {"plan", "export", "track", "tune", "inspect", "schema"}

    @settings(SETTINGS, max_examples=30)
    @given(option=st.sampled_from(options), value=st.sampled_from(BAD_OPTION_VALUES))
    def one(option, value):
        command, flag = option
        out = tmp_path / "out"
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir()
        call = [*_base_call(command, plan_result, out), flag, value]
        # A subprocess, as a user runs it: a run that a value makes long is cut at the timeout.
        try:
            done = subprocess.run(
                [sys.executable, "-m", "redopt", *call],
                capture_output=True,
                text=True,
                timeout=120,
                cwd=out,  # a fuzzed --out value is a relative path: it lands here
            )
        except subprocess.TimeoutExpired:
            pytest.fail(f"{command} {flag} {value[:60]!r}: still running after 120 s")
        text = done.stdout + done.stderr
        what = f"{command} {flag} {value[:60]!r}"
        assert done.returncode in (0, 2, 3), f"{what}: exit {done.returncode}\n{text[-3000:]}"
        assert "Traceback" not in text and "internal error" not in text, f"{what}\n{text[-3000:]}"
        assert "Warning" not in text, f"{what}\n{text[-3000:]}"

    one()
