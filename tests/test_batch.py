"""`redopt batch`: every file it finds is a task, named by its path; regressions exit 1."""

import json

from typer.testing import CliRunner

from redopt.cli import app
from redopt.config.source import TaskSource
from tests.conftest import ROOT

runner = CliRunner()
THESIS = ROOT / "tasks" / "thesis"


def portable_copy(name, folder):
    """A shipped task written into ``folder`` with its references made absolute."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.yaml"
    path.write_text(TaskSource.from_file(THESIS / f"{name}.yaml").to_yaml())
    return path


def expectations(folder, names, change=None):
    expected = json.loads((THESIS / "expected.json").read_text())
    subset = {name: expected[name] for name in names}
    if change is not None:
        change(subset)
    path = folder / "expected.json"
    path.write_text(json.dumps(subset))
    return path


def run_batch(*args):
    result = runner.invoke(app, ["batch", *map(str, args), "-j", "2"])
    return result, " ".join(result.output.split())


def test_batch_exits_1_on_a_regression_and_0_otherwise(tmp_path):
    tasks = [portable_copy(name, tmp_path) for name in ("ch2_3r_line", "ch3_3r_short")]
    good = expectations(tmp_path, ["ch2_3r_line", "ch3_3r_short"])
    result, text = run_batch(*tasks, "--expect", good, "--out", tmp_path / "a")
    assert result.exit_code == 0, result.output
    assert "as expected" in text
    rows = json.loads((tmp_path / "a" / "batch.json").read_text())
    assert [row["name"] for row in rows] == ["ch2_3r_line", "ch3_3r_short"]

    def slower(subset):
        subset["ch3_3r_short"]["mean_torque_norm"]["value"] *= 1.01

    bad = expectations(tmp_path, ["ch2_3r_line", "ch3_3r_short"], slower)
    result, text = run_batch(*tasks, "--expect", bad, "--out", tmp_path / "b")
    assert result.exit_code == 1
    assert "regression" in text and "ch3_3r_short" in text and "mean_torque_norm" in text
    assert "ch2_3r_line:" not in text.split("regression:")[-1]


def test_a_broken_or_missing_expected_task_is_a_regression(tmp_path):
    portable_copy("ch2_3r_line", tmp_path)
    broken = tmp_path / "ch3_3r_short.yaml"
    broken.write_text("name: ch3_3r_short\nq0: [0, 1\n")  # cut off: malformed
    expected = expectations(tmp_path, ["ch2_3r_line", "ch3_3r_short"])
    data = json.loads(expected.read_text())
    data["gone"] = {"status": "ok"}
    expected.write_text(json.dumps(data))
    result, text = run_batch(tmp_path, "--expect", expected, "--out", tmp_path / "o")
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output
    rows = {r["name"]: r for r in json.loads((tmp_path / "o" / "batch.json").read_text())}
    assert rows["ch3_3r_short"]["status"] == "input_error"
    assert "malformed YAML at line 3" in rows["ch3_3r_short"]["message"]
    assert rows["ch2_3r_line"]["status"] == "ok"
    assert "gone: expected, but there is no task file" in text
    assert "ch3_3r_short: status input_error (expected ok)" in text
    # Selected alone, the good task passes, and the broken one is still read and reported.
    result, text = run_batch(
        tmp_path / "ch2_3r_line.yaml", "--expect", expected, "--out", tmp_path / "p"
    )
    assert result.exit_code == 1
    assert "ch3_3r_short: expected, but the task file is broken" in text


def test_every_file_found_is_a_row_and_names_are_relative_paths(tmp_path):
    portable_copy("ch2_3r_line", tmp_path / "a")
    portable_copy("ch2_3r_line", tmp_path / "b")  # the same task name in two folders
    (tmp_path / "a" / "latin1.yaml").write_bytes("name: caf\xe9\n".encode("latin-1"))
    (tmp_path / "a" / "notes.yaml").write_text("just: a mapping\n")
    (tmp_path / "robot.yaml").write_text((ROOT / "robots" / "planar3r.yaml").read_text())
    result, text = run_batch(tmp_path, "--out", tmp_path / "o")
    assert result.exit_code == 3, result.output
    assert "Traceback" not in result.output and "internal error" not in text
    rows = {r["name"]: r for r in json.loads((tmp_path / "o" / "batch.json").read_text())}
    assert sorted(rows) == ["a/ch2_3r_line", "a/latin1", "a/notes", "b/ch2_3r_line"]
    assert rows["a/ch2_3r_line"]["status"] == rows["b/ch2_3r_line"]["status"] == "ok"
    assert rows["a/latin1"]["status"] == "input_error"
    assert "not a UTF-8 text file" in rows["a/latin1"]["message"]
    assert rows["a/notes"]["status"] == "input_error"


def test_write_expected_follows_the_single_file_rule(tmp_path):
    task = portable_copy("ch2_3r_line", tmp_path)
    target = tmp_path / "expected.json"
    result, _ = run_batch(task, "--out", tmp_path / "out" / "batch", "--write-expected", target)
    assert result.exit_code == 0, result.output
    written = json.loads(target.read_text())
    assert written["ch2_3r_line"]["duration_s"]["value"] > 0
    target.write_text("{}\n")  # now a file redopt did not write: refused before the run
    result, text = run_batch(task, "--out", tmp_path / "again", "--write-expected", target)
    assert result.exit_code == 2 and "add --force" in text
    assert target.read_text() == "{}\n" and not (tmp_path / "again").exists()
    result, _ = run_batch(task, "--out", tmp_path / "again", "--write-expected", target, "--force")
    assert result.exit_code == 0 and json.loads(target.read_text()) == written


def _row(**figures):
    from redopt.runs.batch import BatchRow

    return BatchRow("t.yaml", "t", "plan", "ok", 0.0, figures)


def test_limit_ratios_may_fall_but_not_rise_and_margins_the_other_way():
    from redopt.runs.batch import EXPECTED, regressions

    spec = EXPECTED["plan"]
    expected = {
        "status": "ok",
        "max_torque_ratio": {"value": 1.0, **spec["max_torque_ratio"]},
        "min_range_margin_rad": {"value": 0.3, **spec["min_range_margin_rad"]},
        "duration_s": {"value": 0.5, **spec["duration_s"]},
    }
    assert regressions(_row(max_torque_ratio=0.95, min_range_margin_rad=0.4, duration_s=0.5),
                       expected) == []  # fmt: skip
    assert regressions(_row(max_torque_ratio=1.00009, min_range_margin_rad=0.29991,
                            duration_s=0.5), expected) == []  # fmt: skip
    # Just beyond the allowance: 2e-4 over.
    found = regressions(_row(max_torque_ratio=1.0002, min_range_margin_rad=0.3, duration_s=0.5),
                        expected)  # fmt: skip
    assert found == ["max_torque_ratio = 1.0002, expected at most 1 + 0.0001"]
    # A TOPP 0.19 % over its torque limits: within the check's 1 %, not within the pin.
    found = regressions(_row(max_torque_ratio=1.0019, min_range_margin_rad=0.3, duration_s=0.5),
                        expected)  # fmt: skip
    assert found == ["max_torque_ratio = 1.0019, expected at most 1 + 0.0001"]
    found = regressions(_row(max_torque_ratio=1.0, min_range_margin_rad=0.2998, duration_s=0.5),
                        expected)  # fmt: skip
    assert found == ["min_range_margin_rad = 0.2998, expected at least 0.3 - 0.0001"]
    # t_f both ways at 0.1 %.
    assert regressions(_row(max_torque_ratio=1.0, min_range_margin_rad=0.3, duration_s=0.4994),
                       expected) == ["duration_s = 0.4994, expected 0.5 +- 0.0005"]  # fmt: skip


def test_no_pinned_figure_of_the_shipped_expectations_can_move_by_more_than_0_1_percent():
    expected = json.loads((THESIS / "expected.json").read_text())
    assert len(expected) == 34
    for name, entry in expected.items():
        assert entry["status"] == "ok", name
        for figure, spec in entry.items():
            if figure == "status" or "rise" in spec or "fall" in spec:
                continue
            tolerance = max(spec["rel"] * abs(spec["value"]), spec["abs"])
            assert tolerance <= 1e-3 * abs(spec["value"]) + 1e-9, (name, figure)
        kind = "plan" if "duration_s" in entry else "simulate"
        ratios = {"plan": ("max_torque_ratio",), "simulate": ("max_torque_ratio",)}[kind]
        assert all(spec in entry for spec in ratios), name
