"""JSON Schemas: shipped, current, named by every shipped file, and strict like redopt."""

import json
import re
from pathlib import Path

import jsonschema
import pytest
import yaml
from typer.testing import CliRunner

from redopt.cli import app
from redopt.config.files import task_kind
from redopt.config.schema import KINDS, json_schema
from tests.conftest import ROOT

runner = CliRunner()
SHIPPED = sorted((ROOT / "robots").glob("*.yaml")) + sorted((ROOT / "tasks").rglob("*.yaml"))
MODELINE = re.compile(r"^# yaml-language-server: \$schema=(\S+)\n")


def validator(kind: str):
    return jsonschema.Draft202012Validator(json_schema(kind))


def errors(kind: str, data) -> list[str]:
    return [f"{e.json_path}: {e.message}" for e in validator(kind).iter_errors(data)]


@pytest.mark.parametrize("kind", KINDS)
def test_the_shipped_schema_is_the_current_one(kind):
    shipped = json.loads((ROOT / "schemas" / f"{kind}.schema.json").read_text())
    assert shipped == json_schema(kind)
    jsonschema.Draft202012Validator.check_schema(shipped)
    result = runner.invoke(app, ["schema", kind])
    assert result.exit_code == 0 and json.loads(result.output) == shipped


def test_every_shipped_file_names_its_schema_and_validates():
    assert len(SHIPPED) > 40
    for path in SHIPPED:
        text = path.read_text()
        match = MODELINE.match(text)
        assert match, f"{path}: no yaml-language-server line"
        kind = (
            "robot"
            if path.parent.name == "robots"
            else ("simulation" if task_kind(path) == "simulate" else "task")
        )
        target = (path.parent / match.group(1)).resolve()
        assert target == ROOT / "schemas" / f"{kind}.schema.json", path
        assert errors(kind, yaml.safe_load(text)) == [], path


@pytest.mark.parametrize(
    ("file", "edit", "where"),
    [
        ("tasks/thesis/ch2_3r_line.yaml", lambda d: d.update(planer=d.pop("planner")), "planer"),
        ("tasks/thesis/ch2_3r_line.yaml", lambda d: d["planner"]["acc"].update(gama=1), "gama"),
        ("tasks/thesis/ch2_3r_line.yaml", lambda d: d["topp"].update(gridpoint=5), "gridpoint"),
        ("robots/ur10.yaml", lambda d: d["joints"][0].update(torgue=5), "torgue"),
        ("tasks/thesis/ch3_3r_long.yaml", lambda d: d["simulation"].update(metod="mbp"), "metod"),
        # A file that extends a base may leave fields out, but not misspell one.
        ("tasks/thesis/ch3_3r_preview/T1.yaml", lambda d: d.update(simulaton={}), "simulaton"),
    ],
)
def test_a_misspelled_field_is_rejected(file, edit, where):
    path = ROOT / file
    data = yaml.safe_load(path.read_text())
    kind = (
        "robot"
        if file.startswith("robots")
        else ("simulation" if task_kind(path) == "simulate" else "task")
    )
    edit(data)
    found = errors(kind, data)
    assert found and any(where in message for message in found), found


@pytest.mark.parametrize(
    ("value", "valid"),
    [(1.5, True), ("pi/4", True), ("-2*pi", True), ("(1 + sqrt(2))/2", True),
     ("2*pj", False), ("import os", False), (True, False)],
)  # fmt: skip
def test_numbers_may_be_expressions_as_redopt_reads_them(value, valid):
    data = yaml.safe_load((ROOT / "robots" / "planar3r.yaml").read_text())
    data["joints"][0]["velocity"] = value
    assert (errors("robot", data) == []) is valid


def test_bounds_hold_on_numbers():
    data = yaml.safe_load((ROOT / "robots" / "planar3r.yaml").read_text())
    data["joints"][0]["torque"] = -1
    assert errors("robot", data)
    data["joints"][0]["torque"] = "-20"
    assert errors("robot", data) == []  # an expression's value is redopt's to check
    data["joints"][0]["torque"] = 1e8
    assert errors("robot", data)


def test_a_complete_task_needs_its_required_fields():
    data = yaml.safe_load((ROOT / "tasks" / "thesis" / "ch2_3r_line.yaml").read_text())
    del data["robot"]
    assert any("'robot' is a required property" in e for e in errors("task", data))
    data["extends"] = "other.yaml"  # a base may give it
    assert errors("task", data) == []


def test_schema_out_writes_a_file_and_keeps_one_redopt_did_not_write(tmp_path):
    out = tmp_path / "robot.schema.json"
    result = runner.invoke(app, ["schema", "robot", "--out", str(out)])
    assert result.exit_code == 0 and json.loads(out.read_text()) == json_schema("robot")
    mine = tmp_path / "mine.json"
    mine.write_text("{}")
    result = runner.invoke(app, ["schema", "task", "--out", str(mine)])
    assert result.exit_code == 2 and mine.read_text() == "{}"
    result = runner.invoke(app, ["schema", "tsk"])
    assert result.exit_code == 2 and "expected one of task, robot, simulation" in result.output


def test_shipped_files_still_load_with_the_modeline():
    from redopt import api

    for path in (ROOT / "tasks" / "thesis" / "ch2_3r_line.yaml", ROOT / "robots" / "ur10.yaml"):
        assert Path(path).read_text().startswith("# yaml-language-server")
    assert api.read_task(ROOT / "tasks" / "thesis" / "ch2_3r_line.yaml").name == "ch2_3r_line"
