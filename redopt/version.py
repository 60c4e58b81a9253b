"""The package's version: the one place it is written (pyproject.toml reads it from here).

A plain string rather than ``importlib.metadata``, whose import costs start-up
time (about 0.08 s) on every command.
"""

__version__ = "0.8.0"
