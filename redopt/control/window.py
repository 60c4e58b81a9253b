"""The preview window of MBP and MBPD chosen online: ``null_space`` and ``predictive``.

``null_space`` (:class:`NullSpaceWindow`) reads the window off the local
null-space dynamics; ``predictive`` (:class:`PredictiveWindow`) simulates the
scheme's model ahead with each candidate window.

MBP previews the torque T ahead with the first-order prediction
q_k+ = q_k + qd_k T (eqs. 3.15-3.16). A short window sees too little of what
the null-space motion is about to do (T = Ts behaves like MTN); a long one
predicts from a model that no longer holds. The time scale that separates
the two is that of the null-space motion itself.

At each step the rule linearizes the closed loop of the scheme without its
preview, qdd = F(q, qd) (MTN for MBP, MTND with D_k for MBPD), in the null
space of J: with N an orthonormal basis of null(J_k) (n - m columns),

    A = [[0, I], [N^T dF/dq N, N^T dF/dqd N]]

(finite differences of that scheme's compiled command along N), and takes

    T_k = 1 / rho(A),

clipped to [Ts, t_f]: one radian of the fastest local null-space mode (one
e-folding time where the mode is real). No number is tuned per task: on the
3R long path (no gravity, slow self-motion) it gives T of 0.2-1.8 s, on the
UR10 half circle (gravity-driven self-motion) 0.03-0.05 s.
"""

from __future__ import annotations

import numpy as np

from redopt.results import SimStatus

#: Step of the finite differences along the null-space basis [rad, rad/s].
STEP = 1e-6


class NullSpaceWindow:
    """T_k = 1 / rho(A) of the linearized null-space dynamics (module notes).

    Args:
        scheme: The scheme without preview (MTN or MTND) on the scheme's model.
        ts: Control period Ts [s], the shortest window.
        longest: The longest window [s] (the task's t_f).
    """

    def __init__(self, scheme, ts: float, longest: float) -> None:
        self.scheme, self.ts, self.longest = scheme, float(ts), float(longest)

    def null_space_rate(self, q: np.ndarray, qd: np.ndarray, references: np.ndarray) -> float:
        """rho(A) [1/s] at (q, qd) with the reference row of t_k."""
        scheme = self.scheme
        jacobian = scheme.model.jacobian(q)
        _, singular, vt = np.linalg.svd(jacobian)
        basis = vt[len(singular) :].T
        size = basis.shape[1]
        if size == 0:
            return 0.0
        base = scheme.command(q, qd, references).qdd
        A = np.zeros((2 * size, 2 * size))
        A[:size, size:] = np.eye(size)
        for j in range(size):
            direction = STEP * basis[:, j]
            along_q = scheme.command(q + direction, qd, references).qdd
            along_qd = scheme.command(q, qd + direction, references).qdd
            A[size:, j] = basis.T @ (along_q - base) / STEP
            A[size:, size + j] = basis.T @ (along_qd - base) / STEP
        return float(np.max(np.abs(np.linalg.eigvals(A))))

    def __call__(self, t: float, q: np.ndarray, qd: np.ndarray, references: np.ndarray) -> float:
        """The window T_k [s] at (q, qd) (t_k = t is not used)."""
        rate = self.null_space_rate(q, qd, references)
        if not rate > 0.0:
            return self.longest
        return float(min(max(self.ts, 1.0 / rate), self.longest))


class PredictiveWindow:
    """T_k from the candidates by simulating the scheme's own model ahead (``predictive``).

    Every ``every`` periods the rule runs, for each candidate window T, the
    scheme with the fixed window T on its model (not the plant) from the
    current state to t_f, in the loop itself
    (the ``rollout`` the simulator hands in), and predicts the motion's
    peak ||tau|| and max ||qd|| (with the part already run). The first choice
    is the candidate of the lowest predicted peak (then max ||qd||). Later it
    moves only to a candidate predicted no worse on both figures than keeping
    its window, the lowest of those by the same order. With an exact model
    the predictions are what happens, so the run's peak ||tau|| and max
    ||qd|| are at most those of the best fixed candidate by peak; with a
    model mismatch that holds only as far as the model does.

    Args:
        schemes: The scheme with each candidate window fixed, by window [s].
        desired: The desired task trajectory x_d(t).
        settings: The loop's settings (Ts, integrator, max ||qd||).
        every: Periods between choices.
        rollout: The loop itself, ``rollout(plant, scheme, desired, q0, settings,
            start_time=, qd0=)`` -> SimResult: the simulator hands it in, so the
            controllers never import the simulator that runs them.
    """

    def __init__(self, schemes: dict, desired, settings, every: int, rollout) -> None:
        self.rollout = rollout
        self.schemes, self.desired, self.settings = dict(sorted(schemes.items())), desired, settings
        self.every = max(1, int(every))
        self.steps = 0
        self.window: float | None = None
        self.peak_so_far = self.speed_so_far = 0.0

    def predict(self, t0: float, q: np.ndarray, qd: np.ndarray, window: float):
        """Peak ||tau|| and max ||qd|| from t0 to t_f with ``window`` fixed.

        Returns (peak, max speed, the same two over the next ``every``
        periods); inf where the run fails (a rank loss, a divergence).
        """
        scheme = self.schemes[window]
        run = self.rollout(scheme.model, scheme, self.desired, q, self.settings,
                           start_time=t0, qd0=qd)  # fmt: skip
        if run.status != SimStatus.OK:
            return np.inf, np.inf, np.inf, np.inf
        torque, speed = run.torque_norm, run.velocity_norm
        near = slice(0, self.every)
        return torque.max(), speed.max(), torque[near].max(), speed[near].max()

    def __call__(self, t: float, q: np.ndarray, qd: np.ndarray, references: np.ndarray) -> float:
        """The window T_k [s] at t_k = t."""
        due = self.window is None or self.steps % self.every == 0
        self.steps += 1
        if not due:
            return self.window
        outcomes = {}
        for window in self.schemes:
            peak, speed, near_peak, near_speed = self.predict(t, q, qd, window)
            whole = (max(peak, self.peak_so_far), max(speed, self.speed_so_far))
            outcomes[window] = (whole, (near_peak, near_speed))
        if self.window is None:
            allowed = list(outcomes)
        else:
            keep = outcomes[self.window][0]
            allowed = [w for w, (whole, _) in outcomes.items()
                       if whole[0] <= keep[0] and whole[1] <= keep[1]]  # fmt: skip
            allowed = allowed or [self.window]
        self.window = min(allowed, key=lambda w: outcomes[w][0])
        near_peak, near_speed = outcomes[self.window][1]
        if np.isfinite(near_peak):
            self.peak_so_far = max(self.peak_so_far, near_peak)
            self.speed_so_far = max(self.speed_so_far, near_speed)
        return self.window
