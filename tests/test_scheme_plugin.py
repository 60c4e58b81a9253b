"""A step-1 scheme is one file: added, it is everywhere; removed, it is nowhere.

The file declares its catalog line (``CATALOG = {...}``); the command
line's ``--method``, the task schema's ``planner.<name>`` section, tune grid
keys and the schemes' table of docs/files.md come from the registry. Tried on a copy of the
package, so that the tree the other tests use is not touched.
"""

import json
import os
import shutil
import subprocess
import sys

import pytest

from tests.conftest import ROOT

TOY = '''"""A toy scheme: PGV under another name, with its own parameter class."""

from dataclasses import dataclass

from redopt.redundancy.params import SchemeParams
from redopt.redundancy.pgv import PGV

CATALOG = {"class": "Toy", "params": "ToyParams", "help": "PGV renamed, for a test", "order": 9}


@dataclass(frozen=True)
class ToyParams(SchemeParams):
    """The toy's one parameter (PGV's gradient gain, per sample)."""

    delta: float = 0.0


class Toy(PGV):
    """PGV, registered as ``toy``."""

    name = "toy"
    Params = ToyParams
'''


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    root = tmp_path_factory.mktemp("tree")
    for name in ("redopt", "robots", "tasks", "docs"):
        shutil.copytree(ROOT / name, root / name, ignore=shutil.ignore_patterns("*.pyc"))
    return root


def _redopt(root, *args):
    env = {**os.environ, "PYTHONPATH": str(root), "COLUMNS": "200"}
    return subprocess.run(
        [sys.executable, "-m", "redopt", *args],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )


def _script(root, script) -> str:
    env = {**os.environ, "PYTHONPATH": str(root)}
    done = subprocess.run(
        [sys.executable, script], cwd=root, env=env, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.mark.slow
def test_a_scheme_file_is_the_whole_registration(tree, tmp_path):
    toy = tree / "redopt" / "redundancy" / "toy.py"
    toy.write_text(TOY)
    task = "tasks/thesis/ch2_3r_line.yaml"
    help_text = _redopt(tree, "plan", "-h").stdout
    assert "toy" in help_text
    schema = json.loads(_redopt(tree, "schema", "task").stdout)
    planner = schema["$defs"]["PlannerSpec"]["properties"]
    assert "toy" in planner and "toy" in json.dumps(planner["method"])
    planned = _redopt(tree, "plan", task, "-m", "toy", "--set", "planner.toy.delta=0.005", "--json")
    assert planned.returncode == 0, planned.stdout + planned.stderr
    summary = json.loads(planned.stdout)
    assert summary["status"] == "ok" and summary["method"] == "toy"
    assert summary["params"]["delta"] == 0.005
    # The toy is PGV: the same minimum time as PGV's with the same gain.
    pgv = json.loads(_redopt(tree, "plan", task, "-m", "pgv", "--json").stdout)
    assert summary["duration_s"] == pytest.approx(pgv["duration_s"], rel=1e-9)
    grid = [task, "-m", "toy", "--grid", "planner.toy.delta=0,0.005", "--out", str(tmp_path / "t")]
    tuned = _redopt(tree, "tune", *grid, "--json")
    assert tuned.returncode == 0, tuned.stdout + tuned.stderr
    assert json.loads(tuned.stdout)["best"]["values"]["planner.toy.delta"] == 0.005
    table = _script(tree, "docs/scripts/schemes_table.py")
    assert "| `toy` | PGV renamed, for a test | `delta` (0.0) |" in table
    # Removed, it is gone everywhere: an unknown method, no section.
    toy.unlink()
    assert "toy" not in _redopt(tree, "plan", "-h").stdout
    schema = json.loads(_redopt(tree, "schema", "task").stdout)
    assert "toy" not in schema["$defs"]["PlannerSpec"]["properties"]
    assert "`toy`" not in _script(tree, "docs/scripts/schemes_table.py")
    refused = _redopt(tree, "plan", task, "-m", "toy")
    assert refused.returncode == 2 and "toy" in refused.stderr
