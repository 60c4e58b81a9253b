"""The preview window of MBP and MBPD chosen online from the local null-space dynamics.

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

#: Step of the finite differences along the null-space basis [rad, rad/s].
STEP = 1e-6

#: The rules ``simulation.mbp.window`` takes.
WINDOW_RULES = ("fixed", "null_space")


class NullSpaceWindow:
    """T_k = 1 / rho(A) of the linearized null-space dynamics (module notes).

    Args:
        mtn: The scheme without preview (MTN or MTND) on the scheme's model.
        ts: Control period Ts [s], the shortest window.
        longest: The longest window [s] (the task's t_f).
    """

    def __init__(self, mtn, ts: float, longest: float) -> None:
        self.mtn, self.ts, self.longest = mtn, float(ts), float(longest)

    def null_space_rate(self, q: np.ndarray, qd: np.ndarray, references: np.ndarray) -> float:
        """rho(A) [1/s] at (q, qd) with the reference row of t_k."""
        model, mtn = self.mtn.model, self.mtn
        jacobian = model.jacobian(q)
        _, singular, vt = np.linalg.svd(jacobian)
        basis = vt[len(singular) :].T
        size = basis.shape[1]
        if size == 0:
            return 0.0
        base = mtn.command(q, qd, references).qdd
        A = np.zeros((2 * size, 2 * size))
        A[:size, size:] = np.eye(size)
        for j in range(size):
            direction = STEP * basis[:, j]
            A[size:, j] = basis.T @ (mtn.command(q + direction, qd, references).qdd - base) / STEP
            A[size:, size + j] = (
                basis.T @ (mtn.command(q, qd + direction, references).qdd - base) / STEP
            )
        return float(np.max(np.abs(np.linalg.eigvals(A))))

    def __call__(self, q: np.ndarray, qd: np.ndarray, references: np.ndarray) -> float:
        """The window T_k [s] at (q, qd)."""
        rate = self.null_space_rate(q, qd, references)
        if not rate > 0.0:
            return self.longest
        return float(min(max(self.ts, 1.0 / rate), self.longest))
