"""Result folders: redopt replaces only what it wrote, atomically, and cleans up after kills."""

import errno
import json
import os
import random
import signal
import time

import pytest

import redopt
from redopt import folders
from redopt.errors import InputError
from redopt.folders import MANIFEST, OutputError
from tests.conftest import ROOT

THESIS = ROOT / "tasks" / "thesis"


@pytest.fixture(scope="module")
def planned():
    source = redopt.read_task(THESIS / "ch2_3r_line.yaml", method="pgv")
    problem = source.build()
    return source, problem, redopt.plan(problem)


@pytest.fixture(scope="module")
def simulated():
    source = redopt.read_task(THESIS / "ch3_3r_short.yaml")
    problem = source.build()
    return source, problem, redopt.simulate(problem)


def listing(folder):
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*"))


def write(folder, run, force=False):
    source, problem, result = run
    return redopt.write(folder, problem, result, source.path, force, source)


def test_a_new_folder_lists_every_file_it_holds_in_its_manifest(tmp_path, planned):
    folder = write(tmp_path / "r", planned)
    manifest = json.loads((folder / MANIFEST).read_text())
    assert sorted(manifest["files"]) == [f for f in listing(folder) if f != MANIFEST]
    assert {"summary.json", "trajectory.csv"} <= set(manifest["files"])


def test_a_result_folder_is_replaced_and_figures_drawn_later_are_its_own(tmp_path, planned):
    folder = write(tmp_path / "r", planned)
    redopt.api.draw(folder)
    assert (folder / "phase_plane.png").is_file()
    write(folder, planned)  # the figures were added to the manifest: no refusal
    assert not (folder / "phase_plane.png").exists()  # the old result is gone whole


def test_a_folder_redopt_did_not_write_is_refused_and_kept(tmp_path, planned):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("x")
    with pytest.raises(OutputError, match="not a redopt result folder"):
        write(folder, planned)
    assert listing(folder) == ["notes.txt"]


def test_files_added_to_a_result_folder_stop_its_replacement(tmp_path, planned):
    folder = write(tmp_path / "r", planned)
    (folder / "mine.txt").write_text("x")
    with pytest.raises(OutputError, match=r"files redopt did not write \(mine.txt\)"):
        write(folder, planned)
    assert (folder / "mine.txt").read_text() == "x"


def test_force_writes_next_to_other_files_and_deletes_only_its_own(tmp_path, planned):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("x")
    write(folder, planned, force=True)
    (folder / "joint_path.csv").unlink()
    (folder / "old_redopt_file.csv").write_text("1")
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest["files"].append("old_redopt_file.csv")  # as if an earlier run wrote it
    (folder / MANIFEST).write_text(json.dumps(manifest))
    write(folder, planned, force=True)
    assert (folder / "notes.txt").read_text() == "x"
    assert (folder / "joint_path.csv").is_file()
    assert not (folder / "old_redopt_file.csv").exists()
    assert "notes.txt" not in json.loads((folder / MANIFEST).read_text())["files"]


def test_the_task_file_inside_the_target_is_never_written_over(tmp_path, planned):
    source, problem, result = planned
    folder = tmp_path / "d"
    folder.mkdir()
    task = folder / "t.yaml"
    task.write_text(source.to_yaml())
    inside = redopt.read_task(task, method="pgv")
    with pytest.raises(OutputError, match="an input of this run"):
        redopt.write(folder, problem, result, task, False, inside)
    redopt.write(folder, problem, result, task, True, inside)
    assert task.read_text() == source.to_yaml()


def test_out_naming_a_file_is_an_input_error(tmp_path, planned):
    target = tmp_path / "f"
    target.write_text("keep")
    with pytest.raises(InputError, match="is a file"):
        write(target, planned)
    assert target.read_text() == "keep"


def test_a_read_only_place_is_an_input_error_and_leaves_nothing(tmp_path, planned, monkeypatch):
    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(folders.Path, "mkdir", read_only)
    with pytest.raises(OutputError, match="Read-only file system"):
        write(tmp_path / "r", planned)
    assert listing(tmp_path) == []


def test_the_current_folder_as_target_is_filled_in_place(tmp_path, planned, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write(tmp_path, planned)
    assert (tmp_path / "summary.json").is_file() and os.getcwd() == str(tmp_path)


def test_leftovers_of_killed_runs_are_removed_and_a_stranded_result_put_back(tmp_path):
    dead = 2**22 + 12345  # above pid_max on most systems: no such process
    target = tmp_path / "r"
    staging = tmp_path / f".r.redopt-{dead}-0a1b"
    staging.mkdir()
    (tmp_path / f".r.redopt-{dead}-0c0d.old").mkdir()
    (tmp_path / f".r.redopt-{dead}-0c0d.old" / "summary.json").write_text("{}")
    alive = tmp_path / f".r.redopt-{os.getpid()}-0e0f"
    alive.mkdir()
    legacy = tmp_path / ".r.ab12cd34"  # a staging folder of redopt 0.2
    legacy.mkdir()
    (legacy / "summary.json").write_text("{}")
    (tmp_path / f".r.old-{dead}").mkdir()
    users = tmp_path / ".r.zz12cd34"  # the same shape of name, but not redopt's
    users.mkdir()
    (users / "mine.txt").write_text("x")
    folders.clean_leftovers(target)
    assert not staging.exists() and not legacy.exists()
    assert not (tmp_path / f".r.old-{dead}").exists()
    assert (users / "mine.txt").read_text() == "x"
    assert (target / "summary.json").read_text() == "{}"  # the old result, back in place
    assert alive.exists()  # a running process's staging folder is left alone


def _kill_loop(tmp_path, run, tries=50):
    """Fork a writer, SIGKILL it 0-60 ms into its write; the target is whole every time."""
    target = tmp_path / "r"
    write(target, run)
    for _ in range(tries):
        ready, go = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: say when the write starts, then write
            os.close(ready)
            os.write(go, b"1")
            try:
                write(target, run)
            finally:
                os._exit(0)
        os.close(go)
        os.read(ready, 1)
        os.close(ready)
        time.sleep(random.uniform(0.0, 0.06))
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        manifest = json.loads((target / MANIFEST).read_text())
        assert sorted(manifest["files"]) == [f for f in listing(target) if f != MANIFEST]
        json.loads((target / "summary.json").read_text())
    write(target, run)  # the next run cleans what the killed ones left
    assert [p.name for p in tmp_path.iterdir()] == ["r"]


def test_killing_a_plan_write_leaves_the_old_or_the_new_result(tmp_path, planned):
    _kill_loop(tmp_path, planned)


def test_killing_a_simulation_write_leaves_the_old_or_the_new_result(tmp_path, simulated):
    _kill_loop(tmp_path, simulated)
