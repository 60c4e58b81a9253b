"""Step 2: time-optimal parameterization of a joint path (§2.2) with TOPP-RA.

The torque bounds (2.3) become, along q(s), the linear constraints (2.4) on
(s-dd, s-dot^2): tau_min <= a(s) s-dd + b(s) s-dot^2 + g(s) <= tau_max, with
a = M q' and b = M q'' + S(q, q') q'. The coefficients come from Pinocchio's
RNEA; toppra's reachability analysis then finds the fastest rest-to-rest s(t).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from redopt.model import Robot
from redopt.model.robot import AppliedLimits
from redopt.results import JointPath, TimeParameterization
from redopt.timing import torque_rate
from redopt.timing.coefficients import dynamics_coefficients

#: |a_i(s)| below this is a zero-inertia point of joint i (§2.2) [Nm per unit s-dd].
ZERO_INERTIA = 1e-12


class InfeasibleParameterization(Exception):
    """No parameterization of the path satisfies the limits."""


@dataclass(frozen=True)
class ToppSettings(AppliedLimits):
    """What step 2 enforces and on which grid.

    The limits are :class:`~redopt.model.robot.AppliedLimits`'s (step 2
    cannot enforce joint position ranges on a given joint path; the
    independent check reports them).

    Attributes:
        gridpoints: Number of grid points on [0, 1]; None uses the step-1 samples.
        refine_tolerance: If given, the grid is refined (intervals doubled) until
            t_f changes by less than this share between two grids.
        max_gridpoints: The finest grid refinement may reach.
        regrid: How many times the planner may double the grid's intervals when
            the check finds torques or velocities above the limits between grid
            points (:func:`redopt.planner.plan`).
        sd_start: Path velocity at s = 0 [1/s] (0 for a start at rest).
        sd_end: Path velocity at s = 1 [1/s] (0 for a stop at rest).
        duration: A prescribed motion time T [s], at least the minimum t_f*; None
            for the minimum time (:meth:`TimeParameterization.slowed_to`).
        rate_intervals: Equal time intervals of the third-order motion when a
            torque-rate bound applies (:mod:`redopt.timing.torque_rate`).
        rate_tightening: The program's torque-rate bound is the applied one
            divided by this (>= 1; set by the planner when the check finds the
            rates of the motion above the bound).
        torque_tightening: Likewise for the torque bound of the program (the
            third-order one, or TOPP-RA's on its last run), set when the motion's
            RNEA torques exceed it by a small excess.
    """

    gridpoints: int | None = None
    refine_tolerance: float | None = None
    max_gridpoints: int = 65537
    regrid: int = 5
    sd_start: float = 0.0
    sd_end: float = 0.0
    duration: float | None = None
    rate_intervals: int = 160
    rate_tightening: float = 1.0
    torque_tightening: float = 1.0


def linear_mvc(A: np.ndarray, B: np.ndarray, C: np.ndarray) -> np.ndarray:
    """The maximum velocity curve of rows A u + B x <= C, u = s-dd, x = s-dot^2 [1/s].

    A, B, C have shape (K, r): r rows at each of K grid points. A row with
    A > 0 bounds u from above by a line in x, one with A < 0 from below; a
    feasible u exists iff every lower line lies below every upper line, each
    pair a linear inequality in x (§2.2's alpha_i(x) <= beta_j(x)). Rows with
    A = 0 bound x directly. The curve is the root of the largest x meeting all
    of them, and 0 where even x = 0 fails.
    """
    upper = A > ZERO_INERTIA
    lower = A < -ZERO_INERTIA
    safe = np.where(upper | lower, A, 1.0)
    # u <= h0 + h1 x (upper rows), u >= l0 + l1 x (lower rows).
    h0, h1 = C / safe, -B / safe
    # Pairwise, lower row i and upper row j: (l1_i - h1_j) x <= h0_j - l0_i.
    slope = h1[:, :, None] - h1[:, None, :]
    room = h0[:, None, :] - h0[:, :, None]
    pair = lower[:, :, None] & upper[:, None, :]
    slope = np.where(pair, slope, 0.0)
    room = np.where(pair, room, np.inf)
    x_max = np.where(slope > 0, room / np.where(slope > 0, slope, 1.0), np.inf).min(axis=(1, 2))
    infeasible_at_rest = (room < 0).any(axis=(1, 2))
    # Rows without u: B x <= C.
    direct = ~(upper | lower)
    with np.errstate(divide="ignore", invalid="ignore"):
        bound = np.where(direct & (B > 0), C / np.where(B > 0, B, 1.0), np.inf)
    infeasible_at_rest |= (direct & (C < 0)).any(axis=1)
    x_max = np.minimum(x_max, bound.min(axis=1))
    return np.where(infeasible_at_rest, 0.0, np.sqrt(np.maximum(x_max, 0.0)))


def symmetric_rows(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, limits: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """|a u + b x + c| <= limits (per column) as rows A u + B x <= C, shape (K, 2n)."""
    return (
        np.hstack([a, -a]),
        np.hstack([b, -b]),
        np.hstack([limits - c, limits + c]),
    )


def torque_mvc(
    a: np.ndarray, b: np.ndarray, g: np.ndarray, torque_limits: np.ndarray
) -> np.ndarray:
    """Maximum velocity curve MVC_t(s) of §2.2 from the coefficients of eq. (2.4) [1/s].

    For x = s-dot^2, joint i bounds s-dd between the lines alpha_i(x) and
    beta_i(x) of §2.2; alpha(x) <= beta(x) holds iff alpha_i(x) <= beta_j(x)
    for every pair (i, j), each a linear inequality in x. MVC_t is the root of
    the largest x meeting all of them, and 0 where even x = 0 fails.
    """
    return linear_mvc(*symmetric_rows(a, b, g, torque_limits))


#: Sides of the regular polygon inscribed in the disk ||x-ddot|| <= a_max that
#: step 2 enforces: a linear stand-in for the norm, at most 0.5 % inside it.
PATH_ACCELERATION_SIDES = 32


def path_point_rows(
    xp: np.ndarray, xpp: np.ndarray, settings: ToppSettings
) -> list[tuple[np.ndarray, ...]]:
    """Rows (a, b, c, F, h) of the path point's speed and acceleration bounds, if set.

    Along the path x-dot = x' s-dot and x-ddot = x' u + x'' x (u = s-dd, x =
    s-dot^2). ||x-dot|| <= v_max is ||x'||^2 x <= v_max^2. x-ddot splits into
    a tangential part a_t = ||x'|| u + (x'.x''/||x'||) x and a normal part
    a_n = ||x''_perp|| x >= 0; ||(a_t, a_n)|| <= a_max is enforced as the
    upper half of a regular PATH_ACCELERATION_SIDES-gon inscribed in that disk.
    """
    rows = []
    speed = np.linalg.norm(xp, axis=1)
    if settings.path_speed is not None:
        rows.append(
            (np.zeros((len(xp), 1)), (speed**2)[:, None], np.zeros((len(xp), 1)),
             np.ones((1, 1)), np.array([settings.path_speed**2]))
        )  # fmt: skip
    if settings.path_acceleration is not None:
        tangent = xp / speed[:, None]
        along = np.sum(xpp * tangent, axis=1)
        normal = np.linalg.norm(xpp - along[:, None] * tangent, axis=1)
        a = np.column_stack([speed, np.zeros(len(xp))])
        b = np.column_stack([along, normal])
        sides = PATH_ACCELERATION_SIDES
        angles = 2.0 * np.pi * np.arange(sides // 2 + 1) / sides
        F = np.column_stack([np.cos(angles), np.sin(angles)])
        h = np.full(len(angles), settings.path_acceleration * np.cos(np.pi / sides))
        rows.append((a, b, np.zeros_like(a), F, h))
    return rows


def rows_mvc(a, b, c, F, h) -> np.ndarray:
    """The maximum velocity curve of the rows F (a u + b x + c) <= h [1/s]."""
    return linear_mvc(a @ F.T, b @ F.T, h[None, :] - c @ F.T)


def velocity_mvc(qp: np.ndarray, velocity_limits: np.ndarray) -> np.ndarray:
    """Maximum velocity curve MVC_v(s) = min_i qd_max_i / |q'_i(s)|, eqs. (2.7)-(2.8)."""
    with np.errstate(divide="ignore"):
        return np.min(velocity_limits / np.abs(qp), axis=1)


#: Samples per grid interval at which :func:`interval_velocity_bounds` looks at q'(s).
VELOCITY_SAMPLES = 8


def interval_velocity_bounds(
    joint_path: JointPath, grid: np.ndarray, velocity_limits: np.ndarray
) -> np.ndarray:
    """The bound on x = s-dot^2 at each grid point that keeps |qd| within limits between them.

    Step 2's motion has s-dd constant on each grid interval, so x is linear
    in s there and never above the larger of its two ends. Bounding x at
    each grid point by the least of MVC_v^2 over both intervals beside it
    (sampled at ``VELOCITY_SAMPLES`` points each) therefore bounds the
    velocities between grid points too, not only at them: toppra's
    velocity constraint, at the grid points alone, let a joint path that
    turns fast between them (WPV's wrist on the Z1 circle) exceed its
    velocity limit by 1.8 % on 1000 intervals.
    """
    fractions = np.arange(VELOCITY_SAMPLES + 1) / VELOCITY_SAMPLES
    inside = grid[:-1, None] + np.diff(grid)[:, None] * fractions[None, :]
    rates = np.abs(joint_path(inside.ravel(), 1)).reshape(*inside.shape, -1)
    with np.errstate(divide="ignore"):
        least = np.min((velocity_limits / rates) ** 2, axis=(1, 2))
    bounds = np.full(len(grid), np.inf)
    bounds[:-1] = least
    bounds[1:] = np.minimum(bounds[1:], least)
    return bounds


def time_grid(joint_path: JointPath, settings: ToppSettings) -> np.ndarray:
    """Grid of step 2: the step-1 samples, or ``gridpoints`` uniform points."""
    if settings.gridpoints is None:
        return joint_path.s.copy()
    return np.linspace(joint_path.s[0], joint_path.s[-1], settings.gridpoints)


def _static_conflict(a_k, g_k, tau, label) -> str:
    """Why no path acceleration holds at rest at one grid point ("" if one does)."""
    static = np.abs(a_k) < ZERO_INERTIA
    over = static & (np.abs(g_k) > tau)
    if over.any():
        j = int(np.flatnonzero(over)[0])
        return (
            f"{label(j)}'s gravity torque {g_k[j]:.4g} Nm exceeds its torque limit "
            f"{tau[j]:.4g} Nm, and moving along the path does not move that joint"
        )
    moving = ~static
    with np.errstate(divide="ignore", invalid="ignore"):
        bounds = np.stack([(-tau - g_k) / a_k, (tau - g_k) / a_k])
    low = np.where(moving, bounds.min(axis=0), -np.inf)
    high = np.where(moving, bounds.max(axis=0), np.inf)
    i, j = int(np.argmax(low)), int(np.argmin(high))
    if low[i] <= high[j]:
        return ""
    return (
        f"the torque limits of {label(i)} and {label(j)} leave no path acceleration even "
        f"at rest ({label(i)} needs s-dd >= {low[i]:.4g}, {label(j)} allows at most "
        f"{high[j]:.4g} [1/s^2]): gravity is too strong for these limits there"
    )


def infeasibility_reason(
    grid: np.ndarray,
    controllable: np.ndarray | None,
    a: np.ndarray,
    g: np.ndarray,
    torque_limits: np.ndarray,
    settings: ToppSettings,
    label=lambda j: f"joint {j + 1}",
) -> str:
    """Where and why step 2 failed: the first infeasible s, and the joints that bind there.

    At rest, joint i allows path accelerations in [(-tau_i - g_i)/a_i,
    (tau_i - g_i)/a_i]. The first grid point where a joint's gravity torque
    alone exceeds its limit (a_i = 0), or where two joints' intervals do not
    meet, cannot be passed at any speed. Otherwise the path is feasible at
    rest everywhere but not controllable between its boundary speeds: TOPP-RA
    computes the controllable sets backward from s = 1, and the point where
    they become empty is named. ``label(j)`` names joint j (its number and name).
    """
    if settings.torque:
        for index in range(len(grid)):
            conflict = _static_conflict(a[index], g[index], torque_limits, label)
            if conflict:
                return (
                    f"TOPP-RA found no parameterization: at s = {grid[index]:.4f} (grid point "
                    f"{index} of {len(grid)}) {conflict}"
                )
    if settings.torque:
        ends = [(index, end, speed) for index, end, speed in (
            (0, "start", settings.sd_start), (len(grid) - 1, "end", settings.sd_end)
        ) if speed == 0.0]  # fmt: skip
        for index, end, _ in ends:
            ratio = np.abs(g[index]) / torque_limits
            if ratio.max() > 1.0:
                j = int(np.argmax(ratio))
                return (
                    f"TOPP-RA found no parameterization: the path must {end} at rest at "
                    f"s = {grid[index]:g}, but holding the arm still there takes {label(j)}'s "
                    f"gravity torque {g[index][j]:.4g} Nm, {ratio[j]:.4g} of its limit "
                    f"{torque_limits[j]:.4g} Nm: move the path or q0 so that the arm can rest "
                    "there"
                )
    where = ""
    if controllable is not None:
        empty = np.isnan(controllable).any(axis=1) | (controllable[:, 1] < controllable[:, 0])
        if empty.any():
            index = int(np.flatnonzero(empty).max())
            where = f" below s = {grid[index]:.4f} (grid point {index} of {len(grid)})"
    limits = "torque and velocity" if settings.torque and settings.velocity else "applied"
    return (
        f"TOPP-RA found no parameterization: the path is not controllable{where} from "
        f"s-dot(0) = {settings.sd_start:g} to s-dot(1) = {settings.sd_end:g} within the "
        f"{limits} limits"
    )


def parameterize(
    robot: Robot, joint_path: JointPath, settings: ToppSettings
) -> TimeParameterization:
    """Minimum-time s(t) along ``joint_path`` under the limits of ``settings``.

    With ``settings.refine_tolerance``, the grid's intervals are doubled until
    t_f changes by less than that share (or ``max_gridpoints`` is reached);
    the finest grid's result is returned, with every grid's t_f in
    ``refinement``. TOPP-RA's t_f on a grid of N points converges as N grows
    (the discretized constraints hold at the grid points only).

    Raises:
        InfeasibleParameterization: toppra finds no parameterization (it
            returns None/NaN), e.g. because the path cannot start or stop at
            the requested velocities within the limits.
    """
    timing = _parameterize_on(robot, joint_path, settings, time_grid(joint_path, settings))
    if settings.torque_rate is not None:
        return _rate_limited(robot, joint_path, settings, timing)
    if settings.refine_tolerance is None:
        return timing
    history = [(len(timing.grid), timing.duration)]
    while 2 * (len(timing.grid) - 1) + 1 <= settings.max_gridpoints:
        grid = np.linspace(joint_path.s[0], joint_path.s[-1], 2 * (len(timing.grid) - 1) + 1)
        finer = _parameterize_on(robot, joint_path, settings, grid)
        history.append((len(grid), finer.duration))
        change = abs(finer.duration - timing.duration) / finer.duration
        timing = finer
        if change < settings.refine_tolerance:
            break
    return dataclasses.replace(timing, refinement=tuple(history))


def _rate_limited(
    robot: Robot, joint_path: JointPath, settings: ToppSettings, timing: TimeParameterization
) -> TimeParameterization:
    """The minimum time with the torque-rate bound too (:mod:`redopt.timing.torque_rate`)."""
    # The tables at step 1's samples, the knots of the joint path's spline:
    # between them q''' is constant, so the rates' model follows the motion's
    # own torques without the kinks a finer table would add.
    samples = joint_path.s
    if len(samples) > torque_rate.MAX_TABLE_POINTS:
        samples = np.linspace(samples[0], samples[-1], torque_rate.MAX_TABLE_POINTS)
    problem = torque_rate.rate_problem(robot, joint_path, settings, samples)
    return torque_rate.rate_limited(problem, timing, settings.rate_intervals)


def _parameterize_on(
    robot: Robot, joint_path: JointPath, settings: ToppSettings, grid: np.ndarray
) -> TimeParameterization:
    a, b, g = dynamics_coefficients(robot, joint_path, grid)
    torque_limits = settings.torque_limits(robot)
    # The bound TOPP-RA enforces: below the limit on step 2's last run, when
    # the check found the torques over it by a small excess (timing.regrid).
    program_torque = torque_limits / settings.torque_tightening
    velocity_limits = settings.velocity_limits(robot)
    qp, qpp = joint_path(grid, 1), joint_path(grid, 2)
    mvc_t = torque_mvc(a, b, g, program_torque)
    mvc_v = velocity_mvc(qp, velocity_limits)

    # toppra (and the matplotlib it imports) loads only when step 2 runs.
    from redopt.timing import toppra_backend

    constraints = []
    if settings.torque:
        constraints.append(toppra_backend.symmetric_constraint(a, b, g, program_torque))
    if settings.velocity:
        bounds = interval_velocity_bounds(joint_path, grid, velocity_limits)
        constraints.append(toppra_backend.speed_bound_constraint(bounds))
    extra = {}
    if settings.acceleration:
        limits = settings.acceleration_limits(robot)
        zero = np.zeros_like(qp)
        constraints.append(toppra_backend.symmetric_constraint(qp, qpp, zero, limits))
        extra["mvc_acceleration"] = linear_mvc(*symmetric_rows(qp, qpp, zero, limits))
    if settings.path_limited:
        xp, xpp = robot.point_motion(joint_path(grid), qp, qpp)
        rows = path_point_rows(xp, xpp, settings)
        names = [n for n, v in (("mvc_path_speed", settings.path_speed),
                                ("mvc_path_acceleration", settings.path_acceleration))
                 if v is not None]  # fmt: skip
        for name, row in zip(names, rows, strict=True):
            constraints.append(toppra_backend.RowsConstraint(*row))
            extra[name] = rows_mvc(*row)
    if not constraints:
        raise InfeasibleParameterization(
            "no limit applies (torque and velocity are both off): the minimum time is zero"
        )
    instance = toppra_backend.toppra_instance(constraints, joint_path, grid)
    _, sd, _, controllable = instance.compute_parameterization(
        settings.sd_start, settings.sd_end, return_data=True
    )
    if sd is None or not np.all(np.isfinite(sd)):
        raise InfeasibleParameterization(
            infeasibility_reason(
                grid, controllable, a, g, torque_limits, settings, robot.joint_label
            )
        )
    # Path accelerations consistent with the returned velocities (toppra trims
    # each x_i+1 slightly below the greedy value, so its own u_i differ a bit).
    return TimeParameterization.from_speeds(grid, sd, mvc_t, mvc_v, **extra)
