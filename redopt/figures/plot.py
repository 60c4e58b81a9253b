"""`redopt plot RESULT_DIR`: the figures of a result folder, whatever made it."""

from __future__ import annotations

import json
from pathlib import Path

from redopt.errors import InputError
from redopt.figures import plots
from redopt.figures.batch import batch_overview
from redopt.figures.data import read_csv, read_summary
from redopt.figures.index import write_index
from redopt.manifest import MANIFEST, verify_files

#: The numeric tables of result folders (grid.csv and batch.csv hold text too).
RESULT_TABLES = ("joint_path.csv", "phase.csv", "trajectory.csv", "timeseries.csv", "points.csv")


def plot_folder(folder: Path) -> list[Path]:
    """Draw every figure a result folder supports, and its index.html; the files written.

    Plan folders (summary.json, trajectory.csv): phase plane, normalized
    profiles, stroboscopic view. Simulation folders (timeseries.csv): norms,
    joint positions, Cartesian error, stroboscopic view. Comparison folders
    (compare.json): one figure over the methods, then each method's folder.
    Tuning folders (grid.csv): their heat maps and line plots are drawn by
    the tuning run; index.html shows them.

    Raises:
        InputError: ``folder`` is not a redopt result folder.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(f"{folder}: no such result folder.")
    # Every table is read before any figure is drawn: a damaged folder gets none.
    for checked in [folder, *(p.parent for p in folder.glob(f"*/{MANIFEST}"))]:
        verify_files(checked, [*RESULT_TABLES, "summary.json", "compare.json"])
    for table in folder.rglob("*.csv"):
        if table.name in RESULT_TABLES:
            read_csv(table)
    written: list[Path] = []
    if (folder / "compare.json").is_file():
        methods = plots.comparison_methods(folder)
        for method in methods:
            written += plot_folder(folder / method)
        if methods and (folder / methods[0] / "timeseries.csv").is_file():
            written.append(plots.simulation_comparison(folder, methods))
            title = f"{read_summary(folder / methods[0]).get('task')}: torque-control schemes"
        else:
            written += plots.plan_comparison(folder, methods)
            title = f"{read_summary(folder / methods[0]).get('task')}: global optimum vs two-step"
    elif (folder / "timeseries.csv").is_file():
        summary = read_summary(folder)
        written += plots.simulation_norms(folder, summary)
        written.append(plots.stroboscopic(folder, summary, "timeseries.csv"))
        title = f"{summary.get('task')}: {summary.get('method')} simulation"
    elif (folder / "summary.json").is_file():
        summary = read_summary(folder)
        written.append(plots.phase_plane(folder, summary))
        written.append(plots.normalized_profiles(folder, summary))
        written.append(plots.stroboscopic(folder, summary, "trajectory.csv"))
        title = f"{summary.get('task')}: {summary.get('method')} plan"
    elif (folder / "grid.csv").is_file():
        title = f"{folder.name}: {_sampler(folder)} search"
    elif (folder / "batch.json").is_file():
        written.append(batch_overview(folder))
        title = f"{folder.name}: batch"
    else:
        raise InputError(
            f"{folder}: not a redopt result folder (no summary.json, compare.json, grid.csv "
            "or batch.json)."
        )
    written = [path for path in written if path is not None]
    written.append(write_index(folder, title))
    return written


def _sampler(folder: Path) -> str:
    """The sampler a tune folder's best.json names (grid if none can be read)."""
    try:
        recorded = json.loads((folder / "best.json").read_text()).get("sampler")
    except (OSError, ValueError, AttributeError):
        recorded = None
    return recorded if isinstance(recorded, str) else "grid"
