"""Errors that reach the user, each with its exit code.

Numerical code raises these with a one-paragraph message; the CLI prints the
message and exits with the code, without a traceback unless ``--debug``.
"""


class RedoptError(Exception):
    """Base class of the errors redopt reports to its user."""

    exit_code = 1


class InputError(RedoptError):
    """A task or robot file, or a command-line value, is not acceptable."""

    exit_code = 2


class PlanFailure(RedoptError):
    """A plan could not be made or failed its checks (infeasible, singular)."""

    exit_code = 3


class SimulationFailure(RedoptError):
    """A simulation stopped early: it diverged or its Jacobian lost rank."""

    exit_code = 3


class TuneFailure(RedoptError):
    """No evaluation of a grid was feasible."""

    exit_code = 3


class BatchFailure(RedoptError):
    """A task of a batch (run without expectations) did not succeed."""

    exit_code = 3
