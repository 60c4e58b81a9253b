"""The code base passes ruff (lint and format), as the contributing rules ask."""

import subprocess
import sys

from tests.conftest import ROOT

TARGETS = ["redopt", "tests", "benchmarks", "docs/scripts"]


def ruff(*args):
    return subprocess.run(
        [sys.executable, "-m", "ruff", *args, *TARGETS],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )


def test_ruff_check():
    result = ruff("check")
    assert result.returncode == 0, result.stdout + result.stderr


def test_ruff_format():
    result = ruff("format", "--check")
    assert result.returncode == 0, result.stdout + result.stderr


def test_every_subpackage_is_installed():
    """pyproject.toml lists packages by hand: a new one left out would be missing
    from a non-editable install (`pip install .`) while the tests, run from the
    source tree, still pass."""
    import tomllib

    listed = set(
        tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]
    )
    found = {
        ".".join(path.parent.relative_to(ROOT).parts)
        for path in (ROOT / "redopt").rglob("__init__.py")
    }
    assert found <= listed, sorted(found - listed)
