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
from dataclasses import dataclass

import casadi as ca
import numpy as np

from redopt import interrupts
from redopt.collocation.problem import CollocationSettings, Goal, Solution
from redopt.collocation.transcription import (
    TRANSCRIPTIONS,
    Transcription,
    integrate_acceleration,
    interval_coefficients,
)
from redopt.model import Robot
from redopt.model.symbolic import symbolic_robot
from redopt.timing import ToppSettings


def _velocity_bezier_points(X, A, Am, h, n) -> list:
    """The inner Bezier points of qd on every interval (columns), for its bounds.

    With qdd = c0 + c1 sigma + c2 sigma^2 (:func:`interval_coefficients`),
    qd = qd_k + h (c0 sigma + c1 sigma^2 / 2 + c2 sigma^3 / 3): quadratic
    (c2 = 0, trapezoid) with inner point qd_k + h c0 / 2, or cubic with inner
    points qd_k + h c0 / 3 and qd_k + h (2 c0 / 3 + c1 / 6).
    """
    qd, start = X[n:, :-1], A[:, :-1]
    if Am is None:
        return [qd + 0.5 * h * start]
    c0, c1, _ = interval_coefficients(start, A[:, 1:], Am)
    return [qd + h * c0 / 3.0, qd + h * (2.0 * c0 / 3.0 + c1 / 6.0)]


@dataclass
class _Nlp:
    """A built NLP: the solver, where each block sits in x, and the bounds."""

    solver: ca.Function
    controls: ca.Function
    offsets: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    midpoints: bool
    scale: np.ndarray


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
        q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
        self.inverse_dynamics = ca.Function(
            "rnea", [q, qd, qdd], [sym.recursive_inverse_dynamics(q, qd, qdd)]
        )
        self.position = ca.Function("fk", [sym.q], [sym.position])
        self._nlps: dict[int, _Nlp] = {}
        #: The unit of t_f in the NLP's variables [s] (:meth:`_scales`); every
        #: NLP of this problem uses the same, so a start's result does not
        #: depend on which start built it.
        self.time_unit: float | None = None

    def _interior(self, transcription: Transcription) -> ca.Function | None:
        """Velocities and torques inside one interval, at the transcription's interior phases.

        Inputs (x_k, a_k, x_k+1, a_k+1, h) and, with midpoints, a_m; outputs
        qd and the torque by inverse dynamics along the interpolated states,
        one column per phase. One SX
        function, mapped over the intervals: its derivatives stay inside SX.
        """
        if not transcription.interior_phases:
            return None
        n = self.robot.n
        x0, x1 = ca.SX.sym("x0", 2 * n), ca.SX.sym("x1", 2 * n)
        a0, a1, h = ca.SX.sym("a0", n), ca.SX.sym("a1", n), ca.SX.sym("h")
        inputs, accelerations = [x0, a0, x1, a1, h], interval_coefficients(a0, a1)
        rnea = self.inverse_dynamics
        if transcription.has_midpoints:
            am = ca.SX.sym("am", n)
            inputs.append(am)
            accelerations = interval_coefficients(a0, a1, am)
        velocity, torque = [], []
        for sigma in transcription.interior_phases:
            q, qd, qdd = integrate_acceleration(x0[:n], x0[n:], accelerations, h, sigma)
            velocity.append(qd)
            torque.append(rnea(q, qd, qdd))
        return ca.Function("interior", inputs, [ca.horzcat(*velocity), ca.horzcat(*torque)])

    def hessian(self) -> str:
        """The Hessian IPOPT uses: ``exact`` or ``limited-memory`` (``settings.hessian``)."""
        if self.settings.hessian != "auto":
            return self.settings.hessian
        return "exact" if self.robot.n <= 4 else "limited-memory"

    def _scales(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Units of t_f [s], of a state (q [rad], qd [rad/s]) and of an acceleration [rad/s^2].

        IPOPT scales constraints but not variables: on an arm whose
        accelerations reach thousands of rad/s^2 while t_f is a tenth of a
        second, unscaled variables cost it two to three times the iterations
        (xArm goal: 245 against 61). The units are ``time_unit`` (t_f of the
        first guess unless set), the
        velocity limits, and the accelerations the torque limits give at q0
        (|M(q0)^-1| tau_max, gravity left out); a missing limit falls back to 1.
        """
        robot, n, time_unit = self.robot, self.robot.n, self.time_unit or 1.0
        velocity = self.limits.velocity_limits(robot)
        velocity = np.where(np.isfinite(velocity) & (velocity > 0), velocity, 1.0)
        torque = self.limits.torque_limits(robot)
        acceleration = np.abs(np.linalg.inv(robot.mass_matrix(self.q0))) @ torque
        acceleration = np.where(
            np.isfinite(acceleration) & (acceleration > 0), acceleration, velocity / time_unit
        )
        return float(time_unit), np.concatenate([np.ones(n), velocity]), acceleration

    def build(self, intervals: int) -> None:
        """Build the NLP on ``intervals`` intervals now (before forking workers that share it)."""
        self._nlp(intervals)

    def _nlp(self, intervals: int) -> _Nlp:
        """The NLP on ``intervals`` intervals, built once in SX and kept for every start."""
        if intervals in self._nlps:
            return self._nlps[intervals]
        robot, n = self.robot, self.robot.n
        transcription = TRANSCRIPTIONS[self.settings.transcription](intervals)
        midpoints = transcription.has_midpoints
        # The variables are in the units of _scales; the expressions below
        # see them in SI units.
        t_unit, state_unit, acceleration_unit = self._scales()
        units = [np.array([t_unit]), state_unit, acceleration_unit]
        units += [state_unit, acceleration_unit] if midpoints else []
        counts = [1, intervals + 1, intervals + 1] + ([intervals, intervals] if midpoints else [])
        variables = [
            ca.SX.sym(name, len(unit), count)
            for name, unit, count in zip(("t_f", "X", "A", "Xm", "Am"), units, counts, strict=False)
        ]
        t_f, X, A, *middle = [
            ca.mtimes(ca.diag(ca.DM(unit)), variable)
            for unit, variable in zip(units, variables, strict=True)
        ]
        # Accelerations are decision variables and torques are expressions of
        # them (inverse dynamics): cheaper derivatives than forward dynamics,
        # and the interpolated torques between nodes stay low-order.
        Xm, Am = middle if midpoints else (None, None)

        def torques(states, accelerations):
            rnea = self.inverse_dynamics.map(states.shape[1])
            return rnea(states[:n, :], states[n:, :], accelerations)

        def f(states, accelerations):
            return ca.vertcat(states[n:, :], accelerations)

        U = torques(X, A)
        Um = torques(Xm, Am) if midpoints else None
        constraints: list[tuple[ca.SX, np.ndarray, np.ndarray]] = []

        def bound(expression, lower, upper):
            rows, cols = expression.shape
            lower = np.broadcast_to(np.asarray(lower, float).reshape(-1, 1), (rows, cols))
            upper = np.broadcast_to(np.asarray(upper, float).reshape(-1, 1), (rows, cols))
            constraints.append((ca.vec(expression), lower.ravel(order="F"), upper.ravel(order="F")))

        defects = transcription.defects(f, X, A, t_f / intervals, Xm, Am)
        bound(defects, 0.0, 0.0)
        if self.goal.position is not None:
            goal = np.asarray(self.goal.position, float)
            bound(self.position(X[:n, -1]), goal, goal)
        velocity = self.limits.velocity_limits(robot) if self.limits.velocity else None
        torque = self.limits.torque_limits(robot) if self.limits.torque else None
        if torque is not None:
            bound(U, -torque, torque)
            if Um is not None:
                bound(Um, -torque, torque)
        interior = self._interior(transcription)
        if self.settings.interval_bounds and interior is not None:
            arguments = [X[:, :-1], A[:, :-1], X[:, 1:], A[:, 1:], t_f / intervals]
            if Am is not None:
                arguments.append(Am)
            inside_qd, inside_tau = interior.map(intervals)(*arguments)
            if velocity is not None:
                bound(inside_qd, -velocity, velocity)
            if torque is not None:
                bound(inside_tau, -torque, torque)
            if velocity is not None:
                # Between nodes qd is a polynomial of the phase (quadratic for the
                # trapezoid, cubic for Hermite-Simpson): it lies in the hull of its
                # Bezier points, so bounding the inner ones bounds it everywhere.
                for point in _velocity_bezier_points(X, A, Am, t_f / intervals, n):
                    bound(point, -velocity, velocity)
            if torque is not None and Um is not None:
                # The quadratic control through (u_k, u_m, u_k+1) lies in the
                # hull of its Bezier points u_k, 2 u_m - (u_k + u_k+1)/2, u_k+1:
                # bounding the middle one keeps it within bounds everywhere.
                bound(2.0 * Um - 0.5 * (U[:, :-1] + U[:, 1:]), -torque, torque)

        # Simple bounds on the variables themselves (states, t_f, boundary conditions).
        lower_x = np.full((2 * n, intervals + 1), -np.inf)
        upper_x = np.full((2 * n, intervals + 1), np.inf)
        if self.limits.position:
            lower_x[:n] = robot.limits.position_lower[:, None]
            upper_x[:n] = robot.limits.position_upper[:, None]
        if velocity is not None:
            lower_x[n:], upper_x[n:] = -velocity[:, None], velocity[:, None]
        lower_x[:n, 0] = upper_x[:n, 0] = self.q0
        lower_x[n:, 0] = upper_x[n:, 0] = 0.0
        lower_x[n:, -1] = upper_x[n:, -1] = 0.0
        if self.goal.q is not None:
            lower_x[:n, -1] = upper_x[:n, -1] = self.goal.q
        free = np.full(n * (intervals + 1), np.inf)
        lower = [np.array([1e-3]), lower_x.ravel(order="F"), -free]
        upper = [np.array([1e3]), upper_x.ravel(order="F"), free]
        if midpoints:
            lower_m = np.full((2 * n, intervals), -np.inf)
            upper_m = np.full((2 * n, intervals), np.inf)
            if self.limits.position:
                lower_m[:n] = robot.limits.position_lower[:, None]
                upper_m[:n] = robot.limits.position_upper[:, None]
            if velocity is not None:
                lower_m[n:], upper_m[n:] = -velocity[:, None], velocity[:, None]
            lower += [lower_m.ravel(order="F"), np.full(n * intervals, -np.inf)]
            upper += [upper_m.ravel(order="F"), np.full(n * intervals, np.inf)]
        w = ca.vertcat(*[ca.vec(variable) for variable in variables])
        scale = np.concatenate([np.tile(u, c) for u, c in zip(units, counts, strict=True)])
        g = ca.vertcat(*[c[0] for c in constraints])
        options = {
            "print_level": 0,
            "sb": "yes",
            **self.settings.time_limits(),
            "max_iter": 3000,
            **self.settings.ipopt,
        }
        if self.hessian() == "limited-memory":
            options = {"hessian_approximation": "limited-memory",
                       "limited_memory_max_history": 20, **options}  # fmt: skip
        problem = {"x": w, "f": t_f, "g": g}
        solver = ca.nlpsol("collocation", "ipopt", problem, {"print_time": False, "ipopt": options})
        controls = ca.Function("controls", [w], [U, Um if Um is not None else ca.SX(0, 1)])
        sizes = [variable.numel() for variable in variables]
        nlp = _Nlp(
            solver=solver,
            controls=controls,
            offsets=np.concatenate([[0], np.cumsum(sizes)]).astype(int),
            lbx=np.concatenate(lower) / scale,
            ubx=np.concatenate(upper) / scale,
            scale=scale,
            lbg=np.concatenate([c[1] for c in constraints]),
            ubg=np.concatenate([c[2] for c in constraints]),
            midpoints=midpoints,
        )
        self._nlps[intervals] = nlp
        return nlp

    def solve(self, intervals: int, guess: Solution) -> Solution:
        """One IPOPT solve on ``intervals`` intervals from ``guess``."""
        n = self.robot.n
        if self.time_unit is None:
            self.time_unit = float(guess.t_f)
        nlp = self._nlp(intervals)
        nodes = np.linspace(0.0, 1.0, intervals + 1)
        guess_q, guess_qd, guess_qdd = guess.states(nodes * guess.t_f)
        blocks = [
            np.array([guess.t_f]),
            np.vstack([guess_q.T, guess_qd.T]).ravel(order="F"),
            guess_qdd.T.ravel(order="F"),
        ]
        if nlp.midpoints:
            middle = (nodes[:-1] + 0.5 / intervals) * guess.t_f
            mq, mqd, mqdd = guess.states(middle)
            blocks += [np.vstack([mq.T, mqd.T]).ravel(order="F"), mqdd.T.ravel(order="F")]
        x0 = np.clip(np.concatenate(blocks) / nlp.scale, nlp.lbx, nlp.ubx)
        start = time.perf_counter()
        try:
            answer = nlp.solver(x0=x0, lbx=nlp.lbx, ubx=nlp.ubx, lbg=nlp.lbg, ubg=nlp.ubg)
            scaled_values = np.asarray(answer["x"]).ravel()
        except RuntimeError:
            scaled_values = x0
        values = scaled_values * nlp.scale
        # CasADi turns a Ctrl-C during the solve into a status: raise it again.
        interrupts.raise_pending()
        stats = nlp.solver.stats()
        wall = time.perf_counter() - start

        def block(index, rows):
            lo, hi = nlp.offsets[index], nlp.offsets[index + 1]
            return values[lo:hi].reshape(rows, -1, order="F")

        t_final = float(values[0])
        states, accelerations = block(1, 2 * n), block(2, n)
        U, Um = (np.asarray(v) for v in nlp.controls(scaled_values))
        middle = None
        if nlp.midpoints:
            mid_states = block(3, 2 * n)
            middle = (
                mid_states[:n].T.copy(),
                mid_states[n:].T.copy(),
                Um.reshape(n, -1).T.copy(),
                block(4, n).T.copy(),
            )
        return Solution(
            t_f=t_final,
            t=nodes * t_final,
            q=states[:n].T.copy(),
            qd=states[n:].T.copy(),
            tau=U.reshape(n, -1).T.copy(),
            intervals=intervals,
            status=str(stats.get("return_status", "unknown")),
            success=bool(stats.get("success", False)),
            iterations=int(stats.get("iter_count", 0)),
            wall_s=wall,
            qdd=accelerations.T.copy(),
            middle=middle,
        )
