"""Schema of Cartesian paths x(s), s in [0, 1]: line, circle/arc, ellipse, spline."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, PositiveFloat, model_validator

from redopt.config.common import Number, StrictModel
from redopt.config.files import read_text
from redopt.errors import InputError

Vector = list[Number]


class LineSpec(StrictModel):
    """Straight line: ``start`` and ``end``, or ``start``, ``direction`` and ``length`` [m].

    ``start: auto`` starts the line at f(q0), where the task's start posture
    puts the end effector (with ``direction`` and ``length``).
    """

    type: Literal["line"]
    start: Annotated[Vector, Field(min_length=2, max_length=3)] | Literal["auto"]
    end: Vector | None = Field(default=None, min_length=2, max_length=3)
    direction: Vector | None = Field(default=None, min_length=2, max_length=3)
    length: PositiveFloat | None = None

    @model_validator(mode="after")
    def _one_form(self) -> LineSpec:
        by_end = self.end is not None
        by_direction = self.direction is not None or self.length is not None
        if by_end == by_direction:
            raise ValueError("give either 'end', or 'direction' and 'length'")
        if by_direction and (self.direction is None or self.length is None):
            raise ValueError("'direction' and 'length' go together")
        other = self.end if by_end else self.direction
        if self.start == "auto":
            if by_end:
                raise ValueError("start: auto goes with 'direction' and 'length', not 'end'")
        elif len(other) != len(self.start):
            raise ValueError("start and end/direction must have the same dimension")
        if self.direction is not None and np.linalg.norm(self.direction) == 0:
            raise ValueError("direction must be non-zero")
        return self

    def arguments(self, origin: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """Constructor arguments of :class:`redopt.paths.Line` (``origin``: f(q0), for auto)."""
        start = np.array(origin if self.start == "auto" else self.start, float)
        if self.end is not None:
            return {"start": start, "end": np.array(self.end, float)}
        direction = np.array(self.direction, float)
        return {"start": start, "end": start + self.length * direction / np.linalg.norm(direction)}


class _PlanarCurveSpec(StrictModel):
    centre: Vector = Field(min_length=2, max_length=3)
    axes: list[Vector] = Field(
        default_factory=lambda: [[1.0, 0.0], [0.0, 1.0]], min_length=2, max_length=2
    )
    start_angle: Number = 0.0
    sweep: Number = 2.0 * np.pi

    @model_validator(mode="after")
    def _axes_fit(self) -> _PlanarCurveSpec:
        if any(len(axis) != len(self.centre) for axis in self.axes):
            raise ValueError("each in-plane axis must have the centre's dimension")
        axes = np.array(self.axes, float)
        if not np.allclose(axes @ axes.T, np.eye(2), atol=1e-6):
            raise ValueError("the two in-plane axes must be orthonormal")
        if self.sweep == 0:
            raise ValueError("sweep must be non-zero")
        return self

    def arguments(self) -> dict:
        """Constructor arguments of the path class, as plain values."""
        values = self.model_dump(exclude={"type"})
        values["centre"] = np.array(self.centre, float)
        values["axes"] = np.array(self.axes, float)
        return values


class CircleSpec(_PlanarCurveSpec):
    """Circle or arc: ``centre``, ``radius``, in-plane ``axes``, ``start_angle``, ``sweep``."""

    type: Literal["circle", "arc"]
    radius: PositiveFloat


class EllipseSpec(_PlanarCurveSpec):
    """Ellipse: ``centre``, ``semi_axes`` along the two in-plane ``axes``."""

    type: Literal["ellipse"]
    semi_axes: tuple[PositiveFloat, PositiveFloat]


class SplineSpec(StrictModel):
    """Cubic spline through ``points`` (inline) or a ``csv`` file (one point per row)."""

    type: Literal["spline"]
    points: list[Vector] | None = Field(default=None, min_length=2)
    csv: str | None = None

    @model_validator(mode="after")
    def _one_source(self) -> SplineSpec:
        if (self.points is None) == (self.csv is None):
            raise ValueError("give exactly one of 'points' and 'csv'")
        if self.points is not None and len({len(p) for p in self.points}) != 1:
            raise ValueError("all spline points must have the same dimension")
        return self


PathSpec = Annotated[LineSpec | CircleSpec | EllipseSpec | SplineSpec, Field(discriminator="type")]


def build_path(spec, task_path: Path, origin: np.ndarray | None = None):
    """The :class:`redopt.paths.CartesianPath` of a validated path spec.

    ``origin`` is f(q0), where a line with ``start: auto`` begins.
    """
    from redopt.paths import PATHS, SplinePath

    if isinstance(spec, LineSpec) and spec.start == "auto":
        if origin is None:
            raise InputError(
                f"{task_path}: field 'path.start' = 'auto' needs q0 as joint angles (or a "
                "rest-equilibrium seed): it starts the line at f(q0)."
            )
        if len(spec.direction) != len(origin):
            raise InputError(
                f"{task_path}: field 'path.direction' has {len(spec.direction)} coordinates "
                f"but f(q0) has {len(origin)}."
            )
        return PATHS["line"](**spec.arguments(origin))
    if not isinstance(spec, SplineSpec):
        try:
            return PATHS[spec.type](**spec.arguments())
        except ValueError as exc:
            raise InputError(f"{task_path}: field 'path' ({spec.type}): {exc}.") from None
    if spec.points is not None:
        points = np.array(spec.points, float)
    else:
        points = _read_points_csv(task_path.parent / spec.csv, task_path)
    try:
        return SplinePath(points)
    except ValueError as exc:
        raise InputError(f"{task_path}: field 'path': {exc}.") from None


def _read_points_csv(path: Path, task_path: Path) -> np.ndarray:
    if not path.is_file():
        raise InputError(f"{task_path}: field 'path.csv': no such file {path}.")
    rows = []
    first = True
    for number, row in enumerate(csv.reader(read_text(path, "CSV file").splitlines()), start=1):
        if not row or row[0].lstrip().startswith("#"):
            continue
        try:
            rows.append([float(cell) for cell in row])
        except ValueError:
            if not first:  # only the first row may be a header
                raise InputError(
                    f"{path}: line {number} is not a row of numbers (expected x, y[, z])."
                ) from None
        first = False
    if len(rows) < 2 or len({len(r) for r in rows}) != 1:
        raise InputError(f"{path}: expected at least two rows of equal length (x, y[, z]).")
    return np.array(rows)
