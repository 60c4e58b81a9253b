"""Task and robot files as data: YAML, ``extends``, ``--set`` overrides, kind of file.

Every way a file can be wrong ends here as an :class:`InputError` whose
message names the file, the field, the value and what is expected.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from redopt.catalog import PATH_TASK, PLANNERS, SIMULATION
from redopt.errors import InputError

#: The largest task or robot file redopt reads [bytes]: a task's own points fit many
#: times over; longer point lists belong in a CSV file (``path.csv``).
MAX_FILE_BYTES = 8 * 2**20
#: The most values a YAML document may hold once its aliases are expanded.
MAX_YAML_VALUES = 10**6

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_Loader):
    """PyYAML's safe loader, with duplicate keys rejected (the first and second line named)."""

    def construct_mapping(self, node, deep=False):
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            try:
                first = seen.setdefault(key, line)
            except TypeError:
                continue  # an unhashable key: the constructor reports it
            if first != line:
                where = f"at lines {first} and {line}"
                raise _DuplicateKey(f"key {describe(key)} appears twice, {where}")
        return super().construct_mapping(node, deep)


class _DuplicateKey(Exception):
    pass


def _expanded_size(root) -> int:
    """How many values the document holds with every alias expanded (a bomb is huge)."""
    sizes: dict[int, int] = {}
    order, stack = [], [root]
    while stack:  # children before parents, each node once
        node = stack.pop()
        if id(node) in sizes:
            continue
        sizes[id(node)] = 0
        order.append(node)
        if isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)
        elif isinstance(node, yaml.MappingNode):
            stack.extend(item for pair in node.value for item in pair)
    for node in reversed(order):
        children = []
        if isinstance(node, yaml.SequenceNode):
            children = node.value
        elif isinstance(node, yaml.MappingNode):
            children = [item for pair in node.value for item in pair]
        sizes[id(node)] = min(1 + sum(sizes[id(c)] for c in children), MAX_YAML_VALUES + 1)
    return sizes[id(root)]


def load_yaml(text: str, where: str) -> Any:
    """YAML text as data: safe, duplicate keys and alias bombs rejected.

    Raises:
        InputError: The text is not valid YAML, repeats a key, or expands to
            more than MAX_YAML_VALUES values. The message names ``where`` and
            the line, and never quotes the text.
    """
    loader = _StrictLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if _expanded_size(node) > MAX_YAML_VALUES:
            raise InputError(
                f"{where}: the YAML expands to more than {MAX_YAML_VALUES:,} values through its "
                "aliases (&name / *name); redopt does not read it."
            )
        return loader.construct_document(node)
    except _DuplicateKey as exc:
        raise InputError(f"{where}: {exc}; each key may be given once.") from None
    except yaml.YAMLError as exc:
        place = ""
        mark = getattr(exc, "problem_mark", None)
        if mark is not None:
            place = f" at line {mark.line + 1}, column {mark.column + 1}"
        problem = getattr(exc, "problem", None) or type(exc).__name__
        raise InputError(f"{where}: malformed YAML{place}: {problem}.") from None
    except RecursionError:
        raise InputError(f"{where}: the YAML nests too deeply.") from None
    finally:
        loader.dispose()


def read_text(path: Path | str, what: str = "file") -> str:
    """A UTF-8 text file, at most MAX_FILE_BYTES, or an InputError that names it."""
    path = Path(path)
    try:
        if not path.exists():
            raise InputError(f"{path}: no such file.")
        if path.is_dir():
            raise InputError(f"{path}: is a folder; expected a {what}.")
        if not path.is_file():
            raise InputError(f"{path}: not a regular file; expected a {what}.")
        with path.open("rb") as stream:
            data = stream.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror}).") from None
    if len(data) > MAX_FILE_BYTES:
        raise InputError(
            f"{path}: larger than {MAX_FILE_BYTES // 2**20} MiB; expected a {what} (long point "
            "lists go in a CSV file, path.csv)."
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(
            f"{path}: not a UTF-8 text file (byte {exc.start} is not UTF-8); expected a {what}."
        ) from None


def read_yaml(path: Path | str) -> dict[str, Any]:
    """A YAML mapping from ``path``, or an InputError naming the problem and the line."""
    path = Path(path)
    data = load_yaml(read_text(path, "YAML file"), str(path))
    if not isinstance(data, dict):
        raise InputError(
            f"{path}: expected a YAML mapping of fields at the top level, "
            f"got {type(data).__name__}."
        )
    return data


_UNION_TAGS = {
    "joints list",
    "joints by key",
    "q0 angles",
    "q0 search",
    "q0 rest equilibrium",
    "line",
    "circle",
    "arc",
    "ellipse",
    "spline",
}


def describe(value: Any) -> str:
    """A value for an error message, cut to 80 characters."""
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _from_command_line(location: str, overridden: Iterable[str]) -> str:
    if any(location == key or location.startswith(key + ".") for key in overridden):
        return " (set on the command line)"
    return ""


#: pydantic's error types, said in redopt's words ("expected ..."); ctx fills the braces.
_EXPECTED = {
    "less_than_equal": "expected at most {le}",
    "less_than": "expected less than {lt}",
    "greater_than_equal": "expected at least {ge}",
    "greater_than": "expected more than {gt}",
    "string_too_long": "expected at most {max_length} characters",
    "string_too_short": "expected at least {min_length} character",
    "too_long": "expected at most {max_length} items",
    "too_short": "expected at least {min_length} items",
    "finite_number": "expected a finite number",
    "float_parsing": "expected a number",
    "float_type": "expected a number",
    "int_parsing": "expected a whole number",
    "int_type": "expected a whole number",
    "int_from_float": "expected a whole number",
    "bool_parsing": "expected true or false",
    "bool_type": "expected true or false",
    "string_type": "expected a text",
    "list_type": "expected a list",
    "dict_type": "expected a section of fields",
    "model_type": "expected a section of fields",
    "model_attributes_type": "expected a section of fields",
    "literal_error": "expected {expected}",
}


def _expected(error: dict[str, Any]) -> str:
    """What a field should be, in redopt's words (pydantic's message if the type is not known)."""
    template = _EXPECTED.get(error["type"])
    if template is None:
        return error["msg"].removeprefix("Value error, ")
    context = {
        key: format(value, "g") if isinstance(value, float) else value
        for key, value in (error.get("ctx") or {}).items()
    }
    try:
        return template.format(**context)
    except (KeyError, IndexError):
        return error["msg"]


def validation_message(path: Path, exc: ValidationError, overridden: Iterable[str] = ()) -> str:
    """One paragraph listing each invalid field of ``path`` with its value."""
    parts = []
    for error in exc.errors(include_url=False):
        # Tags of tagged unions (q0, the path type) are not fields.
        parts_of_loc = [str(item) for item in error["loc"] if item not in _UNION_TAGS]
        location = ".".join(parts_of_loc) or "(top level)"
        message = _expected(error)
        if error["type"] == "extra_forbidden":
            message = "unknown field (check its spelling and the schema in docs/)"
        if error["type"] == "union_tag_not_found":
            # pydantic's "Unable to extract tag using discriminator 'type'"
            tag = (error.get("ctx") or {}).get("discriminator", "type").strip("'")
            message = f"needs a field '{tag}' saying which kind it is (docs/files.md lists them)"
        if error["type"] == "missing":
            parts.append(f"field '{location}' is missing: it is required")
            continue
        source = _from_command_line(location, overridden)
        parts.append(f"field '{location}' = {describe(error['input'])}{source}: {message}")
    return f"{path}: " + "; ".join(parts) + "."


def validate(model: type[BaseModel], data: dict[str, Any], path: Path, overridden=()):
    """``model`` validated from ``data``, or an InputError naming the fields."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise InputError(validation_message(path, exc, overridden)) from None


def parse_override(text: str) -> tuple[str, Any]:
    """``key.sub=value`` into its dotted key and YAML-parsed value."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise InputError(f"--set {text!r}: expected KEY=VALUE, e.g. --set planner.pgv.delta=0.005.")
    value = load_yaml(raw, f"--set {text!r}: the value") if raw.strip() else None
    return key, value


def parse_overrides(overrides: Mapping[str, Any] | Iterable[str] | None) -> dict[str, Any]:
    """Overrides as ``{dotted key: value}``: a mapping as it is, ``KEY=VALUE`` texts parsed."""
    if overrides is None:
        return {}
    if isinstance(overrides, Mapping):
        return dict(overrides)
    return dict(parse_override(text) for text in overrides)


def set_fields(data: dict[str, Any], values: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of ``data`` with each dotted key set to its value."""
    result = copy.deepcopy(data)
    for key, value in values.items():
        node = result
        parts = key.split(".")
        for part in parts[:-1]:
            child = node.get(part)
            if child is None:
                child = node[part] = {}
            if not isinstance(child, dict):
                raise InputError(f"--set {key}=...: '{part}' is not a section with fields.")
            node = child
        node[parts[-1]] = copy.deepcopy(value)
    return result


def _deep_merge(base: dict[str, Any], child: dict[str, Any]) -> dict[str, Any]:
    merged = dict(base)
    for key, value in child.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _deep_merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def read_task_data(path: Path, chain: tuple[Path, ...] = ()) -> dict[str, Any]:
    """A task file's fields, with ``extends: base.yaml`` merged in.

    A task may extend another: its fields override the base's, section by
    section (lists are replaced whole). Relative file references of the base
    (``robot``, ``path.csv``) stay relative to the base file.
    """
    path = Path(path).resolve()
    if path in chain:
        cycle = " -> ".join(str(p) for p in (*chain, path))
        raise InputError(f"{path}: field 'extends' makes a cycle: {cycle}.")
    data = read_yaml(path)
    reference = data.pop("extends", None)
    if reference is None:
        return data
    if not isinstance(reference, str):
        raise InputError(f"{path}: field 'extends' = {reference!r}: expected a task file path.")
    base_path = path.parent / reference
    if not base_path.is_file():
        raise InputError(
            f"{path}: field 'extends' = {reference!r}: no such task file (looked for "
            f"{base_path.resolve()})."
        )
    base = absolute_references(read_task_data(base_path, (*chain, path)), base_path.parent)
    return _deep_merge(base, data)


def absolute_references(data: dict[str, Any], folder: Path) -> dict[str, Any]:
    """``data`` with its relative file references (``robot``, ``path.csv``) made absolute.

    References are relative to ``folder``, the task file's; a robot given by a
    shipped name stays a name.
    """
    robot = data.get("robot")
    if isinstance(robot, str) and (folder / robot).is_file():
        data["robot"] = str((folder / robot).resolve())
    route = data.get("path")
    if isinstance(route, dict) and isinstance(route.get("csv"), str):
        route["csv"] = str((folder / route["csv"]).resolve())
    return data


def section_of(data: Mapping[str, Any]) -> str:
    """The section whose ``method`` picks the scheme: ``simulation`` or ``planner``."""
    return "simulation" if "simulation" in data else "planner"


def kind_of(data: Mapping[str, Any]) -> str:
    """The problem kind of task data: a key of :data:`redopt.catalog.PROBLEM_KINDS`.

    A ``simulation`` section makes a simulation task; otherwise the planner
    method's registered kind decides (a path task for the step-1 schemes, a
    point-to-point task for the global solver), except that the global solver
    on a task with a ``path`` and no ``goal`` solves along that path (the path
    optimum).
    """
    if "simulation" in data:
        return SIMULATION
    planner = data.get("planner")
    method = planner.get("method", "auto") if isinstance(planner, dict) else "auto"
    entry = PLANNERS.entries.get(method) if isinstance(method, str) else None
    if entry is None or ("path" in data and "goal" not in data):
        return PATH_TASK
    return entry.kind


def task_kind(path: Path | str) -> str:
    """'simulate' for a file with a ``simulation`` section, else 'plan'."""
    return "simulate" if section_of(read_task_data(Path(path))) == "simulation" else "plan"
