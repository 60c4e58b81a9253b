"""Schema of simulation task files: torque control along a timed path (Chapter 3).

A simulation task names a robot, a path, a start configuration at rest, a
timing law along the path, and the controller with its parameters. Example
(the 3R long path of §3.5)::

    name: ch3_3r_long
    robot: planar3r_heavy
    q0: ["-pi/4", "3*pi/4", "-3*pi/4"]
    path: {type: line, start: ["sqrt(2)", "1 - sqrt(2)"], direction: [1, 1], length: 1.1738}
    start: q0                           # as written (default: the nearest rest equilibrium)
    timing: {a_max: "sqrt(2)"}          # bang-bang; or v_max + a_max, or t_f + one of them
    simulation:
      method: mbp                       # mtn | mtnd | mbp | mbpd (default mbpd)
      ts: 0.001
      integrator: kinematic             # default semi_implicit
      kp: 10
      kd: 1
      mtnd: {D: 10}
      mbp: {preview_steps: 100}
      mbpd: {preview_steps: 100, D: 10, D_next: 10}

Gains and dampings are a number (times the identity) or one value per task
coordinate (kp, kd) or per joint (D, D_next). Left out, they follow from the
step Ts (:func:`redopt.config.gains.simulation_step_defaults`, docs/files.md).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, PositiveInt, Tag, model_validator

from redopt.catalog import CONTROLLERS
from redopt.config.common import FileReference, Name, Number, OutputFolder, StrictModel
from redopt.config.task import LimitsSpec, PathSpec, TuneSpec, Vector

Diagonal = Number | Vector
#: A positive number, possibly written as an expression ("sqrt(2)").
Positive = Annotated[Number, Field(gt=0)]


class TimingSpec(StrictModel):
    """Rest-to-rest trapezoidal speed along the path's arc length, eqs. (3.30)-(3.33).

    Give two of v_max, a_max, t_f, or a_max alone (bang-bang, no cruise).
    """

    v_max: Annotated[Positive, Field(le=1e3)] | None = None  # [m/s]
    a_max: Annotated[Positive, Field(le=1e5)] | None = None  # [m/s^2]
    t_f: Annotated[Positive, Field(le=1e5)] | None = None  # [s]

    @model_validator(mode="after")
    def _enough(self) -> TimingSpec:
        given = [name for name in ("v_max", "a_max", "t_f") if getattr(self, name) is not None]
        if given not in (["a_max"], ["v_max", "a_max"], ["v_max", "t_f"], ["a_max", "t_f"]):
            raise ValueError(
                f"got {given or 'none'}; give two of v_max, a_max and t_f, or a_max alone"
            )
        return self


#: What the target torque damps: ``momentum``, tau_D = -D M qd as eq. (3.23);
#: ``null_space_momentum``, tau_D = -D M (I - J+ J) qd, the self-motion only.
DampingTarget = Literal["momentum", "null_space_momentum"]


class MTNDSection(StrictModel):
    """MTND: the damping D_k of eq. (3.23) [1/s] (default: from Ts) and what it damps."""

    D: Diagonal | None = None
    target: DampingTarget = "null_space_momentum"


class _PreviewSection(StrictModel):
    preview_steps: PositiveInt | None = None
    T: Positive | None = None
    omega_k: Positive = 1.0
    omega_next: Positive = 1.0
    #: ``fixed`` (preview_steps or T); ``null_space``: T chosen at each step from
    #: the local null-space dynamics; ``predictive``: chosen among window_steps
    #: every window_every periods by simulating the scheme's model ahead
    #: (redopt.control.window).
    window: Literal["fixed", "null_space", "predictive"] = "fixed"
    window_steps: list[PositiveInt] = Field(
        default=[1, 10, 100, 500, 900, 1000], min_length=1, max_length=20
    )
    window_every: PositiveInt = 100

    @model_validator(mode="after")
    def _one_window(self) -> _PreviewSection:
        if self.preview_steps is not None and self.T is not None:
            raise ValueError(
                "give the preview window as preview_steps (T = p Ts) or T [s], not both"
            )
        if self.window != "fixed" and (self.preview_steps is not None or self.T is not None):
            raise ValueError(
                f"window: {self.window} chooses T at each step: remove preview_steps and T"
            )
        return self


class MBPSection(_PreviewSection):
    """MBP: preview window and the weights omega_k, omega_k+1 > 0 of eq. (3.14).

    The window is preview_steps p >= 1 (T = p Ts) or T [s]; by default p = 1.
    """


class MBPDSection(_PreviewSection):
    """MBPD: MBP's fields and the dampings D_k, D_k+1 of eq. (3.27) [1/s] (default: from Ts)."""

    D: Diagonal | None = None
    D_next: Diagonal | None = None
    target: DampingTarget = "null_space_momentum"


class MismatchSpec(StrictModel):
    """A controller model that differs from the simulated robot.

    Each link's mass is multiplied by ``mass_scale`` and its rotational inertia
    about its centre of mass by ``mass_scale * inertia_scale``.
    """

    mass_scale: Positive = 1.0
    inertia_scale: Positive = 1.0


class SimulationSpec(StrictModel):
    """The controller and the simulation loop.

    Unset gains and dampings follow from ``ts`` (docs/files.md, "Simulation defaults").
    """

    method: Literal[CONTROLLERS.names()] = "mbpd"
    ts: Annotated[Number, Field(gt=0, le=1.0)] = 0.001
    integrator: Literal["kinematic", "semi_implicit", "dynamic"] = "semi_implicit"
    substeps: PositiveInt = Field(default=10, le=1000)
    kp: Diagonal | None = None
    kd: Diagonal | None = None
    max_velocity_norm: Positive = 100.0
    min_singular_value: Positive = 1e-4
    model_mismatch: MismatchSpec = MismatchSpec()
    mtnd: MTNDSection = MTNDSection()
    mbp: MBPSection = MBPSection()
    mbpd: MBPDSection = MBPDSection()


class RestEquilibriumSpec(StrictModel):
    """``q0: {auto: rest_equilibrium, seed: [...]}``: start at rest in MTN's equilibrium.

    The posture on the path's start point nearest the seed where MTN has no
    null-space acceleration at rest, (I - J+ J) M g = 0, and whose linearized
    step map (integrator, Ts, MTN's gains) has spectral radius <= 1
    (:mod:`redopt.simulation.start`).
    """

    auto: Literal["rest_equilibrium"]
    seed: Vector = Field(min_length=1)


def _q0_kind(value: Any) -> str:
    return "q0 rest equilibrium" if isinstance(value, dict) else "q0 angles"


#: ``q0``: joint angles, or the rest-equilibrium search; tags keep errors readable.
SimulationQ0 = Annotated[
    Annotated[Vector, Tag("q0 angles")]
    | Annotated[RestEquilibriumSpec, Tag("q0 rest equilibrium")],
    Discriminator(_q0_kind),
]


class SimulationCheckSpec(StrictModel):
    """The check of a simulation: the relative excess over a limit that fails."""

    limit_tolerance: float = Field(default=0.01, ge=0.0)


class SimulationTaskFile(StrictModel):
    """A simulation task file (it has a ``simulation`` section)."""

    name: Name
    description: str = ""
    robot: FileReference
    path: PathSpec
    q0: SimulationQ0
    #: With q0 as angles: ``nearest_rest`` starts at the rest equilibrium nearest
    #: q0 when one lies within 0.5 rad of it on every joint (else at q0, with a
    #: note); ``q0`` starts at q0 as written.
    start: Literal["nearest_rest", "q0"] = "nearest_rest"
    start_tolerance_m: Positive = 1e-3
    timing: TimingSpec
    simulation: SimulationSpec
    limits: LimitsSpec = LimitsSpec()
    check: SimulationCheckSpec = SimulationCheckSpec()
    tune: TuneSpec | None = None
    output: OutputFolder | None = None
