"""Cache of built CasADi functions, in memory and on disk.

Building a scheme's integration function (symbolic model, Jacobi sweeps,
automatic differentiation, mapaccum) takes tens of milliseconds, about as
long as a whole TOPP-RA run; loading it back takes a few. Functions are kept
in memory for the process, and saved under ``REDOPT_CACHE_DIR`` (default
``~/.cache/redopt``) for later runs. Set ``REDOPT_CACHE_DIR=off`` to keep
them in memory only. A file that cannot be read is rebuilt; the folder may
be deleted at any time, and it is pruned (least recently used first) past
256 MB.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import casadi as ca

from redopt import __version__

_MEMORY: dict[str, ca.Function] = {}


def cache_folder() -> Path | None:
    """Where functions are saved, or None when the disk cache is off."""
    setting = os.environ.get("REDOPT_CACHE_DIR")
    if setting is not None and setting.strip().lower() in ("", "off", "0", "none"):
        return None
    base = Path(setting) if setting else Path.home() / ".cache" / "redopt"
    return base / f"casadi-{ca.__version__}-redopt-{__version__}"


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
        except Exception:  # noqa: BLE001 - a damaged or foreign file: rebuild it
            function = None
    if function is None:
        function = build()
        if path is not None:
            _save(function, path)
    _MEMORY[digest] = function
    return function


#: The disk cache is pruned, oldest files first, when it grows past this [bytes].
MAX_CACHE_BYTES = 256 * 2**20


def _save(function: ca.Function, path: Path) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        os.close(handle)
        function.save(temporary)
        os.replace(temporary, path)
        _prune(path.parent, keep=path)
    except OSError:
        pass  # a read-only home is no reason to fail a plan


def _prune(folder: Path, keep: Path) -> None:
    """Delete the least recently used files until the folder is under half the cap."""
    files = [(p.stat(), p) for p in folder.glob("*.casadi")]
    total = sum(stat.st_size for stat, _ in files)
    if total <= MAX_CACHE_BYTES:
        return
    for stat, file in sorted(files, key=lambda item: max(item[0].st_atime, item[0].st_mtime)):
        if total <= MAX_CACHE_BYTES // 2:
            break
        if file != keep:
            file.unlink(missing_ok=True)
            total -= stat.st_size
