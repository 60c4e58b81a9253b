"""Figures: every shipped thesis task draws its PNGs, none blank, index.html consistent."""

import re

import matplotlib.image
import numpy as np
import pytest
from typer.testing import CliRunner

from redopt.cli import app
from redopt.config import load_simulation, load_task, task_kind
from redopt.figures import plot_folder
from redopt.output import write_plan, write_simulation
from redopt.planner import plan
from redopt.simulation import run_simulation
from tests.conftest import ROOT, fast_few

TASKS = sorted((ROOT / "tasks" / "thesis").rglob("*.yaml"))
#: Collocation tasks run coarse here: the figures, not the optimum, are under test.
COARSE = ["collocation.intervals=12", "collocation.starts=1", "collocation.refine=[]"]
PLAN_FIGURES = {"profiles.png", "stroboscopic.png"}
SIMULATION_FIGURES = {"norms.png", "joints.png", "error.png", "stroboscopic.png"}


def check_folder(folder, expected):
    written = {path.name for path in plot_folder(folder)}
    assert expected <= written, expected - written
    for png in folder.glob("*.png"):
        image = matplotlib.image.imread(png)
        assert image.shape[:2] == (640, 960), png.name
        assert float(np.var(image[..., :3])) > 1e-3, f"{png.name} is blank"
    index = (folder / "index.html").read_text()
    references = re.findall(r"(?:src|href)='([^']+)'", index)
    assert {p for p in references if p.endswith(".png")} == {p.name for p in folder.glob("*.png")}
    for reference in references:
        assert (folder / reference).is_file(), reference


@pytest.mark.parametrize(
    "path",
    fast_few(TASKS, {"ch2_3r_line", "ch3_3r_short", "ch2_3r_ptp_task2"}, [p.stem for p in TASKS]),
)
def test_every_shipped_thesis_task_draws_its_figures(path, tmp_path):
    folder = tmp_path / "result"
    if task_kind(path) == "simulate":
        _, problem = load_simulation(path)
        write_simulation(folder, problem, run_simulation(problem), path)
        check_folder(folder, SIMULATION_FIGURES)
        return
    _, problem = load_task(path)
    if problem.method == "collocation":
        _, problem = load_task(path, COARSE)
    result = plan(problem)
    write_plan(folder, problem, result, path)
    expected = set(PLAN_FIGURES)
    if result.timing is not None:
        expected.add("phase_plane.png")
    check_folder(folder, expected)


@pytest.mark.slow
def test_simulate_compare_and_plot_command(tmp_path):
    runner = CliRunner()
    task = ROOT / "tasks" / "thesis" / "ch3_3r_short.yaml"
    out = tmp_path / "all"
    result = runner.invoke(app, ["simulate", str(task), "--compare", "--plot", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert (out / "norms_compare.png").is_file()
    index = (out / "index.html").read_text()
    for method in ("mtn", "mtnd", "mbp", "mbpd"):
        assert f"{method}/index.html" in index
        assert (out / method / "norms.png").is_file()
    # `redopt plot` on a folder already written draws the same files again.
    again = runner.invoke(app, ["plot", str(out)])
    assert again.exit_code == 0, again.output


def test_plot_rejects_a_folder_that_is_no_result(tmp_path):
    result = CliRunner().invoke(app, ["plot", str(tmp_path)])
    assert result.exit_code == 2
    assert "not a redopt result folder" in result.output


def test_index_links_every_data_file_describes_every_figure_at_four_digits(tmp_path):
    from redopt.figures.index import write_index

    folder = tmp_path / "r"
    folder.mkdir()
    (folder / "summary.json").write_text(
        '{"status": "ok", "duration_s": 0.89912345678, "params": {"a": 1},'
        ' "q0": [0.123456789012, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0]}'
    )
    (folder / "trajectory.csv").write_text("t,q1\n0,0\n")
    (folder / ".redopt-result.json").write_text("{}")  # the manifest: not a result to read
    matplotlib.image.imsave(folder / "profiles.png", np.zeros((4, 4)))
    matplotlib.image.imsave(folder / "heatmap_stage2.png", np.zeros((4, 4)))
    index = (write_index(folder, "task")).read_text()
    links = set(re.findall(r"href='([^']+)'", index))
    assert links == {"summary.json", "trajectory.csv"}
    alts = dict(re.findall(r"<img src='([^']+)' alt='([^']+)'>", index))
    assert alts["profiles.png"].startswith("Joint velocities and torques over time")
    assert alts["heatmap_stage2.png"].endswith("(a heat map), stage 2")
    # Four significant digits (summary.json, linked, has every digit); no list is cut.
    assert "<td>0.8991</td>" in index and "[0.1235, 2.5, 3, " in index and ", 11]" in index
    assert "0.89912345678" not in index


def test_a_batch_folder_draws_its_overview(tmp_path):
    import json

    from redopt.errors import InputError
    from redopt.figures.batch import _outcome

    folder = tmp_path / "b"
    folder.mkdir()
    plan_figures = {"duration_s": 0.4, "max_torque_ratio": 1.0, "max_velocity_ratio": 0.7}
    rows = [
        {"name": "a", "kind": "plan", "status": "ok", "wall_s": 1.5, "figures": plan_figures,
         "regressions": []},
        {"name": "b", "kind": "plan", "status": "ok", "wall_s": 0.5, "figures": plan_figures,
         "regressions": ["duration_s 0.4 != 0.3"]},
        {"name": "c", "kind": "simulation", "status": "diverged", "wall_s": 2.0,
         "figures": {"mean_torque_norm": 3.0}, "regressions": []},
    ]  # fmt: skip
    assert [_outcome(row) for row in rows] == ["ok", "regression", "failed"]
    (folder / "batch.json").write_text(json.dumps(rows))
    written = {path.name for path in plot_folder(folder)}
    assert {"batch.png", "index.html"} <= written
    assert matplotlib.image.imread(folder / "batch.png").shape[:2] == (640, 960)
    assert "batch.png" in (folder / "index.html").read_text()
    (folder / "batch.json").write_text('{"not": "rows"}')
    with pytest.raises(InputError, match="not a batch's rows"):
        plot_folder(folder)
