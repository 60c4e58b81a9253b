"""The ``redopt`` console script: Ctrl-C and SIGTERM end every run the same clean way.

This module imports nothing heavy, so that an interrupt that comes while the
CLI is still importing (typer, numpy, CasADi, Pinocchio) is handled too.
SIGTERM is turned into :class:`~redopt.interrupts.Terminated`, a
KeyboardInterrupt, so every ``finally`` block and staging-folder cleanup
runs for it as for Ctrl-C (:mod:`redopt.interrupts`).
The process then ends with ``os._exit``: an interrupted interpreter that
shuts down normally can print tracebacks from the threads of a process pool
(or crash in an extension's exit handler), and nothing is left to finalize.

A run that ends by itself ends the same way once its ``atexit`` handlers have
run: the interpreter's teardown (freeing every module and object of numpy,
pydantic, Pinocchio, CasADi) takes some 50 ms and does nothing a finished
run needs. While another thread is alive it is left to the normal exit,
which waits for it.
"""

from __future__ import annotations

import atexit
import ctypes
import os
import sys
import threading

from redopt import interrupts
from redopt.interrupts import Terminated

#: Exit codes of a run ended by Ctrl-C (SIGINT) and by SIGTERM.
INTERRUPTED, TERMINATED = 130, 143
#: Exit code when stdout was closed under redopt (``redopt ... | head``): 128 + SIGPIPE.
CLOSED_PIPE = 141


def _leave(code: int) -> None:
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:  # noqa: BLE001, S110 - a closed pipe: nothing more to say
            pass
    # And C's stdio buffers, which os._exit does not flush: a C library's lines
    # in a pipe (fully buffered there) would be lost.
    ctypes.CDLL(None).fflush(None)
    os._exit(code)


def _finish(code: object) -> None:
    """End a run that completed with ``sys.exit(code)``: its exit handlers, then no teardown."""
    if code is None:
        code = 0
    if not isinstance(code, int) or threading.active_count() > 1:
        raise SystemExit(code)  # a message to print, or threads to wait for
    atexit._run_exitfuncs()  # noqa: SLF001 - what a normal exit runs first
    _leave(code)


def main() -> None:
    """Run the command line; exit 130 on Ctrl-C and 143 on SIGTERM, without a traceback."""
    interrupts.install()
    try:
        from redopt.cli import main as run

        run()
    except BrokenPipeError:
        # Nothing more can be said on stdout; point it at /dev/null so that the
        # final flush does not fail again.
        with open(os.devnull, "w") as sink:
            os.dup2(sink.fileno(), sys.stdout.fileno())
        _leave(CLOSED_PIPE)
    except Terminated:
        _leave(TERMINATED)
    except KeyboardInterrupt:
        _leave(INTERRUPTED)
    except SystemExit as exit_:
        if exit_.code in (INTERRUPTED, TERMINATED):
            _leave(exit_.code)
        _finish(exit_.code)
    _finish(0)
