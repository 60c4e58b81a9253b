"""Compiled steps (redopt.compiled): built once, in the background or waited for, same results."""

import hashlib
import os
import subprocess
import sys
import time

import casadi as ca
import numpy as np
import pytest

from redopt import cache, compiled
from redopt.redundancy.scheme import CHUNK
from tests.conftest import ROOT

needs_cc = pytest.mark.skipif(compiled.compiler() is None, reason="no C compiler on this machine")


def _square_library():
    x = ca.SX.sym("x")
    square = ca.Function("square", [x], [x**2])
    return {"square": square, "squares": square.map(10)}


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("REDOPT_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(compiled, "_LOADED", {})
    monkeypatch.setattr(cache, "_MEMORY", {})
    return tmp_path


def _wait_until(condition, seconds=120.0):
    deadline = time.time() + seconds
    while not condition() and time.time() < deadline:
        time.sleep(0.1)
    return condition()


@needs_cc
def test_wait_mode_compiles_now_and_the_library_evaluates_its_functions(fresh_cache, monkeypatch):
    monkeypatch.setenv("REDOPT_COMPILE", "wait")
    before = len(compiled.COMPILED)
    functions = compiled.compiled_library(("squares",), _square_library)
    assert functions is not None and len(compiled.COMPILED) == before + 1
    assert functions["square"].is_a("External") and float(functions["square"](3.0)) == 9.0
    np.testing.assert_array_equal(np.asarray(functions["squares"](np.arange(10.0))).ravel(),
                                  np.arange(10.0) ** 2)  # fmt: skip
    assert not list(fresh_cache.glob("*/*.lock")) and not list(fresh_cache.glob("*/tmp*"))


@needs_cc
def test_auto_mode_builds_in_the_background_and_a_later_call_loads_it(fresh_cache, monkeypatch):
    monkeypatch.setenv("REDOPT_COMPILE", "auto")
    started = time.perf_counter()
    assert compiled.compiled_library(("squares",), _square_library) is None
    assert time.perf_counter() - started < 5.0  # the compiler did not run in the foreground
    folder = cache.cache_folder()
    # While the build runs nobody starts another: a call gets None (or the
    # library, if the compiler was quick), and never builds.
    calls = []
    compiled.compiled_library(("squares",), lambda: calls.append(1))
    assert not calls
    assert _wait_until(lambda: not list(folder.glob("*.lock")))
    assert len(list(folder.glob("*.so"))) == 1 and not list(folder.glob("tmp*"))
    functions = compiled.compiled_library(("squares",), lambda: calls.append(1))
    assert not calls and float(functions["square"](4.0)) == 16.0


@needs_cc
def test_a_dead_builders_lock_is_taken_over(fresh_cache, monkeypatch):
    monkeypatch.setenv("REDOPT_COMPILE", "wait")
    folder = cache.cache_folder()
    folder.mkdir(parents=True)
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.split()[0]  # fmt: skip
    key = ("squares",)
    digest = "lib" + hashlib.sha1(repr(("compiled", key)).encode()).hexdigest()
    (folder / f"{digest}.lock").write_text(f"{dead} {time.time()}\n")
    functions = compiled.compiled_library(key, _square_library)
    assert functions is not None and float(functions["square"](2.0)) == 4.0


SCRIPT = """
import casadi as ca
from redopt import compiled
x = ca.SX.sym("x")
square = ca.Function("square", [x], [x**2])
functions = compiled.compiled_library(("shared",), lambda: {"square": square})
print(len(compiled.COMPILED), float(functions["square"](5.0)))
"""


@needs_cc
def test_two_processes_needing_one_library_build_it_once(fresh_cache):
    environment = {**os.environ, "REDOPT_CACHE_DIR": str(fresh_cache), "REDOPT_COMPILE": "wait"}
    processes = [
        subprocess.Popen(
            [sys.executable, "-c", SCRIPT],
            cwd=ROOT,
            env=environment,
            stdout=subprocess.PIPE,
            text=True,
        )  # fmt: skip
        for _ in range(2)
    ]
    outputs = sorted(p.communicate(timeout=300)[0].split()[0] for p in processes)
    assert outputs == ["0", "1"]  # one built it, the other waited for it
    assert len(list(fresh_cache.glob("*/*.so"))) == 1


@needs_cc
def test_a_compiled_step_gives_the_same_joint_path(fresh_cache, monkeypatch):
    """The UR10's PGV step compiled to C, against CasADi's own evaluation of it."""
    from redopt.api import load_task
    from redopt.redundancy import SCHEMES

    # 1250 steps: 12 loops of CHUNK = 100 steps and 50 single steps.
    problem = load_task(
        ROOT / "tasks" / "thesis" / "ch2_ur10_line.yaml", ["planner.ds=0.0008"], "pgv"
    )
    q0 = problem.robot.move_to(problem.q0, problem.path.position(0.0))
    paths = {}
    for setting in ("off", "wait"):
        monkeypatch.setenv("REDOPT_COMPILE", setting)
        monkeypatch.setattr(compiled, "_LOADED", {})
        monkeypatch.setattr(cache, "_MEMORY", {})
        scheme = SCHEMES["pgv"](problem.robot, problem.params, joint_ranges=problem.joint_ranges)
        paths[setting] = scheme.resolve(problem.path, q0, problem.ds)
    assert "compile_wall_s" in paths["wait"].info
    assert "compile_wall_s" not in paths["off"].info
    assert (len(paths["wait"].s) - 1) % CHUNK == 50
    np.testing.assert_allclose(paths["wait"].q, paths["off"].q, rtol=0, atol=1e-12)


def test_off_compiles_nothing(fresh_cache, monkeypatch):
    monkeypatch.setenv("REDOPT_COMPILE", "off")
    calls = []
    assert compiled.compiled_library(("x",), lambda: calls.append(1)) is None
    assert not calls and not list(fresh_cache.glob("*/*.so"))


def test_an_unwritable_cache_folder_leaves_the_step_to_casadi(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("REDOPT_CACHE_DIR", str(blocker / "cache"))  # its parent is a file
    monkeypatch.setattr(compiled, "_LOADED", {})
    for mode in ("auto", "wait"):
        monkeypatch.setenv("REDOPT_COMPILE", mode)
        assert compiled.compiled_library(("squares",), _square_library) is None
