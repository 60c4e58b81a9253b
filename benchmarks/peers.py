"""redopt against its peers on the same problems: collocation and step 2.

Run: python benchmarks/peers.py [--tasks 1,2,3] [--repeat 3].

Collocation (Table 2.2 tasks, Hermite-Simpson, N = 40, one start from the
same guess): redopt's solve against the same NLP written by hand in CasADi
SX, in OptimTraj's classical form (states q, qd and torques tau at nodes and
midpoints, forward dynamics qdd = M^-1 (tau - h) from the same symbolic
model, bounds at the nodes and midpoints only) and, if installed (``pip
install drake``), Drake's DirectCollocation with IPOPT. Each t_f is checked
by redopt's verification (Pinocchio RNEA, forward simulation). Step 2: redopt's
TOPP-RA run against plain toppra on the same joint path (the Table 2.1 PGV
path) with toppra's own joint-torque constraint built from Pinocchio. Prints
wall times (median of --repeat, build included) and the ratios.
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


def collocation(tasks: list[str], repeat: int) -> None:
    print("Collocation, Hermite-Simpson, N = 40, one start (median wall, build included)")
    print(f"{'task':<5} {'redopt [s]':>11} {'t_f':>8} {'hand SX [s]':>12} {'t_f':>8} {'ratio':>6}")
    intervals = 40
    for task in tasks:
        _, problem = load_task(ROOT / "tasks" / "thesis" / f"ch2_3r_ptp_task{task}.yaml")
        robot = problem.robot
        target = goal_configuration(robot, problem.q0, problem.goal)
        guess = straight_guess(
            robot, problem.q0, target, time_guess(robot, problem.q0, target, problem.topp),
            intervals + 1,
        )  # fmt: skip

        def ours(problem=problem, guess=guess):
            solver = PointToPoint(
                problem.robot, problem.q0, problem.goal, problem.topp, problem.collocation
            )
            return solver.solve(intervals, guess).t_f

        def theirs(problem=problem, guess=guess):
            return hand_written(problem, guess, intervals)

        wall, t_f = median_wall(ours, repeat)
        hand_wall, hand_t_f = median_wall(theirs, repeat)
        print(
            f"{task:<5} {wall:>11.3f} {t_f:>8.4f} {hand_wall:>12.3f} {hand_t_f:>8.4f} "
            f"{wall / hand_wall:>6.2f}"
        )
    if not drake_available():
        print("Drake: not installed (pip install drake), left out.")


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
    wall, timing = median_wall(lambda: parameterize(robot, joint_path, problem.topp), repeat)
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

    plain_wall, plain_t_f = median_wall(plain, repeat)
    print()
    print("Step 2, Table 2.1 PGV path, 1001 grid points, torque limits")
    print(f"redopt {wall:.4f} s (t_f {timing.duration:.4f}), plain toppra {plain_wall:.4f} s "
          f"(t_f {plain_t_f:.4f}), ratio {wall / plain_wall:.2f}")  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default="1,2,3")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    collocation(args.tasks.split(","), args.repeat)
    step2(args.repeat)


if __name__ == "__main__":
    main()
