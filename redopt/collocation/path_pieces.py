"""The constraint pieces of the NLP along a path, with their derivatives, compiled to C.

The NLP of :mod:`redopt.collocation.along_path` is two small functions
repeated over the mesh: one per knot and one per interval. Each comes with
its Jacobian and the Hessian of its weighted sum (:mod:`.separable` places
them), built once in SX and, for a robot and a kind of path, compiled to C
through :func:`redopt.compiled.compiled_library`: IPOPT spends most of a
solve evaluating them, and compiled they run several times faster than in
CasADi's virtual machine. What changes from task to task (the path's
points, the torque limits) is a parameter vector, not part of the code, so
one library serves every line (or circle) the robot is given.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import casadi as ca
import numpy as np

from redopt.cache import source_digest
from redopt.collocation.path_expression import path_expression, path_parameters
from redopt.collocation.transcription import integrate_acceleration, interval_coefficients
from redopt.compiled import compiled_library
from redopt.model import Robot
from redopt.model.symbolic import model_fingerprint, symbolic_robot
from redopt.paths import CartesianPath

#: The names of a piece's functions in its library: values, values and
#: Jacobian, Hessian of the multipliers' weighted sum (upper triangle).
KINDS = ("value", "jacobian", "hessian")


@dataclass(frozen=True)
class Structure:
    """What shapes the pieces beyond the robot and the kind of path.

    Attributes:
        path_speed: The knots carry the path point's squared speed.
        path_acceleration: Knots and middles carry its squared acceleration.
    """

    path_speed: bool
    path_acceleration: bool


@dataclass(frozen=True)
class PieceFunctions:
    """The knot's and the interval's functions, each by kind, and their parameters."""

    knot: dict[str, ca.Function]
    interval: dict[str, ca.Function]
    parameters: np.ndarray
    compiled: bool


def piece_functions(
    robot: Robot, path: CartesianPath, torque_unit: np.ndarray, structure: Structure
) -> PieceFunctions:
    """The pieces of the NLP along ``path``: compiled when a library is there, else SX.

    Args:
        robot: The robot.
        path: The Cartesian path x(s).
        torque_unit: The torque limits the torque rows are divided by [Nm].
        structure: Which rows beyond the path and the torques the pieces carry.
    """
    path_values, path_kind = path_parameters(path)
    parameters = np.concatenate([np.asarray(torque_unit, float), path_values])
    key = (
        "along_path",
        model_fingerprint(robot),
        source_digest(__name__, "redopt.collocation.path_expression", "redopt.model.symbolic"),
        path_kind,
        structure,
    )
    library = compiled_library(key, lambda: _derivatives(robot, path, structure, key))
    compiled = library is not None
    if library is None:
        library = _derivatives(robot, path, structure, key)
    # The values stay in SX, differentiable: CasADi's NLP builds the gradient
    # of the Lagrangian from them (for the multipliers it returns), which a
    # compiled function cannot give; IPOPT evaluates them a few dozen times.
    values = _values(robot, path, structure, key)
    split = {
        piece: {"value": values[piece], **{name.split("_", 1)[1]: f for name, f in library.items()
                                           if name.startswith(piece)}}
        for piece in ("knot", "interval")
    }  # fmt: skip
    return PieceFunctions(split["knot"], split["interval"], parameters, compiled)


_BUILT: dict[tuple[str, str], dict[str, ca.Function]] = {}


def _values(robot, path, structure, key) -> dict[str, ca.Function]:
    """The pieces' values (SX), by piece, once per process and key."""
    digest = ("values", hashlib.sha1(repr(key).encode()).hexdigest())
    if digest not in _BUILT:
        _BUILT[digest] = {
            name: ca.Function(f"{name}_value", [inputs, p], [c])
            for name, (inputs, p, c) in _expressions(robot, path, structure).items()
        }
    return _BUILT[digest]


def _derivatives(robot, path, structure, key) -> dict[str, ca.Function]:
    """The pieces' Jacobians and Hessians (SX), by ``{piece}_{kind}``, once per key."""
    digest = ("derivatives", hashlib.sha1(repr(key).encode()).hexdigest())
    if digest not in _BUILT:
        functions = {}
        for name, (inputs, p, c) in _expressions(robot, path, structure).items():
            lam = ca.SX.sym("lam", c.shape[0])
            hessian = ca.triu(ca.hessian(ca.dot(lam, c), inputs)[0])
            functions[f"{name}_jacobian"] = ca.Function(
                f"{name}_jacobian", [inputs, p], [c, ca.jacobian(c, inputs)]
            )
            functions[f"{name}_hessian"] = ca.Function(
                f"{name}_hessian", [inputs, p, lam], [hessian]
            )
        _BUILT[digest] = functions
    return _BUILT[digest]


def _expressions(robot: Robot, path: CartesianPath, structure: Structure) -> dict[str, tuple]:
    """(inputs, parameters, constraints) of the knot and the interval pieces, in SX.

    Knot (z = q, qd, a, s, sd, sdd), in SI units:

    * f(q) - x(s) = 0, eq. (2.9) (not also at velocity level: with J qd =
      x' sd at the knots too, the linear accelerations leave n + 1 - 2m
      degrees of freedom per knot, none on a 5-joint arm along a 3-D path);
    * RNEA(q, qd, a) / tau_max in [-1, 1];
    * |x' sd|^2 (path speed) and |J a + J' qd|^2 (path acceleration), if bounded.

    Interval (z0, z1, h): continuity of q, qd, s, sd (the accelerations are
    linear and integrated exactly), RNEA at the middle, the inner Bezier
    points of qd (quadratic), of q (cubic) and of sd (quadratic: sd >= 0 at
    them keeps s monotone, and inside [0, 1], everywhere), and the path
    acceleration at the middle.
    """
    n = robot.n
    sym = symbolic_robot(robot)
    width = 3 * n + 3
    torque_count = n
    path_count = len(path_parameters(path)[0])
    p = ca.SX.sym("p", torque_count + path_count)
    torque_unit, path_p = p[:torque_count], p[torque_count:]
    z0, z1, h = ca.SX.sym("z0", width), ca.SX.sym("z1", width), ca.SX.sym("h")

    def parts(z):
        return z[:n], z[n : 2 * n], z[2 * n : 3 * n], z[3 * n], z[3 * n + 1], z[3 * n + 2]

    def rnea(q, qd, a):
        return sym.recursive_inverse_dynamics(q, qd, a) / torque_unit

    def point_acceleration(q, qd, a):
        if not structure.path_acceleration:
            return []
        return [ca.sumsqr(sym.task_point_acceleration(q, qd, a))]

    q, qd, a, s, sd, _ = parts(z0)
    x, x_s, _ = path_expression(path, s, path_p)
    position = ca.substitute(sym.position, sym.q, q)
    knot = [position - x, rnea(q, qd, a)]
    if structure.path_speed:
        knot.append(ca.sumsqr(x_s[:3] * sd))
    knot += point_acceleration(q, qd, a)

    q1, qd1, a1, s1, sd1, sdd1 = parts(z1)
    sdd = z0[3 * n + 2]
    joints = interval_coefficients(a, a1)
    end_q, end_qd, _ = integrate_acceleration(q, qd, joints, h, 1.0)
    end_s, end_sd, _ = integrate_acceleration(s, sd, interval_coefficients(sdd, sdd1), h, 1.0)
    middle_q, middle_qd, middle_a = integrate_acceleration(q, qd, joints, h, 0.5)
    interval = [
        ca.vertcat(q1 - end_q, qd1 - end_qd, s1 - end_s, sd1 - end_sd),
        rnea(middle_q, middle_qd, middle_a),
        qd + 0.5 * h * a,
        q + h * qd / 3.0,
        q1 - h * qd1 / 3.0,
        sd + 0.5 * h * sdd,
        *point_acceleration(middle_q, middle_qd, middle_a),
    ]
    return {
        "knot": (z0, p, ca.vertcat(*knot)),
        "interval": (ca.vertcat(z0, z1, h), p, ca.vertcat(*interval)),
    }


def knot_rows(robot: Robot, structure: Structure) -> dict[str, slice]:
    """Where each kind of row sits in the knot piece's output."""
    n = robot.n
    m = len(robot.rows) + (0 if robot.orientation is None else robot.orientation.dim)
    rows, start = {}, 0
    for name, size in (
        ("path", m),
        ("torque", n),
        ("path_speed", int(structure.path_speed)),
        ("path_acceleration", int(structure.path_acceleration)),
    ):
        rows[name] = slice(start, start + size)
        start += size
    return rows


def interval_rows(robot: Robot, structure: Structure) -> dict[str, slice]:
    """Where each kind of row sits in the interval piece's output."""
    n = robot.n
    rows, start = {}, 0
    for name, size in (
        ("continuity", 2 * n + 2),
        ("torque", n),
        ("velocity_bezier", n),
        ("position_bezier", 2 * n),
        ("s_rate_bezier", 1),
        ("path_acceleration", int(structure.path_acceleration)),
    ):
        rows[name] = slice(start, start + size)
        start += size
    return rows
