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
