"""Step 2 with a bound on the torque rate |dtau_i/dt| (issue 17, item 3).

TOPP-RA's minimum-time motion is bang-bang: s-dd is constant on each grid
interval, so the torques jump wherever s-dd switches, and no bound on
dtau/dt can hold. A bound on the torque rate needs a motion of third order:
here s(t) is a cubic on each of N equal time intervals (the path jerk s-ddd
is constant on each), so s-dd, the torques and their rates are continuous in
time; the rates jump only with the jerk, at the knots. This is the idea of
Constantinescu and Croft (2000), written as a direct transcription rather
than their phase-plane search.

With the knots' s-dot_k and s-dd_k and the interval h = t_f / N, the jerk is
j_k = (s-dd_k+1 - s-dd_k) / h and constant jerk integrates exactly:

    s_k+1 = s_k + s-dot_k h + (2 s-dd_k + s-dd_k+1) h^2 / 6,
    s-dot_k+1 = s-dot_k + (s-dd_k + s-dd_k+1) h / 2.

The motion starts and ends at rest with s-dd = 0, so that the torque leaves
and reaches the static torque g(q) continuously: a drive holding the arm
still can follow it.

The torque is eq. (2.4), tau = a(s) s-dd + b(s) s-dot^2 + g(s), and its rate

    dtau/dt = (a'(s) s-dd + b'(s) s-dot^2 + g'(s)) s-dot + 2 b(s) s-dot s-dd + a(s) j.

a, b, g and q' are cubic B-splines (CasADi) through RNEA's values at step
1's samples (at most 2001 points), so the rates are exact derivatives of a smooth model of the
torques. The torque, velocity and rate bounds hold at every knot (the rate
with the jerk on both sides) and at every interval's midpoint. The
independent check (:func:`redopt.verify.check_plan`) resamples the motion
densely in time and recomputes the torques by RNEA, so a bound that only
holds where the program looks is caught there. The planner then runs step 2
again (``topp.regrid``): on twice the intervals for torques above their
limits, and with the program's rate bound tightened by the excess found for
rates above theirs (the B-splines smooth the jumps of the joint path's third
derivative at step 1's samples, which the motion's own torques keep).

The program, minimum t_f, is solved by IPOPT from TOPP-RA's motion slowed by
5 % on up to 160 intervals; a finer mesh starts from the 160-interval motion
(160, 320, ... N).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from redopt.results import CubicTimeParameterization, JointPath, TimeParameterization
from redopt.timing.coefficients import dynamics_coefficients

#: Time intervals of the program when the task does not give ``topp.rate_intervals``.
DEFAULT_INTERVALS = 160

#: The most points of the program's tables of a, b, g and q' along s.
MAX_TABLE_POINTS = 2001

#: The coarsest mesh of the sequence :func:`rate_limited` solves.
COARSEST_INTERVALS = 160


class TorqueRateFailure(Exception):
    """IPOPT did not converge; ``return_status`` is IPOPT's."""

    def __init__(self, return_status: str, message: str) -> None:
        super().__init__(message)
        self.return_status = return_status


@dataclass(frozen=True)
class RateProblem:
    """What the third-order program needs, as plain arrays.

    Attributes:
        grid: s grid of the tables, shape (K,).
        a, b, g: Coefficients of eq. (2.4) on the grid, each (K, n).
        qp: q'(s) on the grid, shape (K, n).
        torque_limits: |tau_i| bounds [Nm], shape (n,) (inf: none).
        velocity_limits: |qd_i| bounds [rad/s], shape (n,) (inf: none).
        rate_limits: |dtau_i/dt| bounds [Nm/s], shape (n,).
    """

    grid: np.ndarray
    a: np.ndarray
    b: np.ndarray
    g: np.ndarray
    qp: np.ndarray
    torque_limits: np.ndarray
    velocity_limits: np.ndarray
    rate_limits: np.ndarray


def rate_problem(robot, joint_path: JointPath, settings, grid: np.ndarray) -> RateProblem:
    """The program's tables on ``grid`` and the applied bounds of ``settings``."""
    a, b, g = dynamics_coefficients(robot, joint_path, grid)
    n = robot.n
    return RateProblem(
        grid=grid,
        a=a,
        b=b,
        g=g,
        qp=joint_path(grid, 1),
        torque_limits=(
            settings.torque_limits(robot) / settings.torque_tightening
            if settings.torque
            else np.full(n, np.inf)
        ),
        velocity_limits=(
            settings.velocity_limits(robot) if settings.velocity else np.full(n, np.inf)
        ),
        rate_limits=settings.torque_rate_limits(robot) / settings.rate_tightening,
    )


def rate_limited(
    problem: RateProblem,
    start: TimeParameterization,
    intervals: int = DEFAULT_INTERVALS,
    max_iterations: int = 500,
    time_limit_s: float = 120.0,
) -> CubicTimeParameterization:
    """The minimum-time third-order motion under the torque, velocity and rate bounds.

    The program is solved on a sequence of meshes, from about
    :data:`COARSEST_INTERVALS` intervals doubling to ``intervals``, each
    started from the motion of the one before (sampled at its knots, which
    is exact): the first, from TOPP-RA's motion slowed by 5 %.

    Args:
        problem: Tables and bounds.
        start: TOPP-RA's motion on the same joint path; its t_f is recorded as
            ``minimum_duration`` (the minimum time without the rate bound).
        intervals: Number N of equal time intervals of the result.
        max_iterations: IPOPT's iteration limit, per mesh.
        time_limit_s: IPOPT's CPU-time limit [s], per mesh (CPU time: a busy
            machine slows the solve but does not fail it).

    Raises:
        TorqueRateFailure: IPOPT did not converge on a mesh.
    """
    meshes = [int(intervals)]
    while meshes[0] >= 2 * COARSEST_INTERVALS:
        meshes.insert(0, meshes[0] // 2)
    guess: TimeParameterization = start.slowed_to(1.05 * start.duration)
    for mesh in meshes:
        guess = _solve(problem, guess, mesh, max_iterations, time_limit_s)
    return dataclasses.replace(
        guess,
        mvc_torque=np.interp(guess.grid, start.grid, start.mvc_torque),
        mvc_velocity=np.interp(guess.grid, start.grid, start.mvc_velocity),
        minimum_duration=start.duration,
    )


def _solve(
    problem: RateProblem,
    start: TimeParameterization,
    N: int,
    max_iterations: int,
    time_limit_s: float,
) -> CubicTimeParameterization:
    """The program on N intervals, from the motion ``start``."""
    import casadi as ca

    grid = problem.grid

    def spline(name: str, values: np.ndarray):
        return ca.interpolant(name, "bspline", [grid], np.ascontiguousarray(values).ravel())

    a_of, b_of, g_of, qp_of = (
        spline(name, getattr(problem, name)) for name in ("a", "b", "g", "qp")
    )
    s_sym, v_sym, w_sym, j_sym = (ca.MX.sym(name) for name in ("s", "v", "w", "j"))
    tau_expr = a_of(s_sym) * w_sym + b_of(s_sym) * v_sym**2 + g_of(s_sym)
    # d tau / dt by the chain rule through (s, s-dot, s-dd).
    rate_expr = (
        ca.jacobian(tau_expr, s_sym) * v_sym
        + ca.jacobian(tau_expr, v_sym) * w_sym
        + ca.jacobian(tau_expr, w_sym) * j_sym
    )
    point = ca.Function(
        "point", [s_sym, v_sym, w_sym, j_sym], [tau_expr, rate_expr, qp_of(s_sym) * v_sym]
    ).map(N)

    t_guess = start.duration
    # Variables scaled to O(1): s-dot in 1/t_guess, s-dd in 1/t_guess^2. MX, so
    # that the B-splines are evaluated as native calls.
    v_unit, w_unit = 1.0 / t_guess, 1.0 / t_guess**2
    T = ca.MX.sym("T")
    s = ca.MX.sym("s", N + 1)
    v_scaled = ca.MX.sym("v", N + 1)
    w_scaled = ca.MX.sym("w", N + 1)
    v, w = v_unit * v_scaled, w_unit * w_scaled
    h = T / N
    jerk = (w[1:] - w[:-1]) / h
    first, last = slice(0, N), slice(1, N + 1)
    constraints, lower, upper = [], [], []

    def add(expression, low, high):
        constraints.append(ca.vec(expression))
        size = expression.numel()
        lower.append(np.broadcast_to(low, (size,)) if np.ndim(low) == 0 else np.ravel(low))
        upper.append(np.broadcast_to(high, (size,)) if np.ndim(high) == 0 else np.ravel(high))

    # Exact integration of constant jerk over each interval.
    add(s[last] - s[first] - v[first] * h - h**2 * (2 * w[first] + w[last]) / 6, 0.0, 0.0)
    add((v[last] - v[first] - h * (w[first] + w[last]) / 2) / v_unit, 0.0, 0.0)
    # Midpoints of the intervals.
    s_mid = s[first] + v[first] * h / 2 + w[first] * h**2 / 8 + jerk * h**3 / 48
    v_mid = v[first] + w[first] * h / 2 + jerk * h**2 / 8
    w_mid = w[first] + jerk * h / 2
    add(s_mid, float(grid[0]), float(grid[-1]))
    add(v_mid / v_unit, 0.0, np.inf)
    torque_rows = np.flatnonzero(np.isfinite(problem.torque_limits)).tolist()
    velocity_rows = np.flatnonzero(np.isfinite(problem.velocity_limits)).tolist()
    rate_scale = ca.DM(problem.rate_limits)
    tau_scale = ca.DM(np.where(np.isfinite(problem.torque_limits), problem.torque_limits, 1.0))
    qd_scale = ca.DM(np.where(np.isfinite(problem.velocity_limits), problem.velocity_limits, 1.0))
    # The knots see the jerk on both sides (of the interval starting there, and
    # of the one ending there); a point's torques and velocities do not depend
    # on it, and at the last knot, at rest, they are the static torques.
    evaluations = [
        (s[first], v[first], w[first], jerk, True),
        (s[last], v[last], w[last], jerk, False),
        (s_mid, v_mid, w_mid, jerk, True),
    ]
    for s_e, v_e, w_e, j_e, all_rows in evaluations:
        tau, rate, qd = point(s_e.T, v_e.T, w_e.T, j_e.T)  # each (n, N)
        add(rate / ca.repmat(rate_scale, 1, N), -1.0, 1.0)
        if not all_rows:
            continue
        if torque_rows:
            add((tau / ca.repmat(tau_scale, 1, N))[torque_rows, :], -1.0, 1.0)
        if velocity_rows:
            add((qd / ca.repmat(qd_scale, 1, N))[velocity_rows, :], -1.0, 1.0)

    variables = ca.vertcat(T, s, v_scaled, w_scaled)
    nlp = {"x": variables, "f": T / t_guess, "g": ca.vertcat(*constraints)}
    options = {
        "print_time": False,
        "ipopt": {"print_level": 0, "max_iter": max_iterations, "max_cpu_time": time_limit_s,
                  "tol": 1e-9,
                  "acceptable_tol": 1e-6, "sb": "yes"},
    }  # fmt: skip
    solver = ca.nlpsol("torque_rate", "ipopt", nlp, options)

    s0, sd0, sdd0 = start.sample_in_time(np.linspace(0.0, t_guess, N + 1))
    guess = np.concatenate([[t_guess], s0, sd0 / v_unit, sdd0 / w_unit])
    K = N + 1
    lbx = np.concatenate([[0.01 * t_guess], np.full(K, grid[0]), np.zeros(K),
                          np.full(K, -np.inf)])  # fmt: skip
    ubx = np.concatenate([[np.inf], np.full(K, grid[-1]), np.full(K, np.inf),
                          np.full(K, np.inf)])  # fmt: skip
    # Rest at both ends, with s-dd = 0 there.
    lbx[1] = ubx[1] = grid[0]
    lbx[K] = ubx[K] = grid[-1]
    for index in (1 + K, 2 * K, 1 + 2 * K, 3 * K):
        lbx[index] = ubx[index] = 0.0
    solution = solver(
        x0=np.clip(guess, lbx, ubx),
        lbx=lbx,
        ubx=ubx,
        lbg=np.concatenate(lower),
        ubg=np.concatenate(upper),
    )
    stats = solver.stats()
    if not stats.get("success", False):
        raise TorqueRateFailure(
            stats.get("return_status", "unknown"),
            f"IPOPT stopped with {stats.get('return_status', 'unknown')} after "
            f"{stats.get('iter_count', 0)} iterations on {N} intervals",
        )
    values = np.asarray(solution["x"]).ravel()
    duration = float(values[0])
    s_out = values[1 : K + 1]
    sd_out = np.maximum(v_unit * values[K + 1 : 2 * K + 1], 0.0)
    sdd_out = w_unit * values[2 * K + 1 :]
    return CubicTimeParameterization.from_knots(
        np.linspace(0.0, duration, K),
        s_out,
        sd_out,
        sdd_out,
        mvc_torque=np.interp(s_out, start.grid, start.mvc_torque),
        mvc_velocity=np.interp(s_out, start.grid, start.mvc_velocity),
    )
