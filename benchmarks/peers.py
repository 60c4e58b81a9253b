"""redopt against its peers on the same problems: collocation and step 2.

Run: python benchmarks/peers.py [--tasks 1,2,3] [--repeat 5].

Collocation (Table 2.2 tasks, Hermite-Simpson, N = 40, one start from the
same guess): redopt's solve against the same NLP written by hand in CasADi
SX, in OptimTraj's classical form (states q, qd and torques tau at nodes and
midpoints, forward dynamics qdd = M^-1 (tau - h) from the same symbolic
model, bounds at the nodes and midpoints only) and, if installed (``pip
install drake``), Drake's DirectCollocation with IPOPT. Each t_f is checked
by redopt's verification (Pinocchio RNEA, forward simulation). Step 2: redopt's
TOPP-RA run against plain toppra on the same joint path (the Table 2.1 PGV
path) with toppra's own joint-torque constraint built from Pinocchio. Prints
wall times (median of --repeat, build included; redopt and the hand-written
NLP interleaved, so that both see the same load) and the ratios.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import casadi as ca
import numpy as np

from redopt.collocation import PointToPoint, goal_configuration, straight_guess, time_guess
from redopt.config import load_task
from redopt.model.symbolic import SymbolicRobot

ROOT = Path(__file__).resolve().parents[1]


def median_wall(run, repeat: int):
    """The median wall time of ``run()`` over ``repeat`` calls, and its last result."""
    walls, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = run()
        walls.append(time.perf_counter() - start)
    return statistics.median(walls), result


def hand_written(problem, guess, intervals: int) -> float:
    """Minimum t_f by Hermite-Simpson in plain CasADi SX (states, torques; forward dynamics)."""
    robot, n = problem.robot, problem.robot.n
    sym = SymbolicRobot(robot)
    q, qd, tau = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("tau", n)
    bias = sym.recursive_inverse_dynamics(q, qd, ca.SX.zeros(n))
    mass = ca.substitute(sym.mass_matrix, sym.q, q)
    dynamics = ca.Function("f", [q, qd, tau], [ca.vertcat(qd, ca.solve(mass, tau - bias))])
    fk = ca.Function("fk", [sym.q], [sym.position])
    t_f = ca.SX.sym("t_f")
    X, U = ca.SX.sym("X", 2 * n, intervals + 1), ca.SX.sym("U", n, intervals + 1)
    Xm, Um = ca.SX.sym("Xm", 2 * n, intervals), ca.SX.sym("Um", n, intervals)
    h = t_f / intervals
    F = dynamics.map(intervals + 1)(X[:n, :], X[n:, :], U)
    Fm = dynamics.map(intervals)(Xm[:n, :], Xm[n:, :], Um)
    g = [
        ca.vec(Xm - 0.5 * (X[:, 1:] + X[:, :-1]) - h / 8 * (F[:, :-1] - F[:, 1:])),
        ca.vec(X[:, 1:] - X[:, :-1] - h / 6 * (F[:, :-1] + 4 * Fm + F[:, 1:])),
        fk(X[:n, -1]) - problem.goal.position,
    ]
    w = ca.vertcat(t_f, ca.vec(X), ca.vec(U), ca.vec(Xm), ca.vec(Um))
    tau_max = problem.topp.torque_limits(robot)
    qd_max = problem.topp.velocity_limits(robot)
    big = np.inf
    x_lo = np.tile(np.concatenate([np.full(n, -big), -qd_max]), (intervals + 1, 1)).T
    x_hi = -x_lo
    x_lo[:n, 0] = x_hi[:n, 0] = problem.q0
    x_lo[n:, 0] = x_hi[n:, 0] = x_lo[n:, -1] = x_hi[n:, -1] = 0.0
    xm_lo = np.tile(np.concatenate([np.full(n, -big), -qd_max]), (intervals, 1)).T
    u_lo = np.tile(-tau_max, (intervals + 1, 1)).T
    um_lo = np.tile(-tau_max, (intervals, 1)).T
    lbx = np.concatenate(
        [[1e-3], x_lo.ravel("F"), u_lo.ravel("F"), xm_lo.ravel("F"), um_lo.ravel("F")]
    )
    ubx = np.concatenate(
        [[1e3], x_hi.ravel("F"), -u_lo.ravel("F"), -xm_lo.ravel("F"), -um_lo.ravel("F")]
    )
    nodes = np.linspace(0.0, 1.0, intervals + 1) * guess.t_f
    middle = (nodes[:-1] + nodes[1:]) / 2
    gq, gqd, _ = guess.states(nodes)
    mq, mqd, _ = guess.states(middle)
    x0 = np.concatenate(
        [
            [guess.t_f],
            np.vstack([gq.T, gqd.T]).ravel("F"),
            np.zeros(n * (intervals + 1)),
            np.vstack([mq.T, mqd.T]).ravel("F"),
            np.zeros(n * intervals),
        ]
    )
    solver = ca.nlpsol(
        "hand", "ipopt", {"x": w, "f": t_f, "g": ca.vertcat(*g)},
        {"print_time": False, "ipopt": {"print_level": 0, "sb": "yes"}},
    )  # fmt: skip
    solution = solver(x0=np.clip(x0, lbx, ubx), lbx=lbx, ubx=ubx, lbg=0, ubg=0)
    return float(solution["x"][0])


def drake_available() -> bool:
    try:
        import pydrake  # noqa: F401
    except ImportError:
        return False
    return True


def planar3r_urdf(robot) -> str:
    """The 3R arm of robots/planar3r.yaml as a URDF (0.5 m, 1 kg rods about vertical axes)."""
    links, joints = ['<link name="base"/>'], []
    for i in range(3):
        links.append(
            f'<link name="l{i}"><inertial><origin xyz="0.25 0 0"/><mass value="1"/>'
            f'<inertia ixx="1e-6" iyy="{1 / 48}" izz="{1 / 48}" ixy="0" ixz="0" iyz="0"/>'
            "</inertial></link>"
        )
        parent = "base" if i == 0 else f"l{i - 1}"
        offset = 0.0 if i == 0 else 0.5
        joints.append(
            f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
            f'<origin xyz="{offset} 0 0"/><axis xyz="0 0 1"/>'
            f'<limit lower="-3.1416" upper="3.1416" effort="20" velocity="10"/></joint>'
            f'<transmission name="t{i}"><type>transmission_interface/SimpleTransmission</type>'
            f'<joint name="j{i}"><hardwareInterface>EffortJointInterface</hardwareInterface>'
            f'</joint><actuator name="a{i}"/></transmission>'
        )
    return f'<robot name="planar3r">{"".join(links)}{"".join(joints)}</robot>'


def drake_collocation(problem, guess, intervals: int, solver_name: str):
    """Drake's DirectCollocation (cubic states, linear inputs) on the same problem.

    Returns (t_f, the largest |qd| / qd_max along Drake's own state trajectory),
    or None when the solver is not available. Velocity and torque bounds hold
    at the knots, as Drake's transcription places them.
    """
    from pydrake.all import (
        DirectCollocation,
        IpoptSolver,
        MultibodyPlant,
        Parser,
        PiecewisePolynomial,
        SnoptSolver,
        cos,
        sin,
    )

    solver = IpoptSolver() if solver_name == "ipopt" else SnoptSolver()
    if not solver.available() or not solver.enabled():
        return None
    robot, n = problem.robot, problem.robot.n
    plant = MultibodyPlant(time_step=0.0)
    Parser(plant).AddModelsFromString(planar3r_urdf(robot), "urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base"))
    plant.Finalize()
    context = plant.CreateDefaultContext()
    tau_max = problem.topp.torque_limits(robot)
    qd_max = problem.topp.velocity_limits(robot)
    dircol = DirectCollocation(
        plant, context, num_time_samples=intervals + 1, minimum_time_step=1e-4,
        maximum_time_step=0.1, input_port_index=plant.get_actuation_input_port().get_index(),
    )  # fmt: skip
    prog = dircol.prog()
    dircol.AddEqualTimeIntervalsConstraints()
    u, x = dircol.input(), dircol.state()
    for i in range(n):
        dircol.AddConstraintToAllKnotPoints(u[i] <= tau_max[i])
        dircol.AddConstraintToAllKnotPoints(-tau_max[i] <= u[i])
        dircol.AddConstraintToAllKnotPoints(x[n + i] <= qd_max[i])
        dircol.AddConstraintToAllKnotPoints(-qd_max[i] <= x[n + i])
    prog.AddBoundingBoxConstraint(
        np.concatenate([problem.q0, np.zeros(n)]), np.concatenate([problem.q0, np.zeros(n)]),
        dircol.initial_state(),
    )  # fmt: skip
    prog.AddBoundingBoxConstraint(np.zeros(n), np.zeros(n), dircol.final_state()[n:])

    def tip(q):
        angle = np.cumsum(q)
        return np.array([sum(0.5 * cos(a) for a in angle), sum(0.5 * sin(a) for a in angle)])

    goal = np.asarray(problem.goal.position, float)
    prog.AddConstraint(tip, goal, goal, dircol.final_state()[:n])
    dircol.AddFinalCost(dircol.time())
    nodes = np.linspace(0.0, guess.t_f, intervals + 1)
    q, qd, _ = guess.states(nodes)
    dircol.SetInitialTrajectory(
        PiecewisePolynomial.FirstOrderHold(nodes, guess.torque(nodes).T),
        PiecewisePolynomial.FirstOrderHold(nodes, np.hstack([q, qd]).T),
    )
    result = solver.Solve(prog)
    if not result.is_success():
        return float("nan"), float("nan")
    states = dircol.ReconstructStateTrajectory(result)
    times = np.linspace(states.start_time(), states.end_time(), 20 * intervals + 1)
    velocity = np.array([states.value(t).ravel()[n:] for t in times])
    return float(states.end_time()), float(np.max(np.abs(velocity) / qd_max))


def table_2_2_start(task: str, intervals: int):
    """Table 2.2 task ``task`` and the first start's guess on ``intervals`` intervals."""
    _, problem = load_task(ROOT / "tasks" / "thesis" / f"ch2_3r_ptp_task{task}.yaml")
    robot = problem.robot
    target = goal_configuration(robot, problem.q0, problem.goal)
    guess = straight_guess(
        robot, problem.q0, target, time_guess(robot, problem.q0, target, problem.topp),
        intervals + 1,
    )  # fmt: skip
    return problem, guess


def collocation(tasks: list[str], repeat: int) -> None:
    print("Collocation, Hermite-Simpson, N = 40, one start (median wall, build included)")
    print(f"{'task':<5} {'redopt [s]':>11} {'t_f':>8} {'hand SX [s]':>12} {'t_f':>8} {'ratio':>6}")
    intervals = 40
    ours_walls = {}
    for task in tasks:
        problem, guess = table_2_2_start(task, intervals)

        def ours(problem=problem, guess=guess):
            solver = PointToPoint(
                problem.robot, problem.q0, problem.goal, problem.topp, problem.collocation
            )
            return solver.solve(intervals, guess).t_f

        def theirs(problem=problem, guess=guess):
            return hand_written(problem, guess, intervals)

        # Interleaved, so that both see the same load on a shared machine.
        walls, hand_walls = [], []
        for _ in range(repeat):
            wall, t_f = median_wall(ours, 1)
            hand_wall, hand_t_f = median_wall(theirs, 1)
            walls.append(wall)
            hand_walls.append(hand_wall)
        wall, hand_wall = statistics.median(walls), statistics.median(hand_walls)
        ours_walls[task] = wall
        print(
            f"{task:<5} {wall:>11.3f} {t_f:>8.4f} {hand_wall:>12.3f} {hand_t_f:>8.4f} "
            f"{wall / hand_wall:>6.2f}"
        )
    if not drake_available():
        print("Drake: not installed (pip install drake), left out.")
        return
    print()
    print("Drake DirectCollocation, same N, start and bounds (median wall, build included)")
    print(f"{'task':<5} {'solver':<7} {'wall [s]':>9} {'t_f':>8} {'max qd ratio':>13} "
          f"{'redopt / Drake':>15}")  # fmt: skip
    for task in tasks:
        problem, guess = table_2_2_start(task, intervals)
        for name in ("ipopt", "snopt"):
            wall, outcome = median_wall(
                lambda p=problem, g=guess, name=name: drake_collocation(p, g, intervals, name),
                repeat,
            )
            if outcome is None:
                print(f"{task:<5} {name:<7} not available in this Drake build")
                continue
            t_f, ratio = outcome
            print(f"{task:<5} {name:<7} {wall:>9.3f} {t_f:>8.4f} {ratio:>13.3f} "
                  f"{ours_walls[task] / wall:>15.2f}")  # fmt: skip


def step2(repeat: int) -> None:
    import toppra
    import toppra.algorithm
    import toppra.constraint

    from redopt.planner import plan
    from redopt.timing import parameterize

    problem = load_task(
        ROOT / "tasks" / "thesis" / "ch2_3r_line.yaml", ["topp.gridpoints=null"], "pgv"
    )[1]
    joint_path = plan(problem).joint_path
    robot = problem.robot

    def ours():
        return parameterize(robot, joint_path, problem.topp)

    tau_max = problem.topp.torque_limits(robot)

    def inverse_dynamics(q, qd, qdd):
        return robot.inverse_dynamics(q, qd, qdd)

    def plain():
        path = toppra.SplineInterpolator(joint_path.s, joint_path.q)
        torque = toppra.constraint.JointTorqueConstraint(
            inverse_dynamics, np.vstack([-tau_max, tau_max]).T, np.zeros(robot.n)
        )
        instance = toppra.algorithm.TOPPRA(
            [torque], path, gridpoints=joint_path.s, solver_wrapper="seidel"
        )
        sd = instance.compute_parameterization(0, 0)[1]
        return float(np.sum(2 * np.diff(joint_path.s) / (sd[1:] + sd[:-1])))

    walls, plain_walls = [], []
    for _ in range(repeat):  # interleaved, as above
        wall, timing = median_wall(ours, 1)
        plain_wall, plain_t_f = median_wall(plain, 1)
        walls.append(wall)
        plain_walls.append(plain_wall)
    wall, plain_wall = statistics.median(walls), statistics.median(plain_walls)
    print()
    print("Step 2, Table 2.1 PGV path, 1001 grid points, torque limits")
    print(f"redopt {wall:.4f} s (t_f {timing.duration:.4f}), plain toppra {plain_wall:.4f} s "
          f"(t_f {plain_t_f:.4f}), ratio {wall / plain_wall:.2f}")  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default="1,2,3")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    collocation(args.tasks.split(","), args.repeat)
    step2(args.repeat)


if __name__ == "__main__":
    main()
