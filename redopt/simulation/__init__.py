"""Torque-control simulation of local redundancy resolution (Chapter 3)."""

from redopt.simulation.run import METHODS, SimulationProblem, run_simulation
from redopt.simulation.simulator import INTEGRATORS, SimulationSettings, simulate

__all__ = [
    "INTEGRATORS",
    "METHODS",
    "SimulationProblem",
    "SimulationSettings",
    "run_simulation",
    "simulate",
]
