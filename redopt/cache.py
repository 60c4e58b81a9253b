"""Cache of built CasADi functions, in memory and on disk.

Building a scheme's integration function (symbolic model, Jacobi sweeps,
automatic differentiation, mapaccum) takes tens of milliseconds, about as
long as a whole TOPP-RA run; loading it back takes a few. Functions are kept
in memory for the process, and saved under ``REDOPT_CACHE_DIR`` (default
``~/.cache/redopt``) for later runs. Set ``REDOPT_CACHE_DIR=off`` to keep
them in memory only. A file that cannot be read is rebuilt; the folder may
be deleted at any time. It is capped at ``REDOPT_CACHE_MAX_MB`` (default
200) across every redopt and CasADi version's subfolder: past the cap the
least recently used files go, down to half of it. Files are written to a
temporary name and renamed, and a file another process removes meanwhile is
simply rebuilt, so concurrent processes may share the folder.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import os
import shutil
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import casadi as ca

from redopt.version import __version__

_MEMORY: dict[str, ca.Function] = {}


def cache_root() -> Path | None:
    """The cache's base folder (``REDOPT_CACHE_DIR``), or None when the disk cache is off."""
    setting = os.environ.get("REDOPT_CACHE_DIR")
    if setting is not None and setting.strip().lower() in ("", "off", "0", "none"):
        return None
    return Path(setting) if setting else Path.home() / ".cache" / "redopt"


def cache_folder() -> Path | None:
    """Where this redopt and CasADi save their functions, or None when the cache is off."""
    root = cache_root()
    return None if root is None else root / f"casadi-{ca.__version__}-redopt-{__version__}"


#: The default cap of the disk cache [MB] (``REDOPT_CACHE_MAX_MB``).
DEFAULT_CACHE_MB = 200


def cache_cap_bytes() -> int:
    """The disk cache's cap [bytes], from ``REDOPT_CACHE_MAX_MB`` (default 200 MB)."""
    setting = os.environ.get("REDOPT_CACHE_MAX_MB", "")
    try:
        megabytes = float(setting) if setting.strip() else DEFAULT_CACHE_MB
    except ValueError:
        megabytes = DEFAULT_CACHE_MB
    return int(max(megabytes, 1.0) * 2**20)


@functools.cache
def source_digest(*modules: str) -> str:
    """Hash of the source of ``modules``: part of a cache key, so edits rebuild."""
    digest = hashlib.sha1()
    for name in modules:
        spec = importlib.util.find_spec(name)
        if spec is not None and spec.origin:
            digest.update(Path(spec.origin).read_bytes())
    return digest.hexdigest()


def cached_function(key: tuple, build: Callable[[], ca.Function]) -> ca.Function:
    """The function for ``key``: from memory, from disk, or built (and saved).

    The key must name everything the function depends on, including the
    source of the code that builds it (see :func:`source_digest`).
    """
    digest = hashlib.sha1(repr(key).encode()).hexdigest()
    if digest in _MEMORY:
        return _MEMORY[digest]
    folder = cache_folder()
    path = None if folder is None else folder / f"{digest}.casadi"
    function = None
    if path is not None and path.is_file():
        try:
            function = ca.Function.load(str(path))
            os.utime(path)  # recently used: the last to be pruned (atime may be off)
        except Exception:  # noqa: BLE001 - a damaged, foreign or vanished file: rebuild it
            function = None
    if function is None:
        function = build()
        if path is not None:
            _save(function, path)
    _MEMORY[digest] = function
    return function


#: A temporary file older than this was left by a killed process [s].
STALE_TEMPORARY_S = 3600.0


def _save(function: ca.Function, path: Path) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        os.close(handle)
        try:
            function.save(temporary)
            os.replace(temporary, path)
        finally:
            Path(temporary).unlink(missing_ok=True)
        prune(path.parent.parent, keep=path)
    except OSError:
        pass  # a read-only home is no reason to fail a plan


def prune(root: Path, keep: Path | None = None, cap: int | None = None) -> int:
    """Delete the least recently used files of every version's folder under ``root``.

    Past the cap, files go oldest first (by their last use) until the total is
    under half of it; ``keep`` (the file just written) stays. Temporary files
    and compile folders older than an hour are removed. Files that vanish meanwhile (another
    process pruning) are skipped. Returns the bytes left.
    """
    cap = cache_cap_bytes() if cap is None else cap
    files, now = [], time.time()
    for file in root.glob("casadi-*-redopt-*/*"):
        try:
            stat = file.stat()
        except OSError:
            continue
        if file.is_dir():  # a compile's work folder, left by a killed process
            if file.name.startswith("tmp") and now - stat.st_mtime > STALE_TEMPORARY_S:
                shutil.rmtree(file, ignore_errors=True)
            continue
        if file.suffix == ".tmp":
            if now - stat.st_mtime > STALE_TEMPORARY_S:
                file.unlink(missing_ok=True)
            continue
        if file.suffix in (".casadi", ".so"):
            files.append((max(stat.st_atime, stat.st_mtime), stat.st_size, file))
    total = sum(size for _, size, _ in files)
    if total <= cap:
        return total
    for _, size, file in sorted(files, key=lambda item: item[0]):
        if total <= cap // 2:
            break
        if file == keep:
            continue
        try:
            file.unlink()
        except OSError:
            continue
        total -= size
    return total
