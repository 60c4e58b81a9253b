"""Figures of a search: stage figures of a grid, and the trials of a sampled search.

A grid draws a heat map per two-axis stage and a line per one-axis stage; a
sampled search draws each trial's objective and the best so far.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from redopt.tuning.store import GridStore


def _cell(rows: list[dict[str, str]], objective: str, match: dict[str, str]) -> float | None:
    """The objective of the row with these parameter texts, NaN if infeasible, None if absent."""
    for row in reversed(rows):
        if all(row[key] == text for key, text in match.items()):
            try:
                value = float(row[objective])
            except ValueError:
                value = math.nan
            return value if row["status"] == "ok" and math.isfinite(value) else math.nan
    return None


def _text(value: Any) -> str:
    return repr(value) if isinstance(value, float) else str(value)


def _label(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def stage_figures(
    folder: Path,
    store: GridStore,
    stages: list[list[tuple[str, list[Any]]]],
    objective: str,
    name: str = "",
    fixed: list[dict[str, Any]] | None = None,
) -> list[Path]:
    """heatmap_stage<k>.png for two-axis stages, line_stage<k>.png for one-axis ones.

    Args:
        folder: The tuning folder.
        store: Its grid.csv.
        stages: The stages, as run.
        objective: The minimized field.
        name: The task's name, for the titles.
        fixed: Per stage, the values fixed by the stages before it.
    """
    import matplotlib

    from redopt.figures import style

    written = []
    for number, stage in enumerate(stages, start=1):
        rows = [row for row in store.rows if row["stage"] == str(number)]
        if not rows or len(stage) not in (1, 2):
            continue
        if len(stage) == 1:
            ((key, values),) = stage
            points = [(_label(v), _cell(rows, objective, {key: _text(v)})) for v in values]
            fig, ax = style.new()
            x = np.arange(len(points))
            y = np.array([np.nan if v is None else v for _, v in points], float)
            ax.plot(x, y, "o-", color="tab:blue", label="feasible")
            bad = [i for i, (_, v) in enumerate(points) if v is not None and math.isnan(v)]
            if bad:
                ax.plot(
                    bad,
                    np.full(len(bad), np.nanmin(y) if np.isfinite(y).any() else 0.0),
                    "x",
                    color="tab:red",
                    label="infeasible or failed",
                )
            ax.set_xticks(x, [p for p, _ in points], rotation=45, ha="right")
            ax.set_xlabel(key)
            ax.set_ylabel(objective)
            ax.set_title(f"{name} stage {number}: {objective} against {key}{_fixed(fixed, number)}")
            ax.legend()
            ax.grid(alpha=0.3)
            path = Path(folder) / f"line_stage{number}.png"
        else:
            (key_x, values_x), (key_y, values_y) = stage
            grid = np.full((len(values_y), len(values_x)), np.nan)
            missing = np.zeros_like(grid, bool)
            for j, vy in enumerate(values_y):
                for i, vx in enumerate(values_x):
                    value = _cell(rows, objective, {key_x: _text(vx), key_y: _text(vy)})
                    if value is None:
                        missing[j, i] = True
                    else:
                        grid[j, i] = value
            fig, ax = style.new()
            ax.grid(False)
            masked = np.ma.masked_invalid(grid)
            cmap = matplotlib.colormaps["viridis"].with_extremes(bad="lightgray")
            mesh = ax.pcolormesh(masked, cmap=cmap, shading="flat")
            fig.colorbar(mesh, ax=ax, label=objective)
            for j, i in zip(*np.nonzero(np.isnan(grid) & ~missing), strict=True):
                ax.plot(i + 0.5, j + 0.5, "x", color="tab:red", markersize=6)
            if np.isfinite(grid).any():
                j, i = np.unravel_index(np.nanargmin(grid), grid.shape)
                ax.plot(
                    i + 0.5,
                    j + 0.5,
                    "*",
                    color="white",
                    markersize=14,
                    markeredgecolor="black",
                    label=f"best {grid[j, i]:.4g}",
                )
                ax.legend(loc="upper right")
            ax.set_xticks(
                np.arange(len(values_x)) + 0.5,
                [_label(v) for v in values_x],
                rotation=45,
                ha="right",
            )
            ax.set_yticks(np.arange(len(values_y)) + 0.5, [_label(v) for v in values_y])
            ax.set_xlabel(key_x)
            ax.set_ylabel(key_y)
            ax.set_title(
                f"{name} stage {number}: {objective}{_fixed(fixed, number)}\n"
                "x: infeasible or failed; gray: not run"
            )
            path = Path(folder) / f"heatmap_stage{number}.png"
        written.append(style.save(fig, path))
    return written


def _fixed(fixed: list[dict[str, Any]] | None, number: int) -> str:
    values = (fixed or [])[number - 1] if fixed and len(fixed) >= number else {}
    if not values:
        return ""
    return " (" + ", ".join(f"{k} = {_label(v)}" for k, v in values.items()) + " fixed)"


def trials_figure(folder: Path, rows: list[dict[str, Any]], objective: str, name: str = "",
                  sampler: str = "") -> Path | None:  # fmt: skip
    """trials.png of a sampled search: each trial's objective, and the best so far.

    Args:
        folder: The tuning folder.
        rows: grid.csv's rows as :meth:`GridStore.all_parsed` reads them, in trial order.
        objective: The minimized field.
        name: The task's name, for the title.
        sampler: The sampler's name, for the title.
    """
    from redopt.figures import style

    if not rows:
        return None
    values = np.array([np.nan if r["value"] is None else r["value"] for r in rows], float)
    trial = np.arange(1, len(rows) + 1)
    fig, ax = style.new()
    for stage in sorted({r["stage"] for r in rows}):
        mine = np.array([r["stage"] == stage for r in rows])
        ax.plot(trial[mine], values[mine], "o", label=f"stage {stage}")
    running = np.fmin.accumulate(np.where(np.isnan(values), np.inf, values))
    shown = np.isfinite(running)
    if shown.any():
        ax.step(trial[shown], running[shown], where="post", color="black", label="best so far")
    failed = np.isnan(values)
    if failed.any() and np.isfinite(values).any():
        ax.plot(trial[failed], np.full(failed.sum(), np.nanmin(values)), "x", color="tab:red",
                label="infeasible or failed")  # fmt: skip
    ax.set_xlabel("trial")
    ax.set_ylabel(objective)
    ax.set_title(f"{name}: {objective} by trial ({sampler} search)")
    ax.legend()
    ax.grid(alpha=0.3)
    return style.save(fig, Path(folder) / "trials.png")
