"""Every name a task file or the command line can pick, and where its code is.

This module is the registry: a name maps to the class that implements it,
named as ``"module:attribute"`` and imported only when it is used. The
command line, the file schemas and the figures read names, help texts and
colours from here without importing any numerical code, so that adding a
scheme, a controller or a transcription is one file and one line below.
"""

from __future__ import annotations

import ast
import importlib
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Entry:
    """One registered name.

    Attributes:
        name: The name a file or option uses (``acc``).
        target: ``"module:attribute"`` of its implementation.
        help: One line for the command line's help and the docs.
        kind: For planner methods, the problem kind they solve.
        color: The method's colour in every figure.
        params: ``"module:attribute"`` of its parameter class, for the names
            whose parameters load without their implementation (step-1 schemes).
        section: ``"module:attribute"`` of the pydantic model of its task-file
            section (step-1 schemes; "" derives one from ``params``).
    """

    name: str
    target: str
    help: str
    kind: str = ""
    color: str = "tab:gray"
    params: str = ""
    section: str = ""

    def load(self) -> Any:
        """The implementation (imports its module)."""
        return _load(self.target)

    def load_params(self) -> Any:
        """The parameter class (``params``), or the implementation's ``Params``."""
        return _load(self.params) if self.params else self.load().Params

    def load_section(self) -> Any:
        """The pydantic model of its task-file section (``section``), or None to derive one."""
        return _load(self.section) if self.section else None


def _load(target: str) -> Any:
    module, _, attribute = target.partition(":")
    return getattr(importlib.import_module(module), attribute)


class Registry(Mapping[str, Any]):
    """Names to implementations, imported on first use; iterates in registration order."""

    def __init__(self, what: str, *entries: Entry) -> None:
        self.what = what
        self.entries = {entry.name: entry for entry in entries}
        self._loaded: dict[str, Any] = {}

    def __getitem__(self, name: str) -> Any:
        if name not in self._loaded:
            try:
                entry = self.entries[name]
            except KeyError:
                raise KeyError(
                    f"unknown {self.what} {name!r}; known: {', '.join(self.entries)}"
                ) from None
            self._loaded[name] = entry.load()
        return self._loaded[name]

    def __contains__(self, name: object) -> bool:
        # Mapping's default would import the implementation to answer.
        return name in self.entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.entries)

    def __len__(self) -> int:
        return len(self.entries)

    def names(self, kind: str | None = None) -> tuple[str, ...]:
        """The registered names (of one problem ``kind`` if given)."""
        return tuple(e.name for e in self.entries.values() if kind is None or e.kind == kind)

    def choices(self, kind: str | None = None) -> str:
        """``a | b | c``, for help texts and messages."""
        return " | ".join(self.names(kind))


#: Problem kinds: what a task file describes, and how it is built and run.
PATH_TASK, POINT_TO_POINT, SIMULATION = "path", "point_to_point", "simulation"


def scheme_entries(folder: Path = Path(__file__).parent / "redundancy") -> list[Entry]:
    """The step-1 schemes: every module of ``folder`` with a ``CATALOG`` line, in its order.

    A scheme is one file: its module declares ``CATALOG = {"class": ..., "help":
    ..., ...}`` (a literal, read here with :mod:`ast`, so that listing the
    schemes imports none of them); removing the file removes the scheme
    everywhere: ``--method``, the task schema's ``planner.<name>``, tune
    grids and the docs table (docs/architecture.md, "Where to add things").
    """
    found = []
    for path in sorted(folder.glob("*.py")):
        line = _catalog_literal(path.read_text())
        if line is None:
            continue
        module = f"redopt.redundancy.{path.stem}"
        params = line.get("params", "Params")
        entry = Entry(
            path.stem,
            f"{module}:{line['class']}",
            line["help"],
            PATH_TASK,
            line.get("color", "tab:gray"),
            params=params if ":" in params else f"{module}:{params}",
            section=line.get("section", ""),
        )
        found.append((line.get("order", 100), path.stem, entry))
    return [entry for _, _, entry in sorted(found)]


def _catalog_literal(text: str) -> dict | None:
    """A module's top-level ``CATALOG = {...}`` literal, or None if it has none.

    Only that statement is parsed (its first lines that parse), not the whole
    module: every command lists the schemes at start-up.
    """
    start = re.search(r"^CATALOG = ", text, re.MULTILINE)
    if start is None:
        return None
    lines = text[start.start() :].splitlines()
    for end in range(1, len(lines) + 1):
        try:
            statement = ast.parse("\n".join(lines[:end])).body[0]
        except SyntaxError:
            continue
        return ast.literal_eval(statement.value)
    return None


#: ``planner.method``: step-1 schemes (path tasks) and the point-to-point solver.
PLANNERS = Registry(
    "planner method",
    *scheme_entries(),
    Entry(
        "auto",
        "redopt.planner:default_plan",
        "the path optimum seeded by PGV, WPV and ACC (each with its section's parameters), "
        "or the fastest of their plans if the optimum does not pass or is slower",
        PATH_TASK,
        "tab:brown",
    ),
    Entry(
        "collocation",
        "redopt.collocation.plan:solve",
        "minimum time by direct collocation: point-to-point (eq. 2.31), or along a path "
        "with the joint path free (the path optimum)",
        POINT_TO_POINT,
        "black",
    ),
)

#: The step-1 schemes alone (the planners with a parameter class): name -> RedundancyScheme.
SCHEMES = Registry(
    "redundancy scheme",
    *(e for e in PLANNERS.entries.values() if e.kind == PATH_TASK and e.params),
)

#: ``simulation.method``: torque controllers of Chapter 3, name -> TorqueController subclass.
CONTROLLERS = Registry(
    "controller",
    Entry("mtn", "redopt.control.mtn:MTN", "minimum torque norm, eq. (3.8)", color="tab:red"),
    Entry(
        "mtnd",
        "redopt.control.mtnd:MTND",
        "minimum torque norm with null-space damping, eq. (3.23)",
        color="tab:purple",
    ),
    Entry(
        "mbp",
        "redopt.control.mbp:MBP",
        "model-based preview of the next step, eq. (3.14)",
        color="tab:blue",
    ),
    Entry(
        "mbpd",
        "redopt.control.mbpd:MBPD",
        "model-based preview with damping, eq. (3.27)",
        color="tab:green",
    ),
)

#: ``collocation.transcription``: name -> Transcription subclass.
TRANSCRIPTIONS = Registry(
    "transcription",
    Entry("trapezoid", "redopt.collocation.transcription:Trapezoid", "trapezoidal rule"),
    Entry(
        "hermite_simpson",
        "redopt.collocation.transcription:HermiteSimpson",
        "Hermite-Simpson, separated form",
    ),
)


@dataclass(frozen=True)
class Kind(Entry):
    """A problem kind: the builder of its plain problem (``target``) and its conventions.

    Attributes:
        section: The task section whose ``method`` picks the scheme.
        command: The command that runs it (``plan`` or ``simulate``).
        objective: The summary field ``redopt tune`` minimizes by default.
    """

    section: str = "planner"
    command: str = "plan"
    objective: str = "duration_s"


#: Problem kinds by name; :func:`redopt.config.files.kind_of` tells which a task is.
PROBLEM_KINDS = Registry(
    "problem kind",
    Kind(PATH_TASK, "redopt.config.problems:build_path_problem", "a Cartesian path (step 1 + 2)"),
    Kind(
        POINT_TO_POINT,
        "redopt.config.problems:build_point_to_point_problem",
        "a point-to-point goal",
    ),
    Kind(
        SIMULATION,
        "redopt.config.simulation_problem:build_simulation_problem",
        "torque control along a timed path",
        section="simulation",
        command="simulate",
        objective="mean_torque_norm",
    ),
)


def color(method: str) -> str:
    """The colour of a planner method or controller in every figure."""
    for registry in (PLANNERS, CONTROLLERS):
        if method in registry.entries:
            return registry.entries[method].color
    return "tab:gray"
