"""CasADi functions compiled to C, built without making a plan wait for the compiler.

A step of ACC on seven joints is some 40 000 instructions: compiled, it runs
about ten times faster than in CasADi's virtual machine, but the C compiler
takes 10-70 s over it. So by default (``REDOPT_COMPILE=auto``) the first run
that needs a library generates its C code (a fraction of a second), starts
the compiler as a detached background process at low priority, and goes on
in the virtual machine; the compiler renames its library into the cache
folder when done, and later runs load it in a millisecond. A lock file next
to the library makes sure one process builds it: the others use the virtual
machine meanwhile (``auto``) or wait for that build (``wait``).

``REDOPT_COMPILE``: ``auto`` (the default), ``wait`` (compile in the
foreground, and wait for another process's build: benchmarks that need the
compiled speed at once), or ``off`` (never compile). No C compiler (``CC``,
else ``cc`` or ``gcc``) means ``off``.
"""

from __future__ import annotations

import hashlib
import os
import shlex
import shutil
import subprocess
import tempfile
import time
from collections.abc import Callable
from functools import cache
from pathlib import Path

import casadi as ca

from redopt.cache import cache_folder, cached_function, prune

#: Compile functions to C (``REDOPT_COMPILE``: ``auto``, ``wait`` or ``off``).
COMPILE_SETTING = "REDOPT_COMPILE"
#: Flags of the C compiler: -O1 runs within a few percent of -O2, and compiles faster.
COMPILE_FLAGS = ("-O1", "-shared", "-fPIC")
#: The longest a compile may take [s]; a lock older than this is a dead build's.
COMPILE_TIMEOUT_S = 900.0

#: (key, seconds) of every library this process compiled in the foreground, for notes.
COMPILED: list[tuple[tuple, float]] = []
#: Keys of the libraries this process started compiling in the background.
STARTED: list[tuple] = []

_LOADED: dict[str, dict[str, ca.Function]] = {}


def compile_mode() -> str:
    """``auto``, ``wait`` or ``off``: ``REDOPT_COMPILE``, off without a C compiler."""
    setting = os.environ.get(COMPILE_SETTING, "auto").strip().lower()
    if setting in ("off", "0", "no", "false") or compiler() is None:
        return "off"
    return "wait" if setting in ("wait", "sync", "foreground") else "auto"


def compiler() -> str | None:
    """The C compiler used for compiled functions, or None (none found)."""
    return shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")


def compiled_library(
    key: tuple, build: Callable[[], dict[str, ca.Function]]
) -> dict[str, ca.Function] | None:
    """The functions ``build`` gives, by name, from one compiled library; None if not there yet.

    ``build`` is called only to generate the library's C code. None means:
    use CasADi's own evaluation this time, because compiling is off or
    failed, or because the library is being built (in the background by this
    process or by another one; ``wait`` mode waits for it instead).
    """
    digest = "lib" + hashlib.sha1(repr(("compiled", key)).encode()).hexdigest()
    if digest in _LOADED:
        return _LOADED[digest]
    mode = compile_mode()
    if mode == "off":
        return None
    folder = cache_folder() or _session_folder()
    library = folder / f"{digest}.so"
    names = folder / f"{digest}.names"
    lock = folder / f"{digest}.lock"
    if not library.is_file():
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            return None  # a read-only cache is no reason to fail a plan
        if not _take(lock):
            if mode == "auto" or not _wait_for(lock):
                return None
        elif not _build(key, build, digest, folder, lock, mode):
            return None
    try:
        functions = {
            name: ca.external(f"{digest}_{name}", str(library))
            for name in names.read_text().split()
        }
        os.utime(library)
    except (OSError, RuntimeError):
        return None
    _LOADED[digest] = functions
    return functions


def compiled_or_cached(key: tuple, build: Callable[[], ca.Function], compile: bool) -> ca.Function:
    """``build``'s function from its compiled library when there is one (and ``compile``).

    Otherwise CasADi's own, from :func:`redopt.cache.cached_function` (the
    library is built meanwhile, as :func:`compiled_library` says).
    """
    if compile:
        library = compiled_library(key, lambda: {"function": build()})
        if library is not None:
            return library["function"]
    return cached_function(key, build)


def _build(key, build, digest: str, folder: Path, lock: Path, mode: str) -> bool:
    """Generate the C code and compile it: now (``wait``), or in the background (``auto``).

    Returns whether the library is there now. The lock is released by whoever
    finishes the build (this process, or the background compiler's shell).
    """
    start = time.perf_counter()
    try:
        work = Path(tempfile.mkdtemp(dir=folder))
    except OSError:
        lock.unlink(missing_ok=True)
        return False
    try:
        functions = build()
        generator = ca.CodeGenerator(f"{digest}.c", {"with_header": False})
        for name, function in functions.items():
            # The library's symbols are unique per key: loaded libraries share a namespace.
            inputs = function.mx_in()
            generator.add(ca.Function(f"{digest}_{name}", inputs, function.call(inputs)))
        generator.generate(str(work) + os.sep)
        (work / f"{digest}.names").write_text(" ".join(functions))
    except (OSError, RuntimeError):
        shutil.rmtree(work, ignore_errors=True)
        lock.unlink(missing_ok=True)
        return False
    source, target = work / f"{digest}.c", work / f"{digest}.so"
    compile_command = [compiler(), *COMPILE_FLAGS, "-o", str(target), str(source), "-lm"]
    # The names file first: a library is only ever seen with its names.
    moves = [(work / f"{digest}.names", folder / f"{digest}.names"), (target, folder / target.name)]
    if mode == "wait":
        try:
            subprocess.run(
                compile_command, check=True, capture_output=True, timeout=COMPILE_TIMEOUT_S
            )
            for source_file, destination in moves:
                os.replace(source_file, destination)
        except (OSError, subprocess.SubprocessError):
            return False
        finally:
            shutil.rmtree(work, ignore_errors=True)
            lock.unlink(missing_ok=True)
        COMPILED.append((key, time.perf_counter() - start))
        prune(folder.parent, keep=folder / f"{digest}.so")
        return True
    install = [["mv", "-f", str(a), str(b)] for a, b in moves]
    script = " && ".join(shlex.join(command) for command in [compile_command, *install])
    script = f"nice -n 10 {script}; rm -rf {shlex.quote(str(work))}; rm -f {shlex.quote(str(lock))}"
    try:
        process = subprocess.Popen(
            ["/bin/sh", "-c", script],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            start_new_session=True,  # outlives this process, and its Ctrl-C
        )
    except OSError:
        shutil.rmtree(work, ignore_errors=True)
        lock.unlink(missing_ok=True)
        return False
    lock.write_text(f"{process.pid} {time.time()}\n")
    STARTED.append(key)
    return False


def _take(lock: Path) -> bool:
    """Whether this process now holds ``lock`` (a dead build's lock is taken over)."""
    for _ in range(2):
        try:
            handle = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            if not _stale(lock):
                return False
            lock.unlink(missing_ok=True)
            continue
        except OSError:
            return False
        os.write(handle, f"{os.getpid()} {time.time()}\n".encode())
        os.close(handle)
        return True
    return False


def _stale(lock: Path) -> bool:
    """A lock whose builder is gone, or older than any compile may take."""
    try:
        pid_text, stamp = lock.read_text().split()[:2]
        pid, started = int(pid_text), float(stamp)
    except (OSError, ValueError):
        return True  # unreadable or half-written: its writer died between open and write
    if time.time() - started > COMPILE_TIMEOUT_S:
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        return False
    return False


def _wait_for(lock: Path) -> bool:
    """Wait until another process's build releases ``lock``; whether it did in time."""
    deadline = time.time() + COMPILE_TIMEOUT_S
    while lock.exists() and time.time() < deadline:
        if _stale(lock):
            return False
        time.sleep(0.2)
    return not lock.exists()


@cache
def _session_folder() -> Path:
    """Where compiled libraries go when the disk cache is off: a folder of this process."""
    return Path(tempfile.mkdtemp(prefix="redopt-compiled-")) / "casadi-session-redopt-session"
