"""redopt's CasADi linear algebra against numpy/scipy."""

import casadi as ca
import numpy as np
import pytest

from redopt.redundancy import symbolic
from tests import reference

_BUILT = {}


def evaluate(build, *values):
    """Evaluate ``build(*symbols)`` at numeric ``values`` (matrices).

    The function is built once per ``build`` and shape, then evaluated.
    """
    key = (build, tuple(np.shape(v) for v in values))
    if key not in _BUILT:
        symbols = [ca.SX.sym(f"a{i}", *np.shape(v)) for i, v in enumerate(values)]
        outputs = build(*symbols)
        outputs = outputs if isinstance(outputs, tuple) else (outputs,)
        _BUILT[key] = ca.Function("f", symbols, list(outputs))
    result = _BUILT[key](*values)
    result = result if isinstance(result, tuple) else (result,)
    return [np.asarray(r) for r in result]


def random_spd(rng, n, condition=1e3):
    basis, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return basis @ np.diag(np.geomspace(1.0, condition, n)) @ basis.T


@pytest.mark.parametrize("n", [2, 3, 5, 7])
def test_jacobi_eigen_matches_numpy(rng, n):
    for _ in range(10):
        A = random_spd(rng, n, condition=1e6)
        eigenvalues, vectors = evaluate(symbolic.symmetric_eigen, A)
        expected = np.linalg.eigvalsh(A)
        np.testing.assert_allclose(
            np.sort(eigenvalues.ravel()), expected, rtol=1e-10, atol=1e-13 * expected[-1]
        )
        np.testing.assert_allclose(
            vectors @ np.diag(eigenvalues.ravel()) @ vectors.T, A, atol=1e-9 * np.abs(A).max()
        )
        np.testing.assert_allclose(vectors.T @ vectors, np.eye(n), atol=1e-12)


def _pseudoinverse_and_projector(j, w):
    J_pinv = symbolic.weighted_pseudoinverse(j, ca.inv(w))
    return J_pinv, symbolic.null_space_projector(j, J_pinv)


@pytest.mark.parametrize("m,n", [(2, 3), (3, 5), (3, 6)])
def test_weighted_pseudoinverse_identities(rng, m, n):
    for _ in range(10):
        J = rng.normal(size=(m, n))
        W = random_spd(rng, n)
        J_pinv, projector = evaluate(_pseudoinverse_and_projector, J, W)
        np.testing.assert_allclose(J @ J_pinv, np.eye(m), atol=1e-10)
        np.testing.assert_allclose(J @ projector, 0.0, atol=1e-10)
        np.testing.assert_allclose(projector @ projector, projector, atol=1e-10)
        np.testing.assert_allclose(J_pinv, reference.weighted_pseudoinverse(J, W), atol=1e-10)
        # J#_W xd is the minimum W-norm solution of J qd = xd (eq. 1.3).
        xd = rng.normal(size=m)
        qd = J_pinv @ xd
        for _ in range(5):
            other = qd + projector @ rng.normal(size=n)
            assert other @ W @ other >= qd @ W @ qd - 1e-9


@pytest.mark.parametrize("gamma", [0.0, 0.5, 0.8, 1.0, 1.3, 2.0])
def test_q_gamma_is_expm_of_gamma_logm(rng, gamma):
    limits = np.array([20.0, 10.0, 5.0, 2.0])

    def weights(mass, g):
        return symbolic.inertia_weights(mass, limits, g)

    for _ in range(5):
        M = random_spd(rng, 4, condition=50.0)
        Q_gamma, Q_gamma_inv = evaluate(weights, M, np.array(gamma))
        expected = reference.q_gamma(M, limits, gamma)
        np.testing.assert_allclose(
            Q_gamma, expected, rtol=1e-8, atol=1e-12 * np.abs(expected).max()
        )
        inverse = reference.q_gamma(M, limits, -gamma)
        np.testing.assert_allclose(
            Q_gamma_inv, inverse, rtol=1e-8, atol=1e-10 * np.abs(inverse).max()
        )


def test_q_gamma_derivative_against_finite_differences(rng):
    """AD through the Jacobi sweeps gives the derivative of the matrix power."""
    limits = np.array([20.0, 20.0, 20.0])
    base, direction = random_spd(rng, 3, condition=30.0), random_spd(rng, 3, condition=5.0)
    t = ca.SX.sym("t")
    Q_gamma, _ = symbolic.inertia_weights(ca.DM(base) + t * ca.DM(direction), limits, 0.8)
    derivative = ca.Function("d", [t], [ca.jacobian(ca.vec(Q_gamma), t)])(0.0)
    h = 1e-6
    numeric = (
        reference.q_gamma(base + h * direction, limits, 0.8)
        - reference.q_gamma(base - h * direction, limits, 0.8)
    ) / (2 * h)
    np.testing.assert_allclose(
        np.asarray(derivative).reshape(3, 3, order="F"), numeric, rtol=1e-6, atol=1e-9
    )
