import numpy as np
import pinocchio as pin
import pytest

from redopt.model import (
    DHRow,
    JointLimits,
    LinkInertia,
    RobotDescription,
    build_robot,
)
from tests.conftest import ROOT


def planar_closed_form(q, length=0.5, mass=1.0):
    """f(q), J(q) and M(q) of a planar 3R arm of uniform rods, by hand."""
    angles = np.cumsum(q)
    x = length * np.array([np.sum(np.cos(angles)), np.sum(np.sin(angles))])
    J = np.zeros((2, 3))
    for i in range(3):
        J[0, i] = -length * np.sum(np.sin(angles[i:]))
        J[1, i] = length * np.sum(np.cos(angles[i:]))
    # M = sum_i m Jc_i^T Jc_i + I (omega_i), omega_i = sum_{j<=i} qd_j.
    moment = mass * length**2 / 12.0
    M = np.zeros((3, 3))
    for i in range(3):
        Jc = np.zeros((2, 3))
        for j in range(i + 1):
            lever = sum(
                length * np.array([np.cos(angles[k]), np.sin(angles[k])]) for k in range(j, i)
            ) + 0.5 * length * np.array([np.cos(angles[i]), np.sin(angles[i])])
            Jc[:, j] = [-lever[1], lever[0]]
        Jw = np.zeros(3)
        Jw[: i + 1] = 1.0
        M += mass * Jc.T @ Jc + moment * np.outer(Jw, Jw)
    return x, J, M


def test_planar3r_matches_closed_form(planar3r, rng):
    for _ in range(50):
        q = rng.uniform(-np.pi, np.pi, 3)
        x, J, M = planar_closed_form(q)
        np.testing.assert_allclose(planar3r.forward_kinematics(q), x, atol=1e-12)
        np.testing.assert_allclose(planar3r.jacobian(q), J, atol=1e-12)
        np.testing.assert_allclose(planar3r.mass_matrix(q), M, atol=1e-12)
        # Horizontal plane: gravity acts along the joint axes and gives no torque.
        np.testing.assert_allclose(planar3r.gravity_torque(q), 0.0, atol=1e-12)


def test_jacobian_and_drift_against_finite_differences(planar3r, rng):
    h = 1e-6
    for _ in range(20):
        q, v = rng.uniform(-np.pi, np.pi, 3), rng.normal(size=3)
        J = planar3r.jacobian(q)
        numeric = np.column_stack(
            [
                (planar3r.forward_kinematics(q + h * e) - planar3r.forward_kinematics(q - h * e))
                / (2 * h)
                for e in np.eye(3)
            ]
        )
        np.testing.assert_allclose(J, numeric, atol=1e-8)
        drift = (planar3r.jacobian(q + h * v) - planar3r.jacobian(q - h * v)) / (2 * h) @ v
        np.testing.assert_allclose(planar3r.jacobian_drift(q, v), drift, atol=1e-7)


def test_inverse_dynamics_decomposes(planar3r, rng):
    for _ in range(20):
        q, v, a = (rng.normal(size=3) for _ in range(3))
        tau = planar3r.inverse_dynamics(q, v, a)
        bias = planar3r.inverse_dynamics(q, v, np.zeros(3))
        np.testing.assert_allclose(tau, planar3r.mass_matrix(q) @ a + bias, atol=1e-10)
        np.testing.assert_allclose(
            planar3r.inverse_dynamics_without_gravity(q, v, a),
            tau - planar3r.gravity_torque(q),
            atol=1e-12,
        )


def spatial_description(frozen=None):
    rows = (DHRow(0.0, np.pi / 2, 0.3), DHRow(0.4, 0.0, 0.0), DHRow(0.35, -np.pi / 2, 0.1, 0.2))
    links = tuple(
        LinkInertia(1.0 + i, np.array([0.05, -0.02, 0.01 * i]), np.diag([0.02, 0.03, 0.025]))
        for i in range(3)
    )
    limits = JointLimits(-np.pi * np.ones(3), np.pi * np.ones(3), np.ones(3), 50 * np.ones(3))
    return RobotDescription(
        "spatial3", limits, np.array([0, 0, -9.81]), "position", rows, links, frozen=frozen or {}
    )


def test_dh_convention_matches_explicit_product(rng):
    robot = build_robot(spatial_description())

    def rz(t):
        return np.array(
            [
                [np.cos(t), -np.sin(t), 0, 0],
                [np.sin(t), np.cos(t), 0, 0],
                [0, 0, 1, 0],
                [0, 0, 0, 1],
            ]
        )

    def rx(t):
        return np.array(
            [
                [1, 0, 0, 0],
                [0, np.cos(t), -np.sin(t), 0],
                [0, np.sin(t), np.cos(t), 0],
                [0, 0, 0, 1],
            ]
        )

    def trans(x, z):
        T = np.eye(4)
        T[0, 3], T[2, 3] = x, z
        return T

    rows = spatial_description().dh
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 3)
        T = np.eye(4)
        for row, angle in zip(rows, q, strict=True):
            T = T @ rz(angle + row.offset) @ trans(0, row.d) @ trans(row.a, 0) @ rx(row.alpha)
        np.testing.assert_allclose(robot.forward_kinematics(q), T[:3, 3], atol=1e-12)


def test_gravity_and_mass_matrix_positive_definite(rng):
    robot = build_robot(spatial_description())
    for _ in range(100):
        q = rng.uniform(-np.pi, np.pi, 3)
        assert np.linalg.eigvalsh(robot.mass_matrix(q))[0] > 0
        np.testing.assert_allclose(
            robot.gravity_torque(q),
            robot.inverse_dynamics(q, np.zeros(3), np.zeros(3)),
            atol=1e-12,
        )
    assert np.linalg.norm(robot.gravity_torque(np.array([0.0, 0.3, 0.2]))) > 1.0


def test_frozen_joint_gives_the_full_model_at_that_value(rng):
    full = build_robot(spatial_description())
    reduced = build_robot(spatial_description(frozen={2: 0.7}))
    assert reduced.n == 2
    for _ in range(10):
        q = rng.uniform(-np.pi, np.pi, 2)
        q_full = np.array([q[0], q[1], 0.7])
        np.testing.assert_allclose(
            reduced.forward_kinematics(q), full.forward_kinematics(q_full), atol=1e-12
        )
        np.testing.assert_allclose(
            reduced.mass_matrix(q), full.mass_matrix(q_full)[:2, :2], atol=1e-12
        )
        np.testing.assert_allclose(reduced.jacobian(q), full.jacobian(q_full)[:, :2], atol=1e-12)


def test_rod_inertia():
    rod = LinkInertia.uniform_rod(0.5, 1.0)
    np.testing.assert_allclose(rod.com, [-0.25, 0, 0])
    assert rod.inertia[1, 1] == pytest.approx(1.0 * 0.25 / 12)
    inertia = pin.Inertia(rod.mass, rod.com, rod.inertia)
    # Moment about the joint (rod end): m l^2 / 3.
    assert inertia.inertia[2, 2] + rod.mass * 0.25**2 == pytest.approx(0.25 / 3)


def symbolic_values(robot, q, v):
    import casadi as ca

    from redopt.redundancy import symbolic_robot

    sym = symbolic_robot(robot)
    velocity = ca.SX.sym("v", robot.n)
    function = ca.Function(
        "model",
        [sym.q, velocity],
        [sym.position, sym.jacobian, sym.mass_matrix, sym.drift(sym.q, velocity)],
    )
    return [np.asarray(value) for value in function(q, v)]


@pytest.mark.parametrize("frozen", [None, {2: 0.7}])
def test_symbolic_model_matches_pinocchio(rng, frozen, planar3r):
    for robot in (build_robot(spatial_description(frozen)), planar3r):
        for _ in range(20):
            q, v = rng.uniform(-np.pi, np.pi, robot.n), rng.normal(size=robot.n)
            x, J, M, drift = symbolic_values(robot, q, v)
            np.testing.assert_allclose(x.ravel(), robot.forward_kinematics(q), atol=1e-12)
            np.testing.assert_allclose(J, robot.jacobian(q), atol=1e-12)
            np.testing.assert_allclose(M, robot.mass_matrix(q), atol=1e-12)
            np.testing.assert_allclose(drift.ravel(), robot.jacobian_drift(q, v), atol=1e-12)


def test_a_prismatic_joint_in_the_symbolic_model_matches_pinocchio(rng):
    """An RPRR arm from a URDF: f, J, M and J' v against Pinocchio at random states."""
    from redopt.config import load_robot
    from tests.conftest import ROOT

    robot = load_robot(ROOT / "tests" / "data" / "rprr.yaml")
    assert [robot.model.joints[j].shortname() for j in range(1, 5)][1] == "JointModelPX"
    for _ in range(20):
        q = rng.uniform(robot.limits.position_lower, robot.limits.position_upper)
        v = rng.normal(size=robot.n)
        x, J, M, drift = symbolic_values(robot, q, v)
        np.testing.assert_allclose(x.ravel(), robot.forward_kinematics(q), atol=1e-12)
        np.testing.assert_allclose(J, robot.jacobian(q), atol=1e-12)
        np.testing.assert_allclose(M, robot.mass_matrix(q), atol=1e-12)
        np.testing.assert_allclose(drift.ravel(), robot.jacobian_drift(q, v), atol=1e-12)


@pytest.mark.parametrize(
    "name",
    ["planar3r", "ur10", "lwr4", "panda", "xarm7_full", "jaco2_full", "z1_full", "rprr"],
)
def test_symbolic_inverse_dynamics_matches_pinocchio(name, rng):
    import casadi as ca

    from redopt.config import load_robot
    from redopt.redundancy import symbolic_robot
    from tests.conftest import ROOT

    folder = ROOT / "tests" / "data" if name == "rprr" else ROOT / "robots"
    robot = load_robot(folder / f"{name}.yaml")
    sym = symbolic_robot(robot)
    v, a = ca.SX.sym("v", robot.n), ca.SX.sym("a", robot.n)
    function = ca.Function(
        "rnea", [sym.q, v, a], [sym.inverse_dynamics(sym.q, v, a), sym.gravity_torque]
    )
    for _ in range(20):
        q, qd, qdd = (rng.uniform(-2, 2, robot.n) for _ in range(3))
        tau, gravity = (np.asarray(x).ravel() for x in function(q, qd, qdd))
        np.testing.assert_allclose(tau, robot.inverse_dynamics(q, qd, qdd), atol=1e-9)
        np.testing.assert_allclose(gravity, robot.gravity_torque(q), atol=1e-9)


def test_armature_adds_reflected_rotor_inertia_to_the_mass_matrix(tmp_path, rng):
    """`armature` (one value per joint, frozen ones included) lands on M's diagonal,
    in Pinocchio's dynamics and in the symbolic model alike."""
    import casadi as ca
    import yaml

    from redopt.config import load_robot
    from redopt.model.symbolic import SymbolicRobot, model_fingerprint
    from tests.conftest import ROOT

    data = yaml.safe_load((ROOT / "robots" / "ur10.yaml").read_text())
    plain = load_robot(ROOT / "robots" / "ur10.yaml")
    data["armature"] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]  # joint 6 is frozen
    path = tmp_path / "ur10_armature.yaml"
    path.write_text(yaml.safe_dump(data))
    robot = load_robot(path)
    np.testing.assert_allclose(robot.model.armature, [0.1, 0.2, 0.3, 0.4, 0.5])
    assert model_fingerprint(robot) != model_fingerprint(plain)
    sym = SymbolicRobot(robot)
    mass = ca.Function("M", [sym.q], [sym.mass_matrix])
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, robot.n)
        expected = plain.mass_matrix(q) + np.diag([0.1, 0.2, 0.3, 0.4, 0.5])
        np.testing.assert_allclose(robot.mass_matrix(q), expected, atol=1e-12)
        np.testing.assert_allclose(np.asarray(mass(q)), expected, atol=1e-9)
        qdd = rng.normal(size=robot.n)
        np.testing.assert_allclose(
            robot.inverse_dynamics(q, np.zeros(robot.n), qdd),
            plain.inverse_dynamics(q, np.zeros(robot.n), qdd) + [0.1, 0.2, 0.3, 0.4, 0.5] * qdd,
            atol=1e-9,
        )
    data["armature"] = [0.1, 0.2]
    path.write_text(yaml.safe_dump(data))
    from redopt.errors import InputError

    with pytest.raises(InputError, match="armature has 2 values for 6 joints"):
        load_robot(path)


def test_fingerprint_tells_robots_apart_by_gravity(tmp_path):
    """Compiled functions are cached by fingerprint: gravity must be part of it."""
    import yaml

    from redopt.config import load_robot
    from redopt.model.symbolic import model_fingerprint
    from tests.conftest import ROOT

    data = yaml.safe_load((ROOT / "robots" / "lwr4.yaml").read_text())
    data["gravity"] = [0, 0, 0]
    path = tmp_path / "lwr4_no_gravity.yaml"
    path.write_text(yaml.safe_dump(data))
    plain = load_robot(ROOT / "robots" / "lwr4.yaml")
    assert model_fingerprint(load_robot(path)) != model_fingerprint(plain)


@pytest.mark.parametrize(
    "robot_file", ["ur10.yaml", "planar3r.yaml", "xarm7.yaml"], ids=["ur10", "3r", "xarm7"]
)
def test_task_point_acceleration_matches_pinocchio(robot_file, rng):
    """J qdd + J' qd by the recursive forward pass, against Pinocchio's frame kinematics."""
    import casadi as ca

    from redopt.config.robots import load_robot
    from redopt.model.symbolic import symbolic_robot

    robot = load_robot(ROOT / "robots" / robot_file)
    sym, n = symbolic_robot(robot), robot.n
    q, v, a = ca.SX.sym("q", n), ca.SX.sym("v", n), ca.SX.sym("a", n)
    function = ca.Function("f", [q, v, a], [sym.task_point_acceleration(q, v, a)])
    for _ in range(5):
        Q, V, A = rng.normal(size=(3, n))
        _, expected = robot.point_motion(Q[None], V[None], A[None])
        got = np.asarray(function(Q, V, A)).ravel()[robot.rows]
        assert np.max(np.abs(expected[0])) > 0.1
        np.testing.assert_allclose(got, expected[0][: len(got)], atol=1e-12)
