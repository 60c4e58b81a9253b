"""A task source: one task file's data, where it came from, and what was changed.

Everything that runs a task goes through a :class:`TaskSource`: the CLI,
``redopt tune`` (one source per grid point, made in memory), ``redopt
compare`` (the derived path task) and ``redopt batch``. No task is turned
into YAML text and parsed again, and the file is read once.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from redopt.catalog import PROBLEM_KINDS
from redopt.config.files import (
    absolute_references,
    describe,
    kind_of,
    parse_overrides,
    read_task_data,
    section_of,
    set_fields,
    validate,
)
from redopt.config.robots import store_robot_data
from redopt.errors import InputError

Overrides = Mapping[str, Any] | Iterable[str] | None


def plain_values(value: Any) -> Any:
    """``value`` as YAML loads it: numpy arrays and tuples as lists, numpy numbers as floats."""
    if isinstance(value, Mapping):
        return {plain_values(key): plain_values(item) for key, item in value.items()}
    if hasattr(value, "tolist") and callable(value.tolist):  # numpy arrays and scalars
        return plain_values(value.tolist())
    if isinstance(value, list | tuple):
        return [plain_values(item) for item in value]
    return value


@dataclass(frozen=True)
class TaskSource:
    """A task's data (``extends`` resolved, overrides applied) and its origin.

    Attributes:
        path: The task file; relative references in ``data`` are relative to its folder.
        data: The task's fields.
        overrides: ``(dotted key, value)`` pairs applied to the file's data, in order.
    """

    path: Path
    data: dict[str, Any]
    overrides: tuple[tuple[str, Any], ...] = field(default=())

    @classmethod
    def from_file(cls, path: Path | str, overrides: Overrides = None) -> TaskSource:
        """The source of a task file, with ``overrides`` (``KEY=VALUE`` texts or a mapping)."""
        path = Path(path)
        return cls(path, read_task_data(path)).with_overrides(overrides)

    @classmethod
    def from_data(
        cls,
        data: Mapping[str, Any],
        folder: Path | str | None = None,
        overrides: Overrides = None,
    ) -> TaskSource:
        """A task given as data: the fields a task file holds, as Python values.

        Relative file references (a robot file, a CSV path) are relative to
        ``folder`` (default: the current folder), as a file's are to its own
        folder. Arrays may be numpy arrays. ``robot`` may also be a robot
        (:func:`redopt.api.load_robot`'s, or a mapping of a robot file's
        fields): it is named by its file. Error messages name the task as
        ``<folder>/<name> (task data)``.
        """
        plain = plain_values(data)
        if not isinstance(plain, dict):
            raise InputError(
                f"a task given as data must be a mapping of task fields, not {type(data).__name__}."
            )
        robot = data.get("robot")
        if isinstance(robot, Mapping):
            plain["robot"] = str(store_robot_data(plain["robot"]))
        elif getattr(robot, "source", None):
            plain["robot"] = str(robot.source)
        name = str(plain.get("name") or "task")
        path = Path(folder if folder is not None else Path.cwd()).resolve() / f"{name} (task data)"
        return cls(path, plain).with_overrides(overrides)

    @property
    def folder(self) -> Path:
        """The folder that relative references are relative to."""
        return self.path.resolve().parent

    @property
    def overridden(self) -> frozenset[str]:
        """The dotted keys the overrides set."""
        return frozenset(key for key, _ in self.overrides)

    @property
    def kind(self) -> str:
        """The problem kind, a key of :data:`redopt.catalog.PROBLEM_KINDS`."""
        return kind_of(self.data)

    @property
    def section(self) -> str:
        """The section whose ``method`` picks the scheme (``planner`` or ``simulation``)."""
        return section_of(self.data)

    @property
    def name(self) -> str:
        """The task's name (the file's stem if it gives none)."""
        return str(self.data.get("name") or self.path.stem)

    @property
    def command(self) -> str:
        """The command that runs this task: ``plan`` or ``simulate``."""
        return PROBLEM_KINDS.entries[self.kind].command

    def with_overrides(self, overrides: Overrides) -> TaskSource:
        """A new source with dotted fields set (``KEY=VALUE`` texts or ``{key: value}``)."""
        values = parse_overrides(overrides)
        if not values:
            return self
        data = set_fields(self.data, values)
        return TaskSource(self.path, data, self.overrides + tuple(values.items()))

    def with_method(self, method: str | None) -> TaskSource:
        """A new source whose scheme is ``method`` (``planner.method`` or ``simulation.method``)."""
        if method is None:
            return self
        if not isinstance(self.data.get(self.section, {}), dict):
            raise InputError(f"{self.path}: field '{self.section}' must be a section with fields.")
        return self.with_overrides({f"{self.section}.method": method})

    def validated(self, schema: type) -> Any:
        """The data validated by ``schema``, or an InputError naming each bad field.

        A schema may list keys that have moved (``moved_fields``): each is an
        error that names its new home, before any other check.
        """
        moved = getattr(schema, "moved_fields", lambda data: {})(self.data)
        if moved:
            parts = []
            for key, homes in moved.items():
                section, _, name = key.partition(".")
                where = " (set on the command line)" if key in self.overridden else ""
                parts.append(
                    f"field '{key}' = {describe(self.data[section][name])}{where}: a scheme's "
                    f"parameters live in its own section; write {' or '.join(map(repr, homes))}"
                )
            raise InputError(f"{self.path}: " + "; ".join(parts) + ".")
        return validate(schema, self.data, self.path, self.overridden)

    def build(self) -> Any:
        """The plain problem of this task (PlanningProblem, PointToPointProblem, ...).

        Raises:
            InputError: Anything in the task, its robot or the overrides is not acceptable.
        """
        return PROBLEM_KINDS[self.kind](self)

    def digest(self) -> str:
        """A short hash of the task's full data: equal data, equal digest."""
        text = json.dumps(self.data, sort_keys=True, default=str)
        import hashlib  # on use: loading OpenSSL costs each start-up a few ms

        return hashlib.sha1(text.encode()).hexdigest()[:16]

    def portable_data(self) -> dict[str, Any]:
        """The data with file references made absolute, to be written anywhere."""
        return absolute_references(copy.deepcopy(self.data), self.folder)

    def to_yaml(self, header: str = "", drop: Iterable[str] = ()) -> str:
        """The task as a complete YAML file (references absolute), after ``header`` lines."""
        data = self.portable_data()
        for key in drop:
            data.pop(key, None)
        return header + yaml.safe_dump(data, sort_keys=False)

    def input_files(self) -> list[Path]:
        """The files this task reads: the task file, its robot file and its CSV path."""
        files = [self.path]
        data = self.portable_data()
        route = data.get("path")
        for reference in (data.get("robot"), isinstance(route, dict) and route.get("csv")):
            if isinstance(reference, str) and Path(reference).is_file():
                files.append(Path(reference))
        return files

    def output_folder(self) -> Path:
        """Folder for results: ``output`` inside the task file's folder, else ``results/<name>``.

        A written ``output:`` is a reference like ``robot:``, relative to the task file; the
        default, which the file does not name, is in the current folder. A link on the way
        that leads out of the task's folder is refused like a climbing ``..``.

        Raises:
            InputError: ``output`` resolves outside the task file's folder.
        """
        output = self.data.get("output")
        if not (isinstance(output, str) and output):
            return Path("results") / self.name
        folder = self.path.parent / output
        if not folder.resolve().is_relative_to(self.folder):
            raise InputError(
                f"{self.path}: field 'output' = {output!r} leads out of the task file's folder "
                f"({self.folder}) through a symbolic link, to {folder.resolve()}; a task file "
                "writes only inside its own folder (give --out on the command line to write "
                "elsewhere)"
            )
        return folder
