"""A simulation task as plain values, and running it."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from redopt.control import CONTROLLERS, ControlParams
from redopt.model import Robot
from redopt.paths import CartesianPath
from redopt.results import SimResult, SimStatus
from redopt.simulation.advice import divergence_detail, next_steps
from redopt.simulation.check import SimulationLimits, checked, orientation_errors
from redopt.simulation.simulator import SimulationSettings, simulate
from redopt.timing.law import ArcLengthPath, DesiredTrajectory, TrapezoidalSpeed

#: The order `simulate --compare` runs and prints the schemes in (their registration's).
METHODS = CONTROLLERS.names()


@dataclass(frozen=True)
class SimulationProblem:
    """A validated simulation task, as plain values.

    Attributes:
        name: Task name.
        robot: The simulated robot (the plant).
        model: The controller's model of it (the plant itself without mismatch).
        path: Cartesian path x(s), s in [0, 1].
        law: Timing law along the path's arc length.
        q0: Start configuration at rest [rad].
        method: Controller name, a key of ``CONTROLLERS``.
        params: The controller's parameters, one set per method.
        settings: Loop settings.
        mismatch: (mass_scale, inertia_scale) of the controller's model.
        limits: The limits of the robot file the run is held to.
        start: How q0 was chosen: the rest-equilibrium search of ``q0: {auto: ...}``, or
            the default start's choice (:class:`~redopt.simulation.start.StartChoice`).
        notes: What was chosen on the task's behalf (where the start moved), for the user.
        source: The task source it was built from (None if built by hand).
    """

    name: str
    robot: Robot
    model: Robot
    path: CartesianPath
    law: TrapezoidalSpeed
    q0: np.ndarray
    method: str
    params: dict[str, ControlParams]
    settings: SimulationSettings
    mismatch: tuple[float, float] = (1.0, 1.0)
    limits: SimulationLimits = SimulationLimits()
    start: Any = None
    notes: tuple[str, ...] = ()
    source: Any = None

    def recorded_params(self, method: str) -> dict:
        """The parameters of a run, for summary.json."""
        return {
            **self.params[method].as_dict(),
            "ts": self.settings.ts,
            "integrator": self.settings.integrator,
            "substeps": self.settings.substeps,
            "max_velocity_norm": self.settings.max_velocity_norm,
            "mass_scale": self.mismatch[0],
            "inertia_scale": self.mismatch[1],
            "t_f": self.law.duration,
            "v_peak": self.law.v_peak,
            "a_max": self.law.a_max,
            "path_length_m": self.law.length,
        }


def run_simulation(
    problem: SimulationProblem,
    method: str | None = None,
    progress: Callable[[float], None] | None = None,
) -> SimResult:
    """Simulate ``problem`` with its method (or ``method``) from rest at q0.

    The run is then checked against the robot's limits (:mod:`redopt.simulation.check`).
    """
    method = method or problem.method
    controller = CONTROLLERS[method](problem.model, problem.params[method])
    desired = DesiredTrajectory(ArcLengthPath(problem.path), problem.law)
    result = simulate(
        problem.robot,
        controller,
        desired,
        problem.q0,
        problem.settings,
        problem.recorded_params(method),
        progress,
    )
    errors = orientation_errors(problem.robot, desired, result)
    result = checked(problem.robot, dataclasses.replace(result, orientation_error_rad=errors),
                     problem.limits, problem.settings.integrator)  # fmt: skip
    if result.status == SimStatus.OK:
        return result
    detail = divergence_detail(problem.robot, result, problem.limits.velocity_limits(problem.robot))
    advice = next_steps(method, problem.params[method], problem.settings.ts, problem.law, result)
    return dataclasses.replace(result, message=f"{result.message}{detail}; {advice}")
