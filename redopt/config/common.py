"""Shared pieces of the file schemas: strict models, numbers as expressions.

Numbers in robot and task files may be written as plain numbers or as short
arithmetic expressions in strings, so that the thesis's tables can be typed in
as printed: ``"pi/4"``, ``"3*pi/8"``, ``"(1 + sqrt(2))/2"``. Only numbers,
``pi``, ``e``, ``sqrt``, ``sin``, ``cos``, ``tan``, ``+ - * / **`` and
parentheses are allowed.
"""

from __future__ import annotations

import ast
import math
import operator
from pathlib import PurePosixPath, PureWindowsPath
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field

_CONSTANTS = {"pi": math.pi, "e": math.e}
_FUNCTIONS = {"sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan}
_BINARY = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
}
_UNARY = {ast.UAdd: operator.pos, ast.USub: operator.neg}


def evaluate_expression(text: str) -> float:
    """Value of an arithmetic expression such as ``"3*pi/8"``.

    Raises:
        ValueError: The text is not such an expression.
    """

    def visit(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return visit(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
            return float(node.value)
        if isinstance(node, ast.Name) and node.id in _CONSTANTS:
            return _CONSTANTS[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            return _BINARY[type(node.op)](visit(node.left), visit(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
            return _UNARY[type(node.op)](visit(node.operand))
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in _FUNCTIONS
            and len(node.args) == 1
            and not node.keywords
        ):
            return _FUNCTIONS[node.func.id](visit(node.args[0]))
        raise ValueError("not an arithmetic expression")

    try:
        value = visit(ast.parse(text.strip(), mode="eval"))
    except (SyntaxError, ValueError, ZeroDivisionError, OverflowError) as exc:
        raise ValueError(
            f"{text!r} is not a number or an arithmetic expression of numbers, pi, e, "
            "sqrt, sin, cos, tan"
        ) from exc
    if not math.isfinite(value):
        raise ValueError(f"{text!r} is not a finite number")
    return value


def _number(value: Any) -> Any:
    if isinstance(value, bool):
        raise ValueError("expected a number, got a boolean")
    if isinstance(value, str):
        return evaluate_expression(value)
    return value


#: What an expression string may hold, for the JSON Schema (editors): the
#: evaluator above is the full check.
EXPRESSION_PATTERN = r"^(?:[\s0-9.+\-*/()eE]|pi|sqrt|sin|cos|tan)+$"

#: A float that may be written as an expression string.
Number = Annotated[
    float,
    BeforeValidator(
        _number,
        json_schema_input_type=float | Annotated[str, Field(pattern=EXPRESSION_PATTERN)],
    ),
]


#: Physical quantities of robot files, bounded to what a manipulator can have:
#: values far outside make the dynamics overflow or lose all precision.
def _contained_folder(value: str) -> str:
    parts = PurePosixPath(value).parts
    if not value.strip() or value.startswith(("/", "~")) or PureWindowsPath(value).drive:
        raise ValueError(
            f"{value!r} is not a relative folder; a task file writes only inside its own folder "
            "(give --out on the command line to write elsewhere)"
        )
    if ".." in parts:
        raise ValueError(
            f"{value!r} climbs out of the task file's folder with '..'; a task file writes only "
            "inside its own folder (give --out on the command line to write elsewhere)"
        )
    return value


#: A task's ``output:``: a folder inside the task file's own (no absolute path, no ``..``), so
#: a task file from elsewhere cannot choose where on the machine redopt writes.
OutputFolder = Annotated[
    str, Field(min_length=1, max_length=1000), AfterValidator(_contained_folder)
]


def _nameable(value: str) -> str:
    longest = max((len(part.encode()) for part in PurePosixPath(value).parts), default=0)
    if longest > 255:
        raise ValueError(
            f"a part of the path is {longest} bytes long; file systems name at most 255"
        )
    return value


#: A file a file names (a robot, a URDF, a CSV path): short enough for any file system.
FileReference = Annotated[str, Field(min_length=1, max_length=1000), AfterValidator(_nameable)]
#: A task's or robot's name: it names folders (results/<name>), so it fits in one.
Name = Annotated[str, Field(min_length=1, max_length=200)]

Mass = Annotated[Number, Field(ge=1e-6, le=1e6)]  # [kg]
Length = Annotated[Number, Field(gt=0, le=1e3)]  # [m]
Distance = Annotated[Number, Field(ge=-1e3, le=1e3)]  # [m]
Inertia = Annotated[Number, Field(ge=-1e6, le=1e6)]  # [kg m^2]
JointSpeed = Annotated[Number, Field(gt=0, le=1e4)]  # [rad/s]
JointTorque = Annotated[Number, Field(gt=0, le=1e7)]  # [Nm]
JointAcceleration = Annotated[Number, Field(gt=0, le=1e6)]  # [rad/s^2]


class StrictModel(BaseModel):
    """Base of every file schema: unknown fields are errors, values are checked."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, defer_build=True)
