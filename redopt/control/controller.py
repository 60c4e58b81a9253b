"""Local torque optimization: the base class and registry of the schemes (Chapter 3).

Every scheme is a choice of (Q, r, A, b) for the LQ problem (3.1), solved in
closed form by :func:`redopt.control.lq.solve_lq`. A scheme writes its
choice once, as CasADi expressions of the state, the reference and its
parameters; the command is compiled into one function per model and scheme
(parameters are inputs, so a parameter grid reuses it), which is what makes
the simulation loop fast. A task file picks a scheme by name
(``simulation: {method: mbpd}``). A controller sees the robot through its own
model, which may differ from the simulated plant (model mismatch).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, fields
from typing import ClassVar

import casadi as ca
import numpy as np

from redopt.catalog import CONTROLLERS  # noqa: F401 - re-exported registry
from redopt.control.lq import RankLoss, solve_lq
from redopt.model import Robot
from redopt.model.symbolic import SymbolicRobot, model_fingerprint, symbolic_robot
from redopt.timing.law import Reference

_COMPILED: dict[tuple[str, str, str], ca.Function] = {}


class TaskRankLoss(RankLoss):
    """The task Jacobian's smallest singular value fell below the threshold."""


@dataclass(frozen=True)
class ControlParams:
    """Parameters every scheme shares.

    Attributes:
        kp: Diagonal of the task position gain K_p of eq. (3.12) [1/s^2], shape (m,).
        kd: Diagonal of the task velocity gain K_d of eq. (3.12) [1/s], shape (m,).
        min_singular_value: Rank threshold on J [m/rad].
    """

    kp: np.ndarray
    kd: np.ndarray
    min_singular_value: float = 1e-4

    def as_dict(self) -> dict:
        """JSON-ready values."""
        return {
            f.name: np.asarray(getattr(self, f.name)).tolist()
            for f in fields(self)
            if getattr(self, f.name) is not None
        }


@dataclass(frozen=True)
class Command:
    """The scheme's qdd_k [rad/s^2] and tau_k [Nm], and the task position x_k [m]."""

    qdd: np.ndarray
    tau: np.ndarray
    x: np.ndarray


@dataclass(frozen=True)
class Terms:
    """Model quantities at one configuration and velocity (eqs. 1.29, 1.32, 1.34).

    Attributes:
        M: Inertia matrix [kg m^2].
        S: Coriolis factorization, c = S qd, M' = S + S^T [kg m^2/s].
        g: Gravity torques [Nm].
        J: Task Jacobian [m/rad].
        x: Task position [m].
        h: Task drift J'(q, qd) qd [m/s^2].
    """

    M: ca.SX
    S: ca.SX
    g: ca.SX
    J: ca.SX
    x: ca.SX
    h: ca.SX


@dataclass(frozen=True)
class Symbols:
    """The inputs of a compiled command.

    Attributes:
        q, qd: State [rad], [rad/s].
        x_d, xd_d, xdd_d: Reference at t_k [m], [m/s], [m/s^2].
        xdd_preview: Desired task acceleration at t_k + T [m/s^2].
        kp, kd: Task gains (diagonals).
        extra: The scheme's own parameter vector.
    """

    q: ca.SX
    qd: ca.SX
    x_d: ca.SX
    xd_d: ca.SX
    xdd_d: ca.SX
    xdd_preview: ca.SX
    kp: ca.SX
    kd: ca.SX
    extra: ca.SX


class SymbolicTerms:
    """Terms at any (q, qd) expression, from the symbolic model of a robot."""

    def __init__(self, sym: SymbolicRobot) -> None:
        v = ca.SX.sym("v", sym.n)
        self._function = ca.Function(
            "terms",
            [sym.q, v],
            [
                sym.mass_matrix,
                sym.coriolis_matrix(v),
                sym.gravity_torque,
                sym.jacobian,
                sym.position,
                sym.drift(sym.q, v),
            ],
        )

    def __call__(self, q: ca.SX, qd: ca.SX) -> Terms:
        return Terms(*self._function(q, qd))


class TorqueController(ABC):
    """A scheme of local torque optimization, eq. (3.1).

    Subclasses set ``name`` and ``Params`` and define :meth:`problem` and
    :meth:`extra_parameters`.

    Args:
        model: The robot model the controller uses.
        params: The scheme's parameters (its ``Params`` class).
    """

    name: ClassVar[str]
    Params: ClassVar[type[ControlParams]] = ControlParams
    #: Size of the scheme's own parameter vector, in units of n (joints) plus a constant.
    extra_size: ClassVar[tuple[int, int]] = (0, 0)

    def __init__(self, model: Robot, params: ControlParams) -> None:
        self.model, self.params = model, params
        self._function = self._compiled()
        self._fixed = fixed = np.concatenate(
            [np.asarray(params.kp, float), np.asarray(params.kd, float), self.extra_parameters()]
        )
        n, m = model.n, model.m
        # Evaluation through CasADi's buffer interface: the function reads and
        # writes these arrays in place, without converting arguments per call.
        self._input = np.zeros(2 * n + 4 * m + fixed.size)
        self._input[2 * n + 4 * m :] = fixed
        self._output = np.zeros(self._function.nnz_out(0))
        self._buffer, self._evaluate = self._function.buffer()
        self._buffer.set_arg(0, memoryview(self._input))
        self._buffer.set_res(0, memoryview(self._output))
        self._threshold = params.min_singular_value**2

    @property
    def variant(self) -> str:
        """What else than the model and the name the compiled command depends on ("" here)."""
        return ""

    @property
    def preview(self) -> float:
        """Preview window T [s]; 0 for schemes without preview."""
        return 0.0

    def extra_parameters(self) -> np.ndarray:
        """The scheme's own parameters as the vector its compiled command takes."""
        return np.zeros(0)

    def window_rule(self, desired, settings, rollout=None):
        """An online rule for the preview window, T = rule(t, q, qd, references); None here.

        ``rollout`` is the simulation loop, for rules that simulate ahead.
        """
        return None

    def set_preview(self, window: float) -> None:
        """Use the preview window T [s] from the next command on (schemes with a rule)."""
        raise NotImplementedError(f"{self.name} has no preview window")

    @abstractmethod
    def problem(self, s: Symbols, terms: SymbolicTerms) -> tuple[ca.SX, ca.SX, ca.SX, ca.SX]:
        """Q, r, A, b of the scheme's LQ problem (3.1), as expressions of ``s``."""

    def rank_checked_jacobians(self, s: Symbols, terms: SymbolicTerms) -> list[ca.SX]:
        """The task Jacobians whose rank the loop watches (J_k, and J_k+ with preview)."""
        return [terms(s.q, s.qd).J]

    @staticmethod
    def task_acceleration(s: Symbols, at_k: Terms) -> ca.SX:
        """x''_k with the PD feedback of eq. (3.12), before subtracting h_k [m/s^2]."""
        velocity = at_k.J @ s.qd
        return s.xdd_d + s.kd * (s.xd_d - velocity) + s.kp * (s.x_d - at_k.x)

    def _symbols(self) -> tuple[ca.SX, Symbols, SymbolicTerms]:
        """The packed input symbol, its named parts, and the model's terms."""
        sym = symbolic_robot(self.model)
        n, m = sym.n, sym.m
        per_joint, constant = self.extra_size
        sizes = [n, n, m, m, m, m, m, m, per_joint * n + constant]
        packed = ca.SX.sym("inputs", sum(sizes))
        parts = ca.vertsplit(packed, np.cumsum([0, *sizes]).tolist())
        return packed, Symbols(*parts), SymbolicTerms(sym)

    def lq_problem(
        self, q: np.ndarray, qd: np.ndarray, references: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The numbers Q, r, A, b of (3.1) at a state (for checks and studies).

        Args:
            q: Joint positions [rad].
            qd: Joint velocities [rad/s].
            references: One row of :meth:`pack_references`.
        """
        key = (model_fingerprint(self.model), self.name, self.variant, "problem")
        if key not in _COMPILED:
            packed, s, terms = self._symbols()
            _COMPILED[key] = ca.Function("lq_problem", [packed], list(self.problem(s, terms)))
        values = _COMPILED[key](np.concatenate([q, qd, references, self._fixed]))
        Q, r, A, b = (np.asarray(v) for v in values)
        return Q, r.ravel(), A, b.ravel()

    def _compiled(self) -> ca.Function:
        """The command as one function of one packed input vector, built once.

        Packing the inputs (state, reference, gains, parameters) and the
        outputs (qdd, tau, smallest singular values squared) into single
        vectors, and common-subexpression elimination, cut a call to a few
        tens of microseconds: most of a call's cost is argument conversion.
        """
        key = (model_fingerprint(self.model), self.name, self.variant, "command")
        if key not in _COMPILED:
            sym = symbolic_robot(self.model)
            n = sym.n
            packed, s, terms = self._symbols()
            Q, r, A, b = self.problem(s, terms)
            qdd = solve_lq(Q, r, A, b)[:n]
            at_k = terms(s.q, s.qd)
            tau = at_k.M @ qdd + at_k.S @ s.qd + at_k.g
            # m <= 3: the smallest eigenvalue of J J^T in closed form; above, the
            # Gram matrices themselves, whose eigenvalues command() takes.
            smallest = [
                smallest_eigenvalue(J @ J.T) if J.shape[0] <= 3 else ca.vec(J @ J.T)
                for J in self.rank_checked_jacobians(s, terms)
            ]
            _COMPILED[key] = ca.Function(
                f"command_{self.name}",
                [packed],
                [ca.vertcat(qdd, tau, at_k.x, *smallest)],
                {"cse": True},
            )
        return _COMPILED[key]

    @staticmethod
    def pack_references(reference: Reference, preview: np.ndarray) -> np.ndarray:
        """Rows (x_d, x_d', x_d'', x_d'' at t + T) for :meth:`command`, shape (K, 4 m)."""
        return np.hstack([reference.position, reference.velocity, reference.acceleration, preview])

    def command(self, q: np.ndarray, qd: np.ndarray, references: np.ndarray) -> Command:
        """qdd_k from (3.8) and tau_k = M_k qdd_k + n_k of (3.1b).

        Args:
            q: Joint positions at t_k [rad].
            qd: Joint velocities at t_k [rad/s].
            references: One row of :meth:`pack_references`: x_d, x_d', x_d'' at
                t_k and x_d'' at t_k + T (the last is ignored without preview).

        Raises:
            TaskRankLoss: J_k (or J_k+) has a singular value below the threshold.
        """
        n, m = self.model.n, self.model.m
        self._input[:n], self._input[n : 2 * n] = q, qd
        self._input[2 * n : 2 * n + 4 * m] = references
        self._evaluate()
        output = self._output.copy()
        rank = output[2 * n + m :]
        smallest = rank.min() if m <= 3 else np.linalg.eigvalsh(rank.reshape(-1, m, m)).min()
        if not smallest >= self._threshold:
            raise TaskRankLoss(
                "the task Jacobian lost rank (smallest singular value "
                f"{np.sqrt(max(smallest, 0.0)):.2e} m/rad)"
            )
        return Command(output[:n], output[n : 2 * n], output[2 * n : 2 * n + m])


def damping_matrix(damping: ca.SX, M: ca.SX, J: ca.SX, null_space: bool) -> ca.SX:
    """D M, eq. (3.23), or D M (I - J+ J): tau_D = -(this) qd.

    With ``null_space`` the target torque damps the self-motion only, the
    null-space part (I - J+ J) qd of the velocity: (3.23) damps the task
    velocity too, which the task constraint then cancels by a null-space
    acceleration that grows with D (the light joints of a URDF arm reach
    their velocity limits). The choice is made when the command is compiled,
    so the plain (3.23) pays nothing for the projector.

    Args:
        damping: Diagonal of D [1/s], shape (n,).
        M: Inertia matrix [kg m^2].
        J: Task Jacobian [m/rad] (of full row rank).
        null_space: Damp the null-space momentum only.
    """
    if not null_space:
        return ca.diag(damping) @ M
    task_projector = J.T @ ca.solve(J @ J.T, J)
    return ca.diag(damping) @ M @ (ca.SX.eye(M.shape[0]) - task_projector)


def smallest_eigenvalue(gram: ca.SX) -> ca.SX:
    """Smallest eigenvalue of a symmetric 1x1, 2x2 or 3x3 matrix, in closed form.

    For 3x3, the trigonometric solution of the characteristic cubic
    (O. K. Smith, 1961).
    """
    size = gram.shape[0]
    if size == 1:
        return gram[0, 0]
    if size == 2:
        a, b, d = gram[0, 0], gram[0, 1], gram[1, 1]
        return 0.5 * (a + d) - ca.sqrt(0.25 * (a - d) ** 2 + b**2)
    if size != 3:
        raise ValueError("closed form for 1 to 3 task coordinates only")
    mean = ca.trace(gram) / 3.0
    off = gram[0, 1] ** 2 + gram[0, 2] ** 2 + gram[1, 2] ** 2
    spread = ca.sqrt(
        ((gram[0, 0] - mean) ** 2 + (gram[1, 1] - mean) ** 2 + (gram[2, 2] - mean) ** 2 + 2 * off)
        / 6.0
    )
    safe = ca.if_else(spread > 1e-300, spread, 1.0)
    half_det = ca.det((gram - mean * ca.SX.eye(3)) / safe) / 2.0
    angle = ca.acos(ca.fmin(ca.fmax(half_det, -1.0), 1.0)) / 3.0
    return ca.if_else(spread > 1e-300, mean + 2.0 * safe * ca.cos(angle + 2.0 * np.pi / 3.0), mean)
