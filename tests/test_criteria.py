"""Gradients of k (2.14) and k1 (2.23): library finite differences vs CasADi AD.

The AD side is an independent model: the 3R arm's kinematics and inertia
written by hand in CasADi symbols, differentiated exactly.
"""

import casadi as ca
import numpy as np
import pytest

from redopt.redundancy.criteria import (
    chiacchio_criterion,
    chiacchio_gradient,
    normalized_at,
    normalized_criterion,
    normalized_gradient,
    projected_gradient,
)
from redopt.redundancy.linalg import (
    inertia_weights,
    null_space_basis,
    null_space_projector,
    weighted_pseudoinverse,
)

LENGTH, MASS = 0.5, 1.0
TORQUE_LIMITS = np.array([20.0, 20.0, 20.0])


def symbolic_3r():
    q = ca.SX.sym("q", 3)
    angles = [q[0], q[0] + q[1], q[0] + q[1] + q[2]]
    x = ca.vertcat(sum(LENGTH * ca.cos(a) for a in angles), sum(LENGTH * ca.sin(a) for a in angles))
    J = ca.jacobian(x, q)
    moment = MASS * LENGTH**2 / 12.0
    M = ca.SX.zeros(3, 3)
    for i in range(3):
        centre = sum(LENGTH * ca.vertcat(ca.cos(angles[k]), ca.sin(angles[k])) for k in range(i))
        centre = centre + 0.5 * LENGTH * ca.vertcat(ca.cos(angles[i]), ca.sin(angles[i]))
        Jc = ca.jacobian(centre, q)
        Jw = ca.DM([[1.0 if j <= i else 0.0 for j in range(3)]])
        M = M + MASS * Jc.T @ Jc + moment * Jw.T @ Jw
    return q, J, M


def symbolic_criteria(gamma: int):
    q, J, M = symbolic_3r()
    t = ca.SX.sym("t", 2)
    J_pinv = J.T @ ca.inv(J @ J.T)
    u = M @ J_pinv @ t
    k = ca.dot(u, u)
    A = M / 20.0
    # Q^-gamma as a power of Q^-1 = A^-1 A^-T, to keep the symbolic inverse well conditioned.
    A_inv = ca.inv(A)
    Q_inv = A_inv @ A_inv.T
    W_inv = ca.SX.eye(3)
    for _ in range(gamma):
        W_inv = W_inv @ Q_inv
    J_w = W_inv @ J.T @ ca.inv(J @ W_inv @ J.T)
    w = A @ J_w @ t
    k1 = ca.dot(w, w)
    return (
        ca.Function("k", [q, t], [k, ca.gradient(k, q)]),
        ca.Function("k1", [q, t], [k1, ca.gradient(k1, q)]),
    )


def random_state(rng):
    while True:
        q = rng.uniform(-np.pi, np.pi, 3)
        if abs(np.sin(q[1])) > 0.2 or abs(np.sin(q[2])) > 0.2:  # away from singularities
            tangent = rng.normal(size=2)
            return q, tangent / np.linalg.norm(tangent)


def test_k_and_gradient_match_ad(planar3r, rng):
    k_ad, _ = symbolic_criteria(1)
    for _ in range(20):
        q, t = random_state(rng)
        value, gradient = (np.array(v).ravel() for v in k_ad(q, t))
        M, J = planar3r.mass_matrix(q), planar3r.jacobian(q)
        assert chiacchio_criterion(M, J, t) == pytest.approx(value[0], rel=1e-10)
        np.testing.assert_allclose(
            chiacchio_gradient(planar3r, q, t),
            gradient,
            rtol=0,
            atol=1e-6 * np.linalg.norm(gradient),
        )


@pytest.mark.parametrize("gamma", [0, 1, 2])
def test_k1_and_gradient_match_ad(planar3r, rng, gamma):
    _, k1_ad = symbolic_criteria(gamma)
    for _ in range(20):
        q, t = random_state(rng)
        value, gradient = (np.array(v).ravel() for v in k1_ad(q, t))
        M, J = planar3r.mass_matrix(q), planar3r.jacobian(q)
        assert normalized_criterion(M, J, t, TORQUE_LIMITS, gamma) == pytest.approx(
            value[0], rel=1e-7
        )
        np.testing.assert_allclose(
            normalized_gradient(planar3r, q, t, gamma),
            gradient,
            rtol=0,
            atol=1e-5 * np.linalg.norm(gradient),
        )


def test_k1_gradient_at_fractional_gamma_is_converged(planar3r, rng):
    """At gamma = 0.8 (no AD of matrix powers), compare steps h and h/10."""
    for _ in range(10):
        q, t = random_state(rng)
        coarse = normalized_gradient(planar3r, q, t, 0.8, step=1e-4)
        fine = normalized_gradient(planar3r, q, t, 0.8, step=1e-5)
        np.testing.assert_allclose(fine, coarse, rtol=1e-5, atol=1e-9)


def test_k1_reduces_to_k_scaled_at_gamma_zero(planar3r, rng):
    for _ in range(10):
        q, t = random_state(rng)
        M, J = planar3r.mass_matrix(q), planar3r.jacobian(q)
        k = chiacchio_criterion(M, J, t)
        k1 = normalized_criterion(M, J, t, TORQUE_LIMITS, 0.0)
        assert k1 == pytest.approx(k / 400.0, rel=1e-12)


@pytest.mark.parametrize("gamma", [0.0, 0.8, 1.0])
def test_projected_gradient_is_the_projection_of_the_gradient(planar3r, rng, gamma):
    """(I - J#_W J) grad k1 from n - m directional derivatives equals the full projection."""
    for _ in range(10):
        q, t = random_state(rng)
        M, J = planar3r.mass_matrix(q), planar3r.jacobian(q)
        W, W_inv = inertia_weights(M, TORQUE_LIMITS, gamma)
        projector = null_space_projector(J, weighted_pseudoinverse(J, W_inv))
        full = projector @ normalized_gradient(planar3r, q, t, gamma)
        fast = projected_gradient(normalized_at(planar3r, t, gamma), q, null_space_basis(J), W)
        np.testing.assert_allclose(fast, full, atol=1e-7 * np.linalg.norm(full) + 1e-14)
