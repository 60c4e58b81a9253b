import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from redopt.paths import Circle, Ellipse, Line, SplinePath

H = 1e-5


def check_derivatives(path, s_values):
    for s in s_values:
        d1 = (path.position(s + H) - path.position(s - H)) / (2 * H)
        d2 = (path.velocity(s + H) - path.velocity(s - H)) / (2 * H)
        np.testing.assert_allclose(path.velocity(s), d1, atol=1e-6)
        np.testing.assert_allclose(path.acceleration(s), d2, atol=1e-5)


def plane_axes(rng, dim):
    if dim == 2:
        angle = rng.uniform(0, 2 * np.pi)
        u = np.array([np.cos(angle), np.sin(angle)])
        return np.array([u, [-u[1], u[0]]])
    basis, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return basis[:, :2].T


@pytest.mark.parametrize("dim", [2, 3])
def test_path_derivatives_against_finite_differences(rng, dim):
    s_values = np.linspace(0.05, 0.95, 7)
    paths = [
        Line(rng.normal(size=dim), rng.normal(size=dim)),
        Circle(rng.normal(size=dim), 0.3, plane_axes(rng, dim), 0.4, 1.5 * np.pi),
        Ellipse(rng.normal(size=dim), (0.2, 0.1), plane_axes(rng, dim), -0.3, -2 * np.pi),
        SplinePath(np.cumsum(rng.normal(size=(6, dim)), axis=0)),
    ]
    for path in paths:
        assert path.dim == dim
        check_derivatives(path, s_values)
        assert path.position(s_values).shape == (len(s_values), dim)


def test_line_ends_and_length():
    line = Line(np.array([0.0, 1.2]), np.array([0.75, 0.2]))
    np.testing.assert_allclose(line.position(0.0), [0.0, 1.2])
    np.testing.assert_allclose(line.position(1.0), [0.75, 0.2])
    assert line.length() == pytest.approx(1.25)


def test_circle_radius_and_arc_length(rng):
    axes = plane_axes(rng, 3)
    circle = Circle(np.zeros(3), 0.25, axes, 0.0, np.pi)
    s = np.linspace(0, 1, 50)
    np.testing.assert_allclose(np.linalg.norm(circle.position(s), axis=1), 0.25)
    assert circle.length() == pytest.approx(np.pi * 0.25, rel=1e-6)
    # The path stays in the plane of the axes.
    normal = np.cross(axes[0], axes[1])
    np.testing.assert_allclose(circle.position(s) @ normal, 0.0, atol=1e-12)


def test_spline_passes_through_points_at_arc_length_knots(rng):
    points = np.cumsum(rng.uniform(0.1, 1.0, size=(7, 2)), axis=0)
    spline = SplinePath(points)
    np.testing.assert_allclose(spline.position(spline.knots), points, atol=1e-12)
    # Knots are at the normalized arc length of the spline itself.
    for knot in spline.knots[1:-1]:
        s = np.linspace(0, knot, 4001)
        speed = np.linalg.norm(spline.velocity(s), axis=1)
        partial = np.sum(0.5 * (speed[1:] + speed[:-1]) * np.diff(s))
        assert partial / spline.length(20001) == pytest.approx(knot, abs=1e-4)


@settings(max_examples=30, deadline=None)
@given(
    a=st.floats(0.01, 2.0),
    b=st.floats(0.01, 2.0),
    start=st.floats(-np.pi, np.pi),
    sweep=st.floats(0.1, 2 * np.pi),
)
def test_ellipse_points_satisfy_the_ellipse_equation(a, b, start, sweep):
    ellipse = Ellipse(np.array([0.1, -0.2]), (a, b), np.eye(2), start, sweep)
    points = ellipse.position(np.linspace(0, 1, 25)) - np.array([0.1, -0.2])
    np.testing.assert_allclose((points[:, 0] / a) ** 2 + (points[:, 1] / b) ** 2, 1.0, atol=1e-9)


def test_bad_paths_are_rejected():
    with pytest.raises(ValueError):
        Line(np.zeros(2), np.zeros(2))
    with pytest.raises(ValueError):
        Circle(np.zeros(3), 0.2, np.array([[1, 0, 0], [1, 0, 0]]))
    with pytest.raises(ValueError):
        SplinePath(np.array([[0.0, 0.0], [0.0, 0.0]]))
