"""Nothing lost, round 2: outputs never overwrite a result, results are checked when read.

The bad-input corpus (tests/bad_input/) holds each refused input; these tests
hold what takes more than one command: a refused export leaves a result that
still exports, a link is followed and kept, a killed export leaves no partial
file, a closed pipe ends quietly, runs sharing a study storage share its budget.
"""

import json
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from redopt.cli import app
from redopt.config.source import TaskSource
from redopt.errors import InputError
from redopt.manifest import MANIFEST, fingerprint, own, read_manifest, verify_files
from tests.conftest import TASK_3R_LINE

runner = CliRunner()


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture(scope="module")
def plan_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("plans") / "pgv"
    result = run("plan", TASK_3R_LINE, "-m", "pgv", "--out", folder, "-q")
    assert result.exit_code == 0, result.output
    return folder


def _contents(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


def test_the_manifest_records_every_file_and_its_writer(plan_folder):
    listed, records = read_manifest(plan_folder)
    assert listed == {"joint_path.csv", "phase.csv", "summary.json", "trajectory.csv"}
    for name in listed:
        record = records[name]
        assert record == fingerprint(plan_folder / name, "plan")
        lines = (plan_folder / name).read_bytes().count(b"\n")
        assert record["lines"] == lines and record["bytes"] == (plan_folder / name).stat().st_size


def test_an_edited_file_fails_verification_and_own_does_not_bless_it(tmp_path, plan_folder):
    folder = tmp_path / "copy"
    folder.mkdir()
    for name, data in _contents(plan_folder).items():
        (folder / name).write_bytes(data)
    (folder / MANIFEST).write_bytes((plan_folder / MANIFEST).read_bytes())
    verify_files(folder, ["summary.json", "phase.csv"])  # as written: passes
    text = (folder / "phase.csv").read_text()
    (folder / "phase.csv").write_text(text.replace("\n0,", "\n1,", 1))
    (folder / "extra.csv").write_text("x\n")
    own([folder / "extra.csv"], "export")  # adding a file keeps the old records
    with pytest.raises(InputError, match="phase.csv: has the same size .* other contents"):
        verify_files(folder, ["phase.csv"])
    (folder / "summary.json").unlink()
    with pytest.raises(InputError, match="missing, though the result's manifest lists it"):
        verify_files(folder, ["summary.json"])
    assert read_manifest(folder)[1]["extra.csv"]["by"] == "export"


def test_export_over_the_results_own_files_is_refused_and_the_result_still_exports(
    tmp_path, plan_folder
):
    before = _contents(plan_folder)
    for target in ("summary.json", "joint_path.csv"):
        result = run("export", plan_folder, "--rate", 100, "--out", plan_folder / target)
        assert result.exit_code == 2, result.output
    result = run("schema", "task", "--out", plan_folder / "summary.json", "--force")
    assert result.exit_code == 2 and "may not go into a result folder" in result.output
    assert _contents(plan_folder) == before
    out = tmp_path / "motion.csv"
    result = run("export", plan_folder, "--rate", 100, "--out", out)
    assert result.exit_code == 0, result.output
    assert out.read_text().startswith("t,")
    # Export again to the same file: the one redopt did not write by this rule is refused.
    assert run("export", plan_folder, "--rate", 100, "--out", out).exit_code == 2
    assert run("export", plan_folder, "--rate", 100, "--out", out, "--force").exit_code == 0


def test_an_export_default_file_is_the_exports_own_and_may_be_written_again(tmp_path):
    folder = tmp_path / "r"
    assert run("plan", TASK_3R_LINE, "-m", "pgv", "--out", folder, "-q").exit_code == 0
    for _ in range(2):
        result = run("export", folder, "--rate", 50)
        assert result.exit_code == 0, result.output
    assert read_manifest(folder)[1]["trajectory_50hz.csv"]["by"] == "export"
    verify_files(folder, ["summary.json", "trajectory_50hz.csv"])


def test_out_through_a_link_is_followed_and_the_link_stays(tmp_path):
    real = tmp_path / "real"
    assert run("plan", TASK_3R_LINE, "-m", "pgv", "--out", real, "-q").exit_code == 0
    link = tmp_path / "link"
    link.symlink_to(real)
    result = run("plan", TASK_3R_LINE, "-m", "wpv", "--out", link, "-q")
    assert result.exit_code == 0, result.output
    assert link.is_symlink() and json.loads((real / "summary.json").read_text())["method"] == "wpv"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link", "real"]  # nothing left behind


def test_a_result_is_never_written_inside_another(tmp_path, plan_folder):
    result = run("plan", TASK_3R_LINE, "-m", "pgv", "--out", plan_folder / "inner", "--force")
    assert result.exit_code == 2 and "inside the result folder" in result.output
    assert not (plan_folder / "inner").exists()


def _redopt(*args, **options):
    return subprocess.Popen(
        [sys.executable, "-m", "redopt", *map(str, args)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        **options,
    )


@pytest.mark.parametrize("args", [["schema", "task"], ["inspect", "ur10"]])
def test_a_closed_pipe_ends_quietly_with_its_documented_code(args):
    writer = _redopt(*args)
    writer.stdout.close()  # as `redopt ... | head` does once it has its lines
    code = writer.wait(timeout=60)
    stderr = writer.stderr.read().decode()
    assert code == 141, stderr
    assert "Traceback" not in stderr and "error" not in stderr


@pytest.mark.slow
def test_a_killed_export_never_leaves_a_partial_file(tmp_path, plan_folder):
    target = tmp_path / "motion.json"
    reference = run("export", plan_folder, "--rate", 2000, "-f", "json", "--out", tmp_path / "ref")
    assert reference.exit_code == 0
    complete = (tmp_path / "ref").read_bytes()
    generator = random.Random(7)
    outcomes = set()
    for _ in range(12):
        target.unlink(missing_ok=True)
        process = _redopt("export", plan_folder, "--rate", 2000, "-f", "json", "--out", target)
        time.sleep(generator.uniform(0.3, 2.5))
        process.send_signal(signal.SIGKILL)
        process.wait()
        if target.exists():
            assert target.read_bytes() == complete  # whole, or not there
        outcomes.add(target.exists())
        leftovers = [p for p in tmp_path.iterdir() if p.name.startswith(".")]
        for leftover in leftovers:  # a kill's staging file: hidden, removed by the next write
            assert ".redopt-" in leftover.name
    assert run("export", plan_folder, "--rate", 2000, "-f", "json", "--out", target,
               "--force").exit_code == 0  # fmt: skip
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    assert outcomes  # the loop ran


@pytest.mark.slow
def test_two_tunes_sharing_a_storage_evaluate_the_budget_once(tmp_path):
    optuna = pytest.importorskip("optuna")
    storage = f"sqlite:///{tmp_path / 'shared.db'}"
    grid = "planner.pgv.delta=0:0.02:0.0005"
    processes = [
        _redopt(
            "tune",
            TASK_3R_LINE,
            "-m",
            "pgv",
            "--grid",
            grid,
            "--sampler",
            "random",
            "--trials",
            8,
            "--storage",
            storage,
            "--out",
            tmp_path / name,
            "-q",
        )  # fmt: skip
        for name in ("a", "b")
    ]
    for process in processes:
        assert process.wait(timeout=600) == 0, process.stderr.read().decode()
    study = optuna.load_study(study_name="ch2_3r_line-random", storage=storage)
    counted = [t for t in study.trials if t.state.name == "COMPLETE"]
    assert len(counted) == 8
    rows = sum(len((tmp_path / n / "grid.csv").read_text().splitlines()) - 1 for n in "ab")
    assert rows == 8


def _task_in(folder, **fields):
    folder.mkdir(parents=True, exist_ok=True)
    data = yaml.safe_load(TASK_3R_LINE.read_text())
    data["robot"] = str(TASK_3R_LINE.parents[2] / "robots" / "planar3r.yaml")
    data.update(fields)
    path = folder / "task.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_a_written_output_is_relative_to_the_task_file_the_default_to_the_cwd(
    tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    written = _task_in(tmp_path / "project" / "tasks", output="runs/line")
    assert TaskSource.from_file(written).output_folder() == written.parent / "runs" / "line"
    default = _task_in(tmp_path / "elsewhere")
    assert TaskSource.from_file(default).output_folder() == Path("results") / "ch2_3r_line"
    result = run("plan", written, "-m", "pgv", "-q")
    assert result.exit_code == 0, result.output
    assert (written.parent / "runs" / "line" / "pgv" / "summary.json").is_file()
    assert not (tmp_path / "runs").exists()


def test_an_output_through_a_link_out_of_the_task_folder_is_refused(tmp_path):
    outside = tmp_path / "outside"
    outside.mkdir()
    task = _task_in(tmp_path / "tasks", output="escape/line")
    (task.parent / "escape").symlink_to(outside)
    with pytest.raises(InputError, match="leads out of the task file's folder"):
        TaskSource.from_file(task).output_folder()
    result = run("plan", task, "-m", "pgv", "-q")
    assert result.exit_code == 2 and "field 'output'" in result.output
    assert list(outside.iterdir()) == []
