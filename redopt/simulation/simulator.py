"""The fixed-step simulation loop: a controller against a plant.

Integrators:
    kinematic: qdd_k is applied constant over [t_k, t_k+1), eq. (3.13), as in
        the thesis's simulations: q_k+1 = q_k + Ts qd_k + Ts^2/2 qdd_k,
        qd_k+1 = qd_k + Ts qdd_k. On an undamped mode of frequency w this
        multiplies the amplitude by sqrt(1 + (w Ts)^2 / 2) per step or more
        (it is unstable for every w > 0), so fast null-space modes of a
        link-side model grow.
    semi_implicit: the same qdd_k, with the position updated from the new
        velocity (symplectic Euler): qd_k+1 = qd_k + Ts qdd_k, q_k+1 = q_k +
        Ts qd_k+1, what a position-controlled simulator joint fed with the new
        velocity does. It keeps an undamped mode's amplitude bounded for
        w Ts < 2.
    dynamic: tau_k is held (zero-order hold) and the plant's forward dynamics
        (Pinocchio's ABA) are integrated by RK4 with ``substeps`` per step, so
        the model-based controller runs against a simulated robot.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from redopt.control import RankLoss, TorqueController
from redopt.model import Robot
from redopt.results import SimResult, SimStatus
from redopt.timing.law import DesiredTrajectory

#: Names of the integrators a task file may give (``simulation.integrator``).
INTEGRATORS = ("kinematic", "semi_implicit", "dynamic")


def advance(
    q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, h: float, integrator: str
) -> tuple[np.ndarray, np.ndarray]:
    """One period h [s] with qdd held: eq. (3.13) (``kinematic``) or symplectic Euler."""
    qd_next = qd + h * qdd
    if integrator == "semi_implicit":
        return q + h * qd_next, qd_next
    if integrator == "kinematic":
        return q + (qd + (0.5 * h) * qdd) * h, qd_next
    raise ValueError(f"{integrator!r} does not hold an acceleration over a period")


@dataclass(frozen=True)
class SimulationSettings:
    """How the loop runs.

    Attributes:
        ts: Control period Ts [s].
        integrator: One of INTEGRATORS.
        substeps: RK4 steps per control period (dynamic integrator).
        max_velocity_norm: ||qd|| above which the run is declared diverged [rad/s].
    """

    ts: float
    integrator: str = "kinematic"
    substeps: int = 10
    max_velocity_norm: float = 100.0


def step_dynamics(plant: Robot, q, qd, tau, h, substeps):
    """One period h [s] of the dynamic integrator: RK4 in ``substeps`` steps, tau held."""
    step = h / substeps
    for _ in range(substeps):
        q, qd, _ = plant.rk4_step(q, qd, step, tau)
    return q, qd


def simulate(
    plant: Robot,
    controller: TorqueController,
    desired: DesiredTrajectory,
    q0: np.ndarray,
    settings: SimulationSettings,
    params: dict | None = None,
    progress: Callable[[float], None] | None = None,
    start_time: float = 0.0,
    qd0: np.ndarray | None = None,
) -> SimResult:
    """Run ``controller`` on ``plant`` along ``desired`` from (q0, qd0) at ``start_time``.

    The loop samples t_k = start_time + k Ts up to t_f (the last period
    shortened to end at t_f) and stops early, with the data so far, when
    ||qd|| exceeds ``max_velocity_norm``, a value becomes non-finite, or the
    task loses rank. A task run starts at rest at t = 0; the ``predictive``
    window (redopt.control.window) runs the rest of a motion from mid-way.

    Args:
        plant: The simulated robot.
        controller: The scheme, with its own (possibly perturbed) model.
        desired: x_d(t) with its timing law.
        q0: Start configuration [rad].
        settings: Loop settings.
        params: Parameters to record in the result.
        progress: Called with the fraction done, about every 2 % of the run.
        start_time: The first instant [s].
        qd0: Start joint velocities [rad/s] (default: at rest).
    """
    if settings.integrator not in INTEGRATORS:
        raise ValueError(f"unknown integrator {settings.integrator!r}")
    t_f, ts = desired.duration, settings.ts
    steps = max(1, math.ceil((t_f - start_time) / ts - 1e-9))
    times = np.minimum(start_time + np.arange(steps + 1) * ts, t_f)
    n = plant.n
    q = np.array(q0, float)
    qd = np.zeros(n) if qd0 is None else np.array(qd0, float)
    # The reference at every instant, and its acceleration T ahead, in one pass.
    reference = desired.sample(times)
    preview = (
        desired.sample(times + controller.preview).acceleration
        if controller.preview > 0
        else reference.acceleration
    )
    references = controller.pack_references(reference, preview)
    window = controller.window_rule(desired, settings, simulate)
    windows: list[float] = []
    m = plant.m
    # Without model mismatch the commanded torque is the plant's own.
    same_model = controller.model is plant
    rows: dict[str, list[np.ndarray]] = {k: [] for k in ("q", "qd", "qdd", "tau", "x")}
    status, message, stopped = SimStatus.OK, "", None
    report_every = max(1, steps // 50)
    start = time.perf_counter()
    kinematic = settings.integrator in ("kinematic", "semi_implicit")
    spans = np.diff(times).tolist()
    for k, t in enumerate(times.tolist()):
        try:
            if window is not None:  # T_k from the state, and x_d'' at t_k + T_k
                T = window(t, q, qd, references[k])
                controller.set_preview(T)
                references[k, 3 * m :] = desired.sample(np.array([t + T])).acceleration[0]
                windows.append(T)
            command = controller.command(q, qd, references[k])
        except RankLoss as exc:
            status, message, stopped = SimStatus.SINGULAR, f"at t = {t:.4f} s, {exc}", float(t)
            break
        tau = (
            plant.inverse_dynamics(q, qd, command.qdd)
            if kinematic and not same_model
            else command.tau
        )
        # A sum is finite only if every term is.
        if not math.isfinite(command.qdd.sum() + tau.sum()):
            status, stopped = SimStatus.DIVERGED, float(t)
            message = f"at t = {t:.4f} s the command became non-finite"
            break
        rows["q"].append(q)
        rows["qd"].append(qd)
        rows["qdd"].append(command.qdd)
        rows["tau"].append(tau)
        rows["x"].append(command.x)
        if k == steps:
            break
        h = spans[k]
        if kinematic:
            q, qd = advance(q, qd, command.qdd, h, settings.integrator)
        else:
            q, qd = step_dynamics(plant, q, qd, tau, h, settings.substeps)
        # Finite qdd (checked above) keeps q finite when qd is.
        speed = math.sqrt(qd @ qd)
        if not math.isfinite(speed):
            status, stopped = SimStatus.DIVERGED, float(times[k + 1])
            message = f"at t = {stopped:.4f} s the state became non-finite"
            break
        if speed > settings.max_velocity_norm:
            status, stopped = SimStatus.DIVERGED, float(times[k + 1])
            message = (
                f"at t = {stopped:.4f} s the joint velocity norm reached {speed:.4g} rad/s, "
                f"above simulation.max_velocity_norm = {settings.max_velocity_norm:g} rad/s"
            )
            break
        if progress is not None and k % report_every == 0:
            progress(k / steps)
    wall = time.perf_counter() - start
    count = len(rows["q"])
    width = {"x": plant.m}
    arrays = {k: np.array(v, float).reshape(count, width.get(k, n)) for k, v in rows.items()}
    arrays["x_d"] = reference.position[:count].copy()
    if window is not None:
        arrays["preview_s"] = np.array(windows[:count])
    return SimResult(
        status=status,
        method=controller.name,
        params=dict(params or {}),
        t=times[:count].copy(),
        duration_s=t_f,
        wall_s=wall,
        message=message,
        stopped_at_s=stopped,
        position_rows=len(plant.rows),
        **arrays,
    )
