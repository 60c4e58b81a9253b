"""Where evaluations run: local worker processes, or an existing Dask cluster.

Both are ``concurrent.futures`` executors (Dask's ``Client.get_executor()``
implements the interface), so the grid and the batch share one code path.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Executor, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from typing import Any

from redopt import interrupts
from redopt.errors import InputError

#: How often the parent wakes while it waits for results [s].
WAKE_S = 0.2

#: How long stopping the workers waits for each before it kills it [s].
STOP_WAIT_S = 5.0

#: Backends by the name --backend takes.
BACKENDS = ("local", "dask")


#: Set in every local worker process, so that the work it runs does not start
#: processes of its own (collocation starts) on cores its siblings use.
WORKER_ENV = "REDOPT_WORKER"


def _worker_setup(parent: int) -> None:
    """Set up a worker process: Ctrl-C is the parent's, and the parent's death is ours.

    The parent records what finished and stops the workers on Ctrl-C. If the
    parent is killed outright (kill -9), Linux's parent-death signal ends the
    worker too, so no orphan keeps waiting for work.
    """
    os.environ[WORKER_ENV] = "1"
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    interrupts.reset()  # an interrupt the parent recorded is the parent's
    # The parent's SIGTERM handler (redopt.interrupts) is not the worker's: SIGTERM ends it.
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)


@contextmanager
def _interrupts_deferred() -> Iterator[None]:
    """Hold Ctrl-C back while a submit may fork a worker.

    A worker forked with SIGINT pending would take it before its setup
    ignores it, and print a traceback; blocked, the signal waits for the
    parent, which handles it as soon as the block ends.
    """
    if not hasattr(signal, "pthread_sigmask"):
        with interrupts.deferred():
            yield
        return
    # SIGTERM too: the parent's handler (redopt.interrupts) would raise in a
    # worker that is terminated before its setup restores the default. The
    # kernel may still deliver either to another thread of the parent: the
    # handler then runs in the main thread, and is deferred past the fork.
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        with interrupts.deferred():
            yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def default_jobs() -> int:
    """The number of cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _local_pool(jobs: int) -> ProcessPoolExecutor:
    # fork keeps the parent's imports: workers start in milliseconds.
    method = "fork" if sys.platform.startswith("linux") else None
    return ProcessPoolExecutor(
        max_workers=jobs,
        mp_context=multiprocessing.get_context(method),
        initializer=_worker_setup,
        initargs=(os.getpid(),),
    )


def _stop(pool: ProcessPoolExecutor) -> None:
    """Stop the workers now (Ctrl-C or an error in the parent): nobody records their work."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    # Python 3.11's exit hook writes to the pool's wake-up pipe while the pool's
    # manager thread may be closing it (EBADF, printed at exit; fixed in 3.12 by
    # gh-125451): the thread, which ends fast once the workers are dead, ends here.
    # (shutdown forgets the thread: it is taken first.)
    manager = getattr(pool, "_executor_manager_thread", None)
    for process in processes:
        process.terminate()
    pool.shutdown(wait=False, cancel_futures=True)
    if manager is not None:
        manager.join(timeout=STOP_WAIT_S)
    for process in processes:
        process.join(timeout=STOP_WAIT_S)
        if process.is_alive():
            process.kill()


class _KeptPool:
    """A local pool shared by several :func:`run_all` calls; a broken one is replaced."""

    def __init__(self, jobs: int) -> None:
        self.jobs, self.pool = jobs, None

    def get(self) -> ProcessPoolExecutor:
        if self.pool is not None and getattr(self.pool, "_broken", False):
            _stop(self.pool)
            self.pool = None
        if self.pool is None:
            self.pool = _local_pool(self.jobs)
        return self.pool

    def stop(self) -> None:
        if self.pool is not None:
            _stop(self.pool)
            self.pool = None

    def close(self) -> None:
        if self.pool is not None:
            self.pool.shutdown(wait=True, cancel_futures=True)
            self.pool = None


@dataclass(frozen=True)
class Backend:
    """How to run evaluations.

    Attributes:
        name: One of BACKENDS.
        jobs: Worker processes (local) or evaluations in flight (dask).
        scheduler: Address of the Dask scheduler (dask only).
    """

    name: str = "local"
    jobs: int = 1
    scheduler: str | None = None
    kept_pool: _KeptPool | None = field(default=None, compare=False, repr=False)

    @contextmanager
    def kept(self) -> Iterator[Backend]:
        """This backend, with its local workers kept for every :func:`run_all` in the block.

        The stages of a grid or a study then share warm workers, which have
        loaded the compiled functions already, instead of forking new ones.
        """
        if self.name != "local" or self.kept_pool is not None or self.jobs < 2:
            yield self
            return
        holder = _KeptPool(self.jobs)
        try:
            yield replace(self, kept_pool=holder)
        except BaseException:
            holder.stop()
            raise
        holder.close()

    @contextmanager
    def executor(self) -> Iterator[Executor]:
        """A fresh executor, shut down when the block ends (or the kept one, kept)."""
        if self.name == "local" and self.kept_pool is not None:
            pool = self.kept_pool.get()
            try:
                yield pool
            except BaseException:
                self.kept_pool.stop()
                raise
            return
        if self.name == "local":
            pool = _local_pool(self.jobs)
            try:
                yield pool
            except BaseException:
                _stop(pool)
                raise
            # The work is done and the workers idle: wait for them, so that the
            # pool's manager thread ends here. Left running, it can close its
            # wake-up pipe while CPython 3.11's exit hook writes to it, which
            # prints "Exception ignored ... Bad file descriptor" at exit.
            pool.shutdown(wait=True, cancel_futures=True)
            return
        if self.name != "dask":
            raise InputError(f"--backend {self.name!r}: expected one of {', '.join(BACKENDS)}.")
        try:
            from distributed import Client
        except ImportError:
            raise InputError(
                "--backend dask needs Dask distributed: pip install 'redopt[distributed]'."
            ) from None
        if not self.scheduler:
            raise InputError("--backend dask needs --scheduler ADDRESS (e.g. tcp://10.0.0.5:8786).")
        try:
            client = Client(self.scheduler, timeout=10)
        except OSError as exc:
            raise InputError(
                f"--scheduler {self.scheduler!r}: cannot reach the Dask scheduler ({exc})."
            ) from None
        try:
            yield client.get_executor()
        finally:
            client.close()


def run_all(
    backend: Backend,
    function: Callable[..., Any],
    work: Iterable[tuple[Any, tuple]],
    on_result: Callable[[Any, Any], None],
    on_crash: Callable[[Any, str], None],
) -> None:
    """Run ``function(*arguments)`` for every ``(key, arguments)``; report each result.

    At most ``backend.jobs`` evaluations are in flight. If a local worker
    process dies, the pool is rebuilt; the evaluations that were in flight
    then run again one at a time, each alone in a fresh one-worker pool, so
    that the one that crashes is known for certain and reported through
    ``on_crash`` while the others are reported as usual.
    KeyboardInterrupt propagates after the executor is shut down; results
    already reported stay reported.

    ``work`` is consumed lazily, one item each time a worker is free, so a
    generator may choose its next item from the results reported so far
    (a sampler's next trial); the pool and its warm workers are kept
    throughout.
    """
    source = iter(work)
    queue: list[tuple[Any, tuple]] = []  # taken from ``source`` and not run yet

    def take() -> tuple[Any, tuple] | None:
        return queue.pop() if queue else next(source, None)

    suspects: list[tuple[Any, tuple]] = []
    while True:
        if not suspects:
            item = take()
            if item is None:
                break
            queue.append(item)
        if suspects:
            key, arguments = suspects.pop()
            with replace(backend, jobs=1, kept_pool=None).executor() as alone:
                try:
                    with _interrupts_deferred():
                        future = alone.submit(function, *arguments)
                    while not wait([future], timeout=WAKE_S).done:
                        interrupts.raise_pending()  # wake for Ctrl-C, as below
                    result = future.result()
                except BrokenProcessPool:
                    on_crash(key, "the worker process died (crashed) while evaluating it")
                    continue
                except Exception as exc:  # noqa: BLE001 - e.g. a Dask worker that died
                    on_crash(key, f"{type(exc).__name__}: {exc}")
                    continue
            on_result(key, result)
            continue
        with backend.executor() as executor:
            running: dict[Future, tuple[Any, tuple]] = {}
            broken = False
            while not broken:
                while len(running) < max(1, backend.jobs):
                    item = take()
                    if item is None:
                        break
                    key, arguments = item
                    try:
                        with _interrupts_deferred():
                            future = executor.submit(function, *arguments)
                        running[future] = (key, arguments)
                    except BrokenProcessPool:
                        queue.append((key, arguments))
                        broken = True
                        break
                if broken or not running:
                    break
                # A timeout, so that the main thread wakes for a Ctrl-C that the
                # kernel delivered to another thread (the pool's), and handles it.
                done, _ = wait(running, timeout=WAKE_S, return_when=FIRST_COMPLETED)
                interrupts.raise_pending()  # one a fork hook swallowed
                for future in done:
                    key, arguments = running[future]
                    try:
                        result = future.result()
                    except BrokenProcessPool:
                        broken = True
                        continue
                    except Exception as exc:  # noqa: BLE001 - e.g. a Dask worker that died
                        del running[future]
                        on_crash(key, f"{type(exc).__name__}: {exc}")
                        continue
                    del running[future]
                    on_result(key, result)
            if broken:
                suspects.extend(running.values())
