"""Global point-to-point minimum time by direct collocation, eq. (2.31).

State (q, qd), control tau, free final time t_f: minimize t_f subject to the
robot dynamics (1.32), joint position, velocity and torque bounds, q(0) = q0,
qd(0) = qd(t_f) = 0, and a terminal constraint, either Cartesian,
f(q(t_f)) = x_f (2.32), or in joints, q(t_f) = q_f (2.35). The NLP is solved
with IPOPT through CasADi, from several initial guesses; the best solution
that passes an independent verification is kept.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from redopt.collocation.transcription import TRANSCRIPTIONS, hermite_states
from redopt.model import Robot
from redopt.redundancy.scheme import symbolic_robot
from redopt.timing import ToppSettings


@dataclass(frozen=True)
class Goal:
    """Terminal constraint: a task position x_f [m] or a configuration q_f [rad]."""

    position: np.ndarray | None = None
    q: np.ndarray | None = None


@dataclass(frozen=True)
class CollocationSettings:
    """How the NLP is transcribed and solved.

    Attributes:
        transcription: A key of ``TRANSCRIPTIONS`` (trapezoid, hermite_simpson).
        intervals: Number of intervals N of the first solve.
        refine: Further N, each solve warm-started from the previous solution.
        starts: Number of initial guesses.
        seed: Seed of the random perturbations of the guesses.
        max_wall_s: Wall-clock limit of one IPOPT solve [s].
        ipopt: Options passed to IPOPT (e.g. {"tol": 1e-8}).
    """

    transcription: str = "trapezoid"
    intervals: int = 50
    refine: tuple[int, ...] = ()
    starts: int = 3
    seed: int = 0
    max_wall_s: float = 60.0
    ipopt: dict[str, Any] = field(default_factory=dict)


@dataclass
class Solution:
    """A collocation solution on its nodes (t, q, qd, tau), and how it was found.

    ``qdd`` are the accelerations the dynamics give at the nodes; ``middle``
    holds Hermite-Simpson's midpoint (q, qd, tau, qdd), or None.
    """

    t_f: float
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    intervals: int
    status: str
    success: bool
    iterations: int
    wall_s: float
    qdd: np.ndarray | None = None
    middle: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None

    def states(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, qd, qdd at ``times``, integrating the collocation's own acceleration.

        The acceleration is linear between nodes (trapezoid) or quadratic
        through the midpoint (Hermite-Simpson), as the transcription assumes;
        without node accelerations (a guess), a cubic Hermite interpolation.
        """
        if self.qdd is None:
            return hermite_states(times, self.t, self.q, self.qd)
        t, q, qd, qdd = self._knots()
        k = np.clip(np.searchsorted(t, times, side="right") - 1, 0, len(t) - 2)
        h = (t[k + 1] - t[k])[:, None]
        tau = (times - t[k])[:, None]
        a0, slope = qdd[k], (qdd[k + 1] - qdd[k]) / h
        velocity = qd[k] + a0 * tau + slope * tau**2 / 2
        position = q[k] + qd[k] * tau + a0 * tau**2 / 2 + slope * tau**3 / 6
        return position, velocity, a0 + slope * tau

    def _knots(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Times, q, qd and qdd of the nodes, and of the midpoints if there are any.

        Between knots the acceleration and the control are linear: for
        Hermite-Simpson that avoids the overshoot of a quadratic through a
        control that switches inside an interval (bang-bang).
        """
        if self.middle is None:
            return self.t, self.q, self.qd, self.qdd
        t = np.empty(2 * len(self.t) - 1)
        t[0::2], t[1::2] = self.t, 0.5 * (self.t[1:] + self.t[:-1])

        def merge(nodes, middles):
            merged = np.empty((len(t), nodes.shape[1]))
            merged[0::2], merged[1::2] = nodes, middles
            return merged

        mq, mqd, _, mqdd = self.middle
        return t, merge(self.q, mq), merge(self.qd, mqd), merge(self.qdd, mqdd)

    def torque(self, times: np.ndarray) -> np.ndarray:
        """The control at ``times``: linear between nodes (and midpoints)."""
        t, controls = self.t, self.tau
        if self.middle is not None:
            t = np.empty(2 * len(self.t) - 1)
            t[0::2], t[1::2] = self.t, 0.5 * (self.t[1:] + self.t[:-1])
            controls = np.empty((len(t), self.tau.shape[1]))
            controls[0::2], controls[1::2] = self.tau, self.middle[2]
        return np.array([np.interp(times, t, column) for column in controls.T]).T


@dataclass
class StartRecord:
    """One initial guess and what IPOPT made of it."""

    index: int
    guess: str
    status: str
    success: bool
    t_f: float | None
    iterations: int
    wall_s: float
    verified: bool = False
    verification: dict[str, Any] | None = None

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready record."""
        return dict(self.__dict__)


class PointToPoint:
    """The NLP of eq. (2.31) for one robot, goal, limits and transcription."""

    def __init__(
        self,
        robot: Robot,
        q0: np.ndarray,
        goal: Goal,
        limits: ToppSettings,
        settings: CollocationSettings,
    ) -> None:
        self.robot, self.q0, self.goal = robot, np.asarray(q0, float), goal
        self.limits, self.settings = limits, settings
        sym = symbolic_robot(robot)
        n = robot.n
        x, u = ca.SX.sym("x", 2 * n), ca.SX.sym("u", n)
        q, qd = x[:n], x[n:]
        bias = sym.inverse_dynamics(q, qd, ca.SX.zeros(n))
        M = ca.substitute(sym.mass_matrix, sym.q, q)
        self.dynamics = ca.Function("f", [x, u], [ca.vertcat(qd, ca.solve(M, u - bias))])
        self.position = ca.Function("fk", [sym.q], [sym.position])

    def solve(self, intervals: int, guess: Solution) -> Solution:
        """One IPOPT solve on ``intervals`` intervals from ``guess``."""
        robot, n = self.robot, self.robot.n
        transcription = TRANSCRIPTIONS[self.settings.transcription](intervals)
        opti = ca.Opti()
        t_f = opti.variable()
        X = opti.variable(2 * n, intervals + 1)
        U = opti.variable(n, intervals + 1)
        Xm = opti.variable(2 * n, intervals) if transcription.has_midpoints else None
        Um = opti.variable(n, intervals) if transcription.has_midpoints else None
        dynamics = self.dynamics.map(intervals + 1)
        mid_dynamics = self.dynamics.map(intervals)

        def f(states, controls):
            return (dynamics if states.shape[1] == intervals + 1 else mid_dynamics)(
                states, controls
            )

        opti.minimize(t_f)
        opti.subject_to(transcription.defects(f, X, U, t_f / intervals, Xm, Um) == 0)
        opti.subject_to(X[:n, 0] == self.q0)
        opti.subject_to(X[n:, 0] == 0)
        opti.subject_to(X[n:, -1] == 0)
        if self.goal.position is not None:
            opti.subject_to(self.position(X[:n, -1]) == self.goal.position)
        else:
            opti.subject_to(X[:n, -1] == self.goal.q)
        opti.subject_to(opti.bounded(1e-3, t_f, 1e3))
        lower, upper = robot.limits.position_lower, robot.limits.position_upper
        velocity = self.limits.velocity_limits(robot) if self.limits.velocity else None
        torque = self.limits.torque_limits(robot) if self.limits.torque else None
        for states, controls in ((X, U), (Xm, Um)):
            if states is None:
                continue
            columns = states.shape[1]

            def spread(vector, cols=columns):
                return ca.repmat(ca.DM(vector), 1, cols)

            if self.limits.position:
                opti.subject_to(opti.bounded(spread(lower), states[:n, :], spread(upper)))
            if velocity is not None:
                opti.subject_to(opti.bounded(spread(-velocity), states[n:, :], spread(velocity)))
            if torque is not None:
                opti.subject_to(opti.bounded(spread(-torque), controls, spread(torque)))

        nodes = np.linspace(0.0, 1.0, intervals + 1)
        guess_q, guess_qd, _ = guess.states(nodes * guess.t_f)
        guess_tau = guess.torque(nodes * guess.t_f)
        opti.set_initial(t_f, guess.t_f)
        opti.set_initial(X, np.vstack([guess_q.T, guess_qd.T]))
        opti.set_initial(U, guess_tau.T)
        if Xm is not None:
            middle = (nodes[:-1] + 0.5 / intervals) * guess.t_f
            mq, mqd, _ = guess.states(middle)
            opti.set_initial(Xm, np.vstack([mq.T, mqd.T]))
            opti.set_initial(Um, guess.torque(middle).T)
        options = {
            "print_level": 0,
            "sb": "yes",
            "max_wall_time": float(self.settings.max_wall_s),
            "max_iter": 3000,
            **self.settings.ipopt,
        }
        opti.solver("ipopt", {"print_time": False}, options)
        start = time.perf_counter()
        try:
            solution = opti.solve()
            values = solution.value
            success = True
        except RuntimeError:
            values = opti.debug.value
            success = False
        stats = opti.stats()
        t_final = float(values(t_f))
        # opti returns 1-D arrays for single-row variables: keep (rows, nodes).
        states = np.asarray(values(X)).reshape(2 * n, -1)
        controls = np.asarray(values(U)).reshape(n, -1)
        rates = np.asarray(dynamics(states, controls))
        middle = None
        if Xm is not None:
            mid_states = np.asarray(values(Xm)).reshape(2 * n, -1)
            mid_controls = np.asarray(values(Um)).reshape(n, -1)
            mid_rates = np.asarray(mid_dynamics(mid_states, mid_controls))
            middle = (
                mid_states[:n].T.copy(),
                mid_states[n:].T.copy(),
                mid_controls.T.copy(),
                mid_rates[n:].T.copy(),
            )
        return Solution(
            t_f=t_final,
            t=nodes * t_final,
            q=states[:n].T.copy(),
            qd=states[n:].T.copy(),
            tau=controls.T.copy(),
            intervals=intervals,
            status=str(stats.get("return_status", "unknown")),
            success=success and bool(stats.get("success", False)),
            iterations=int(stats.get("iter_count", 0)),
            wall_s=time.perf_counter() - start,
            qdd=rates[n:].T.copy(),
            middle=middle,
        )


def goal_configuration(robot: Robot, q_start: np.ndarray, goal: Goal) -> np.ndarray | None:
    """A configuration meeting the goal, reached from q_start (None if out of reach).

    For a Cartesian goal: minimum-norm Gauss-Newton steps toward targets moved
    along the straight task-space line from f(q_start) to x_f.
    """
    if goal.q is not None:
        return np.asarray(goal.q, float)
    q = np.asarray(q_start, float).copy()
    start = robot.forward_kinematics(q)
    for fraction in np.linspace(0.0, 1.0, 21)[1:]:
        q = robot.move_to(q, start + fraction * (goal.position - start), 20, 1e-10)
    if np.linalg.norm(robot.forward_kinematics(q) - goal.position) > 1e-6:
        return None
    return q


def straight_guess(
    robot: Robot, q0: np.ndarray, qf: np.ndarray, t_f: float, nodes: int
) -> Solution:
    """Rest-to-rest joint interpolation with a smooth (3 tau^2 - 2 tau^3) profile."""
    t = np.linspace(0.0, t_f, nodes)
    phase = t / t_f
    blend = 3 * phase**2 - 2 * phase**3
    rate = (6 * phase - 6 * phase**2) / t_f
    curvature = (6 - 12 * phase) / t_f**2
    delta = qf - q0
    q = q0 + blend[:, None] * delta
    qd = rate[:, None] * delta
    qdd = curvature[:, None] * delta
    tau = np.array([robot.inverse_dynamics(*row) for row in zip(q, qd, qdd, strict=True)])
    return Solution(t_f, t, q, qd, tau, nodes - 1, "guess", False, 0, 0.0)


def time_guess(robot: Robot, q0: np.ndarray, qf: np.ndarray, limits: ToppSettings) -> float:
    """Minimum time of the straight joint path under the limits (TOPP), or 1 s."""
    from redopt.results import JointPath
    from redopt.timing import InfeasibleParameterization, parameterize

    s = np.linspace(0.0, 1.0, 101)
    path = JointPath(s, q0 + s[:, None] * (qf - q0))
    try:
        return max(parameterize(robot, path, limits).duration, 1e-2)
    except InfeasibleParameterization:
        return 1.0
