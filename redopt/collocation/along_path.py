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
from redopt.collocation.path_pieces import Structure, interval_rows, knot_rows, piece_functions
from redopt.collocation.path_solution import PathSolution
from redopt.collocation.problem import CollocationSettings
from redopt.collocation.separable import (
    Piece,
    constraint_jacobian,
    constraint_values,
    lagrangian_hessian,
)
from redopt.collocation.tightening import Tightening
from redopt.model import Robot
from redopt.paths import CartesianPath
from redopt.timing import ToppSettings

#: IPOPT's options when the guess is a solution on a coarser mesh: a small
#: barrier parameter, and no push away from the bounds the guess sits on
#: (with the defaults, refining the UR10 line from 100 to 200 intervals climbs
#: from 0.3700 s to another basin at 0.3919 s; with these it ends at 0.3699 s).
WARM_START = {"mu_init": 1e-6, "bound_push": 1e-8, "bound_frac": 1e-8}

#: The multipliers of parameters (there are none) and the bounds' consistency
#: would ask CasADi for the gradient of the Lagrangian through the compiled
#: derivative pieces, which have no derivatives of their own.
#: IPOPT's options when the guess is a solution on the same mesh with its
#: multipliers (bounds tightened since): it starts from the solution's primal
#: and dual point instead of its own.
SAME_MESH = {
    "warm_start_init_point": "yes",
    "mu_init": 1e-7,
    "warm_start_bound_push": 1e-9,
    "warm_start_bound_frac": 1e-9,
    "warm_start_slack_bound_push": 1e-9,
    "warm_start_slack_bound_frac": 1e-9,
    "warm_start_mult_bound_push": 1e-9,
}

NO_GRADIENT = {"calc_lam_p": False, "bound_consistency": False}

#: MUMPS orders the KKT matrix by approximate minimum degree (AMD) rather
#: than by its automatic choice: on the banded matrices of a mesh along the
#: path, IPOPT's time falls from 2.6-3.2 s to 1.3-1.8 s on the LWR line and
#: from 1.7 to 1.45 s on the xArm 7 circle, the same solutions.
LINEAR_SOLVER = {"mumps_pivot_order": 0}


@dataclass
class _Nlp:
    solver: ca.Function
    w: ca.MX
    g: ca.MX
    lbx: np.ndarray
    ubx: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    scale: np.ndarray
    #: Indices into g of the rows a tightening scales: torque (knots, then
    #: middles; one row per joint) and the path point's squared speed and
    #: acceleration (knots, then middles).
    torque_rows: tuple[np.ndarray, np.ndarray]
    speed_rows: np.ndarray
    acceleration_rows: tuple[np.ndarray, np.ndarray]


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
        self.structure = Structure(
            path_speed=limits.path_speed is not None,
            path_acceleration=limits.path_acceleration is not None,
        )
        self.functions = piece_functions(robot, path, limits.torque_limits(robot), self.structure)
        self._knot_rows = knot_rows(robot, self.structure)
        self._interval_rows = interval_rows(robot, self.structure)
        self._knot_rows_count = max(r.stop for r in self._knot_rows.values())
        self._interval_rows_count = max(r.stop for r in self._interval_rows.values())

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

    def _nlp(
        self,
        intervals: int,
        warm: bool | str = False,
        barrier: float | None = None,
        tol: float | None = None,
    ) -> _Nlp:
        key = (intervals, warm, barrier, tol)
        if key in self._nlps:
            return self._nlps[key]
        robot, n, limits, width = self.robot, self.robot.n, self.limits, self.width
        units = self.units()
        scale = np.concatenate([[self.time_unit], np.tile(units, intervals + 1)])
        pieces = self._pieces(intervals, scale)
        w, g = constraint_values(len(scale), pieces)
        knot_count = pieces[0].rows.shape[1]
        interval_count = pieces[1].rows.shape[1]

        infinite = np.full(n, np.inf)
        torque_bound = np.ones(n) if limits.torque else infinite
        knot_lower, knot_upper = np.zeros(knot_count), np.zeros(knot_count)
        knot, inside = self._knot_rows, self._interval_rows
        knot_lower[knot["torque"]], knot_upper[knot["torque"]] = -torque_bound, torque_bound
        if limits.path_speed is not None:
            knot_upper[knot["path_speed"]] = limits.path_speed**2
        if limits.path_acceleration is not None:
            knot_upper[knot["path_acceleration"]] = limits.path_acceleration**2
        velocity = limits.velocity_limits(robot) if limits.velocity else infinite
        lowest, highest = -infinite, infinite
        if limits.position:
            lowest, highest = robot.limits.position_lower, robot.limits.position_upper
        interval_lower, interval_upper = np.zeros(interval_count), np.zeros(interval_count)
        for name, lower, upper in (
            ("torque", -torque_bound, torque_bound),
            ("velocity_bezier", -velocity, velocity),
            ("position_bezier", np.tile(lowest, 2), np.tile(highest, 2)),
            ("s_rate_bezier", [0.0], [np.inf]),
        ):
            interval_lower[inside[name]], interval_upper[inside[name]] = lower, upper
        if limits.path_acceleration is not None:
            interval_upper[inside["path_acceleration"]] = limits.path_acceleration**2
        lbg, ubg = np.zeros(g.numel()), np.zeros(g.numel())
        for piece, lower, upper in ((pieces[0], knot_lower, knot_upper),
                                    (pieces[1], interval_lower, interval_upper)):  # fmt: skip
            lbg[piece.rows], ubg[piece.rows] = lower[None, :], upper[None, :]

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
            **self.settings.time_limits(along_path=True),
            "max_iter": 3000,
            **LINEAR_SOLVER,
            **(
                SAME_MESH
                if warm == "same_mesh"
                else WARM_START
                if warm
                else {}
                if barrier is None
                else {"mu_init": barrier}
            ),  # fmt: skip
            **({} if tol is None else {"tol": tol}),
            **self.settings.ipopt,
        }
        extra = {"jac_g": constraint_jacobian(len(scale), g.numel(), pieces)}
        if self.settings.hessian == "limited-memory":
            options = {"hessian_approximation": "limited-memory", **options}
        else:
            extra["hess_lag"] = lagrangian_hessian(len(scale), g.numel(), pieces)
        solver = ca.nlpsol(
            "along_path", "ipopt", {"x": w, "f": w[0], "g": g},
            {"print_time": False, "ipopt": options, **NO_GRADIENT, **extra},
        )  # fmt: skip

        def rows(piece, where):
            return piece.rows[:, where]

        acceleration = knot.get("path_acceleration"), inside.get("path_acceleration")
        nlp = _Nlp(
            solver, w, g, lbx, ubx, lbg, ubg, scale,
            torque_rows=(rows(pieces[0], knot["torque"]), rows(pieces[1], inside["torque"])),
            speed_rows=rows(pieces[0], knot["path_speed"]).ravel(),
            acceleration_rows=tuple(
                rows(p, a).ravel() for p, a in zip(pieces, acceleration, strict=True)
            ),
        )  # fmt: skip
        self._nlps[key] = nlp
        return nlp

    def _pieces(self, intervals: int, scale: np.ndarray) -> list[Piece]:
        """The knot and interval pieces and where they sit (:mod:`.separable`)."""
        width, functions = self.width, self.functions
        knot_rows = self._knot_rows_count
        interval_rows = self._interval_rows_count
        knot_columns = 1 + width * np.arange(intervals + 1)[:, None] + np.arange(width)
        interval_columns = np.hstack(
            [knot_columns[:-1], knot_columns[1:], np.zeros((intervals, 1), int)]
        )
        interval_factors = scale[interval_columns]
        interval_factors[:, -1] = self.time_unit / intervals  # h = T / N
        first_interval_row = knot_rows * (intervals + 1)
        return [
            Piece(functions.knot, knot_columns, scale[knot_columns],
                  knot_rows * np.arange(intervals + 1)[:, None] + np.arange(knot_rows),
                  functions.parameters),
            Piece(functions.interval, interval_columns, interval_factors,
                  first_interval_row + interval_rows * np.arange(intervals)[:, None]
                  + np.arange(interval_rows), functions.parameters),
        ]  # fmt: skip

    def knot(self, z: np.ndarray) -> np.ndarray:
        """The knot piece's rows at one knot's variables z (SI units)."""
        return np.asarray(self.functions.knot["value"](z, self.functions.parameters)).ravel()

    def interval(self, z0: np.ndarray, z1: np.ndarray, h: float) -> np.ndarray:
        """The interval piece's rows between two knots' variables, h [s] apart."""
        y = np.concatenate([z0, z1, [h]])
        return np.asarray(self.functions.interval["value"](y, self.functions.parameters)).ravel()

    def knot_jacobian(self, z: np.ndarray) -> np.ndarray:
        """The knot piece's Jacobian at z, as the NLP's derivatives take it."""
        jacobian = self.functions.knot["jacobian"](z, self.functions.parameters)[1]
        return np.asarray(ca.densify(jacobian))

    def constraints(self, intervals: int) -> ca.Function:
        """g(w) of the NLP on ``intervals`` intervals (scaled variables), for tests."""
        nlp = self._nlp(intervals)
        return ca.Function("constraints", [nlp.w], [nlp.g])

    def build(
        self,
        intervals: int,
        warm: bool = False,
        barrier: float | None = None,
        tol: float | None = None,
    ) -> None:
        """Build the NLP on ``intervals`` intervals now (before forking workers)."""
        self._nlp(intervals, warm, barrier, tol)

    def solve(
        self,
        guess: PathSolution,
        warm: bool = False,
        barrier: float | None = None,
        tightening: Tightening | None = None,
        tol: float | None = None,
    ) -> PathSolution:
        """One IPOPT solve on the guess's mesh.

        Args:
            guess: The start.
            warm: The guess is a solution (on a refined mesh): IPOPT starts with
                a small barrier parameter and pushes nothing off its bounds, so
                that it keeps the guess's active set instead of wandering to
                another basin.
            barrier: IPOPT's initial barrier parameter mu_init (None: its default).
            tightening: Bounds tighter than the limits, where a check found excesses.
            tol: IPOPT's convergence tolerance (None: the task's, or IPOPT's 1e-8).
        """
        n, intervals = self.robot.n, guess.intervals
        nlp = self._nlp(intervals, warm, barrier, tol)
        lbg, ubg = nlp.lbg, nlp.ubg
        if tightening is not None and tightening.tightened:
            lbg, ubg = tightening.bounds(
                nlp.lbg, nlp.ubg, nlp.torque_rows, nlp.speed_rows, nlp.acceleration_rows
            )
        same_mesh = warm and guess.multipliers is not None
        if same_mesh:
            nlp = self._nlp(intervals, "same_mesh", barrier, tol)
        knots = np.hstack([guess.q, guess.qd, guess.qdd, guess.s[:, None], guess.sd[:, None],
                           guess.sdd[:, None]])  # fmt: skip
        x0 = np.concatenate([[guess.t_f], knots.ravel()]) / nlp.scale
        x0 = np.clip(x0, nlp.lbx, nlp.ubx)
        arguments = {"x0": x0, "lbx": nlp.lbx, "ubx": nlp.ubx, "lbg": lbg, "ubg": ubg}
        if same_mesh:
            arguments["lam_x0"], arguments["lam_g0"] = guess.multipliers
        start, cpu_start = time.perf_counter(), time.process_time()
        multipliers = None
        try:
            output = nlp.solver(**arguments)
            scaled = np.asarray(output["x"]).ravel()
            multipliers = (np.asarray(output["lam_x"]).ravel(), np.asarray(output["lam_g"]).ravel())
            stats = nlp.solver.stats()
        except RuntimeError as exc:  # an evaluation error CasADi raises: a failed solve
            scaled, stats = x0, {"return_status": f"solver_failed ({exc})"[:200]}
        interrupts.raise_pending()
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
        values = scaled * nlp.scale
        t_f = float(values[0])
        knots = values[1:].reshape(intervals + 1, self.width)
        q, qd, qdd = knots[:, :n], knots[:, n : 2 * n], knots[:, 2 * n : 3 * n]
        tau = self.robot.inverse_dynamics_along(q, qd, qdd)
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
            cpu_s=cpu,
            qdd=qdd.copy(),
            s=knots[:, 3 * n].copy(),
            sd=knots[:, 3 * n + 1].copy(),
            sdd=knots[:, 3 * n + 2].copy(),
            multipliers=multipliers,
        )
