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


def test_disk_cache_is_pruned_past_its_cap(tmp_path, monkeypatch):
    monkeypatch.setenv("REDOPT_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(cache, "_MEMORY", {})
    monkeypatch.setattr(cache, "MAX_CACHE_BYTES", 3000)
    x = ca.SX.sym("x")
    for power in range(12):
        cache.cached_function(("power", power), lambda p=power: ca.Function("f", [x], [x**p]))
    files = list(cache.cache_folder().glob("*.casadi"))
    assert 0 < len(files) < 12
    assert sum(f.stat().st_size for f in files) <= 3000
