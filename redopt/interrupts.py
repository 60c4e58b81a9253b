"""Ctrl-C and SIGTERM that a C++ library swallowed, raised again.

CasADi's IPOPT interface checks for interrupts during a solve; when one
comes, it stops that solve with a status (``NonIpopt_Exception_Thrown``,
``User_Requested_Stop``) and clears the Python exception, so the run would
go on to its next start. The console script (:mod:`redopt.entry`) installs
:func:`handler` for both signals: it records the signal before raising, and
:func:`raise_pending`, called after every solve, raises it again.
"""

from __future__ import annotations

import signal


class Terminated(KeyboardInterrupt):
    """SIGTERM, delivered as an interrupt (its ``finally`` blocks run as for Ctrl-C)."""


_pending: int | None = None


def _interrupt(signum: int) -> KeyboardInterrupt:
    return Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()


def handler(signum, frame) -> None:
    """Record the signal, then raise it as an interrupt."""
    global _pending
    _pending = signum
    raise _interrupt(signum)


def install() -> None:
    """Handle Ctrl-C (SIGINT) and SIGTERM with :func:`handler`."""
    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)


def raise_pending() -> None:
    """Raise again an interrupt that came during a library call and was swallowed."""
    if _pending is not None:
        raise _interrupt(_pending)
