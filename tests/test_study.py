"""`redopt tune --sampler tpe|random`: the space, budgets, resume, interrupts, errors."""

import csv
import json
import os
import signal
import sys
import threading

import matplotlib.image
import numpy as np
import optuna
import pytest
import yaml
from typer.testing import CliRunner

from redopt import api
from redopt.cli import app
from redopt.errors import InputError
from redopt.tuning import parse_values
from redopt.tuning import trials as study_trials
from redopt.tuning.space import space_of
from redopt.tuning.store import GridStore
from redopt.tuning.study import stage_budgets
from tests.conftest import TASK_3R_LINE, tune_in_background

runner = CliRunner()
#: Two stages on ACC, small: 4 x 3 then 5 points of the grid.
GRIDS = [
    "--stage",
    "planner.acc.gamma=0.6:1.2:0.2 planner.acc.D=0,0.5,1",
    "--stage",
    "planner.acc.delta2=0.1:0.5:0.1",
    "--set",
    "topp.gridpoints=null",
]  # fmt: skip  (TOPP on the 1001 samples: fast)


def read_rows(folder):
    with (folder / "grid.csv").open() as handle:
        return list(csv.DictReader(handle))


def tune(folder, *args):
    return runner.invoke(
        app, ["tune", str(TASK_3R_LINE), "-m", "acc", *GRIDS, "--out", str(folder), *args]
    )


def trials_of(folder, name):
    study = optuna.load_study(study_name=name, storage=f"sqlite:///{folder / 'study.db'}")
    return study.get_trials(deepcopy=False)


def test_space_of_the_spec_forms():
    stage = [
        ("a", parse_values("0.1:2:0.1")),
        ("b", parse_values("log:10:100000:9")),
        ("c", parse_values("0,0.25,5")),
        ("d", parse_values("2:10:2")),
        ("e", parse_values("1:0:-0.25")),
    ]
    a, b, c, d, e = space_of([stage])
    assert (a.form, a.low, a.high) == ("float", 0.1, 2.0)
    assert (b.form, b.low, b.high) == ("log", 10.0, 100000.0)
    assert (c.form, c.choices) == ("categorical", (0.0, 0.25, 5.0))
    assert (d.form, d.low, d.high, d.step) == ("int", 2, 10, 2)
    assert (e.form, e.low, e.high) == ("float", 0.0, 1.0)
    assert b.distribution().log and d.distribution().step == 2


def test_stage_budgets_follow_the_grid_sizes():
    stages = [[("a", list(range(20))), ("b", list(range(6)))], [("c", list(range(180)))]]
    assert stage_budgets(stages, 100) == [40, 60]
    assert stage_budgets(stages, 2) == [1, 1]
    with pytest.raises(InputError, match="at least one per stage"):
        stage_budgets(stages, 1)


def test_tpe_writes_the_grid_files_and_resumes_with_more_trials(tmp_path):
    folder = tmp_path / "tpe"
    result = tune(folder, "--sampler", "tpe", "--trials", "7", "--seed", "3")
    assert result.exit_code == 0, result.output
    rows = read_rows(folder)
    # 12 : 5 grid points split 7 trials as 4 : 3.
    assert sorted(row["stage"] for row in rows) == ["1"] * 4 + ["2"] * 3
    assert [row["stage"] for row in rows][:4] == ["1"] * 4
    gammas = [float(row["planner.acc.gamma"]) for row in rows if row["stage"] == "1"]
    assert all(0.6 <= g <= 1.2 for g in gammas) and len(set(gammas)) == 4
    best = json.loads((folder / "best.json").read_text())
    assert best["sampler"] == "tpe" and best["trials_per_stage"] == [4, 3]
    feasible = [float(r["duration_s"]) for r in rows if r["status"] == "ok"]
    assert best["best"]["value"] == min(feasible)
    # Stage 2 ran with stage 1's best gamma and D fixed.
    stage1_best = min(
        (r for r in rows if r["stage"] == "1" and r["status"] == "ok"),
        key=lambda r: float(r["duration_s"]),
    )
    for row in rows[4:]:
        assert row["planner.acc.gamma"] == stage1_best["planner.acc.gamma"]
    # best.yaml plans to the best value.
    source = api.read_task(folder / "best.yaml")
    assert source.data["topp"]["gridpoints"] is None
    planned = api.plan(source.build())
    assert planned.duration_s == pytest.approx(best["best"]["value"], rel=1e-9)
    assert yaml.safe_load((folder / "best.yaml").read_text())["planner"]["method"] == "acc"
    # The same command with more trials evaluates only the new ones.
    result = tune(folder, "--sampler", "tpe", "--trials", "10", "--seed", "3")
    assert result.exit_code == 0, result.output
    assert "3 evaluated" in result.output  # 10 trials split 7 : 3, so stage 1 gets 3 more
    stage1 = trials_of(folder, "ch2_3r_line-tpe-stage1")
    assert len(stage1) == 7 and all(t.state.name in ("COMPLETE", "FAIL") for t in stage1)
    assert len(read_rows(folder)) == 10
    # Its figure: each trial's objective and the best so far; the page names the sampler.
    image = matplotlib.image.imread(folder / "trials.png")
    assert float(np.var(image[..., :3])) > 1e-3
    assert runner.invoke(app, ["plot", str(folder)]).exit_code == 0
    assert "<title>tpe: tpe search</title>" in (folder / "index.html").read_text()
    # The study names its objective (optuna-dashboard's axis, not "Objective 0").
    storage = f"sqlite:///{folder / 'study.db'}"
    assert optuna.load_study(study_name="ch2_3r_line-tpe-stage1", storage=storage).metric_names == [
        "duration_s"
    ]


@pytest.mark.slow
def test_one_stage_is_one_study_of_all_its_fields(tmp_path):
    folder = tmp_path / "random"
    result = runner.invoke(
        app,
        ["tune", str(TASK_3R_LINE), "-m", "pgv", "--grid", "planner.pgv.delta=0:0.01:0.001",
         "--sampler", "random", "--trials", "4", "--seed", "0", "--out", str(folder)],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    trials = trials_of(folder, "ch2_3r_line-random")
    assert len(trials) == 4 and {t.state.name for t in trials} == {"COMPLETE"}
    assert sorted(t.value for t in trials) == sorted(
        float(r["duration_s"]) for r in read_rows(folder)
    )


def _interrupted(folder, trials):
    """A TPE search of ``trials`` in the background, once it has written 3 rows."""
    return tune_in_background(
        folder, "-m", "acc", *GRIDS, "--sampler", "tpe", "--trials", trials, "--seed", 1,
        "--jobs", 2,
    )  # fmt: skip


def evaluated_rows(folder):
    return [row for row in read_rows(folder) if row["status"] != "interrupted"]


@pytest.mark.slow
@pytest.mark.parametrize(
    "stop,code,how",
    [(signal.SIGINT, 130, "interrupted"), (signal.SIGTERM, 143, "terminated (SIGTERM)")],
)
def test_a_stopped_run_settles_its_trials_and_the_same_command_resumes(tmp_path, stop, code, how):
    folder = tmp_path / "tpe"
    process = _interrupted(folder, 16)
    os.killpg(process.pid, stop)
    _, err = process.communicate(timeout=60)
    assert process.returncode == code, err
    assert "the study's storage; run the same command again to resume" in " ".join(err.split())
    assert "Traceback" not in err
    before = len(evaluated_rows(folder))
    assert 3 <= before < 16
    # Nothing is left running in the storage. The trials under way are failed
    # without a status (not counted), say what stopped them, and have a row.
    stage1 = trials_of(folder, "ch2_3r_line-tpe-stage1")
    assert all(t.state.name != "RUNNING" for t in stage1)
    stopped = [t for t in stage1 if "redopt_interrupted_by" in t.user_attrs]
    assert stopped and all(t.state.name == "FAIL" for t in stopped)
    assert all(t.user_attrs["redopt_interrupted_by"] == how for t in stopped)
    assert all("redopt_status" not in t.user_attrs for t in stopped)
    marked = [row for row in read_rows(folder) if row["status"] == "interrupted"]
    assert {row["task_hash"] for row in marked} == {
        t.user_attrs["redopt_task_hash"] for t in stopped
    }
    assert all(f"the run was {how} during this trial" in row["message"] for row in marked)
    result = tune(folder, "--sampler", "tpe", "--trials", "16", "--seed", "1")
    assert result.exit_code == 0, result.output
    rows = evaluated_rows(folder)
    assert len(rows) == 16 and f"{16 - before} evaluated" in result.output
    assert len({row["task_hash"] for row in rows}) == 16


@pytest.mark.slow
def test_a_killed_run_s_trials_are_settled_by_the_next(tmp_path):
    folder = tmp_path / "tpe"
    process = _interrupted(folder, 16)
    os.killpg(process.pid, signal.SIGKILL)
    process.communicate(timeout=60)
    before = len(evaluated_rows(folder))
    result = tune(folder, "--sampler", "tpe", "--trials", "16", "--seed", "1")
    assert result.exit_code == 0, result.output
    for stage in (1, 2):
        trials = trials_of(folder, f"ch2_3r_line-tpe-stage{stage}")
        assert all(t.state.name != "RUNNING" for t in trials)
    rows = read_rows(folder)
    assert len(rows) >= 16 and len(rows) - before >= 16 - before


def _study_with_running_trial(owner):
    study = optuna.create_study()
    trial = study.ask({"x": optuna.distributions.FloatDistribution(0.0, 1.0)})
    if owner is not None:
        trial.set_user_attr(study_trials.OWNER, owner)
    return study, trial


@pytest.mark.parametrize(
    ("owner", "state"),
    [
        ("DEAD", "FAIL"),  # a killed run's named trial
        (None, "FAIL"),  # asked by a run killed before it could name it
        ("LIVE", "RUNNING"),  # this run's: left to it
    ],
)
def test_settling_fails_a_killed_runs_trials_at_once_even_an_unnamed_one(
    tmp_path, monkeypatch, owner, state
):
    """A run resuming right after a kill settles every trial the killed run left
    running, also one it asked but had not named yet (waited for up to
    UNOWNED_STALE_S, then a killed run's); a live run's trial is left running."""
    monkeypatch.setattr(study_trials, "UNOWNED_STALE_S", 0.5)
    named = {"DEAD": f"{study_trials.this_owner().rpartition(':')[0]}:999999999",
             "LIVE": study_trials.this_owner(), None: None}[owner]  # fmt: skip
    study, trial = _study_with_running_trial(named)
    store = GridStore(tmp_path, ["x"], "duration_s")
    study_trials.settle_stale(study, {}, store)
    assert study.trials[trial.number].state.name == state


def test_settling_bounds_its_wait_by_this_hosts_clock(tmp_path, monkeypatch):
    """An unnamed trial stamped by a host whose clock runs an hour ahead is still
    settled after UNOWNED_STALE_S of this host's time, not an hour later."""
    import datetime
    import time

    monkeypatch.setattr(study_trials, "UNOWNED_STALE_S", 0.3)
    study = optuna.create_study()
    ahead = datetime.datetime.now() + datetime.timedelta(hours=1)
    study.add_trial(
        optuna.trial.FrozenTrial(
            number=0, state=optuna.trial.TrialState.RUNNING, value=None, datetime_start=ahead,
            datetime_complete=None, params={}, distributions={}, user_attrs={},
            system_attrs={}, intermediate_values={}, trial_id=0,
        )
    )  # fmt: skip
    store = GridStore(tmp_path, ["x"], "duration_s")
    start = time.monotonic()
    settling = threading.Thread(
        target=study_trials.settle_stale, args=(study, {}, store), daemon=True
    )
    settling.start()
    settling.join(timeout=5.0)
    assert not settling.is_alive() and time.monotonic() - start >= 0.3
    assert study.trials[0].state.name == "FAIL"


def test_settling_waits_for_a_trial_asked_just_now_to_be_named(tmp_path):
    """A trial another live run asked a moment ago has no owner yet: it is left to
    that run once named, not failed."""
    study, trial = _study_with_running_trial(None)
    # The other run names its trial 0.3 s later.
    timer = threading.Timer(
        0.3, trial.set_user_attr, (study_trials.OWNER, study_trials.this_owner())
    )
    timer.start()
    study_trials.settle_stale(study, {}, GridStore(tmp_path, ["x"], "duration_s"))
    timer.join()
    assert study.trials[trial.number].state.name == "RUNNING"


@pytest.mark.parametrize(
    "args,message",
    [
        (["--trials", "5"], "are for a sampled search: add --sampler tpe"),
        (["--sampler", "tpe"], "give the number of trials, e.g. --trials 100"),
        (["--sampler", "annealing", "--trials", "5"], "expected one of grid, tpe, random"),
        (["--sampler", "tpe", "--trials", "0"], "--trials 0: expected at least 1"),
        (["--sampler", "tpe", "--trials", "1"], "at least one per stage (2 stages)"),
        (["--sampler", "tpe", "--trials", "4", "--storage", "nosuch://x"], "cannot open an Optuna"),
        (
            ["--sampler", "tpe", "--trials", "4", "--storage", "sqlite:////nonexist/a/s.db"],
            "its folder",
        ),
    ],
)
def test_bad_sampler_options_exit_2(tmp_path, args, message):
    result = tune(tmp_path / "o", *args)
    assert result.exit_code == 2, result.output
    assert message in " ".join(result.output.split())
    assert "Traceback" not in result.output
    assert not (tmp_path / "o").exists()  # a rejected input creates nothing, lock included


@pytest.mark.slow
def test_a_study_of_another_space_is_refused(tmp_path):
    folder = tmp_path / "tpe"
    assert tune(folder, "--sampler", "random", "--trials", "2", "--seed", "0").exit_code == 0
    result = runner.invoke(
        app,
        ["tune", str(TASK_3R_LINE), "-m", "acc", "--stage", "planner.acc.gamma=0.5:1:0.1 "
         "planner.acc.D=0,0.5,1", "--stage", "planner.acc.delta2=0.1:0.5:0.1",
         "--sampler", "random", "--trials", "2", "--out", str(folder)],
    )  # fmt: skip
    assert result.exit_code == 2, result.output
    assert "was made for another task, space or objective" in " ".join(result.output.split())


def test_without_optuna_the_error_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "optuna", None)
    result = tune(tmp_path / "o", "--sampler", "tpe", "--trials", "4")
    assert result.exit_code == 2
    assert "pip install 'redopt[tune]'" in result.output
