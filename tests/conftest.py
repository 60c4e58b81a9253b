import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

from redopt.config import load_robot, load_task

# Compiled scheme functions go to a cache of this test session, not the user's.
# The workers of one xdist run share it (the cache is safe across processes),
# so each symbolic function is built once per run, not once per worker.
_RUN = os.environ.get("PYTEST_XDIST_TESTRUNUID")
if _RUN:
    _CACHE = Path(tempfile.gettempdir()) / f"redopt-test-cache-{_RUN}"
    _CACHE.mkdir(exist_ok=True)
    os.environ["REDOPT_CACHE_DIR"] = str(_CACHE)
else:
    os.environ["REDOPT_CACHE_DIR"] = tempfile.mkdtemp(prefix="redopt-test-cache-")
# Compiling each 5+-joint robot's steps to C would cost the fresh cache about
# 90 s; the compiled step evaluates the same expression, which
# tests/test_cache.py checks (with REDOPT_COMPILE=auto), and .ci/run's batch
# plans the thesis tasks with it.
os.environ.setdefault("REDOPT_COMPILE", "off")

ROOT = Path(__file__).resolve().parents[1]
TASK_3R_LINE = ROOT / "tasks" / "thesis" / "ch2_3r_line.yaml"


def fast_few(values, fast, ids=None):
    """Parameters of which only ``fast`` run by default; the rest are marked slow.

    The default run (README) keeps a representative case of each test; .ci/run
    runs the rest with ``-m slow``, so every case still runs in CI.
    """
    names = [str(v) for v in values] if ids is None else ids
    return [
        pytest.param(value, id=name, marks=() if name in fast else pytest.mark.slow)
        for value, name in zip(values, names, strict=True)
    ]


@pytest.fixture(scope="session")
def planar3r():
    return load_robot(ROOT / "robots" / "planar3r.yaml")


@pytest.fixture(scope="session")
def line_problem():
    return load_task(TASK_3R_LINE)


@pytest.fixture
def rng():
    return np.random.default_rng(20181)


def tune_in_background(folder, *args, rows: int = 3):
    """`redopt tune TASK_3R_LINE ARGS --out folder` in its own process group, once it
    has written ``rows`` rows of grid.csv (or after 120 s)."""
    import csv
    import subprocess
    import sys
    import time

    command = [sys.executable, "-m", "redopt", "tune", str(TASK_3R_LINE), *map(str, args),
               "--out", str(folder)]  # fmt: skip
    process = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    deadline = time.time() + 120
    while time.time() < deadline:
        if (folder / "grid.csv").is_file():
            with (folder / "grid.csv").open() as handle:
                if len(list(csv.DictReader(handle))) >= rows:
                    break
        time.sleep(0.05)
    return process
