"""Search for an initial configuration at the path start, eq. (2.29).

From a seed configuration, the arm moves in the time domain under

    qdd = J#(-Jdot qd - Kd xdot + Kp e0) + (I - J# J) qdd0,   qdd0 = -delta1 grad k1 - D qd,

with e0 = x(0) - f(q) and J# weighted by Q_gamma: the task part brings the end
effector to x(0) and keeps it there, while the null-space part lowers k1
(eq. 2.23) along the path's initial tangent. The motion is integrated until
||qd|| < epsilon; a final Gauss-Newton step removes the remaining task error.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from redopt.cache import cached_function, source_digest
from redopt.model import Robot
from redopt.model.symbolic import model_fingerprint, symbolic_robot
from redopt.redundancy.params import InitialSearchSettings
from redopt.redundancy.symbolic import WeightedTerms
from redopt.results import plain_fields

#: Steps integrated per compiled call.
CHUNK = 1000


@dataclass
class InitialSearchResult:
    """Outcome of the search.

    Attributes:
        q0: Configuration found [rad].
        converged: Whether ||qd|| fell below epsilon and f(q0) reached x(0).
        iterations: Integration steps taken.
        final_velocity_norm: ||qd|| when the search stopped [rad/s].
        error_m: ||x(0) - f(q0)|| after the final Gauss-Newton step [m].
        k1_before, k1_after: k1 at the seed and at q0.
        wall_s: Wall time of the search [s].
        message: Why the search failed, if it did.
    """

    q0: np.ndarray
    converged: bool
    iterations: int
    final_velocity_norm: float
    error_m: float
    k1_before: float
    k1_after: float
    wall_s: float
    message: str = ""

    def as_dict(self) -> dict:
        """JSON-ready summary."""
        return plain_fields(self)


def _functions(robot: Robot, reading: str = "matrix") -> tuple[ca.Function, ca.Function]:
    """The search step folded over CHUNK steps, and k1 with the task map."""
    code = source_digest(__name__, "redopt.redundancy.symbolic")
    key = (model_fingerprint(robot), code, reading)

    def build_search() -> ca.Function:
        sym = symbolic_robot(robot)
        n, m = sym.n, sym.m
        q, qd = sym.q, ca.SX.sym("qd", n)
        target, tangent = ca.SX.sym("target", m), ca.SX.sym("t", m)
        params = ca.SX.sym("params", 3 + n + 2 * m)
        gamma, delta1, dt = params[0], params[1], params[2]
        damping, kp, kd = params[3 : 3 + n], params[3 + n : 3 + n + m], params[3 + n + m :]
        terms = WeightedTerms(sym, tangent, gamma, reading=reading)
        task_velocity = sym.jacobian @ qd
        qdd = (
            terms.J_pinv @ (-sym.drift(q, qd) - kd * task_velocity + kp * (target - sym.position))
            - delta1 * terms.projected_gradient
            - terms.projector @ (damping * qd)
        )
        qd_next = qd + dt * qdd
        step = ca.Function(
            "initial_step",
            [ca.vertcat(q, qd), ca.vertcat(target, tangent), params],
            [ca.vertcat(q + dt * qd_next, qd_next)],
        )
        return step.mapaccum(CHUNK)

    def build_terms() -> ca.Function:
        sym = symbolic_robot(robot)
        tangent, gamma = ca.SX.sym("t", sym.m), ca.SX.sym("gamma")
        terms = WeightedTerms(sym, tangent, gamma, reading=reading)
        return ca.Function(
            "initial_terms", [sym.q, tangent, gamma], [terms.k1, sym.position, sym.jacobian]
        )

    return (
        cached_function(("initial_search", *key), build_search),
        cached_function(("initial_terms", *key), build_terms),
    )


def find_initial_configuration(
    robot: Robot, x0: np.ndarray, tangent: np.ndarray, settings: InitialSearchSettings
) -> InitialSearchResult:
    """Integrate eq. (2.29) from the seed until ||qd|| < epsilon; see the module docs.

    The search stops once ||qd|| has stayed below epsilon for ``settle_time``.
    """
    start = time.perf_counter()
    search, terms = _functions(robot, settings.q_gamma)
    n, m = robot.n, robot.m
    params = np.concatenate(
        [
            [settings.gamma, settings.delta1, settings.dt],
            np.broadcast_to(settings.damping, (n,)),
            np.broadcast_to(settings.kp, (m,)),
            np.broadcast_to(settings.kd, (m,)),
        ]
    )
    sample = np.concatenate([x0, tangent])
    state = np.concatenate([settings.seed, np.zeros(n)])
    k1_before = float(terms(settings.seed, tangent, settings.gamma)[0])
    max_steps = int(np.ceil(settings.max_time / settings.dt))
    window = max(1, int(round(settings.settle_time / settings.dt)))
    steps, quiet, stopped = 0, 0, False
    while steps < max_steps and not stopped:
        states = np.asarray(search(state, sample, params))
        if not np.all(np.isfinite(states)):
            state = states[:, -1]
            break
        with np.errstate(over="ignore"):  # a diverging search is reported below
            speeds = np.linalg.norm(states[n:], axis=0)
        stop = CHUNK - 1
        for k, slow in enumerate(speeds < settings.epsilon):
            quiet = quiet + 1 if slow else 0
            if quiet >= window:
                stop, stopped = k, True
                break
        state = states[:, stop]
        steps += stop + 1
    q = state[:n].copy()
    finite = bool(np.all(np.isfinite(state)))
    speed = float(np.linalg.norm(state[n:])) if finite else float("inf")
    if finite:  # the remaining task error, by minimum-norm Gauss-Newton steps
        q = robot.move_to(q, x0, 5, 1e-12)
    k1_after, position, _ = (np.asarray(v) for v in terms(q, tangent, settings.gamma))
    error_m = float(np.linalg.norm(x0 - position.ravel())) if finite else float("inf")
    message = ""
    if not finite:
        message = "the search diverged (x(0) is out of reach, or the gains are too high)"
    elif not stopped:
        message = (
            f"||qd|| did not fall below {settings.epsilon:g} rad/s within "
            f"{settings.max_time:g} s of simulated motion (it is {speed:.3g} rad/s)"
        )
    elif error_m > settings.tolerance_m:
        message = (
            f"the end effector stays {error_m * 1e3:.3f} mm from x(0): the seed does not "
            "reach the path start (is x(0) within reach from it?)"
        )
    return InitialSearchResult(
        q0=q,
        converged=not message,
        iterations=steps,
        final_velocity_norm=speed,
        error_m=error_m,
        k1_before=k1_before,
        k1_after=k1_after.item(),
        wall_s=time.perf_counter() - start,
        message=message,
    )
