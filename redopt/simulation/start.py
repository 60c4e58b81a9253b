"""A start posture for Chapter 3: at rest in MTN's equilibrium, and stable there.

At rest (qd = 0) with no task acceleration, MTN's command (3.19) has a
null-space acceleration exactly when the gravity torque has a component the
null space can reduce: the minimizer of ||M qdd + g||^2 subject to J qdd = 0
is qdd = 0 if and only if

    (I - J+ J) M g = 0,                                     (rest equilibrium)

with g the gravity torque. A start elsewhere makes the arm "fall through its
null space" from the first step. At an equilibrium the question is then
whether the closed loop (scheme, integrator, Ts) keeps a small disturbance
small: the step map (q_k, qd_k) -> (q_k+1, qd_k+1) is linearized there by
central differences and its spectral radius reported. The held-acceleration
update (3.13) multiplies an undamped mode of frequency w by at least
sqrt(1 + (w Ts)^2 / 2) per step, so its radius exceeds 1 wherever the null
space has such a mode; the semi-implicit update keeps it at 1 for w Ts < 2.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from redopt.control import CONTROLLERS, ControlParams
from redopt.model import Robot
from redopt.results import plain_fields
from redopt.simulation.simulator import advance

#: The residual of an accepted equilibrium [Nm kg m^2], and of its position on the path [m].
RESIDUAL_TOLERANCE = 1e-6


@dataclass(frozen=True)
class RestEquilibrium:
    """The outcome of the search.

    Attributes:
        q0: The posture found [rad].
        seed: Where the search started [rad].
        residual: ||(I - J+ J) M g|| at q0.
        position_error_m: ||f(q0) - x0|| [m].
        spectral_radius: Of the linearized step map at (q0, 0), for MTN with the
            task's gains, integrator and Ts.
        distance_rad: ||q0 - seed||.
        converged: residual and position error below RESIDUAL_TOLERANCE, and the
            spectral radius at most 1 (to 1e-6).
        message: Why not, if it did not.
    """

    q0: np.ndarray
    seed: np.ndarray
    residual: float
    position_error_m: float
    spectral_radius: float
    distance_rad: float
    converged: bool
    message: str = ""

    def as_dict(self) -> dict:
        """JSON-ready values."""
        return plain_fields(self)


def equilibrium_residual(robot: Robot, q: np.ndarray) -> np.ndarray:
    """(I - J+ J) M g at q: MTN's null-space torque demand at rest, shape (n,)."""
    J = robot.jacobian(q)
    projector = np.eye(robot.n) - np.linalg.pinv(J) @ J
    return projector @ robot.mass_matrix(q) @ robot.gravity_torque(q)


def step_map(
    robot: Robot,
    params: ControlParams,
    x0: np.ndarray,
    ts: float,
    integrator: str,
    method: str = "mtn",
):
    """(q, qd) -> (q, qd) one control period later, ``method`` holding the task at x0."""
    controller = CONTROLLERS[method](robot, params)
    references = np.concatenate([x0, np.zeros(3 * robot.m)])
    n = robot.n

    def step(state: np.ndarray) -> np.ndarray:
        q, qd = state[:n], state[n:]
        return np.concatenate(
            advance(q, qd, controller.command(q, qd, references).qdd, ts, integrator)
        )

    return step


def spectral_radius(
    robot: Robot,
    params: ControlParams,
    q0: np.ndarray,
    ts: float,
    integrator: str,
    method: str = "mtn",
) -> float:
    """The spectral radius of the linearized step map at rest at q0 (central differences)."""
    step = step_map(robot, params, robot.forward_kinematics(q0), ts, integrator, method)
    state = np.concatenate([q0, np.zeros(robot.n)])
    size, h = state.size, 1e-6
    jacobian = np.empty((size, size))
    for i in range(size):
        delta = np.zeros(size)
        delta[i] = h
        jacobian[:, i] = (step(state + delta) - step(state - delta)) / (2 * h)
    return float(np.max(np.abs(np.linalg.eigvals(jacobian))))


def rest_equilibrium(
    robot: Robot,
    x0: np.ndarray,
    seed: np.ndarray,
    params: ControlParams,
    ts: float,
    integrator: str,
    attempts: int = 20,
    method: str = "mtn",
) -> RestEquilibrium:
    """The rest equilibrium on x0 nearest the seed whose step map is stable.

    A local least-squares search from the seed solves f(q) = x0 and
    (I - J+ J) M g = 0; if the spectral radius there (of ``method``'s step
    map) exceeds 1, the search is repeated from seeds perturbed by 0.05 rad
    (deterministically), and the stable equilibrium nearest the seed is kept.
    """
    seed = np.asarray(seed, float)
    x0 = np.asarray(x0, float)
    # Torque residuals are scaled to metres: 1 m of position error ~ 1 unit.
    scale = 1.0 / max(1.0, float(np.linalg.norm(robot.gravity_torque(seed))) ** 2)

    def residuals(q: np.ndarray) -> np.ndarray:
        return np.concatenate(
            [robot.forward_kinematics(q) - x0, scale * equilibrium_residual(robot, q)]
        )

    rng = np.random.default_rng(0)
    found: list[RestEquilibrium] = []
    for attempt in range(attempts):
        start = seed if attempt == 0 else seed + rng.normal(scale=0.05, size=seed.size)
        solution = least_squares(residuals, start, xtol=1e-15, ftol=1e-15, gtol=1e-15)
        q = solution.x
        residual = float(np.linalg.norm(equilibrium_residual(robot, q)))
        error = float(np.linalg.norm(robot.forward_kinematics(q) - x0))
        if residual > RESIDUAL_TOLERANCE or error > RESIDUAL_TOLERANCE:
            continue
        radius = spectral_radius(robot, params, q, ts, integrator, method)
        candidate = RestEquilibrium(
            q, seed, residual, error, radius, float(np.linalg.norm(q - seed)), radius <= 1 + 1e-6
        )
        found.append(candidate)
        if candidate.converged and attempt == 0:
            break
    stable = [c for c in found if c.converged]
    if stable:
        return min(stable, key=lambda c: c.distance_rad)
    if found:
        best = min(found, key=lambda c: c.spectral_radius)
        hint = (
            "try simulation.integrator: semi_implicit"
            if integrator != "semi_implicit"
            else "the null-space motion under gravity has no stable rest near the seed: "
            "try another seed, or start at rest at given angles (q0: [...]) with a damped "
            "controller (mtnd, mbpd)"
        )
        return dataclasses.replace(
            best,
            message=f"every rest equilibrium found from the seed is unstable with integrator "
            f"{integrator!r} at Ts = {ts:g} s (smallest spectral radius "
            f"{best.spectral_radius:.4f} > 1); {hint}",
        )
    return RestEquilibrium(
        seed, seed, float("nan"), float("nan"), float("nan"), 0.0, False,
        f"no rest equilibrium on the path's start point found in {attempts} searches "
        "from the seed (residual above 1e-6)",
    )  # fmt: skip


#: How far the default start may move from q0 on any joint to reach a rest equilibrium [rad].
MAX_START_SHIFT_RAD = 0.5


@dataclass(frozen=True)
class StartChoice:
    """Where a run with ``start: nearest_rest`` begins, and why.

    Attributes:
        q0: The start posture [rad].
        moved: Whether it differs from the task's q0.
        note: One sentence for the user.
        equilibrium: The rest equilibrium found (also when it was not used).
    """

    q0: np.ndarray
    moved: bool
    note: str
    equilibrium: RestEquilibrium | None = None

    def as_dict(self) -> dict:
        """JSON-ready values (those of the equilibrium, with ``moved`` and the note)."""
        found = {} if self.equilibrium is None else self.equilibrium.as_dict()
        return {**found, "moved": self.moved, "note": self.note}


def _rest_acceleration(robot: Robot, params: ControlParams, q0: np.ndarray, method: str) -> float:
    """||qdd|| the controller commands at rest at q0 holding f(q0) [rad/s^2]."""
    controller = CONTROLLERS[method](robot, params)
    references = np.concatenate([robot.forward_kinematics(q0), np.zeros(3 * robot.m)])
    return float(np.linalg.norm(controller.command(q0, np.zeros(robot.n), references).qdd))


def nearest_rest_start(
    robot: Robot,
    x0: np.ndarray,
    q0: np.ndarray,
    params: ControlParams,
    method: str,
    ts: float,
    integrator: str,
) -> StartChoice:
    """The default start: the rest equilibrium nearest q0, if close enough.

    At a rest equilibrium the controller holds the arm still before the
    path begins; elsewhere it lets gravity accelerate the null space from
    the first period. One search from q0 (:func:`rest_equilibrium`); the
    equilibrium is used when no joint moves more than MAX_START_SHIFT_RAD
    and every joint stays in its range. Its spectral radius is that of
    ``method``'s step map (``dynamic`` is linearized as ``semi_implicit``).
    """
    q0 = np.asarray(q0, float)
    linearized = "semi_implicit" if integrator == "dynamic" else integrator
    found = rest_equilibrium(robot, x0, q0, params, ts, linearized, attempts=1, method=method)

    def stay(why: str) -> StartChoice:
        pull = _rest_acceleration(robot, params, q0, method)
        note = (
            f"{why}: starting at q0 as written, where {method} accelerates the joints at "
            f"{pull:.3g} rad/s^2 at rest (set start: q0 to keep q0 without this note)"
        )
        return StartChoice(q0, False, note, found)

    if not np.isfinite(found.residual) or found.residual > RESIDUAL_TOLERANCE:
        return stay("no rest equilibrium found from q0")
    shift = np.abs(found.q0 - q0)
    worst = int(np.argmax(shift))
    limits = robot.limits
    inside = np.all(found.q0 >= limits.position_lower) and np.all(found.q0 <= limits.position_upper)
    if shift[worst] > MAX_START_SHIFT_RAD or not inside:
        why = (
            f"moves {robot.joint_label(worst)} by {shift[worst]:.3g} rad (more than "
            f"{MAX_START_SHIFT_RAD:g})"
            if inside
            else "leaves a joint's range"
        )
        return stay(f"the nearest rest equilibrium {why}")
    radius = found.spectral_radius
    if radius > 1.0 + 1e-9:
        stability = (
            f"spectral radius {radius:.6f} of {method}'s step map there: a slow drift that "
            f"grows e-fold in {ts / np.log(radius):.3g} s"
        )
    else:
        stability = f"spectral radius {radius:.6f} of {method}'s step map there: stable"
    note = (
        f"start moved to the rest equilibrium nearest q0, by {shift[worst]:.3g} rad at most "
        f"({robot.joint_label(worst)}; ||q - q0|| = {found.distance_rad:.3g} rad); {stability}"
        " (set start: q0 to start at q0 as written)"
    )
    return StartChoice(found.q0, True, note, found)
