"""Figures of result folders: phase planes, profiles, stroboscopic views, norms, index.html."""

from redopt.figures.plot import plot_folder

__all__ = ["plot_folder"]
