"""Real-time factor of the torque-control simulation per method and robot.

Run: python benchmarks/simulate.py [--repeat N]. For each shipped Chapter 3
task and each method it prints the time to build the compiled command (once
per robot model and method, per process), and the real-time factor
(simulated seconds per wall second, the median over --repeat runs) with the
task's integrator (held acceleration) and the dynamic one. Target: >= 20 on the 3R at Ts = 1 ms.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time
from pathlib import Path

from redopt.config import load_simulation
from redopt.control import CONTROLLERS
from redopt.simulation import METHODS, run_simulation

ROOT = Path(__file__).resolve().parents[1]
TASKS = ("ch3_3r_long", "ch3_ur10_halfcircle", "ch3_lwr_line")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print(
        f"{'task':<22} {'method':<6} {'Ts [s]':>7} {'build [s]':>9} "
        f"{'RTF kinematic':>14} {'RTF dynamic':>12} {'status':>9}"
    )
    for task in TASKS:
        path = ROOT / "tasks" / "thesis" / f"{task}.yaml"
        _, problem = load_simulation(path)
        # The same start (a rest-equilibrium search needs a held acceleration).
        dynamic = dataclasses.replace(
            problem, settings=dataclasses.replace(problem.settings, integrator="dynamic")
        )
        for method in METHODS:
            start = time.perf_counter()
            CONTROLLERS[method](problem.model, problem.params[method])
            build = time.perf_counter() - start
            factors = {}
            for name, case in (("kinematic", problem), ("dynamic", dynamic)):
                runs = [run_simulation(case, method) for _ in range(args.repeat)]
                factors[name] = statistics.median(r.indices()["real_time_factor"] for r in runs)
            print(
                f"{task:<22} {method:<6} {problem.settings.ts:>7g} {build:>9.2f} "
                f"{factors['kinematic']:>14.1f} {factors['dynamic']:>12.1f} "
                f"{runs[-1].status!s:>9}"
            )


if __name__ == "__main__":
    main()
