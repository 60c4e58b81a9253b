"""One look for every figure: headless (Agg), labelled axes with units, atomic files."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

from redopt import catalog
from redopt.folders import clean_leftovers
from redopt.manifest import staging_name

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

#: Figure size [in] and resolution [dpi]: 960 x 640 pixels.
SIZE, DPI = (9.6, 6.4), 100


def new(rows: int = 1, columns: int = 1, **kwargs):
    """A figure of the standard size, and its axes."""
    plt.rcParams.update({"axes.grid": True, "grid.alpha": 0.3, "figure.autolayout": False})
    return plt.subplots(rows, columns, figsize=SIZE, dpi=DPI, **kwargs)


def save(fig, path: Path) -> Path:
    """Write ``fig`` to ``path`` (PNG) through a temporary file and a rename."""
    path = Path(path)
    fig.tight_layout()
    clean_leftovers(path)
    staging = staging_name(path)
    try:
        fig.savefig(staging, dpi=DPI, format="png")
        os.replace(staging, path)
    finally:
        plt.close(fig)
        staging.unlink(missing_ok=True)
    return path


def close(fig) -> None:
    """Discard a figure that is not saved."""
    plt.close(fig)


def color(method: str) -> str:
    """The colour of a method, from its registration (:mod:`redopt.catalog`)."""
    return catalog.color(method)
