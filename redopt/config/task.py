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
      method: acc                    # pgv | wpv | acc | collocation
      ds: 0.001
      acc: {gamma: 0.8, delta2: 0.1, delta1_max: 100, D: 0.5}
      pgv: {delta: 0.005}
      wpv: {gamma: 1.3}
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

from typing import Annotated, Any, Literal

from pydantic import (
    Discriminator,
    Field,
    NonNegativeFloat,
    PositiveFloat,
    PositiveInt,
    Tag,
    create_model,
    field_validator,
    model_validator,
)

from redopt.catalog import PLANNERS, POINT_TO_POINT, SCHEMES, TRANSCRIPTIONS
from redopt.config.budget import MAX_PATH_SAMPLES
from redopt.config.common import FileReference, Name, Number, OutputFolder, StrictModel
from redopt.config.paths import PathSpec, SplineSpec, Vector  # noqa: F401 - re-exported
from redopt.config.schemes import (  # noqa: F401 - the sections are re-exported
    SCHEME_SECTIONS,
    ACCSection,
    DiagonalGain,
    PGVSection,
    WPVSection,
)
from redopt.tolerances import CHECK_DENSITY, LIMIT_TOLERANCE, PATH_TOLERANCE_M


class JointRangeSection(StrictModel):
    """The joint-range term of step 1 (docs/files.md, "Joint ranges in step 1").

    Inside a buffer of ``buffer`` x range at each end of a joint's range, the
    null-space motion pushes the joint back at the rate ``gain`` [per unit s];
    ``gain: 0`` turns it off (the thesis's schemes; the thesis tasks do so).
    """

    gain: NonNegativeFloat = 100.0
    buffer: float = Field(default=0.1, gt=0.0, lt=0.5)


class _PlannerSettings(StrictModel):
    """Step 1: the method, the shared sampling settings, and one section per scheme.

    A scheme's parameters live in its own section only (``planner.acc.gamma``),
    spelled the same in a file, in ``--set``, in a tune grid and in best.yaml.
    """

    method: Literal[PLANNERS.names()] = "auto"
    ds: PositiveFloat = Field(default=0.001, le=0.5)
    min_singular_value: PositiveFloat = 1e-4
    joint_ranges: JointRangeSection = JointRangeSection()

    def scheme(self, method: str | None = None) -> StrictModel:
        """The parameter section of ``method`` (default: the planner's method)."""
        return getattr(self, method or self.method)

    @field_validator("ds")
    @classmethod
    def _whole_steps(cls, ds: float) -> float:
        if 1.0 / ds > MAX_PATH_SAMPLES:
            raise ValueError(
                f"makes {1 / ds:.3g} path samples; at most {MAX_PATH_SAMPLES:.0e} "
                f"(ds >= {1 / MAX_PATH_SAMPLES:g}; docs/files.md, size limits)"
            )
        count = round(1.0 / ds)
        if abs(count * ds - 1.0) > 1e-9:
            raise ValueError(f"ds = {ds} must divide [0, 1] into whole steps (1/ds integer)")
        return ds

    @model_validator(mode="after")
    def _stable_range_term(self) -> _PlannerSettings:
        # The term moves a joint by gain * ds * e per sample: beyond 1 it overshoots.
        if self.joint_ranges.gain * self.ds > 1.0:
            raise ValueError(
                f"planner.joint_ranges.gain x planner.ds = {self.joint_ranges.gain:g} x "
                f"{self.ds:g} = {self.joint_ranges.gain * self.ds:g} is above 1: each sample "
                "would push a joint past the middle of its buffer; lower the gain or ds"
            )
        return self


#: ``planner``: the shared settings and one section per registered scheme (the
#: catalog's, :data:`redopt.config.schemes.SCHEME_SECTIONS`).
PlannerSpec = create_model(
    "PlannerSpec",
    __base__=_PlannerSettings,
    __doc__=_PlannerSettings.__doc__,
    **{name: (section, section()) for name, section in SCHEME_SECTIONS.items()},
)


def moved_planner_fields(planner: Any) -> dict[str, list[str]]:
    """Scheme parameters given at the planner level, and the keys they belong to now.

    Before each parameter had one home, ``planner.gamma`` was shared by WPV
    and ACC; such a key is an input error that names the new keys.
    """
    if not isinstance(planner, dict):
        return {}
    moved = {}
    for name in planner:
        homes = [
            f"planner.{m}.{name}" for m, s in SCHEME_SECTIONS.items() if name in s.model_fields
        ]
        if homes:
            moved[f"planner.{name}"] = homes
    return moved


class ToppSpec(StrictModel):
    """Step 2: grid and boundary velocities of the time-optimal parameterization."""

    gridpoints: int | None = Field(default=None, ge=3, le=MAX_PATH_SAMPLES)
    refine_tolerance: PositiveFloat | None = Field(default=None, le=0.1)
    max_gridpoints: int = Field(default=65537, ge=3, le=MAX_PATH_SAMPLES)
    #: Grid doublings allowed when the check finds torque or velocity excesses
    #: between grid points (0: report them as limit_violation at once). Each
    #: doubling cuts the excess about fourfold; five take 1 % to within 1e-4.
    regrid: int = Field(default=5, ge=0, le=8)
    rest_to_rest: bool = True
    sd_start: NonNegativeFloat = 0.0
    sd_end: NonNegativeFloat = 0.0
    #: A prescribed motion time T >= t_f* [s]: the minimum-time motion slowed uniformly.
    duration: PositiveFloat | None = Field(default=None, le=1e5)
    #: Equal time intervals of the third-order motion of ``limits.torque_rate``.
    rate_intervals: int = Field(default=160, ge=8, le=4000)

    @model_validator(mode="after")
    def _rest(self) -> ToppSpec:
        if self.rest_to_rest and (self.sd_start or self.sd_end):
            raise ValueError("sd_start and sd_end need rest_to_rest: false")
        if self.duration is not None and not self.rest_to_rest:
            raise ValueError(
                "duration needs rest_to_rest: true (slowing a motion changes its end speeds)"
            )
        return self


class LimitsSpec(StrictModel):
    """Which limits apply, and what share of the nominal ones.

    Step 2 enforces torque and velocity limits; joint position ranges cannot be
    changed by a time scaling, so the independent check reports them. A
    simulation task's ``limits`` say what its run is held to in its check.
    """

    torque: bool = True
    velocity: bool = True
    position: bool = True
    torque_scale: float = Field(default=1.0, gt=0.0, le=10.0)
    velocity_scale: float = Field(default=1.0, gt=0.0, le=10.0)
    #: Joint acceleration limits (the robot file's ``joints[].acceleration``), path tasks.
    acceleration: bool = False
    acceleration_scale: float = Field(default=1.0, gt=0.0, le=10.0)
    #: Bounds on the path point's speed [m/s] and acceleration [m/s^2], path tasks.
    path_speed: PositiveFloat | None = Field(default=None, le=1e3)
    path_acceleration: PositiveFloat | None = Field(default=None, le=1e5)
    #: Bound on |dtau_i/dt| [Nm/s]: one number, or one per active joint; path tasks
    #: (a third-order step 2, :mod:`redopt.timing.torque_rate`).
    torque_rate: float | list[float] | None = None

    @field_validator("torque_rate")
    @classmethod
    def _positive_rates(cls, value):
        # One check for the number and the list: pydantic's union errors would
        # name both branches.
        values = value if isinstance(value, list) else [value]
        if value is not None and (not values or any(not 0 < v < float("inf") for v in values)):
            raise ValueError("give a positive bound [Nm/s], or a list of one per active joint")
        return value


class CheckSpec(StrictModel):
    """Independent check of every plan, path or point-to-point.

    ``density``: dense samples per TOPP interval (per collocation interval
    for a point-to-point plan); ``limit_tolerance``: the relative excess over
    a limit that fails; ``path_tolerance_m``: the path error that fails [m];
    ``orientation_tolerance_rad``: the orientation error of an oriented path
    that fails [rad]; ``goal_tolerance``: the terminal error of a point-to-point plan that fails
    [m for a position goal, rad for a joint goal]; ``optimum_s``: the path optimum's t_f
    [s] (``redopt plan --optimum RESULT`` sets it), which summaries measure the gap to.
    """

    density: PositiveInt = Field(default=CHECK_DENSITY, ge=10, le=10_000)
    limit_tolerance: float = Field(default=LIMIT_TOLERANCE, ge=0.0)
    path_tolerance_m: PositiveFloat = PATH_TOLERANCE_M
    orientation_tolerance_rad: PositiveFloat = 1e-4
    goal_tolerance: PositiveFloat = 1e-3
    optimum_s: PositiveFloat | None = None


class AutoSearchSpec(StrictModel):
    """Initial-configuration search of eq. (2.29), in the time domain (units of s).

    ``gamma`` and ``delta1`` default to ``planner.acc.gamma`` and ``planner.acc.delta1_max``.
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
    """Direct collocation: of a point-to-point task (a ``goal``), or along a ``path``."""

    #: Hermite-Simpson by default: on 6-7 joint arms the trapezoid's open-loop
    #: re-simulation drifts past the velocity limits unless N is large.
    transcription: Literal[TRANSCRIPTIONS.names()] = "hermite_simpson"
    intervals: int = Field(default=50, ge=2, le=2000)
    refine: list[Annotated[int, Field(ge=2, le=2000)]] = []
    starts: int = Field(default=3, ge=1, le=100)
    seed: int = 0
    max_cpu_s: PositiveFloat = 60.0
    """CPU-time limit of one IPOPT solve [s]: a busy machine slows a start, it does not fail it."""
    max_wall_s: PositiveFloat | None = None
    """Wall-clock limit of one IPOPT solve [s], if one is wanted as well."""
    budget_cpu_s: PositiveFloat = 60.0
    """Along a path: the CPU time [s] the path optimum may use in all (no solve starts
    once it is spent); past it, a task without a method keeps its best two-step plan."""
    ipopt: dict[str, float | int | str] = {}
    interval_bounds: bool = True
    """Bound torque and velocity also at interval middles (trapezoid's interpolation)."""
    auto_refine: int = Field(default=2, ge=0, le=4)
    """When no start passes its verification: solve the fastest again on twice the
    intervals, up to this many times."""
    hessian: Literal["auto", "exact", "limited-memory"] = "auto"
    """IPOPT's Hessian of the Lagrangian: exact, L-BFGS, or auto (exact up to 4 joints)."""
    jobs: int | None = Field(default=None, ge=1, le=64)
    """Worker processes solving starts at once (default: one per core, at most one per start)."""
    warm_starts: list[Literal[SCHEMES.names()]] = Field(default=list(SCHEMES.names()), min_length=1)
    """Along a path: the two-step plans that seed the path optimum (docs/files.md)."""
    barriers: list[Annotated[float, Field(gt=0.0, le=1e3)]] = Field(
        default=[1e-3], min_length=1, max_length=8
    )
    """Along a path: IPOPT's initial barrier parameters (mu_init) each distinct warm
    start is solved with on the first mesh; each value may lead to another local optimum."""


GridValues = list[Number | str] | str


class TuneSpec(StrictModel):
    """Defaults of `redopt tune` for this task: method, objective, and stages.

    Each stage maps dotted task fields to a grid SPEC (a list, or a string
    ``a,b,c``, ``start:stop:step`` or ``log:start:stop:count``); stages run in
    order, each fixing the best values of the ones before (§2.4).
    """

    method: str | None = None
    objective: str | None = None
    stages: list[dict[str, GridValues]] = []


#: Fields of a point-to-point task that a path task does not have.
POINT_TO_POINT_FIELDS = ("goal", "collocation")


class TaskFile(StrictModel):
    """A planning task file."""

    name: Name
    description: str = ""
    robot: FileReference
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
    output: OutputFolder | None = None

    @model_validator(mode="after")
    def _path_or_goal(self) -> TaskFile:
        method = self.planner.method
        if PLANNERS.entries[method].kind == POINT_TO_POINT and self.path is None:
            if self.goal is None:
                raise ValueError(
                    f"method {method} needs a 'goal' ({{position: ...}} or {{q: ...}}) or a 'path'"
                )
            if isinstance(self.q0, AutoQ0Spec):
                raise ValueError(f"method {method} needs q0 as joint angles, not a search")
        elif self.path is None:
            raise ValueError(f"method {self.planner.method} needs a 'path'")
        return self

    @staticmethod
    def moved_fields(data: dict[str, Any]) -> dict[str, list[str]]:
        """Keys of ``data`` that have moved, and where to write them now."""
        return moved_planner_fields(data.get("planner"))
