"""Schema of planning task files (``tasks/**.yaml``).

A task names a robot, a Cartesian path x(s) with s in [0, 1], a start
configuration, the redundancy scheme of step 1 with its parameters, what
step 2 enforces, and where results go. Example (Table 2.1 of the thesis)::

    name: ch2_3r_line
    robot: planar3r                  # a shipped robot, or a path relative to this file
    path:
      type: line
      start: [0, "(1 + sqrt(2))/2"]  # numbers or arithmetic expressions [m]
      end: [0.75, "(1 + sqrt(2))/2 - 1"]
    q0: ["pi/4", "pi/4", "pi/4"]     # [rad]
    planner:
      method: acc                    # pgv | wpv | acc
      ds: 0.001
      gamma: 0.8
      delta2: 0.1
      delta1_max: 100
      D: 0.5
    limits: {torque: true, velocity: false}

Parameter conventions (so the thesis's tables can be typed in as printed):

- ``delta`` (PGV, eq. 2.12) is per path sample: each step of ds moves
  ``-delta (I - J# J) grad k``; the gain per unit s is delta / ds.
- ``gamma`` (WPV and ACC, eq. 2.17) is the exponent of Q_gamma.
- ``delta2``, ``delta1_max``, ``D``, ``kp``, ``kd`` (ACC, eqs. 2.24-2.28) act on
  derivatives with respect to s in [0, 1] (q' = dq/ds), independent of ds.
- ``initial_delta`` (eq. 2.30) is per sample, like PGV's delta.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    Discriminator,
    Field,
    NonNegativeFloat,
    PositiveFloat,
    PositiveInt,
    Tag,
    model_validator,
)

from redopt.config.common import Number, StrictModel

Vector = list[Number]


class LineSpec(StrictModel):
    """Straight line: ``start`` and ``end``, or ``start``, ``direction`` and ``length`` [m]."""

    type: Literal["line"]
    start: Vector = Field(min_length=2, max_length=3)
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
        if len(other) != len(self.start):
            raise ValueError("start and end/direction must have the same dimension")
        if self.direction is not None and np.linalg.norm(self.direction) == 0:
            raise ValueError("direction must be non-zero")
        return self

    def arguments(self) -> dict[str, np.ndarray]:
        """Constructor arguments of :class:`redopt.paths.Line`."""
        start = np.array(self.start, float)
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

DiagonalGain = NonNegativeFloat | list[NonNegativeFloat]


class PGVSection(StrictModel):
    """PGV's own parameters, overriding the planner-level ones for PGV."""

    delta: NonNegativeFloat | None = None


class WPVSection(StrictModel):
    """WPV's own parameters, overriding the planner-level ones for WPV."""

    gamma: NonNegativeFloat | None = None


class ACCSection(StrictModel):
    """ACC's own parameters, overriding the planner-level ones for ACC."""

    gamma: NonNegativeFloat | None = None
    delta2: float | None = Field(default=None, ge=0.0, le=1.0)
    delta1_max: NonNegativeFloat | None = None
    D: DiagonalGain | None = None
    kp: DiagonalGain | None = None
    kd: DiagonalGain | None = None
    initial_delta: NonNegativeFloat | None = None


class PlannerSpec(StrictModel):
    """Step 1: the redundancy scheme and its parameters (see the module docs).

    Parameters may be given at the planner level (shared by the methods that
    use them) and in a section per method (``pgv:``, ``wpv:``, ``acc:``),
    which overrides them for that method, so that a table with one parameter
    set per method can be typed in as printed. A planner-level value set with
    ``--set`` on the command line wins over the method's section.
    """

    method: Literal["pgv", "wpv", "acc", "collocation"] = "acc"
    ds: PositiveFloat = Field(default=0.001, le=0.5)
    delta: NonNegativeFloat = 0.0
    gamma: NonNegativeFloat = 1.0
    delta2: float = Field(default=0.1, ge=0.0, le=1.0)
    delta1_max: NonNegativeFloat = 100.0
    D: DiagonalGain = 1.0
    kp: DiagonalGain = 2.5e5
    kd: DiagonalGain = 1.0e3
    initial_delta: NonNegativeFloat = 0.0
    min_singular_value: PositiveFloat = 1e-4
    pgv: PGVSection = PGVSection()
    wpv: WPVSection = WPVSection()
    acc: ACCSection = ACCSection()

    def value(self, method: str, name: str, from_command_line: bool = False) -> Any:
        """The value of parameter ``name`` for ``method``: its section's, else the shared one."""
        section = getattr(self, method)
        own = getattr(section, name, None)
        return getattr(self, name) if own is None or from_command_line else own

    @model_validator(mode="after")
    def _whole_steps(self) -> PlannerSpec:
        count = round(1.0 / self.ds)
        if abs(count * self.ds - 1.0) > 1e-9:
            raise ValueError(f"ds = {self.ds} must divide [0, 1] into whole steps (1/ds integer)")
        return self


#: Planner fields each method uses; the others are ignored with a note.
METHOD_FIELDS: dict[str, tuple[str, ...]] = {
    "pgv": ("delta",),
    "wpv": ("gamma",),
    "acc": ("gamma", "delta2", "delta1_max", "D", "kp", "kd", "initial_delta"),
    "collocation": (),
}


class ToppSpec(StrictModel):
    """Step 2: grid and boundary velocities of the time-optimal parameterization."""

    gridpoints: int | None = Field(default=None, ge=3)
    rest_to_rest: bool = True
    sd_start: NonNegativeFloat = 0.0
    sd_end: NonNegativeFloat = 0.0

    @model_validator(mode="after")
    def _rest(self) -> ToppSpec:
        if self.rest_to_rest and (self.sd_start or self.sd_end):
            raise ValueError("sd_start and sd_end need rest_to_rest: false")
        return self


class LimitsSpec(StrictModel):
    """Which limits apply, and what share of the nominal ones.

    Step 2 enforces torque and velocity limits; joint position ranges cannot be
    changed by a time scaling, so the independent check reports them.
    """

    torque: bool = True
    velocity: bool = True
    position: bool = True
    torque_scale: float = Field(default=1.0, gt=0.0, le=10.0)
    velocity_scale: float = Field(default=1.0, gt=0.0, le=10.0)


class CheckSpec(StrictModel):
    """Independent check of the plan on a dense resampling."""

    density: PositiveInt = Field(default=10, ge=10)
    limit_tolerance: float = Field(default=0.01, ge=0.0)
    path_tolerance_m: PositiveFloat = 1e-4


class AutoSearchSpec(StrictModel):
    """Initial-configuration search of eq. (2.29), in the time domain (units of s).

    ``gamma`` and ``delta1`` default to the planner's ``gamma`` and ``delta1_max``.
    The damping ``D`` [1/s] and the task gains ``kp`` [1/s^2], ``kd`` [1/s] are
    the search's own: the search stops when ||qd|| < ``epsilon`` [rad/s] holds
    for ``settle_time`` [s], so it needs enough damping to come to rest.
    """

    seed: Vector = Field(min_length=1)
    gamma: NonNegativeFloat | None = None
    delta1: NonNegativeFloat | None = None
    D: DiagonalGain = 5.0
    kp: DiagonalGain = 100.0
    kd: DiagonalGain = 20.0
    epsilon: PositiveFloat = 1e-3
    settle_time: PositiveFloat = 0.05
    dt: PositiveFloat = Field(default=5e-3, le=0.1)
    max_time: PositiveFloat = 100.0
    tolerance_m: PositiveFloat = 1e-6


class AutoQ0Spec(StrictModel):
    """``q0: {auto: {seed: [...]}}``: find q0 from a seed with eq. (2.29)."""

    auto: AutoSearchSpec


def _q0_kind(value: Any) -> str:
    return "q0 search" if isinstance(value, dict) else "q0 angles"


#: ``q0``: joint angles, or ``{auto: {...}}`` for the search; tags keep errors readable.
Q0 = Annotated[
    Annotated[Vector, Tag("q0 angles")] | Annotated[AutoQ0Spec, Tag("q0 search")],
    Discriminator(_q0_kind),
]


class GoalSpec(StrictModel):
    """Point-to-point goal (collocation): ``position`` x_f [m] (2.32) or ``q`` q_f [rad] (2.35)."""

    position: Vector | None = None
    q: Vector | None = None

    @model_validator(mode="after")
    def _one_goal(self) -> GoalSpec:
        if (self.position is None) == (self.q is None):
            raise ValueError("give exactly one of 'position' and 'q'")
        return self


class CollocationSpec(StrictModel):
    """Direct collocation (``planner.method: collocation``), OptimTraj-style."""

    transcription: Literal["trapezoid", "hermite_simpson"] = "trapezoid"
    intervals: int = Field(default=50, ge=2, le=2000)
    refine: list[Annotated[int, Field(ge=2, le=2000)]] = Field(default_factory=list)
    starts: int = Field(default=3, ge=1, le=100)
    seed: int = 0
    max_wall_s: PositiveFloat = 60.0
    ipopt: dict[str, float | int | str] = Field(default_factory=dict)
    interval_bounds: bool = True
    """Bound torque and velocity also at interval middles (trapezoid's interpolation)."""


GridValues = list[Number | str] | str


class TuneSpec(StrictModel):
    """Defaults of `redopt tune` for this task: method, objective, and stages.

    Each stage maps dotted task fields to a grid SPEC (a list, or a string
    ``a,b,c``, ``start:stop:step`` or ``log:start:stop:count``); stages run in
    order, each fixing the best values of the ones before (§2.4).
    """

    method: str | None = None
    objective: str | None = None
    stages: list[dict[str, GridValues]] = Field(default_factory=list)


class TaskFile(StrictModel):
    """A planning task file."""

    name: str
    description: str = ""
    robot: str
    path: PathSpec | None = None
    goal: GoalSpec | None = None
    collocation: CollocationSpec = CollocationSpec()
    q0: Q0
    start_tolerance_m: PositiveFloat = 1e-3
    planner: PlannerSpec = PlannerSpec()
    topp: ToppSpec = ToppSpec()
    limits: LimitsSpec = LimitsSpec()
    check: CheckSpec = CheckSpec()
    tune: TuneSpec | None = None
    output: str | None = None

    @model_validator(mode="after")
    def _path_or_goal(self) -> TaskFile:
        if self.planner.method == "collocation":
            if self.goal is None:
                raise ValueError("method collocation needs a 'goal' ({position: ...} or {q: ...})")
            if isinstance(self.q0, AutoQ0Spec):
                raise ValueError("method collocation needs q0 as joint angles, not a search")
        elif self.path is None:
            raise ValueError(f"method {self.planner.method} needs a 'path'")
        return self

    def output_folder(self) -> Path:
        """Folder for results: ``output``, or ``results/<name>``, relative to the CWD."""
        return Path(self.output) if self.output else Path("results") / self.name
