"""The plain problem of a simulation task (Chapter 3), with its defaults from the robot.

Gains and dampings a task leaves out follow from the control period
(:func:`redopt.config.gains.simulation_step_defaults`); a start given as
angles moves to the rest equilibrium nearest it unless the task says
``start: q0`` (:func:`redopt.simulation.start.nearest_rest_start`).
"""

from __future__ import annotations

import numpy as np

from redopt.config.budget import MAX_SIMULATION_STEPS, within
from redopt.config.checks import check_start, path_origin, task_robot, with_orientation
from redopt.config.gains import diagonal, simulation_step_defaults
from redopt.config.paths import build_path
from redopt.config.problems import applied_limits
from redopt.config.simulation import RestEquilibriumSpec, SimulationSpec, SimulationTaskFile
from redopt.config.source import TaskSource
from redopt.control import ControlParams, MBPParams, MTNDParams
from redopt.errors import InputError
from redopt.simulation import SimulationProblem, SimulationSettings
from redopt.simulation.check import SimulationLimits
from redopt.simulation.start import RestEquilibrium, nearest_rest_start, rest_equilibrium
from redopt.timing.law import ArcLengthPath, TimingLawError, TrapezoidalSpeed


def _rest_start(
    source: TaskSource, robot, x0: np.ndarray, seed: np.ndarray, params, sim: SimulationSpec
) -> RestEquilibrium:
    """The rest-equilibrium start of ``q0: {auto: rest_equilibrium}``, or an InputError."""
    if sim.integrator == "dynamic":
        raise InputError(
            f"{source.path}: field 'q0.auto' = 'rest_equilibrium' needs simulation.integrator "
            "kinematic or semi_implicit (its stability is that of their step map)."
        )
    start = rest_equilibrium(robot, x0, seed, params["mtn"], sim.ts, sim.integrator)
    if not start.converged:
        raise InputError(f"{source.path}: field 'q0.auto' = 'rest_equilibrium': {start.message}.")
    return start


def controller_params(source: TaskSource, sim: SimulationSpec, n: int, m: int) -> dict:
    """Every controller's parameters, with the unset gains from the step Ts."""
    rule = simulation_step_defaults(float(sim.ts))

    def gain(field: str, value, size: int, default: str) -> np.ndarray:
        value = rule[default] if value is None else value
        return diagonal(source, f"simulation.{field}", value, size, minimum=0.0)

    def window(section) -> float:
        if section.T is not None:
            return float(section.T)
        return (section.preview_steps or 1) * sim.ts

    shared = {
        "kp": gain("kp", sim.kp, m, "kp"),
        "kd": gain("kd", sim.kd, m, "kd"),
        "min_singular_value": sim.min_singular_value,
    }

    def preview(section) -> dict:
        return {
            "preview": window(section),
            "omega_k": section.omega_k,
            "omega_next": section.omega_next,
            "window": section.window,
            "window_steps": tuple(section.window_steps),
            "window_every": section.window_every,
        }

    return {
        "mtn": ControlParams(**shared),
        "mtnd": MTNDParams(
            **shared,
            damping=gain("mtnd.D", sim.mtnd.D, n, "D"),
            damping_target=sim.mtnd.target,
        ),
        "mbp": MBPParams(**shared, **preview(sim.mbp)),
        "mbpd": MBPParams(
            **shared,
            **preview(sim.mbpd),
            damping=gain("mbpd.D", sim.mbpd.D, n, "D"),
            damping_next=gain("mbpd.D_next", sim.mbpd.D_next, n, "D_next"),
            damping_target=sim.mbpd.target,
        ),
    }


def build_simulation_problem(source: TaskSource) -> SimulationProblem:
    """The :class:`~redopt.simulation.SimulationProblem` of a simulation task."""
    task = source.validated(SimulationTaskFile)
    robot = task_robot(source, task.robot)
    rest = task.q0 if isinstance(task.q0, RestEquilibriumSpec) else None
    origin = path_origin(source, robot, rest.seed if rest else task.q0)
    cartesian_path = build_path(task.path, source.path, origin)
    q0 = np.array(rest.seed if rest else task.q0, float)
    robot, cartesian_path = with_orientation(source, task, robot, cartesian_path, q0)
    field = "q0.seed" if rest else "q0"
    check_start(source, field, q0, robot, cartesian_path, task.start_tolerance_m, rest is None)
    sim = task.simulation
    try:
        length = ArcLengthPath(cartesian_path).length
        law = TrapezoidalSpeed.from_limits(
            length, v_max=task.timing.v_max, a_max=task.timing.a_max, t_f=task.timing.t_f
        )
    except TimingLawError as exc:
        raise InputError(f"{source.path}: field 'timing': {exc}.") from None
    within(
        source.path,
        f"t_f = {law.duration:.4g} s (timing) / simulation.ts",
        law.duration / sim.ts,
        MAX_SIMULATION_STEPS,
        "simulation steps",
    )
    params = controller_params(source, sim, robot.n, robot.m)
    mismatch = (sim.model_mismatch.mass_scale, sim.model_mismatch.inertia_scale)
    model = robot if mismatch == (1.0, 1.0) else robot.with_scaled_inertia(*mismatch)
    x0 = cartesian_path.position(0.0)
    start, notes = None, []
    if rest is not None:
        start = _rest_start(source, robot, x0, q0, params, sim)
        q0 = start.q0
    elif task.start == "nearest_rest":
        start = nearest_rest_start(
            robot, x0, q0, params[sim.method], sim.method, sim.ts, sim.integrator
        )
        q0 = start.q0
        notes.append(start.note)
    return SimulationProblem(
        name=task.name,
        robot=robot,
        model=model,
        path=cartesian_path,
        law=law,
        q0=q0,
        method=sim.method,
        params=params,
        settings=SimulationSettings(
            ts=sim.ts,
            integrator=sim.integrator,
            substeps=sim.substeps,
            max_velocity_norm=sim.max_velocity_norm,
        ),
        mismatch=mismatch,
        start=start,
        notes=tuple(notes),
        limits=SimulationLimits(
            **applied_limits(task.limits), tolerance=task.check.limit_tolerance
        ),
        source=source,
    )
