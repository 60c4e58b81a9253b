"""Ctrl-C and SIGTERM that something swallowed, raised again.

Two places swallow an interrupt raised by a signal handler. CasADi's IPOPT
interface stops the solve with a status (``NonIpopt_Exception_Thrown``) and
clears the exception, so the run would go on to its next start. A handler
that runs inside an at-fork hook (``logging``'s, while a worker process is
forked) has its exception "ignored", so a batch or grid would go on. The
console script (:mod:`redopt.entry`) installs :func:`handler` for both
signals: it records the signal before raising, and :func:`raise_pending`,
called after every solve and every wait for a worker, raises it again.
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager


class Terminated(KeyboardInterrupt):
    """SIGTERM, delivered as an interrupt (its ``finally`` blocks run as for Ctrl-C)."""


_pending: int | None = None
_deferring = False


def _interrupt(signum: int) -> KeyboardInterrupt:
    return Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()


def handler(signum, frame) -> None:
    """Record the signal, then raise it as an interrupt (unless :func:`deferred`)."""
    global _pending
    _pending = signum
    if not _deferring:
        raise _interrupt(signum)


@contextmanager
def deferred() -> Iterator[None]:
    """Record interrupts without raising them in the block (a fork); raise them after.

    An interrupt raised inside an at-fork hook would be printed as "Exception
    ignored" with a traceback, and lost.
    """
    global _deferring
    previous, _deferring = _deferring, True
    try:
        yield
    finally:
        _deferring = previous
    if not previous:
        raise_pending()


def install() -> None:
    """Handle Ctrl-C (SIGINT) and SIGTERM with :func:`handler`."""
    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)


def reset() -> None:
    """Forget a recorded interrupt (in a new worker process)."""
    global _pending
    _pending = None


def raise_pending() -> None:
    """Raise again an interrupt that came during a library call and was swallowed."""
    if _pending is not None:
        raise _interrupt(_pending)
