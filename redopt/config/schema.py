"""JSON Schemas of robot, task and simulation files, for editors and other tools.

They are made from the pydantic models that validate the files, so they
cannot drift from them; ``schemas/`` ships them (``redopt schema KIND``
writes them again), and every shipped file names its schema on its first
line (``# yaml-language-server: $schema=...``), which the YAML language
server of VS Code, Neovim, Helix and others reads for completion and checks.

A schema checks what one file can check on its own: fields, types, ranges,
enumerations. What needs the robot (vector lengths, reach) or the merged
task is checked by redopt. A task file with ``extends`` may leave out any
field its base gives: its schema then requires no field.
"""

from __future__ import annotations

import copy
from typing import Any

#: Kinds of files and the model of each.
KINDS = ("task", "robot", "simulation")

#: Where schemas/ puts each kind.
FILE_NAMES = {kind: f"{kind}.schema.json" for kind in KINDS}

#: pydantic's constraint names on a number-or-expression field, as JSON Schema's.
_BOUNDS = {"gt": "exclusiveMinimum", "ge": "minimum", "lt": "exclusiveMaximum", "le": "maximum"}


def _model(kind: str):
    if kind == "robot":
        from redopt.config.robot import RobotFile

        return RobotFile
    if kind == "simulation":
        from redopt.config.simulation import SimulationTaskFile

        return SimulationTaskFile
    from redopt.config.task import TaskFile

    return TaskFile


def _bounds_on_numbers(node: Any) -> None:
    """Move bounds pydantic left beside an ``anyOf`` (number | expression) into the number."""
    if isinstance(node, dict):
        bounds = {key: node.pop(key) for key in list(node) if key in _BOUNDS}
        if bounds:
            for branch in node.get("anyOf", []):
                if branch.get("type") == "number":
                    branch.update({_BOUNDS[key]: value for key, value in bounds.items()})
        for value in node.values():
            _bounds_on_numbers(value)
    elif isinstance(node, list):
        for value in node:
            _bounds_on_numbers(value)


def _without_required(node: Any) -> Any:
    """The same schema with no field required anywhere (a file that ``extends`` a base).

    A ``oneOf`` becomes ``anyOf``: without their required tags, a part may match
    several of its kinds (a path section that only adds an orientation).
    """
    if isinstance(node, dict):
        return {
            ("anyOf" if k == "oneOf" else k): _without_required(v)
            for k, v in node.items()
            if k not in ("required", "discriminator")
        }
    if isinstance(node, list):
        return [_without_required(v) for v in node]
    return node


def json_schema(kind: str) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a ``kind`` file (one of :data:`KINDS`)."""
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}; expected one of {', '.join(KINDS)}")
    schema = _model(kind).model_json_schema()
    _bounds_on_numbers(schema)
    titles = {"task": "redopt task file", "robot": "redopt robot file",
              "simulation": "redopt simulation task file"}  # fmt: skip
    head = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": f"https://redopt.dev/schemas/{FILE_NAMES[kind]}",
        "title": titles[kind],
        "description": f"{schema.pop('description', '').strip()} (docs/files.md describes "
        "every field.)".strip(),
    }
    schema.pop("title", None)
    if kind == "robot":
        return {**head, **schema}
    definitions = schema.pop("$defs", {})
    schema["properties"] = {
        "extends": {
            "type": "string",
            "description": "A base task file (a path relative to this one) whose fields "
            "this file's fields are merged into.",
        },
        **schema["properties"],
    }
    partial = _without_required(copy.deepcopy(schema))
    partial_definitions = {f"partial_{k}": _without_required(v) for k, v in definitions.items()}
    partial = _renamed_refs(partial)
    partial_definitions = {k: _renamed_refs(v) for k, v in partial_definitions.items()}
    return {
        **head,
        "$defs": {**definitions, **partial_definitions},
        "if": {"required": ["extends"]},
        "then": partial,
        "else": schema,
    }


def _renamed_refs(node: Any) -> Any:
    """References to ``#/$defs/X`` as ``#/$defs/partial_X``."""
    if isinstance(node, dict):
        return {
            k: ("#/$defs/partial_" + v.rsplit("/", 1)[1])
            if k == "$ref" and isinstance(v, str) and v.startswith("#/$defs/")
            else _renamed_refs(v)
            for k, v in node.items()
        }
    if isinstance(node, list):
        return [_renamed_refs(v) for v in node]
    return node
