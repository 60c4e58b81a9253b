"""Mutants that the default test set must kill: small plausible bugs, planted one at a time.

Run: python benchmarks/mutants.py [--only NAME ...] [--timeout 900]. Each
mutant replaces one snippet of the package in a fresh copy of the project
(the working tree, without .git and results), then runs the README's test
command (``python -m pytest``: the default set) there, stopping at the first
failure. The copy's package is the one imported (PYTHONPATH, and the copy is
the tests' root); a shared REDOPT_CACHE_DIR keeps the compiled steps of
unchanged code. Prints one row per mutant, killed or survived, with the first
failing test; slow (a surviving mutant costs a whole run), so not in CI.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[1]


class Mutant(NamedTuple):
    """One planted bug: ``old`` (which must occur once in ``file``) becomes ``new``."""

    name: str
    file: str
    old: str
    new: str
    what: str


MUTANTS = [
    Mutant("pgv-null-space-sign", "redopt/redundancy/pgv.py",
           "- null_space_projector(J, J_pinv) @ null_space_step",
           "+ null_space_projector(J, J_pinv) @ null_space_step",
           "PGV's null-space step (2.12) with the wrong sign"),
    Mutant("acc-damping-sign", "redopt/redundancy/acc.py",
           "- terms.projector @ (damping * qp)", "+ terms.projector @ (damping * qp)",
           "ACC's null-space damping (2.28) pushing instead of damping"),
    Mutant("acc-kp-sign", "redopt/redundancy/acc.py",
           "(kd * error_rate + kp * error)", "(kd * error_rate - kp * error)",
           "ACC's task-error feedback with the wrong sign"),
    Mutant("wpv-weight-inverse", "redopt/redundancy/wpv.py",
           "J_pinv = weighted_pseudoinverse(sym.jacobian, Q_gamma_inv)",
           "J_pinv = weighted_pseudoinverse(sym.jacobian, Q_gamma_inv @ Q_gamma_inv)",
           "WPV's weight (2.15) squared"),
    Mutant("q-gamma-sign-lost", "redopt/redundancy/symbolic.py",
           "Q_gamma = ca.sign(Q) * ca.power(ca.fabs(Q), gamma)",
           "Q_gamma = ca.power(ca.fabs(Q), gamma)",
           "the entrywise Q_gamma without its signs"),
    Mutant("topp-gravity-dropped", "redopt/timing/coefficients.py",
           "g = np.array([robot.gravity_torque(qi) for qi in q])",
           "g = np.zeros((len(q), robot.n))",
           "gravity left out of TOPP's torque constraints (2.4)"),
    Mutant("check-gravity-dropped", "redopt/verify.py",
           "    tau = robot.inverse_dynamics_along(q, qd, qdd)\n    torque_ratio =",
           "    tau = robot.inverse_dynamics_along(q, qd, qdd) - np.array("
           "[robot.gravity_torque(x) for x in q])\n    torque_ratio =",
           "gravity left out of the plan's independent check"),
    Mutant("topp-grid-off-by-one", "redopt/timing/topp.py",
           "return np.linspace(joint_path.s[0], joint_path.s[-1], settings.gridpoints)",
           "return np.linspace(joint_path.s[0], joint_path.s[-1], settings.gridpoints - 1)",
           "one grid point fewer than asked"),
    Mutant("topp-0.3%-over", "redopt/timing/topp.py",
           "torque_limits = settings.torque_limits(robot)\n",
           "torque_limits = settings.torque_limits(robot) * 1.003\n",
           "TOPP plans 0.3 % over every torque limit"),
    Mutant("topp-0.19%-over", "redopt/timing/topp.py",
           "torque_limits = settings.torque_limits(robot)\n",
           "torque_limits = settings.torque_limits(robot) * 1.0019\n",
           "TOPP plans 0.19 % over every torque limit"),
    Mutant("check-threshold-looser", "redopt/results/plan.py",
           "if self.torque_checked and self.max_torque_ratio > 1.0 + self.tolerance:",
           "if self.torque_checked and self.max_torque_ratio > 1.05 + self.tolerance:",
           "the plan check lets torques 5 % further over"),
    Mutant("urdf-limits-swapped", "redopt/model/build.py",
           "velocity = model.velocityLimit.copy()\n    torque = model.effortLimit.copy()",
           "velocity = model.effortLimit.copy()\n    torque = model.velocityLimit.copy()",
           "a URDF's velocity and effort limits swapped"),
    Mutant("dh-alpha-sign", "redopt/model/dh.py",
           "[[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]]",
           "[[1.0, 0.0, 0.0], [0.0, ca, sa], [0.0, -sa, ca]]",
           "the DH twist Rx(alpha) turned the other way"),
    Mutant("frozen-joint-at-zero", "redopt/model/build.py",
           "reference[index] = value", "reference[index] = 0.0",
           "frozen joints held at 0, not at their value"),
    Mutant("torque-scale-ignored", "redopt/model/limits.py",
           "return self.torque_scale * robot.limits.torque", "return robot.limits.torque",
           "limits.torque_scale ignored"),
    Mutant("velocity-scale-ignored", "redopt/model/limits.py",
           "return self.velocity_scale * robot.limits.velocity", "return robot.limits.velocity",
           "limits.velocity_scale ignored"),
    Mutant("circle-tangent-sign", "redopt/paths/ellipse.py",
           "planar = -np.sin(phi) * self._scaled_axes[0] + np.cos(phi) * self._scaled_axes[1]",
           "planar = np.sin(phi) * self._scaled_axes[0] + np.cos(phi) * self._scaled_axes[1]",
           "a circle's tangent x'(s) with a wrong sign"),
    Mutant("line-tangent-scaled", "redopt/paths/line.py",
           "np.broadcast_to(self.end - self.start,",
           "np.broadcast_to(1.001 * (self.end - self.start),",
           "a line's tangent 0.1 % long"),
    Mutant("casadi-gravity-1%", "redopt/model/symbolic.py",
           "base_acceleration = ca.DM(-self.gravity) if gravity else zero",
           "base_acceleration = ca.DM(-1.01 * self.gravity) if gravity else zero",
           "the symbolic (CasADi) model's gravity 1 % strong"),
    Mutant("casadi-g-of-q-1%", "redopt/model/symbolic.py",
           "potential -= inertia.mass * ca.dot(ca.DM(model.gravity.linear), centre)",
           "potential -= 1.01 * inertia.mass * ca.dot(ca.DM(model.gravity.linear), centre)",
           "the controllers' CasADi g(q) 1 % strong"),
    Mutant("auto-picks-slowest", "redopt/planner.py",
           "best = min(passed or moving", "best = max(passed or moving",
           "method auto keeps the slowest plan"),
    Mutant("ros-time-shifted", "redopt/ros_yaml.py",
           "round(k * 1e9 / trajectory.rate_hz)", "round((k + 1) * 1e9 / trajectory.rate_hz)",
           "ROS points one period late"),
    Mutant("export-effort-static", "redopt/export.py",
           "efforts = _inverse_dynamics(model, positions, velocities, accelerations)",
           "efforts = _inverse_dynamics(model, positions, velocities, 0 * accelerations)",
           "exported efforts without the inertial torque"),
    Mutant("expect-ratio-rise-looser", "redopt/runs/batch.py",
           'if have > want + spec["rise"]:', 'if have > want + 10 * spec["rise"]:',
           "batch --expect lets a limit ratio rise ten times further"),
    Mutant("expect-floor-1e-3", "redopt/runs/batch.py",
           'PINNED = {"rel": 1e-3, "abs": 1e-9}', 'PINNED = {"rel": 1e-3, "abs": 1e-3}',
           "the pinned figures' absolute floor back at 1e-3"),
    Mutant("sim-torque-abs-dropped", "redopt/simulation/check.py",
           "torque = np.abs(plant_torques(robot, result, integrator)) / torque_limits",
           "torque = plant_torques(robot, result, integrator) / torque_limits",
           "the simulation check's torque ratio without abs()"),
    Mutant("sim-velocity-abs-dropped", "redopt/simulation/check.py",
           "velocity = np.abs(result.qd) / velocity_limits",
           "velocity = result.qd / velocity_limits",
           "the simulation check's velocity ratio without abs()"),
    Mutant("sim-range-lower-dropped", "redopt/simulation/check.py",
           "outside = np.maximum(np.maximum(lower - result.q, result.q - upper), 0.0)",
           "outside = np.maximum(result.q - upper, 0.0)",
           "the simulation check blind to the lower end of a range"),
    Mutant("sim-logs-controller-torque", "redopt/simulation/simulator.py",
           "if kinematic and not same_model\n", "if kinematic and not same_model and False\n",
           "under model mismatch the kinematic update logs the controller's torque"),
    Mutant("sim-semi-implicit-explicit", "redopt/simulation/simulator.py",
           "return q + h * qd_next, qd_next", "return q + h * qd, qd_next",
           "the semi-implicit update moved with the old velocity"),
    Mutant("track-no-clip", "redopt/simulation/tracking.py",
           "clipped = np.clip(tau, -limits, limits)", "clipped = tau",
           "track applies torques beyond the limits"),
]  # fmt: skip

#: Left out of the copy: anywhere, and (``results``, run outputs) at the top only.
_ANYWHERE = shutil.ignore_patterns("__pycache__", "*.egg-info", ".pytest_cache")
_AT_THE_TOP = {".git", ".ci-venv", ".ci-results", "results", "build"}


def _ignored(folder: str, names: list[str]) -> set[str]:
    ignored = set(_ANYWHERE(folder, names))
    return ignored | (_AT_THE_TOP & set(names)) if Path(folder) == ROOT else ignored


def _copy(destination: Path) -> Path:
    shutil.copytree(ROOT, destination, ignore=_ignored, symlinks=True)
    return destination


def _mutated(project: Path, mutant: Mutant) -> str:
    """The mutant's file with its snippet replaced (an error unless it occurs once)."""
    text = (project / mutant.file).read_text()
    count = text.count(mutant.old)
    if count != 1:
        raise SystemExit(f"{mutant.name}: {mutant.file} holds its snippet {count} times, not once")
    return text.replace(mutant.old, mutant.new)


def _first_failure(output: str) -> str:
    found = re.search(r"^(?:FAILED|ERROR) (\S+)", output, re.MULTILINE)
    return found.group(1) if found else ""


def run_mutant(
    mutant: Mutant, workdir: Path, cache: Path, timeout: float
) -> tuple[str, str, float]:
    """Killed or survived, the first failing test, and the wall time [s]."""
    project = _copy(workdir / mutant.name)
    (project / mutant.file).write_text(_mutated(project, mutant))
    environment = dict(os.environ, PYTHONPATH=str(project), REDOPT_CACHE_DIR=str(cache))
    start = time.perf_counter()
    try:
        completed = subprocess.run(
            [sys.executable, "-m", "pytest", "-x", "-p", "no:cacheprovider"],
            cwd=project, env=environment, capture_output=True, text=True, timeout=timeout,
        )  # fmt: skip
        outcome = "survived" if completed.returncode == 0 else "killed"
        failure = _first_failure(completed.stdout) if outcome == "killed" else ""
        if outcome == "killed" and not failure:
            failure = f"pytest exit {completed.returncode}"
    except subprocess.TimeoutExpired:
        outcome, failure = "killed", f"timeout after {timeout:g} s"
    finally:
        shutil.rmtree(project, ignore_errors=True)
    return outcome, failure, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", help="Mutant names (default: all).")
    parser.add_argument("--timeout", type=float, default=900.0, help="Per mutant [s].")
    options = parser.parse_args()
    chosen = [m for m in MUTANTS if not options.only or m.name in options.only]
    with tempfile.TemporaryDirectory(prefix="redopt-mutants-") as folder:
        workdir, cache = Path(folder), Path(folder) / "cache"
        for mutant in chosen:  # every snippet is there once, before any run
            _mutated(ROOT, mutant)
        print(f"{len(chosen)} mutants, the default test set on each (python -m pytest -x)")
        print("| mutant | what | outcome | first failing test | wall [s] |")
        print("|---|---|---|---|---|")
        survivors = 0
        for mutant in chosen:
            outcome, failure, wall = run_mutant(mutant, workdir, cache, options.timeout)
            survivors += outcome == "survived"
            print(f"| {mutant.name} | {mutant.what} | {outcome} | {failure} | {wall:.0f} |",
                  flush=True)  # fmt: skip
        print(f"killed {len(chosen) - survivors} of {len(chosen)}; survived {survivors}")


if __name__ == "__main__":
    main()
