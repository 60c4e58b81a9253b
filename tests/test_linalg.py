import numpy as np
import pytest
from scipy.linalg import expm, logm

from redopt.redundancy.linalg import (
    inertia_weights,
    matrix_power_spd,
    null_space_basis,
    null_space_projector,
    weighted_pseudoinverse,
)


def random_spd(rng, n):
    A = rng.normal(size=(n, n))
    return A @ A.T + n * np.eye(n)


@pytest.mark.parametrize("m,n", [(2, 3), (3, 5), (3, 6)])
def test_weighted_pseudoinverse_identities(rng, m, n):
    for _ in range(20):
        J = rng.normal(size=(m, n))
        W = random_spd(rng, n)
        J_pinv = weighted_pseudoinverse(J, np.linalg.inv(W))
        np.testing.assert_allclose(J @ J_pinv, np.eye(m), atol=1e-12)
        projector = null_space_projector(J, J_pinv)
        np.testing.assert_allclose(J @ projector, 0.0, atol=1e-12)
        np.testing.assert_allclose(projector @ projector, projector, atol=1e-12)
        # J#_W xd is the minimum W-norm solution of J qd = xd (eq. 1.3): any
        # null-space change increases the cost.
        xd = rng.normal(size=m)
        qd = J_pinv @ xd
        for _ in range(5):
            other = qd + projector @ rng.normal(size=n)
            assert other @ W @ other >= qd @ W @ qd - 1e-12


def test_plain_pseudoinverse_is_moore_penrose(rng):
    J = rng.normal(size=(3, 6))
    np.testing.assert_allclose(weighted_pseudoinverse(J), np.linalg.pinv(J), atol=1e-12)


def test_batched_pseudoinverse_matches_single(rng):
    J = rng.normal(size=(4, 2, 3))
    batch = weighted_pseudoinverse(J)
    for k in range(4):
        np.testing.assert_allclose(batch[k], np.linalg.pinv(J[k]), atol=1e-12)


@pytest.mark.parametrize("gamma", [0.0, 0.5, 0.8, 1.0, 1.3])
def test_q_gamma_is_expm_of_gamma_logm(rng, gamma):
    M = random_spd(rng, 4)
    limits = np.array([20.0, 10.0, 5.0, 2.0])
    Q_gamma, Q_gamma_inv = inertia_weights(M, limits, gamma)
    L_inv_M = M / limits[:, None]
    Q = L_inv_M.T @ L_inv_M
    expected = expm(gamma * logm(Q)).real
    np.testing.assert_allclose(Q_gamma, expected, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(Q_gamma_inv @ expected, np.eye(4), atol=1e-9)
    np.testing.assert_allclose(matrix_power_spd(Q, gamma), expected, rtol=1e-8, atol=1e-12)


def test_null_space_basis(rng):
    J = rng.normal(size=(3, 6))
    Z = null_space_basis(J)
    assert Z.shape == (6, 3)
    np.testing.assert_allclose(J @ Z, 0.0, atol=1e-12)
    np.testing.assert_allclose(Z.T @ Z, np.eye(3), atol=1e-12)
