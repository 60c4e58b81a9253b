"""Global point-to-point minimum time by direct collocation (CasADi + IPOPT)."""

from redopt.collocation.guess import goal_configuration, straight_guess, time_guess
from redopt.collocation.problem import CollocationSettings, Goal, Solution, StartRecord
from redopt.collocation.solver import PointToPoint
from redopt.collocation.transcription import TRANSCRIPTIONS, HermiteSimpson, Trapezoid

__all__ = [
    "TRANSCRIPTIONS",
    "CollocationSettings",
    "Goal",
    "HermiteSimpson",
    "PointToPoint",
    "Solution",
    "StartRecord",
    "Trapezoid",
    "goal_configuration",
    "straight_guess",
    "time_guess",
]
