"""The figure of a batch folder: each task's outcome, wall time and nearness to its limits."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from redopt.errors import InputError
from redopt.figures import style

#: Bar colours by outcome: as expected (or ok), a regression, a failed run.
OUTCOME_COLORS = {"ok": "tab:green", "regression": "tab:orange", "failed": "tab:red"}


def _outcome(row: dict) -> str:
    if row.get("status") != "ok":
        return "failed"
    return "regression" if row.get("regressions") else "ok"


def batch_overview(folder: Path) -> Path:
    """batch.png: wall time per task coloured by outcome; the plans' torque and velocity ratios.

    Raises:
        InputError: batch.json cannot be read as a batch's rows.
    """
    path = Path(folder) / "batch.json"
    try:
        rows = json.loads(path.read_text())
        names = [str(row["name"]) for row in rows]
        walls = [float(row.get("wall_s") or 0.0) for row in rows]
    except (OSError, ValueError, TypeError, KeyError, AttributeError):
        raise InputError(f"{path}: not a batch's rows; run `redopt batch` again.") from None
    plans = [row for row in rows if "max_torque_ratio" in (row.get("figures") or {})]
    fig, axes = style.new(1, 2 if plans else 1, squeeze=False)
    times = axes[0][0]
    places = np.arange(len(rows))[::-1]
    colors = [OUTCOME_COLORS[_outcome(row)] for row in rows]
    times.barh(places, walls, color=colors)
    times.set_yticks(places, names, fontsize=max(5, min(9, 300 // max(len(rows), 1))))
    times.set_xlabel("wall time [s]")
    counts = {kind: sum(_outcome(row) == kind for row in rows) for kind in OUTCOME_COLORS}
    times.set_title(
        f"{Path(folder).name}: {counts['ok']} as expected, {counts['regression']} regressions, "
        f"{counts['failed']} failed",
        fontsize=10,
    )
    if plans:
        ratios = axes[0][1]
        order = {row["name"]: place for row, place in zip(rows, places, strict=True)}
        y = [order[row["name"]] for row in plans]
        for key, marker, label in (
            ("max_torque_ratio", "o", "max |tau_i| / tau_i,max"),
            ("max_velocity_ratio", "s", "max |qd_i| / qd_i,max"),
        ):
            values = [row["figures"].get(key) for row in plans]
            shown = [(v, place) for v, place in zip(values, y, strict=True) if v is not None]
            if shown:
                ratios.plot(*zip(*shown, strict=True), marker, label=label, alpha=0.8)
        ratios.axvline(1.0, color="k", linestyle="--", linewidth=1)
        ratios.set_yticks(places, [""] * len(rows))
        ratios.set_ylim(times.get_ylim())
        # The plan check's ratios, to the limits as scaled by the task; an ok plan
        # holds those it applies, so above 1 is one it does not (a torque-only task).
        ratios.set_xlabel("largest ratio to the limits (plans; above 1: not applied)")
        ratios.legend(fontsize=8)
    return style.save(fig, Path(folder) / "batch.png")
