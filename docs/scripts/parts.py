"""What the docs' table scripts share: numbers as the docs print them, and parts.

A script of docs/scripts/ that prints several of a doc's tables prints each
after a ``<!-- part: NAME -->`` line, which a doc's block names
(tests/doc_blocks.py); ``--part NAME ...`` prints only those.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

from redopt.api import load_task, plan


def small(error: float) -> str:
    """A path error [m]; below 1e-10 it is rounding, which differs between machines."""
    return "< 1e-10" if error < 1e-10 else f"{error:.1e}"


def duration(result) -> str:
    """A plan's t_f [s], or its status when it has none or is not ok (None: an input error)."""
    if result is None:
        return "input_error"
    if result.duration_s is None:
        return str(result.status)
    text = f"{result.duration_s:.4f}"
    return text if result.status == "ok" else f"{text} ({result.status})"


def print_parts(parts: dict[str, Callable[[], None]], description: str) -> None:
    """Print the parts named by ``--part`` (all by default), each after its mark."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--part", nargs="*", choices=sorted(parts), help="parts to print")
    for name in parser.parse_args().part or parts:
        print(f"<!-- part: {name} -->")
        parts[name]()


#: The broadest search the docs compare the default plan with: every warm
#: start, four initial barrier parameters, twice the intervals and refined.
BROAD_SEARCH = {
    "collocation.intervals": 100,
    "collocation.refine": [200],
    "collocation.barriers": [0.1, 0.01, 0.001, 0.0001],
}


def broad_search(task):
    """The path optimum of ``task`` found by :data:`BROAD_SEARCH` (a PlanResult)."""
    return plan(load_task(task, BROAD_SEARCH, method="collocation"))
