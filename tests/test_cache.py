import casadi as ca
import numpy as np

from redopt import cache


def test_functions_are_saved_reloaded_and_rebuilt_when_damaged(tmp_path, monkeypatch):
    monkeypatch.setenv("REDOPT_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(cache, "_MEMORY", {})
    builds = []

    def build():
        builds.append(1)
        x = ca.SX.sym("x")
        return ca.Function("square", [x], [x**2])

    first = cache.cached_function(("square",), build)
    saved = list(cache.cache_folder().glob("*.casadi"))
    assert len(saved) == 1 and len(builds) == 1
    monkeypatch.setattr(cache, "_MEMORY", {})
    again = cache.cached_function(("square",), build)
    assert len(builds) == 1  # loaded from disk
    assert float(again(3.0)) == float(first(3.0)) == 9.0
    saved[0].write_text("not a casadi function")
    monkeypatch.setattr(cache, "_MEMORY", {})
    rebuilt = cache.cached_function(("square",), build)
    assert len(builds) == 2 and float(rebuilt(2.0)) == 4.0


def test_disk_cache_can_be_turned_off(monkeypatch):
    monkeypatch.setenv("REDOPT_CACHE_DIR", "off")
    assert cache.cache_folder() is None


def test_plans_agree_with_and_without_the_disk_cache(tmp_path, monkeypatch, line_problem):
    from redopt.redundancy import SCHEMES

    _, problem = line_problem
    results = []
    for setting in (str(tmp_path), str(tmp_path), "off"):
        monkeypatch.setenv("REDOPT_CACHE_DIR", setting)
        monkeypatch.setattr(cache, "_MEMORY", {})
        scheme = SCHEMES[problem.method](problem.robot, problem.params)
        results.append(scheme.resolve(problem.path, problem.q0, problem.ds).q)
    np.testing.assert_array_equal(results[0], results[1])
    np.testing.assert_array_equal(results[0], results[2])


def test_disk_cache_stays_under_its_cap_after_100_builds(tmp_path, monkeypatch):
    """REDOPT_CACHE_MAX_MB caps every version's folder together; the newest file stays."""
    monkeypatch.setenv("REDOPT_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(cache, "_MEMORY", {})
    for setting, cap in (
        ("3", 3 * 2**20),
        ("0.05", 2**20),
        ("lots", 200 * 2**20),
        ("", 200 * 2**20),
    ):
        monkeypatch.setenv("REDOPT_CACHE_MAX_MB", setting)
        assert cache.cache_cap_bytes() == cap  # at least 1 MB; unreadable: the default
    monkeypatch.setattr(cache, "cache_cap_bytes", lambda: 50_000)
    old = tmp_path / "casadi-0.0-redopt-0.1"  # a folder of an older version
    old.mkdir()
    (old / "stale.casadi").write_bytes(b"x" * 20_000)
    x = ca.SX.sym("x")
    last = None
    for power in range(100):
        last = cache.cached_function(
            ("power", power), lambda p=power: ca.Function("f", [x], [x**p + ca.sin(x)])
        )
    files = list(tmp_path.glob("*/*.casadi"))
    assert 0 < len(files) < 100
    assert sum(f.stat().st_size for f in files) <= 50_000
    assert not (old / "stale.casadi").exists()  # older versions count, and go first
    assert float(last(1.0)) == 1.0 + np.sin(1.0)
    newest = max(cache.cache_folder().glob("*.casadi"), key=lambda f: f.stat().st_mtime)
    assert ca.Function.load(str(newest))(2.0) == 2.0**99 + np.sin(2.0)


def test_two_processes_building_at_once_both_succeed(tmp_path):
    """Concurrent processes share the folder: each builds, saves and prunes safely."""
    import os
    import subprocess
    import sys

    code = (
        "import casadi as ca\n"
        "from redopt import cache\n"
        "x = ca.SX.sym('x')\n"
        "for k in range(60):\n"
        "    key, build = ('shared', k % 20), lambda k=k: ca.Function('f', [x], [x * (k % 20)])\n"
        "    assert float(cache.cached_function(key, build)(2.0)) == 2.0 * (k % 20)\n"
        "print('ok')\n"
    )
    env = {**os.environ, "REDOPT_CACHE_DIR": str(tmp_path), "REDOPT_CACHE_MAX_MB": "1"}
    processes = [
        subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE, text=True)
        for _ in range(2)
    ]
    outputs = [p.communicate(timeout=120)[0] for p in processes]
    assert [p.returncode for p in processes] == [0, 0]
    assert outputs == ["ok\n", "ok\n"]
    assert not list(tmp_path.glob("*/*.tmp"))


def test_leftovers_of_killed_processes_are_removed(tmp_path):
    import os
    import time

    folder = tmp_path / "casadi-0.0-redopt-0.1"
    work, fresh = folder / "tmpabc", folder / "tmpnew"
    work.mkdir(parents=True)
    fresh.mkdir()
    (work / "lib.c").write_text("int f(void);")
    (folder / "x.tmp").write_bytes(b"")
    hours_ago = time.time() - 2 * cache.STALE_TEMPORARY_S
    for path in (work, folder / "x.tmp"):
        os.utime(path, (hours_ago, hours_ago))
    cache.prune(tmp_path)
    assert not work.exists() and not (folder / "x.tmp").exists()
    assert fresh.exists()  # another process may be compiling in it now
