"""Parameter grids and batch runs: SPECs, resume, kills, best.yaml, Dask, regressions."""

import concurrent.futures.process
import csv
import json
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
from typer.testing import CliRunner

from redopt.cli import app
from redopt.config import load_task
from redopt.errors import InputError
from redopt.executor import run_all
from redopt.planner import plan
from redopt.tuning import Backend, parse_grid_option, parse_values, tune
from tests.conftest import TASK_3R_LINE, tune_in_background

runner = CliRunner()
PGV_GRID = [[("planner.pgv.delta", [0.0, 0.001, 0.002, 0.005])]]


def read_rows(folder):
    with (folder / "grid.csv").open() as handle:
        return list(csv.DictReader(handle))


@pytest.mark.parametrize(
    "spec,values",
    [
        ("0.5,1,5", [0.5, 1.0, 5.0]),
        ("0:1:0.25", [0.0, 0.25, 0.5, 0.75, 1.0]),
        ("0:1:0.3", [0.0, 0.3, 0.6, 0.9]),  # 1 is not on the grid
        ("0:0.3:0.1", [0.0, 0.1, 0.2, 0.3]),  # stop included despite rounding
        ("1:0:-0.5", [1.0, 0.5, 0.0]),
        ("log:10:1000:3", [10.0, 100.0, 1000.0]),
        ("pi/4,pi/2", [np.pi / 4, np.pi / 2]),
        ("pgv,wpv", ["pgv", "wpv"]),
        ([0, 2, 5], [0, 2, 5]),
    ],
)
def test_grid_specs(spec, values):
    np.testing.assert_allclose(
        [v for v in parse_values(spec) if not isinstance(v, str)],
        [v for v in values if not isinstance(v, str)],
        rtol=1e-12,
    )
    assert [v for v in parse_values(spec) if isinstance(v, str)] == [
        v for v in values if isinstance(v, str)
    ]


@pytest.mark.parametrize(
    "text,message",
    [
        ("planner.gamma", "expected KEY=SPEC"),
        ("planner.gamma=", "expected KEY=SPEC"),
        ("planner.gamma=0:1", "expected start:stop:step"),
        ("planner.gamma=0:1:0", "step must be non-zero"),
        ("planner.gamma=0:1:-0.1", "step must be non-zero"),
        ("planner.gamma=log:0:10:3", "needs start and stop > 0"),
        ("planner.gamma=log:1:10:x", "is not an integer"),
        ("planner.gamma=log:1:10", "expected log:start:stop:count"),
        ("planner.gamma=1,,2", "empty item"),
        ("planner.gamma=0:1e9:1e-3", "more than"),
    ],
)
def test_bad_grid_specs_are_input_errors(text, message):
    with pytest.raises(InputError, match=message):
        parse_grid_option(text)


def test_resume_skips_every_finished_evaluation(tmp_path):
    folder = tmp_path / "tune"
    first = tune(TASK_3R_LINE, PGV_GRID, folder, Backend("local", 2), "pgv")
    assert (first.evaluated, first.skipped) == (4, 0)
    again = tune(TASK_3R_LINE, PGV_GRID, folder, Backend("local", 2), "pgv")
    assert (again.evaluated, again.skipped) == (0, 4)
    wider = [[("planner.pgv.delta", [0.0, 0.001, 0.002, 0.005, 0.01])]]
    more = tune(TASK_3R_LINE, wider, folder, Backend("local", 1), "pgv")
    assert (more.evaluated, more.skipped) == (1, 4)
    assert len(read_rows(folder)) == 5
    assert again.best == first.best
    # Of the first four, Table 2.1's delta = 0.005 is best (0.5535 s); 0.01 beats it.
    assert first.best["values"] == {"planner.pgv.delta": 0.005}
    assert first.best["value"] == pytest.approx(0.5535, abs=1e-4)
    assert more.best["values"] == {"planner.pgv.delta": 0.01}
    assert more.best["value"] < first.best["value"]


def test_best_yaml_reproduces_the_best_row_exactly(tmp_path):
    folder = tmp_path / "tune"
    stages = [
        [("planner.acc.gamma", [1.1, 1.3]), ("planner.acc.D", [0.0, 0.5])],
        [("planner.acc.delta2", [0.1, 0.5])],
    ]
    matrix = {"planner.acc.q_gamma": "matrix", "topp.gridpoints": None}
    result = tune(TASK_3R_LINE, stages, folder, Backend("local", 2), "acc", overrides=matrix)
    # Stage 2's delta2 = 0.1 is the task's own value: that evaluation is stage 1's best,
    # found by its task hash and not run again.
    assert (result.evaluated, result.skipped) == (5, 1)
    best = json.loads((folder / "best.json").read_text())["best"]
    assert best["values"]["planner.acc.gamma"] == 1.3 and best["values"]["planner.acc.D"] == 0.0
    _, problem = load_task(folder / "best.yaml")
    assert problem.method == "acc"
    assert plan(problem).duration_s == best["value"]  # exactly
    rows = read_rows(folder)
    assert {row["stage"] for row in rows} == {"1", "2"}
    # Stage 2 ran with stage 1's best fixed.
    assert all(row["planner.acc.gamma"] == "1.3" for row in rows if row["stage"] == "2")
    png = folder / "heatmap_stage1.png"
    assert png.is_file() and png.stat().st_size > 10_000
    assert (folder / "line_stage2.png").is_file()


def test_infeasible_evaluations_are_recorded_and_never_win(tmp_path):
    folder = tmp_path / "tune"
    # delta = 0.5 per sample throws the arm off the path: status path_lost, no duration.
    grid = [[("planner.pgv.delta", [0.5, 0.0])]]
    result = tune(TASK_3R_LINE, grid, folder, Backend("local", 1), "pgv")
    rows = {row["planner.pgv.delta"]: row for row in read_rows(folder)}
    assert rows["0.5"]["status"] == "path_lost" and rows["0.5"]["duration_s"] == ""
    assert rows["0.0"]["status"] == "ok"
    assert result.best["values"] == {"planner.pgv.delta": 0.0}


def _tune_in_background(folder, grid, jobs):
    """`redopt tune` on PGV in its own process group, once it has written 3 rows."""
    return tune_in_background(folder, "-m", "pgv", "--grid", grid, "--jobs", jobs)


@pytest.mark.slow
def test_a_killed_run_leaves_a_csv_that_parses_and_resumes(tmp_path):
    folder = tmp_path / "tune"
    process = _tune_in_background(folder, "planner.pgv.delta=0:0.01:0.0005", 1)
    process.send_signal(signal.SIGKILL)
    process.communicate()
    # Its worker processes die with it (parent-death signal): no orphans left.
    deadline = time.time() + 10
    while time.time() < deadline and _processes_mentioning(str(folder)):
        time.sleep(0.1)
    assert not _processes_mentioning(str(folder))
    # A torn last line, as a kill in the middle of a write would leave.
    with (folder / "grid.csv").open("a") as handle:
        handle.write("1,0.0095,0.5")
    done = read_rows(folder)
    assert 3 <= len(done) < 21
    result = tune(
        TASK_3R_LINE,
        [[("planner.pgv.delta", parse_values("0:0.01:0.0005"))]],
        folder,
        Backend("local", 2),
        "pgv",
    )
    complete = [row for row in done if row["task_hash"]]
    assert result.skipped == len(complete) - (1 if complete[-1]["wall_s"] == "" else 0)
    assert result.evaluated + result.skipped == 21
    assert len(read_rows(folder)) == 21


def _processes_mentioning(text):
    """Live processes whose command line contains ``text`` (Linux /proc)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/cmdline", "rb") as handle:
                    if text.encode() in handle.read():
                        found.append(int(entry))
            except OSError:
                continue
    return found


def _crash_on_three(value):
    if value == 3:
        os._exit(7)
    return value * 10


def test_a_crashing_evaluation_is_recorded_and_the_others_go_on():
    results, crashes = {}, {}
    run_all(
        Backend("local", 2),
        _crash_on_three,
        [(k, (k,)) for k in range(6)],
        results.__setitem__,
        crashes.__setitem__,
    )
    assert set(crashes) == {3}
    assert results == {k: 10 * k for k in range(6) if k != 3}


def _refuse(key, result):
    raise InputError(f"result {key} refused")


def test_an_error_in_the_parent_stops_the_pool_and_its_manager_thread():
    # Left running, the pool's manager thread can close its wake-up pipe while
    # Python 3.11's exit hook writes to it: a traceback printed after a clean exit 2.
    with pytest.raises(InputError, match="refused"):
        run_all(Backend("local", 2), _crash_on_three, [(k, (k,)) for k in range(2)], _refuse, None)
    managers = [
        thread
        for thread in threading.enumerate()
        if isinstance(thread, concurrent.futures.process._ExecutorManagerThread)
    ]
    assert not any(thread.is_alive() for thread in managers)


@pytest.mark.slow
def test_dask_cluster_gives_the_rows_of_the_local_pool(tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
        dashboard_address=None,
    ) as cluster:  # fmt: skip
        remote = tune(
            TASK_3R_LINE, PGV_GRID, tmp_path / "dask",
            Backend("dask", 2, cluster.scheduler_address), "pgv",
        )  # fmt: skip
    local = tune(TASK_3R_LINE, PGV_GRID, tmp_path / "local", Backend("local", 2), "pgv")
    assert remote.evaluated == local.evaluated == 4

    def comparable(folder):
        return sorted(
            tuple(v for k, v in row.items() if k != "wall_s") for row in read_rows(folder)
        )

    assert comparable(tmp_path / "dask") == comparable(tmp_path / "local")


def test_tune_command_uses_the_task_tune_block(tmp_path):
    task = tmp_path / "task.yaml"
    task.write_text(
        f"extends: {TASK_3R_LINE}\nname: t\ntune:\n  method: pgv\n"
        "  stages:\n    - {planner.pgv.delta: [0, 0.005]}\n"
    )
    result = runner.invoke(app, ["tune", str(task), "--jobs", "1", "--out", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    assert "planner.pgv.delta=0.005" in result.output
    assert len(read_rows(tmp_path / "o")) == 2


@pytest.mark.parametrize(
    "args,message",
    [
        (["--grid", "planner.nope=1,2"], "nope"),
        (["--grid", "planner.pgv.delta=0:1"], "start:stop:step"),
        ([], "nothing to tune"),
        (["--grid", "planner.pgv.delta=0,1", "--backend", "dask"], "--scheduler"),
        (
            ["--grid", "planner.pgv.delta=0,0.005", "--objective", "nope"],
            "numeric fields: check_samples",
        ),
    ],
)
def test_tune_bad_input_exits_2(tmp_path, args, message):
    result = runner.invoke(
        app, ["tune", str(TASK_3R_LINE), "-m", "pgv", *args, "--out", str(tmp_path / "o")]
    )
    assert result.exit_code == 2, result.output
    assert message in " ".join(result.output.split())
    assert "Traceback" not in result.output


@pytest.mark.slow
def test_ctrl_c_exits_130_and_keeps_every_finished_row(tmp_path):
    folder = tmp_path / "tune"
    process = _tune_in_background(folder, "planner.pgv.delta=0:0.01:0.0002", 2)
    os.killpg(process.pid, signal.SIGINT)  # Ctrl-C reaches the whole foreground group
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    assert "run the same command again to resume" in " ".join(err.split()), err
    assert "Traceback" not in err, err
    rows = read_rows(folder)
    assert 3 <= len(rows) < 51 and all(row["task_hash"] for row in rows)


def _interrupted_tune(folder, delay):
    """A `redopt tune --jobs 2` interrupted (Ctrl-C) ``delay`` s after it began its grid."""
    command = [
        sys.executable, "-m", "redopt", "tune", str(TASK_3R_LINE), "-m", "pgv",
        "--grid", "planner.pgv.delta=0:0.02:0.0001", "--jobs", "2", "--out", str(folder),
    ]  # fmt: skip
    process = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    deadline = time.time() + 60
    while time.time() < deadline and not (folder / "grid.csv").is_file():
        time.sleep(0.01)
    time.sleep(delay)
    os.killpg(process.pid, signal.SIGINT)
    _, err = process.communicate(timeout=60)
    return process.returncode, err


@pytest.mark.slow
def test_ctrl_c_never_prints_a_traceback(tmp_path):
    from concurrent.futures import ThreadPoolExecutor

    delays = np.random.default_rng(0).uniform(0.0, 1.5, 30)
    with ThreadPoolExecutor(3) as pool:
        runs = list(pool.map(_interrupted_tune, [tmp_path / f"t{i}" for i in range(30)], delays))
    for (code, err), delay in zip(runs, delays, strict=True):
        assert code in (0, 130), (delay, err)  # 0: the grid finished before the signal
        assert "Traceback" not in err and "Exception ignored" not in err, (delay, err)
        assert "Fatal Python error" not in err, (delay, err)


def test_a_second_tune_on_a_held_folder_exits_2_naming_the_holder(tmp_path):
    from redopt.folders import FolderLock

    folder = tmp_path / "tune"
    with FolderLock(folder, "tune"):
        result = runner.invoke(
            app,
            ["tune", str(TASK_3R_LINE), "-m", "pgv", "--grid", "planner.pgv.delta=0,0.001"]
            + ["--out", str(folder)],
        )
    assert result.exit_code == 2, result.output
    assert f"(pid {os.getpid()}) is writing this folder" in " ".join(result.output.split())
    assert not (folder / "grid.csv").exists()
    result = runner.invoke(
        app,
        ["tune", str(TASK_3R_LINE), "-m", "pgv", "--grid", "planner.pgv.delta=0,0.001"]
        + ["--out", str(folder)],
    )
    assert result.exit_code == 0, result.output  # the lock ended with its holder
    assert len(read_rows(folder)) == 2


def test_a_grid_over_the_budget_is_refused_unless_allowed(tmp_path):
    grid = ["--grid", "planner.pgv.delta=0:1:0.0001", "--grid", "limits.torque_scale=0.5:1:0.05"]
    base = ["tune", str(TASK_3R_LINE), "-m", "pgv", *grid, "--out", str(tmp_path / "o")]
    result = runner.invoke(app, base)
    assert result.exit_code == 2
    assert "the grid has 110,011 points (stage 1: 10001 x 11)" in " ".join(result.output.split())
    assert not (tmp_path / "o").exists()
    with pytest.raises(InputError, match="at most 100 in one run"):
        tune(TASK_3R_LINE, [[("planner.pgv.delta", list(range(101)))]], tmp_path / "p",
             Backend("local", 1), method="pgv", max_points=100)  # fmt: skip


def test_a_best_value_on_the_edge_of_its_grid_is_noted(tmp_path):
    from redopt.tuning.tune import edge_warnings

    grid = [[("planner.pgv.delta", [0.0, 0.001, 0.002])]]
    result = tune(TASK_3R_LINE, grid, tmp_path / "t", Backend("local", 1), "pgv")
    assert result.best["values"] == {"planner.pgv.delta": 0.002}
    assert result.warnings == [
        "stage 1: the best planner.pgv.delta = 0.002 is the largest value of its grid "
        "[0, 0.002]; the optimum may lie beyond it, widen the grid"
    ]
    assert json.loads((tmp_path / "t" / "best.json").read_text())["warnings"] == result.warnings
    inside = [{"values": {"planner.acc.D": 0.5}}]
    assert edge_warnings([[("planner.acc.D", [0.0, 0.5, 1.0])]], inside) == []
    method = [{"values": {"planner.method": "wpv"}}]
    assert edge_warnings([[("planner.method", ["pgv", "wpv", "acc"])]], method) == []
