"""Minimum time along a Cartesian path with the redundancy free, by direct collocation.

The joint motion and the timing are solved together: time, not the path
parameter, is the independent variable, so the arm may move in its null space
while the end effector waits (the path optimum of a redundant arm does so at
the start). The transcription, on N intervals of equal length h = T / N:

* at each knot k: q_k, qd_k, the joint acceleration a_k, and the path's s_k,
  sd_k, sdd_k; the accelerations are linear between knots and integrated
  exactly (q and s cubic, C2), so the motion between knots is the one the
  solution's :meth:`~redopt.collocation.solver.Solution.states` samples;
* f(q_k) = x(s_k) at every knot, eq. (2.9), s from 0 to 1 with sd_k >= 0;
* rest at both ends, q_0 = q0 (the task's start);
* torques by recursive Newton-Euler at every knot and at each interval's
  middle; joint velocities and positions at the knots and at the inner
  Bezier points of each interval (qd is quadratic there and q cubic: the
  hull of its Bezier points bounds each); joint accelerations (linear) and
  the path point's speed at the knots, and its acceleration (from the joint
  motion, J a + J' qd) at the knots and the middles.

The NLP is built in MX from per-knot and per-interval SX functions mapped
over the mesh, so its size and build time grow with N only through the map,
and IPOPT runs on the exact Hessian of the Lagrangian.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from redopt import interrupts
from redopt.collocation.path_expression import path_expression
from redopt.collocation.path_solution import PathSolution
from redopt.collocation.problem import CollocationSettings
from redopt.collocation.separable import Piece, constraint_jacobian, lagrangian_hessian
from redopt.collocation.transcription import integrate_acceleration, interval_coefficients
from redopt.model import Robot
from redopt.model.symbolic import symbolic_robot
from redopt.paths import CartesianPath
from redopt.timing import ToppSettings

#: IPOPT's options when the guess is a solution on a coarser mesh: a small
#: barrier parameter, and no push away from the bounds the guess sits on
#: (with the defaults, refining the UR10 line from 100 to 200 intervals climbs
#: from 0.3700 s to another basin at 0.3919 s; with these it ends at 0.3699 s).
WARM_START = {"mu_init": 1e-6, "bound_push": 1e-8, "bound_frac": 1e-8}


@dataclass
class _Nlp:
    solver: ca.Function
    torques: ca.Function
    constraints: ca.Function
    lbx: np.ndarray
    ubx: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    scale: np.ndarray


class AlongPath:
    """The NLP of the minimum time along ``path`` from rest at q0 to rest at its end.

    Args:
        robot: The robot (its task coordinates f(q) match the path's).
        path: The Cartesian path x(s), s in [0, 1].
        q0: Start configuration on the path [rad].
        limits: The limits applied (torque, velocity, ranges, accelerations,
            path speed and acceleration).
        settings: IPOPT's options, wall-time limit and Hessian.
        time_unit: The unit of T in the NLP's variables [s] (the first guess's
            t_f): every mesh of a problem uses the same.
    """

    def __init__(
        self,
        robot: Robot,
        path: CartesianPath,
        q0: np.ndarray,
        limits: ToppSettings,
        settings: CollocationSettings,
        time_unit: float,
    ) -> None:
        self.robot, self.path, self.q0 = robot, path, np.asarray(q0, float)
        self.limits, self.settings, self.time_unit = limits, settings, float(time_unit)
        self._nlps: dict[tuple[int, bool, float | None], _Nlp] = {}
        self._knot, self._interval = self._functions()

    @property
    def width(self) -> int:
        """Variables per knot: q, qd, a (n each) and s, sd, sdd."""
        return 3 * self.robot.n + 3

    def units(self) -> np.ndarray:
        """Units of one knot's variables (IPOPT scales constraints, not variables).

        q [rad] and s in 1; qd in the velocity limits; a in the accelerations the
        torque limits give at q0 (|M(q0)^-1| tau_max); sd and sdd in 1/T and 1/T^2.
        """
        robot, T = self.robot, self.time_unit
        velocity = self.limits.velocity_limits(robot)
        velocity = np.where(np.isfinite(velocity) & (velocity > 0), velocity, 1.0 / T)
        torque = self.limits.torque_limits(robot)
        acceleration = np.abs(np.linalg.inv(robot.mass_matrix(self.q0))) @ torque
        acceleration = np.where(
            np.isfinite(acceleration) & (acceleration > 0), acceleration, velocity / T
        )
        return np.concatenate([np.ones(robot.n), velocity, acceleration, [1.0, 1 / T, 1 / T**2]])

    def _functions(self) -> tuple[ca.Function, ca.Function]:
        """The per-knot and per-interval constraint functions (SX), in SI units."""
        robot, n, limits = self.robot, self.robot.n, self.limits
        sym = symbolic_robot(robot)
        torque_unit = self.limits.torque_limits(robot)
        z0, z1, h = ca.SX.sym("z0", self.width), ca.SX.sym("z1", self.width), ca.SX.sym("h")

        def parts(z):
            return z[:n], z[n : 2 * n], z[2 * n : 3 * n], z[3 * n], z[3 * n + 1], z[3 * n + 2]

        def rnea(q, qd, a):
            return sym.recursive_inverse_dynamics(q, qd, a) / ca.DM(torque_unit)

        def point_acceleration(q, qd, a):
            """The task point's squared acceleration [m^2/s^4] from the joint motion.

            J a + J' qd (by the recursive forward pass), as the check
            measures it: between knots the joints are not tied to x(s(t)),
            and a bound on x' s-dd + x'' s-dot^2 alone lets the motion
            exceed it by 2 % (UR10 line).
            """
            if limits.path_acceleration is None:
                return []
            return [ca.sumsqr(sym.task_point_acceleration(q, qd, a))]

        q, qd, a, s, sd, sdd = parts(z0)
        x, x_s, _ = path_expression(self.path, s)
        position = ca.substitute(sym.position, sym.q, q)
        knot = [position - x, rnea(q, qd, a)]
        if limits.path_speed is not None:
            # At the knots, where f(q) = x(s): the check finds at most 0.5 % more
            # between them on the UR10 line.
            knot.append(ca.sumsqr(x_s[:3] * sd))
        knot += point_acceleration(q, qd, a)
        knot_function = ca.Function("knot", [z0], [ca.vertcat(*knot)])

        q1, qd1, a1, s1, sd1, sdd1 = parts(z1)
        joints = interval_coefficients(a, a1)
        end_q, end_qd, _ = integrate_acceleration(q, qd, joints, h, 1.0)
        end_s, end_sd, _ = integrate_acceleration(s, sd, interval_coefficients(sdd, sdd1), h, 1.0)
        middle_q, middle_qd, middle_a = integrate_acceleration(q, qd, joints, h, 0.5)
        interval = [
            ca.vertcat(q1 - end_q, qd1 - end_qd, s1 - end_s, sd1 - end_sd),
            rnea(middle_q, middle_qd, middle_a),
            qd + 0.5 * h * a,  # the inner Bezier point of the quadratic qd
            q + h * qd / 3.0,  # the inner Bezier points of the cubic q
            q1 - h * qd1 / 3.0,
            *point_acceleration(middle_q, middle_qd, middle_a),
        ]
        interval_function = ca.Function("interval", [z0, z1, h], [ca.vertcat(*interval)])
        return knot_function, interval_function

    def _nlp(self, intervals: int, warm: bool = False, barrier: float | None = None) -> _Nlp:
        key = (intervals, warm, barrier)
        if key in self._nlps:
            return self._nlps[key]
        robot, n, limits, width = self.robot, self.robot.n, self.limits, self.width
        units = self.units()
        scale = np.concatenate([[self.time_unit], np.tile(units, intervals + 1)])
        w = ca.MX.sym("w", 1 + width * (intervals + 1))
        values = w * ca.DM(scale)
        T = values[0]
        Z = ca.reshape(values[1:], width, intervals + 1)
        knots = self._knot.map(intervals + 1)(Z)
        inside = self._interval.map(intervals)(
            Z[:, :-1], Z[:, 1:], ca.repmat(T / intervals, 1, intervals)
        )

        m = len(robot.rows) + (0 if robot.orientation is None else robot.orientation.dim)
        rows_lower, rows_upper = [np.zeros(m)], [np.zeros(m)]
        infinite = np.full(n, np.inf)
        if limits.torque:
            rows_lower.append(-np.ones(n)), rows_upper.append(np.ones(n))
        else:
            rows_lower.append(-infinite), rows_upper.append(infinite)
        if limits.path_speed is not None:
            rows_lower.append([0.0]), rows_upper.append([limits.path_speed**2])
        if limits.path_acceleration is not None:
            rows_lower.append([0.0]), rows_upper.append([limits.path_acceleration**2])
        velocity = limits.velocity_limits(robot) if limits.velocity else infinite
        torque_bound = np.ones(n) if limits.torque else infinite
        lowest, highest = -infinite, infinite
        if limits.position:
            lowest, highest = robot.limits.position_lower, robot.limits.position_upper
        accelerated = [limits.path_acceleration**2] if limits.path_acceleration is not None else []
        interval_lower = np.concatenate(
            [
                np.zeros(2 * n + 2),
                -torque_bound,
                -velocity,
                lowest,
                lowest,
                np.zeros(len(accelerated)),
            ]
        )
        interval_upper = np.concatenate(
            [np.zeros(2 * n + 2), torque_bound, velocity, highest, highest, accelerated]
        )
        lbg = np.concatenate([np.tile(np.concatenate(rows_lower), intervals + 1),
                              np.tile(interval_lower, intervals)])  # fmt: skip
        ubg = np.concatenate([np.tile(np.concatenate(rows_upper), intervals + 1),
                              np.tile(interval_upper, intervals)])  # fmt: skip
        g = ca.vertcat(ca.vec(knots), ca.vec(inside))

        lower = np.full((width, intervals + 1), -np.inf)
        upper = np.full((width, intervals + 1), np.inf)
        if limits.position:
            lower[:n], upper[:n] = (
                robot.limits.position_lower[:, None],
                robot.limits.position_upper[:, None],
            )
        if limits.velocity:
            lower[n : 2 * n], upper[n : 2 * n] = -velocity[:, None], velocity[:, None]
        if limits.acceleration:
            bound = limits.acceleration_limits(robot)[:, None]
            lower[2 * n : 3 * n], upper[2 * n : 3 * n] = -bound, bound
        lower[3 * n], upper[3 * n] = 0.0, 1.0  # s
        lower[3 * n + 1] = 0.0  # sd >= 0
        lower[:n, 0] = upper[:n, 0] = self.q0
        lower[n : 2 * n, 0] = upper[n : 2 * n, 0] = 0.0
        lower[n : 2 * n, -1] = upper[n : 2 * n, -1] = 0.0
        lower[3 * n, 0] = upper[3 * n, 0] = 0.0
        lower[3 * n, -1] = upper[3 * n, -1] = 1.0
        lower[3 * n + 1, [0, -1]] = upper[3 * n + 1, [0, -1]] = 0.0
        lbx = np.concatenate([[1e-3], lower.ravel(order="F")]) / scale
        ubx = np.concatenate([[1e3], upper.ravel(order="F")]) / scale

        options = {
            "print_level": 0,
            "sb": "yes",
            **self.settings.time_limits(),
            "max_iter": 3000,
            **(WARM_START if warm else {} if barrier is None else {"mu_init": barrier}),
            **self.settings.ipopt,
        }
        extra = {}
        if self.settings.hessian == "limited-memory":
            options = {"hessian_approximation": "limited-memory", **options}
        pieces = self._pieces(intervals, scale, knots.shape[0], g.numel())
        extra["jac_g"] = constraint_jacobian(len(scale), g.numel(), pieces)
        if self.settings.hessian != "limited-memory":
            extra["hess_lag"] = lagrangian_hessian(len(scale), g.numel(), pieces)
        solver = ca.nlpsol(
            "along_path", "ipopt", {"x": w, "f": w[0], "g": g},
            {"print_time": False, "ipopt": options, **extra},
        )  # fmt: skip
        torques = ca.Function("torques", [w], [knots[m : m + n, :]])
        constraints = ca.Function("constraints", [w], [g])
        nlp = _Nlp(solver, torques, constraints, lbx, ubx, lbg, ubg, scale)
        self._nlps[key] = nlp
        return nlp

    def _pieces(
        self, intervals: int, scale: np.ndarray, knot_rows: int, constraints: int
    ) -> list[Piece]:
        """The knot and interval functions and where they sit (:mod:`.separable`)."""
        width = self.width
        y = ca.SX.sym("y", 2 * width + 1)
        interval = ca.Function(
            "interval", [y], [self._interval(y[:width], y[width : 2 * width], y[2 * width])]
        )
        interval_rows = (constraints - knot_rows * (intervals + 1)) // intervals
        knot_columns = 1 + width * np.arange(intervals + 1)[:, None] + np.arange(width)
        interval_columns = np.hstack(
            [knot_columns[:-1], knot_columns[1:], np.zeros((intervals, 1), int)]
        )
        interval_factors = scale[interval_columns]
        interval_factors[:, -1] = self.time_unit / intervals  # h = T / N
        pieces = [
            Piece(self._knot, knot_columns, scale[knot_columns],
                  knot_rows * np.arange(intervals + 1)[:, None] + np.arange(knot_rows)),
            Piece(interval, interval_columns, interval_factors,
                  knot_rows * (intervals + 1) + interval_rows * np.arange(intervals)[:, None]
                  + np.arange(interval_rows)),
        ]  # fmt: skip
        return pieces

    def build(self, intervals: int, warm: bool = False, barrier: float | None = None) -> None:
        """Build the NLP on ``intervals`` intervals now (before forking workers)."""
        self._nlp(intervals, warm, barrier)

    def solve(
        self, guess: PathSolution, warm: bool = False, barrier: float | None = None
    ) -> PathSolution:
        """One IPOPT solve on the guess's mesh.

        Args:
            guess: The start.
            warm: The guess is a solution (on a refined mesh): IPOPT starts with
                a small barrier parameter and pushes nothing off its bounds, so
                that it keeps the guess's active set instead of wandering to
                another basin.
            barrier: IPOPT's initial barrier parameter mu_init (None: its default).
        """
        n, intervals = self.robot.n, guess.intervals
        nlp = self._nlp(intervals, warm, barrier)
        knots = np.hstack([guess.q, guess.qd, guess.qdd, guess.s[:, None], guess.sd[:, None],
                           guess.sdd[:, None]])  # fmt: skip
        x0 = np.concatenate([[guess.t_f], knots.ravel()]) / nlp.scale
        x0 = np.clip(x0, nlp.lbx, nlp.ubx)
        arguments = {"x0": x0, "lbx": nlp.lbx, "ubx": nlp.ubx, "lbg": nlp.lbg, "ubg": nlp.ubg}
        start = time.perf_counter()
        try:
            scaled = np.asarray(nlp.solver(**arguments)["x"]).ravel()
            stats = nlp.solver.stats()
        except RuntimeError as exc:  # an evaluation error CasADi raises: a failed solve
            scaled, stats = x0, {"return_status": f"solver_failed ({exc})"[:200]}
        interrupts.raise_pending()
        wall = time.perf_counter() - start
        values = scaled * nlp.scale
        t_f = float(values[0])
        knots = values[1:].reshape(intervals + 1, self.width)
        tau = np.asarray(nlp.torques(scaled)).T * self.limits.torque_limits(self.robot)
        return PathSolution(
            t_f=t_f,
            t=np.linspace(0.0, t_f, intervals + 1),
            q=knots[:, :n].copy(),
            qd=knots[:, n : 2 * n].copy(),
            tau=tau,
            intervals=intervals,
            status=str(stats.get("return_status", "unknown")),
            success=bool(stats.get("success", False)),
            iterations=int(stats.get("iter_count", 0)),
            wall_s=wall,
            qdd=knots[:, 2 * n : 3 * n].copy(),
            s=knots[:, 3 * n].copy(),
            sd=knots[:, 3 * n + 1].copy(),
            sdd=knots[:, 3 * n + 2].copy(),
        )
