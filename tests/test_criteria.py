"""Gradients of k (2.14) and k1 (2.23): library finite differences vs CasADi AD.

The AD side is an independent model: the 3R arm's kinematics and inertia
written by hand in CasADi symbols, differentiated exactly.
"""

import casadi as ca
import numpy as np
import pytest

from redopt.redundancy import symbolic_robot
from redopt.redundancy.symbolic import (
    chiacchio_criterion,
    inertia_weights,
    normalized_criterion,
    null_space_projector,
    weighted_pseudoinverse,
)
from tests import reference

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


def redopt_criteria(robot):
    """redopt's k and k1 with their AD gradients and the ACC projection, as a Function."""
    sym = symbolic_robot(robot)
    t, gamma = ca.SX.sym("t", 2), ca.SX.sym("gamma")
    k = chiacchio_criterion(sym.mass_matrix, sym.jacobian, t)
    _, W_inv = inertia_weights(sym.mass_matrix, sym.torque_limits, gamma)
    J_pinv = weighted_pseudoinverse(sym.jacobian, W_inv)
    k1 = normalized_criterion(sym.mass_matrix, sym.jacobian, t, sym.torque_limits, J_pinv)
    grad_k1 = ca.gradient(k1, sym.q)
    projected = null_space_projector(sym.jacobian, J_pinv) @ grad_k1
    function = ca.Function(
        "criteria", [sym.q, t, gamma], [k, ca.gradient(k, sym.q), k1, grad_k1, projected]
    )

    def evaluate(q, tangent, g):
        return [np.asarray(v).ravel() for v in function(q, tangent, g)]

    return evaluate


def test_k_and_gradient_match_ad(planar3r, rng):
    k_ad, _ = symbolic_criteria(1)
    ours = redopt_criteria(planar3r)
    for _ in range(20):
        q, t = random_state(rng)
        value, gradient = (np.array(v).ravel() for v in k_ad(q, t))
        k, grad_k, *_ = ours(q, t, 1.0)
        assert k[0] == pytest.approx(value[0], rel=1e-10)
        np.testing.assert_allclose(grad_k, gradient, atol=1e-9 * np.linalg.norm(gradient))
        M, J = planar3r.mass_matrix(q), planar3r.jacobian(q)
        assert k[0] == pytest.approx(reference.k_criterion(M, J, t), rel=1e-10)


@pytest.mark.parametrize("gamma", [0, 1, 2])
def test_k1_and_gradient_match_ad(planar3r, rng, gamma):
    _, k1_ad = symbolic_criteria(gamma)
    ours = redopt_criteria(planar3r)
    for _ in range(20):
        q, t = random_state(rng)
        value, gradient = (np.array(v).ravel() for v in k1_ad(q, t))
        _, _, k1, grad_k1, _ = ours(q, t, float(gamma))
        assert k1[0] == pytest.approx(value[0], rel=1e-7)
        np.testing.assert_allclose(grad_k1, gradient, atol=1e-6 * np.linalg.norm(gradient))


@pytest.mark.parametrize("gamma", [0.0, 0.8, 1.3])
def test_k1_gradient_and_projection_against_finite_differences(planar3r, rng, gamma):
    """At fractional gamma (no closed-form AD reference): Pinocchio + scipy + differences."""
    ours = redopt_criteria(planar3r)
    for _ in range(10):
        q, t = random_state(rng)
        _, _, k1, grad_k1, projected = ours(q, t, gamma)
        M, J = planar3r.mass_matrix(q), planar3r.jacobian(q)
        assert k1[0] == pytest.approx(
            reference.k1_criterion(M, J, t, planar3r.limits.torque, gamma), rel=1e-8
        )
        numeric = reference.k1_gradient(planar3r, q, t, gamma)
        np.testing.assert_allclose(grad_k1, numeric, atol=1e-5 * np.linalg.norm(numeric))
        W = reference.q_gamma(M, planar3r.limits.torque, gamma)
        projector = np.eye(3) - reference.weighted_pseudoinverse(J, W) @ J
        np.testing.assert_allclose(
            projected, projector @ numeric, atol=1e-5 * np.linalg.norm(numeric)
        )


def test_k_gradient_against_finite_differences(planar3r, rng):
    ours = redopt_criteria(planar3r)
    for _ in range(10):
        q, t = random_state(rng)
        _, grad_k, *_ = ours(q, t, 1.0)
        numeric = reference.k_gradient(planar3r, q, t)
        np.testing.assert_allclose(grad_k, numeric, atol=1e-6 * np.linalg.norm(numeric))
