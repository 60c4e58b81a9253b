"""The docs print what the code gives: their examples run, their numbers are rerun.

Marked command outputs (``<!-- output of: ... -->``) and the values a code
example's comments say it prints (``# ok 0.4352...``) are rerun and
compared (tests/doc_blocks.py); the comparison itself is tested to fail on
a changed number.
"""

import contextlib
import io
import json
import re
import shlex
import subprocess
import sys

import pytest

import redopt
from tests.conftest import ROOT
from tests.doc_blocks import (
    blocks,
    commented_plans,
    differences,
    expected_prints,
    parts,
    unmatched,
)

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


@pytest.mark.slow
def test_the_api_example_runs(tmp_path, monkeypatch):
    text = (ROOT / "docs" / "api.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    for name in ("tasks", "robots", "schemas"):
        (tmp_path / name).symlink_to(ROOT / name)
    monkeypatch.chdir(tmp_path)
    import redopt.export  # noqa: F401 - as another test would: the module must not shadow the API

    scope: dict = {}
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(compile(code, "docs/api.md", "exec"), scope)  # noqa: S102 - our own docs
    assert expected_prints(code), "the example says what it prints"
    assert not unmatched(expected_prints(code), printed.getvalue()), printed.getvalue()
    assert scope["result"].status == "ok" and scope["tuned"].best is not None
    assert scope["tpe"].best["value"] <= 0.6 and scope["file"].name == "trajectory_1000hz_ros.yaml"
    assert (tmp_path / "results" / "wpv" / "trajectory_1000hz_ros.yaml").is_file()


@pytest.mark.slow
def test_the_readme_api_snippet_prints_what_it_says(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    (tmp_path / "tasks").symlink_to(ROOT / "tasks")
    monkeypatch.chdir(tmp_path)
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(compile(code, "README.md", "exec"), {})  # noqa: S102 - our own docs
    assert expected_prints(code)
    assert not unmatched(expected_prints(code), printed.getvalue()), printed.getvalue()


MARKED = [block for doc in DOCS for block in blocks(doc)]


def test_the_docs_mark_the_outputs_they_print():
    assert MARKED, "no <!-- output of: ... --> block in the docs"
    for block in MARKED:
        assert block.command.startswith("python docs/scripts/"), block.command


COMMANDS = sorted({block.command for block in MARKED})


@pytest.mark.slow
@pytest.mark.parametrize("command", COMMANDS)
def test_every_marked_output_is_what_its_command_prints_today(command):
    words = shlex.split(command)
    assert words[0] == "python"
    produced = subprocess.run(
        [sys.executable, *words[1:]], cwd=ROOT, capture_output=True, text=True, timeout=1200
    )
    assert produced.returncode == 0, produced.stderr
    found = parts(produced.stdout)
    for block in (b for b in MARKED if b.command == command):
        where = f"{block.doc.name}, part {block.part}"
        assert block.part in found, f"{where}: the command printed no such part"
        changed = differences(block.text, found[block.part], block.rel)
        assert not changed, (where, changed)


def test_the_comparison_fails_on_a_changed_number_and_passes_on_the_same_text():
    block = next(b for b in MARKED if re.search(r"\d+\.\d+", b.text) and b.rel < 0.01)
    assert differences(block.text, block.text, block.rel) == []
    first = re.search(r"\d+\.\d+", block.text)
    changed = block.text[: first.start()] + str(float(first.group()) * 1.01 + 0.01)
    changed += block.text[first.end() :]
    assert differences(block.text, changed, block.rel)
    # A comment's value against what a print shows.
    assert unmatched(["ok 0.4352"], "ok 0.43516983036967644\n") == []
    assert unmatched(["ok 0.5957"], "ok 0.5944042874069831\n") == ["ok 0.5957"]
    # A part of an output: the lines after its mark, up to the next.
    output = "head\n<!-- part: a -->\n| 1 |\n<!-- part: b -->\n| 2 |\n"
    assert parts(output)["a"].split() == ["|", "1", "|"] and parts(output)["b"].split() == [
        "|",
        "2",
        "|",
    ]
    assert parts(output)[None] == output


PLANS = commented_plans((ROOT / "README.md").read_text())


def test_the_readme_says_what_its_plan_commands_give():
    assert len(PLANS) >= 8, PLANS
    assert ("redopt plan tasks/thesis/ch2_3r_line.yaml -m acc", 0.3846) in PLANS


@pytest.mark.slow
@pytest.mark.parametrize(("command", "t_f"), PLANS, ids=[c for c, _ in PLANS])
def test_every_readme_plan_line_gives_the_minimum_time_its_comment_prints(tmp_path, command, t_f):
    words = shlex.split(command)[1:]  # the arguments of redopt
    arguments = [*words, "--json", "-q", "--out", str(tmp_path / "out")]
    produced = subprocess.run(
        [sys.executable, "-m", "redopt", *arguments], cwd=ROOT, capture_output=True, text=True
    )
    assert produced.returncode == 0, produced.stdout + produced.stderr
    duration = json.loads(produced.stdout)["duration_s"]
    # The comment rounds to its digits: within half a unit of the last one printed.
    digits = len(str(t_f).split(".")[1])
    assert abs(duration - t_f) <= 0.5 * 10**-digits + 1e-12, (command, duration, t_f)


def test_the_readme_lists_every_shipped_robot():
    text = " ".join((ROOT / "README.md").read_text().split())
    listed = text[text.index("Shipped robots (`robots/`") : text.index("Shipped tasks (")]
    shipped = sorted(path.stem for path in (ROOT / "robots").glob("*.yaml"))
    assert len(shipped) >= 11
    missing = [name for name in shipped if f"`{name}`" not in listed]
    assert not missing, missing


CHECKED_DOCS = [
    ROOT / "README.md",
    *(ROOT / "docs" / n for n in ("api.md", "examples.md", "reproduction.md")),
]


def test_a_version_the_docs_name_is_the_packages():
    # "redopt X.Y.Z" is a claim about the code the docs were measured with;
    # the older versions the docs name as history are written X.Y ("before 0.8").
    for doc in CHECKED_DOCS:
        named = set(re.findall(r"redopt (\d+\.\d+\.\d+)", doc.read_text()))
        assert named <= {redopt.__version__}, (doc.name, named)
    versions = [b for b in MARKED if b.command == "python docs/scripts/versions.py"]
    assert {b.doc.name for b in versions} >= {"examples.md", "reproduction.md"}
    assert all(b.text.split()[1] == redopt.__version__ for b in versions)
