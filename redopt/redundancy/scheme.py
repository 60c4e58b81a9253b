"""Redundancy resolution along a path (step 1 of §2.3): base class and registry.

A scheme writes one integration step as a CasADi expression: from the state
at sample s_k (q, and q' for second-order schemes) and the path data there,
the state at s_k+1. The base class folds that step over all samples with
``Function.mapaccum``, so the whole path is integrated in one call; the
functions are built once per robot and path length and cached. On arms of
five joints or more the step is also compiled to C (:mod:`redopt.compiled`),
in the background the first time, and later runs use the library.
"""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar

import casadi as ca
import numpy as np

from redopt.cache import cached_function, source_digest
from redopt.catalog import SCHEMES  # noqa: F401 - re-exported registry
from redopt.compiled import COMPILED, STARTED, compiled_library
from redopt.model import Robot
from redopt.model.symbolic import SymbolicRobot, model_fingerprint, symbolic_robot
from redopt.paths import CartesianPath
from redopt.redundancy.params import JointRanges, SchemeParams  # noqa: F401 - re-exported
from redopt.redundancy.symbolic import (
    joint_range_excess,
    weighted_pseudoinverse,
)
from redopt.results import JointPath

#: Task error at a sample beyond which the arm has lost the path [m].
LOST_PATH_ERROR = 1e-3

#: Samples per call of a compiled step's loop (:class:`CompiledLoop`).
CHUNK = 100

#: Modules whose code goes into every compiled step (their source keys the cache).
_SYMBOLIC_MODULES = (
    "redopt.redundancy.scheme",
    "redopt.redundancy.symbolic",
    "redopt.model.symbolic",
)


class ResolutionError(Exception):
    """Step 1 cannot go on at path sample ``s``."""

    def __init__(self, s: float, message: str) -> None:
        super().__init__(message)
        self.s = s


class SingularJacobianError(ResolutionError):
    """The task Jacobian lost rank at a path sample."""

    def __init__(self, s: float, sigma_min: float, threshold: float) -> None:
        super().__init__(
            s,
            f"the task Jacobian loses rank at s = {s:.4f}: its smallest singular value "
            f"{sigma_min:.3g} is below {threshold:g} (field 'planner.min_singular_value')",
        )
        self.sigma_min = sigma_min


class PathLostError(ResolutionError):
    """The end effector is too far from the path at a sample (out of reach)."""

    def __init__(self, s: float, error: float) -> None:
        super().__init__(
            s,
            f"the end effector is {error * 1e3:.3f} mm off the path at s = {s:.4f} (more than "
            f"{LOST_PATH_ERROR * 1e3:g} mm): the path leaves the reachable workspace there, "
            "or the joints move too fast for the step ds (try a smaller planner.ds, or more "
            "damping for ACC)",
        )
        self.error = error


@dataclass
class RangeSymbols:
    """Symbols of the joint-range term inside a step.

    Attributes:
        params: Parameter symbol: gain, inner lower bounds, inner upper bounds.
        gain: The gain lambda.
        excess: e at q = ``sym.q`` [rad], shape (n, 1).
    """

    params: ca.SX
    gain: ca.SX
    excess: ca.SX


def range_symbols(sym: SymbolicRobot) -> RangeSymbols:
    """The joint-range term's symbols, appended to a step's parameter vector."""
    n = sym.n
    params = ca.SX.sym("ranges", 1 + 2 * n)
    excess = joint_range_excess(sym.q, params[1 : 1 + n], params[1 + n :])
    return RangeSymbols(params=params, gain=params[0], excess=excess)


@dataclass
class StepExpressions:
    """One integration step of a scheme, as CasADi expressions.

    Attributes:
        state: State symbol at s_k (q, or q and q' stacked).
        sample: Symbol of the path data the step reads (see ``sample_data``).
        params: Symbol of the parameter vector: the scheme's (see
            ``param_vector``), then the joint-range term's (``range_symbols``).
        next_state: State at s_k+1.
        extras: Per-step values to record (e.g. delta1), shape (e, 1).
    """

    state: ca.SX
    sample: ca.SX
    params: ca.SX
    next_state: ca.SX
    extras: ca.SX


class RedundancyScheme(ABC):
    """Turns a Cartesian path into a joint path from a start configuration.

    Subclasses set ``name`` (their registry key) and ``Params``, and define
    the step (:meth:`step`), the path data it reads (:meth:`sample_data`),
    its parameter vector and its initial state.

    Args:
        robot: The robot.
        params: Parameters of the scheme.
        min_singular_value: Smallest singular value of J accepted [m/rad].
        joint_ranges: The joint-range term (gain 0: the thesis's scheme).
    """

    name: ClassVar[str]
    Params: ClassVar[type[SchemeParams]]
    #: Names of the per-step extras, in order.
    extra_names: ClassVar[tuple[str, ...]] = ()

    def __init__(
        self,
        robot: Robot,
        params: SchemeParams,
        min_singular_value: float = 1e-4,
        joint_ranges: JointRanges | None = None,
    ):
        self.robot = robot
        self.params = params
        self.min_singular_value = min_singular_value
        self.joint_ranges = JointRanges() if joint_ranges is None else joint_ranges

    @abstractmethod
    def step(self, sym: SymbolicRobot) -> StepExpressions:
        """The integration step from s_k to s_k+1, with the state symbol q = ``sym.q``."""

    @abstractmethod
    def sample_data(self, path: CartesianPath, s: np.ndarray, ds: float) -> np.ndarray:
        """Path data of every step, one column per step k = 0 .. N-1."""

    @abstractmethod
    def param_vector(self, ds: float) -> np.ndarray:
        """Numeric values for the ``params`` symbol of :meth:`step`."""

    def range_vector(self) -> np.ndarray:
        """Numeric values for the joint-range symbols of :func:`range_symbols`."""
        lower, upper = self.joint_ranges.inner_bounds(self.robot)
        return np.concatenate([[self.joint_ranges.gain], lower, upper])

    def structure(self) -> tuple:
        """Settings that change the compiled step itself (not its numeric inputs).

        They key the compiled-function cache; e.g. the reading of Q_gamma.
        """
        return ()

    def initial_state(self, path: CartesianPath, q0: np.ndarray, ds: float) -> np.ndarray:
        """State at s = 0; first-order schemes start from q0 alone."""
        return np.asarray(q0, dtype=float)

    def finish(self, joint_path: JointPath, path: CartesianPath, ds: float) -> None:  # noqa: B027
        """Add scheme-specific figures to ``joint_path.info``; nothing by default."""

    #: Robots with at least this many joints get their step compiled to C
    #: (:func:`redopt.compiled.compiled_library`): a step of ACC on six joints is
    #: some 20 000 instructions, ten times faster compiled; smaller ones are
    #: not worth the compiler's seconds.
    COMPILE_FROM_JOINTS: ClassVar[int] = 5

    def _functions(self, steps: int) -> tuple[ca.Function, ca.Function]:
        """The step folded over ``steps`` samples, and the per-sample diagnostics."""
        fingerprint = model_fingerprint(self.robot)

        def build_step() -> ca.Function:
            expressions = self.step(symbolic_robot(self.robot))
            return ca.Function(
                f"{self.name}_step",
                [expressions.state, expressions.sample, expressions.params],
                [expressions.next_state, expressions.extras],
            )

        def build_diagnostics() -> ca.Function:
            sym = symbolic_robot(self.robot)
            target = ca.SX.sym("target", sym.m)
            # J itself, not its smallest singular value: numpy's batched SVD
            # takes milliseconds, the symbolic eigenvalues most of a second to build.
            errors = ca.vertcat(ca.norm_2(target - sym.position), ca.vec(sym.jacobian))
            return ca.Function("diagnostics", [sym.q, target], [errors])

        code = source_digest(type(self).__module__, *_SYMBOLIC_MODULES)
        step_key = (self.name, fingerprint, code, self.structure())
        diagnostics_key = ("diagnostics", fingerprint, code)
        step_library = diagnostics_library = None
        if self.robot.n >= self.COMPILE_FROM_JOINTS:
            step_library = compiled_library(step_key, lambda: _looped(build_step(), True))
            diagnostics_library = compiled_library(
                diagnostics_key, lambda: _looped(build_diagnostics(), False)
            )
        if step_library is not None:
            integrate = CompiledLoop(step_library, accumulate=True)
        else:
            integrate = cached_function(
                (*step_key[:2], steps, *step_key[2:]), lambda: build_step().mapaccum(steps)
            )
        if diagnostics_library is not None:
            diagnose = CompiledLoop(diagnostics_library, accumulate=False)
        else:
            diagnose = cached_function(
                (*diagnostics_key[:2], steps, code), lambda: build_diagnostics().map(steps + 1)
            )
        return integrate, diagnose

    def resolve(self, path: CartesianPath, q0: np.ndarray, ds: float) -> JointPath:
        """Joint path through the samples s_k = k ds, starting at q0.

        Raises:
            ResolutionError: J loses rank at a sample, or the arm loses the path.
        """
        s = path_grid(ds)
        start = time.perf_counter()
        compiled_before, started_before = len(COMPILED), len(STARTED)
        integrate, diagnose = self._functions(len(s) - 1)
        build_s = time.perf_counter() - start
        compile_s = sum(seconds for _, seconds in COMPILED[compiled_before:])
        state0 = self.initial_state(path, q0, ds)
        params = np.concatenate([self.param_vector(ds), self.range_vector()])
        states, extras = integrate(state0, self.sample_data(path, s, ds), params)
        n = self.robot.n
        q = np.vstack([np.asarray(q0, float)[None, :], np.asarray(states)[:n].T])
        diagnostics = np.asarray(diagnose(q.T, path.position(s).T))
        error = diagnostics[0]
        jacobians = diagnostics[1:].T.reshape(len(s), n, self.robot.m).transpose(0, 2, 1)
        with np.errstate(invalid="ignore"):
            finite = np.isfinite(jacobians).all(axis=(1, 2))
            sigma_min = np.full(len(s), np.nan)
            sigma_min[finite] = np.linalg.svd(jacobians[finite], compute_uv=False).min(axis=1)
        self._check(s, sigma_min, error)
        info: dict[str, Any] = {
            "min_singular_value": float(np.min(sigma_min)),
            "max_sample_error_m": float(np.max(error)),
            "build_wall_s": build_s,
        }
        if compile_s:
            info["compile_wall_s"] = compile_s
        if len(STARTED) > started_before:
            info["compiling_in_background"] = True
        extras = np.asarray(extras)
        for row, name in enumerate(self.extra_names):
            info[f"{name}_mean"] = float(np.mean(extras[row]))
            info[f"{name}_max"] = float(np.max(extras[row]))
        joint_path = JointPath(s, q, info=info)
        self.finish(joint_path, path, ds)
        return joint_path

    def _check(self, s: np.ndarray, sigma_min: np.ndarray, error: np.ndarray) -> None:
        """Raise at the first sample whose Jacobian is singular or that is off the path."""
        bad = (
            ~np.isfinite(sigma_min)
            | ~np.isfinite(error)
            | (sigma_min < self.min_singular_value)
            | (error > LOST_PATH_ERROR)
        )
        if not bad.any():
            return
        k = int(np.argmax(bad))
        if np.isfinite(sigma_min[k]) and sigma_min[k] < self.min_singular_value:
            raise SingularJacobianError(s[k], float(sigma_min[k]), self.min_singular_value)
        if not (np.isfinite(error[k]) and np.isfinite(sigma_min[k])):
            raise ResolutionError(
                s[k], f"the joint path stops being finite at s = {s[k]:.4f} (the scheme diverged)"
            )
        raise PathLostError(s[k], float(error[k]))


def _looped(function: ca.Function, accumulate: bool) -> dict[str, ca.Function]:
    """A compiled library: ``function``, and ``function`` over CHUNK samples.

    Over CHUNK samples: folded (``mapaccum``, a step) or mapped (``map``, a
    per-sample check). The code generator keeps the loop's call, so the
    library holds one copy of the function; and a process that loads it has
    no ``mapaccum`` to build, which costs tens of milliseconds, as long as a
    whole TOPP-RA run.
    """
    return {
        "one": function,
        "chunk": function.mapaccum(CHUNK) if accumulate else function.map(CHUNK),
    }


class CompiledLoop:
    """A compiled function over all samples: CHUNK at a time, then one by one.

    Called like the folded step, ``(state0, samples, params) -> (states, extras)``
    (``accumulate``: each call starts from the last state), or like the mapped
    check, ``(q, target) -> errors``, with one column per sample.
    """

    def __init__(self, library: dict[str, ca.Function], accumulate: bool) -> None:
        self.one, self.chunk, self.accumulate = library["one"], library["chunk"], accumulate

    def __call__(self, *inputs: np.ndarray):
        inputs = [np.asarray(value, float) for value in inputs]
        samples = inputs[1] if self.accumulate else inputs[0]
        state = inputs[0].ravel() if self.accumulate else None
        blocks: list[list[np.ndarray]] = []
        done, total = 0, samples.shape[1]
        while done < total:
            width = CHUNK if total - done >= CHUNK else 1
            function = self.chunk if width == CHUNK else self.one
            if self.accumulate:
                result = function(state, inputs[1][:, done : done + width], inputs[2])
            else:
                result = function(*(value[:, done : done + width] for value in inputs))
            outputs = [np.asarray(v) for v in (result if isinstance(result, tuple) else (result,))]
            blocks.append(outputs)
            if self.accumulate:
                state = outputs[0][:, -1]
            done += width
        stacked = [np.hstack(parts) for parts in zip(*blocks, strict=True)]
        return tuple(stacked) if len(stacked) > 1 else stacked[0]


def inertia_eigenvectors(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Eigenvectors of Q(q) of eq. (2.16), to warm-start a scheme's Jacobi sweeps."""
    A = robot.mass_matrix(q) / robot.limits.torque[:, None]
    return np.linalg.eigh(A.T @ A)[1]


def first_order_step(
    sym: SymbolicRobot,
    sample: ca.SX,
    params: ca.SX,
    moved: ca.SX,
    target: ca.SX,
    carried: tuple[ca.SX, ca.SX] | None = None,
) -> StepExpressions:
    """A first-order step: the scheme's move to ``moved``, then back onto ``target``.

    Args:
        sym: Symbolic robot; its ``q`` is the state at s_k.
        sample: Symbol of the path data the step reads.
        params: Symbol of the scheme's parameters.
        moved: The scheme's q at s_k+1, before the projection.
        target: x(s_k+1) [m].
        carried: Extra state (symbol at s_k, value for s_k+1) after q, e.g. the
            eigenvectors that warm-start the next sample.
    """
    state, next_state = sym.q, project_onto_path(sym, moved, target)
    if carried is not None:
        state, next_state = ca.vertcat(state, carried[0]), ca.vertcat(next_state, carried[1])
    return StepExpressions(
        state=state,
        sample=sample,
        params=params,
        next_state=next_state,
        extras=ca.SX.zeros(0, 1),
    )


def project_onto_path(sym: SymbolicRobot, q: ca.SX, target: ca.SX) -> ca.SX:
    """One Gauss-Newton step q + J#(q) (target - f(q)) back onto the path.

    First-order steps leave a second-order task error that grows with the
    joint step; this removes it at every sample, so that the samples (and
    the spline through them) stay on the Cartesian path.
    """
    position, jacobian, _ = sym.at(q)
    return q + weighted_pseudoinverse(jacobian) @ (target - position)


def path_grid(ds: float) -> np.ndarray:
    """Samples s_k = k ds on [0, 1], the last one exactly at 1."""
    count = int(round(1.0 / ds))
    if abs(count * ds - 1.0) > 1e-9:
        raise ValueError(f"ds = {ds} does not divide [0, 1] into whole steps")
    return np.linspace(0.0, 1.0, count + 1)
