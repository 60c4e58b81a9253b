"""Schema of Cartesian paths x(s), s in [0, 1]: line, circle/arc, ellipse, spline."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, PositiveFloat, model_validator

from redopt.config.common import FileReference, Number, StrictModel
from redopt.config.files import read_text
from redopt.errors import InputError

Vector = list[Number]
Vector3 = Annotated[list[Number], Field(min_length=3, max_length=3)]


class RotationSpec(StrictModel):
    """A rotation by ``angle`` [rad] about the world axis ``axis``, applied to the start."""

    axis: Vector3
    angle: Number

    @model_validator(mode="after")
    def _axis(self) -> RotationSpec:
        if np.linalg.norm(self.axis) == 0:
            raise ValueError("the rotation axis must be non-zero")
        return self


class OrientationSpec(StrictModel):
    """The end effector's orientation along the path (docs/files.md, "Orientation").

    ``task: pose`` (m = 6) holds the whole orientation; ``task: axis`` (m = 5)
    only the direction of the tool axis ``tool_axis`` (in the end-effector
    frame), leaving the roll about it free. ``start``: ``auto`` (the
    orientation at q0), roll-pitch-yaw angles [rad] (pose) or a direction
    (axis). ``end``: ``same`` (a fixed orientation), roll-pitch-yaw angles or a
    direction, or ``{axis: [...], angle: ...}``, a rotation of the start
    about a world axis. The orientation moves from start to end at a
    constant rate in s (slerp, or a great circle of the tool axis).
    """

    task: Literal["pose", "axis"] = "pose"
    start: Vector3 | Literal["auto"] = "auto"
    end: Vector3 | RotationSpec | Literal["same"] = "same"
    tool_axis: Vector3 = [0.0, 0.0, 1.0]

    @model_validator(mode="after")
    def _directions(self) -> OrientationSpec:
        if np.linalg.norm(self.tool_axis) == 0:
            raise ValueError("tool_axis must be non-zero")
        if self.task == "axis":
            for name in ("start", "end"):
                value = getattr(self, name)
                if isinstance(value, list) and np.linalg.norm(value) == 0:
                    raise ValueError(f"{name} must be a non-zero direction")
        return self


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
    orientation: OrientationSpec | None = None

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
        start = np.array(origin[:3] if self.start == "auto" else self.start, float)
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
    orientation: OrientationSpec | None = None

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
        values = self.model_dump(exclude={"type", "orientation"})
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
    csv: FileReference | None = None
    orientation: OrientationSpec | None = None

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


#: The largest coordinate of a spline's points [m] (as the YAML fields' Distance).
MAX_COORDINATE_M = 1e3


def _read_points_csv(path: Path, task_path: Path) -> np.ndarray:
    if not path.is_file():
        raise InputError(f"{task_path}: field 'path.csv': no such file {path}.")
    rows = []
    first = True
    for number, row in enumerate(csv.reader(read_text(path, "CSV file").splitlines()), start=1):
        if not row or row[0].lstrip().startswith("#"):
            continue
        try:
            values = [float(cell) for cell in row]
        except ValueError:
            if not first:  # only the first row may be a header
                raise InputError(
                    f"{path}: line {number} is not a row of numbers (expected x, y[, z])."
                ) from None
        else:
            for column, value in enumerate(values, start=1):
                if not abs(value) <= MAX_COORDINATE_M:  # nan, inf, 1e308
                    raise InputError(
                        f"{path}: line {number}, column {column} is {row[column - 1].strip()!r}; "
                        f"expected a finite coordinate [m] of at most {MAX_COORDINATE_M:g} in "
                        "magnitude."
                    )
            rows.append(values)
        first = False
    if len(rows) < 2 or len({len(r) for r in rows}) != 1:
        raise InputError(f"{path}: expected at least two rows of equal length (x, y[, z]).")
    return np.array(rows)


def build_orientation(spec: OrientationSpec, task_path: Path, robot, q0: np.ndarray | None):
    """The orientation task and the end orientation of a path's ``orientation``.

    Returns:
        (OrientationTask, end): ``end`` a rotation matrix (pose) or a unit axis.
    """
    import pinocchio as pin

    from redopt.model.orientation import OrientationTask, basis_around

    field = "path.orientation"
    if robot.m != 3:
        raise InputError(
            f"{task_path}: field '{field}': orientation tasks need a spatial position task "
            f"(task: position); robot {robot.name!r} has task {robot.task}."
        )
    tool_axis = np.array(spec.tool_axis, float) / np.linalg.norm(spec.tool_axis)
    if spec.start == "auto":
        if q0 is None or np.shape(q0) != (robot.n,):
            raise InputError(
                f"{task_path}: field '{field}.start' = 'auto' needs q0 as joint angles: it "
                "takes the end effector's orientation at q0."
            )
        _, rotation = robot.end_effector_pose(np.asarray(q0, float))
        start = rotation if spec.task == "pose" else rotation @ tool_axis
    elif spec.task == "pose":
        start = pin.rpy.rpyToMatrix(*map(float, spec.start))
    else:
        start = np.array(spec.start, float) / np.linalg.norm(spec.start)
    if spec.end == "same":
        end = start
    elif isinstance(spec.end, RotationSpec):
        axis = np.array(spec.end.axis, float) / np.linalg.norm(spec.end.axis)
        end = pin.exp3(axis * float(spec.end.angle)) @ start
    elif spec.task == "pose":
        end = pin.rpy.rpyToMatrix(*map(float, spec.end))
    else:
        end = np.array(spec.end, float) / np.linalg.norm(spec.end)
    if spec.task == "pose":
        task = OrientationTask("pose", start)
        angle = float(np.linalg.norm(pin.log3(start.T @ end)))
    else:
        task = OrientationTask("axis", basis_around(start), tool_axis)
        angle = float(np.arctan2(np.linalg.norm(np.cross(start, end)), start @ end))
    if angle > 0.9 * np.pi:
        raise InputError(
            f"{task_path}: field '{field}': the orientation turns by {angle:.4g} rad from start "
            f"to end; redopt's orientation coordinates hold up to 0.9 pi ({0.9 * np.pi:.4g} "
            "rad). Split the path into tasks that turn less."
        )
    return task, end
