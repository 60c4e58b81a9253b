"""Global point-to-point minimum time by direct collocation (CasADi + IPOPT), and the path optimum.

Names load on first use (:mod:`redopt.lazy`): the settings need no CasADi.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from redopt.lazy import lazy_names

if TYPE_CHECKING:
    from redopt.collocation.guess import goal_configuration, straight_guess, time_guess
    from redopt.collocation.problem import Goal, Solution, StartRecord
    from redopt.collocation.settings import CollocationSettings
    from redopt.collocation.solver import PointToPoint
    from redopt.collocation.transcription import TRANSCRIPTIONS, HermiteSimpson, Trapezoid

#: Each public name and the module that defines it.
_HOMES = {
    "TRANSCRIPTIONS": "transcription",
    "CollocationSettings": "settings",
    "Goal": "problem",
    "HermiteSimpson": "transcription",
    "PointToPoint": "solver",
    "Solution": "problem",
    "StartRecord": "problem",
    "Trapezoid": "transcription",
    "goal_configuration": "guess",
    "straight_guess": "guess",
    "time_guess": "guess",
}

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
__getattr__ = lazy_names(__name__, _HOMES)
