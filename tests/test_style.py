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


#: A module a reader can hold in their head (docs/architecture.md).
MAX_MODULE_LINES = 400


def test_no_module_is_over_400_lines():
    sizes = {
        path.relative_to(ROOT): len(path.read_text().splitlines())
        for path in (ROOT / "redopt").rglob("*.py")
    }
    assert sizes, "no modules found"
    too_long = {str(path): lines for path, lines in sizes.items() if lines > MAX_MODULE_LINES}
    assert not too_long, f"split these by concept: {too_long}"
