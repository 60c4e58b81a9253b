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


class OutputError(InputError):
    """An output asked for cannot be written there (exit 2)."""


class ResultFailure(RedoptError):
    """A run finished without the result asked for (its files are still written)."""

    exit_code = 3


class PlanFailure(ResultFailure):
    """A plan could not be made or failed its checks (infeasible, singular)."""


class SimulationFailure(ResultFailure):
    """A simulation stopped early: it diverged or its Jacobian lost rank."""


class TuneFailure(ResultFailure):
    """No evaluation of a grid was feasible."""


class BatchFailure(ResultFailure):
    """A task of a batch (run without expectations) did not succeed."""
