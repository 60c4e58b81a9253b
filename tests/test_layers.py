"""The layering of docs/architecture.md, held by import-linter's contracts (pyproject.toml).

import-linter reads every import, those inside functions included, and
checks indirect chains too: a module may import only from the layers below
its own, and no package's modules import each other in a circle.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT


def _lint(root, package_parent) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(package_parent)}
    script = Path(sys.executable).with_name("lint-imports")  # import-linter's command
    command = [str(script), "--no-cache", "--config"]
    return subprocess.run(
        [*command, str(root / "pyproject.toml")],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_the_package_keeps_its_layers_and_has_no_circles():
    result = _lint(ROOT, ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "2 kept, 0 broken" in result.stdout


def test_an_import_up_the_layers_breaks_the_contract(tmp_path):
    """The check can fail: the timing layer importing the planner is refused."""
    shutil.copytree(ROOT / "redopt", tmp_path / "redopt", ignore=shutil.ignore_patterns("*.pyc"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    law = tmp_path / "redopt" / "timing" / "law.py"
    # A function-level import: hidden from a reader, not from the contract.
    law.write_text(law.read_text() + "\n\ndef _up():\n    from redopt import planner  # noqa\n")
    result = _lint(tmp_path, tmp_path)
    assert result.returncode != 0
    assert "redopt's layers BROKEN" in result.stdout
    assert "redopt.timing.law -> redopt.planner" in result.stdout
