"""Local torque optimization (Chapter 3): MTN, MTND, MBP, MBPD and their LQ solver."""

from redopt.control.controller import (
    CONTROLLERS,
    Command,
    ControlParams,
    TaskRankLoss,
    TorqueController,
)
from redopt.control.lq import RankLoss, solve_lq
from redopt.control.mbp import MBP, MBPParams
from redopt.control.mbpd import MBPD
from redopt.control.mtn import MTN
from redopt.control.mtnd import MTND, MTNDParams

__all__ = [
    "CONTROLLERS",
    "MBP",
    "MBPD",
    "MTN",
    "MTND",
    "Command",
    "ControlParams",
    "MBPParams",
    "MTNDParams",
    "RankLoss",
    "TaskRankLoss",
    "TorqueController",
    "solve_lq",
]
