"""Result folders: what redopt owns, and how it replaces it without losing anything.

The rule (docs/files.md, "Result folders"):

* A result folder carries a manifest, ``.redopt-result.json``, listing every
  file redopt wrote there. redopt replaces a folder only if everything in it
  is listed in its manifest (or it is empty, or absent). A folder with other
  files in it, or without a manifest, is refused (exit 2) unless ``--force``;
  with ``--force`` redopt writes its files into the folder, replaces the
  files it listed before and files of the same names, and deletes nothing
  else. An input of the run (the task file, its robot, its CSV path) inside
  the target is always refused, and so is a target that is a file.
* A new result is written in a hidden staging folder next to the target,
  ``.NAME.redopt-PID-XXXX``, then swapped with the old one in one atomic
  step (Linux ``renameat2(RENAME_EXCHANGE)``); the old one is deleted after.
  At no moment is neither the old nor the new result at the target. Where the
  exchange is not available, two renames are used and the next run puts a
  stranded old result back.
* Staging folders and temporary files are removed on every exit path Python
  sees (errors, Ctrl-C, SIGTERM); those of killed runs (SIGKILL) are removed
  by the next run that writes the same target.
"""

from __future__ import annotations

import ctypes
import errno
import os
import re
import shutil
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path

from redopt.errors import OutputError
from redopt.manifest import (
    MANIFEST,
    manifest_of,
    read_manifest,
    record_all,
    result_folder_of,
    staging_name,
    write_manifest,
)

#: Names redopt 0.2 wrote, before manifests: a folder holding only these is its result.
_LEGACY_NAMES = re.compile(
    r"^(summary\.json|compare\.(json|csv)|(joint_path|phase|trajectory|timeseries|points)\.csv"
    r"|task\.yaml|index\.html|[\w.-]+\.png)$"
)


def _leftover_pattern(name: str) -> re.Pattern:
    return re.compile(rf"^\.{re.escape(name)}\.redopt-(\d+)-[0-9a-f]+(\.old)?$")


def _pid_alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _legacy_leftover(entry: Path, name: str) -> bool:
    """A staging or old folder of redopt 0.2 (``.NAME.XXXXXXXX``, ``.NAME.old-PID``)."""
    legacy = re.match(rf"^\.{re.escape(name)}\.(old-(\d+)|[a-z0-9_]{{8}})$", entry.name)
    if legacy is None or not entry.is_dir() or entry.is_symlink():
        return False
    if legacy.group(2) is not None:  # the old result of a 0.2 run, set aside
        return not _pid_alive(int(legacy.group(2)))
    contents = {child.name for child in entry.iterdir()}
    # A staging folder: only if it holds what redopt writes (empty, or a result).
    return not contents or bool(contents & {"summary.json", "compare.json"})


def clean_leftovers(target: Path) -> None:
    """Remove the staging folders and files of killed runs next to ``target``.

    A stranded old result (a kill between the two renames of the fallback)
    is put back at ``target`` if nothing is there. Leftovers of redopt 0.2
    runs are removed too.
    """
    target = Path(target)
    pattern = _leftover_pattern(target.name)
    try:
        entries = list(target.parent.iterdir())
    except OSError:
        return
    for entry in entries:
        if _legacy_leftover(entry, target.name):
            shutil.rmtree(entry, ignore_errors=True)
            continue
        match = pattern.match(entry.name)
        if match is None or _pid_alive(int(match.group(1))):
            continue
        if match.group(2) and not target.exists():
            os.replace(entry, target)
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry, ignore_errors=True)
        else:
            entry.unlink(missing_ok=True)


def _files_in(folder: Path) -> set[str]:
    """Every file under ``folder`` (symlinks too), relative, with ``/``."""
    found = set()
    for root, dirs, files in os.walk(folder):
        base = Path(root).relative_to(folder)
        found.update((base / name).as_posix() for name in files)
        found.update((base / name).as_posix() for name in dirs if (Path(root) / name).is_symlink())
    return found


def _legacy_manifest(files: set[str]) -> set[str] | None:
    """``files`` if they are what redopt 0.2 wrote (a result without a manifest)."""
    if not any(Path(name).name in ("summary.json", "compare.json") for name in files):
        return None
    if all(_LEGACY_NAMES.match(Path(name).name) for name in files):
        return files
    return None


def _inside(path: Path, folder: Path) -> bool:
    try:
        path.resolve().relative_to(folder.resolve())
    except ValueError:
        return False
    return True


def _preview(names: Iterable[str]) -> str:
    names = sorted(names)
    shown = ", ".join(names[:5])
    return shown + (f" and {len(names) - 5} more" if len(names) > 5 else "")


#: Longest path and path component redopt writes [bytes]: the kernel's limits
#: (4096, 255), less room for the staging name's suffix.
MAX_PATH_BYTES, MAX_NAME_BYTES = 4000, 200


def check_path_length(target: Path, option: str = "--out") -> None:
    """An OutputError if ``target`` is longer than the system can name."""
    encoded = os.fsencode(str(target))
    longest = max((len(os.fsencode(part)) for part in Path(target).parts), default=0)
    if len(encoded) > MAX_PATH_BYTES or longest > MAX_NAME_BYTES:
        raise OutputError(
            f"{option} {str(target)[:60]}...: the path is {len(encoded)} bytes long (a part of it "
            f"{longest}); redopt writes paths up to {MAX_PATH_BYTES} bytes with parts up to "
            f"{MAX_NAME_BYTES}. Choose a shorter path."
        )


def resolved_target(target: Path) -> Path:
    """``target`` made absolute; a symbolic link to a folder is followed to that folder.

    Raises:
        OutputError: The path is longer than the system can name.
    """
    target = Path(os.path.abspath(target))
    check_path_length(target)
    try:
        if target.is_symlink() and target.is_dir():
            return Path(os.path.realpath(target))
    except OSError as exc:
        raise OutputError(f"--out {target}: cannot be read ({exc.strerror or exc}).") from None
    return target


def check_target(target: Path, force: bool = False, inputs: Iterable[Path] = ()) -> str:
    """How a result may be written at ``target``: ``'new'``, ``'replace'`` or ``'merge'``.

    Raises:
        OutputError: ``target`` is a file, holds an input of the run, or holds
            files redopt did not write (without ``force``).
    """
    target = resolved_target(target)
    given = [Path(p) for p in inputs if p is not None]
    held = [path for path in given if path.exists() and _inside(path, target)]
    if held and not force:
        raise OutputError(
            f"--out {target}: the folder holds {held[0]}, an input of this run, and redopt "
            "replaces only folders it wrote. Choose another result folder, or add --force to "
            "write the results next to it (nothing there is deleted)."
        )
    if target.is_symlink() and not target.is_dir():
        raise OutputError(f"--out {target}: a broken symbolic link; expected a folder.")
    if target.exists() and not target.is_dir():
        raise OutputError(f"--out {target}: is a file; expected a folder for the results.")
    enclosing = result_folder_of(target)
    if enclosing is not None:
        raise OutputError(
            f"--out {target}: is inside the result folder {enclosing}, which redopt wrote; a "
            "result is never written into another one (--force does not change that). Choose "
            "a folder outside it."
        )
    if not target.exists():
        return "new"
    holds_cwd = _inside(Path.cwd(), target)
    try:
        present = _files_in(target)
    except OSError as exc:
        raise OutputError(f"--out {target}: cannot be read ({exc.strerror}).") from None
    if not present and not any(target.iterdir()):
        return "merge" if holds_cwd else "replace"
    if held:
        return "merge"
    listed = manifest_of(target)
    if listed is None:
        listed = _legacy_manifest(present)
    if listed is None:
        if force:
            return "merge"
        raise OutputError(
            f"--out {target}: the folder is not a redopt result folder (it has no "
            f"{MANIFEST}) and is not empty ({_preview(present)}); redopt replaces only "
            "folders it wrote. Choose another result folder, or add --force to write the "
            "results into it (nothing there is deleted; files of the same names are replaced)."
        )
    extra = present - listed - {MANIFEST}
    if extra and not force:
        raise OutputError(
            f"--out {target}: the result folder also holds files redopt did not write "
            f"({_preview(extra)}); replacing it would delete them. Move them, choose "
            "another result folder, or add --force to write the results next to them."
        )
    return "merge" if extra or holds_cwd or held else "replace"


_RENAME_EXCHANGE = 2
_AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one atomic step; False where the system cannot."""
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (AttributeError, OSError):
        return False
    if renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP):
        return False
    raise OSError(code, os.strerror(code), str(b))


def _replace(staging: Path, target: Path) -> None:
    if not target.exists():
        os.rename(staging, target)
        return
    if _exchange(staging, target):
        shutil.rmtree(staging, ignore_errors=True)  # the old result, now at the staging name
        return
    old = target.with_name(staging.name + ".old")
    os.replace(target, old)
    os.replace(staging, target)
    shutil.rmtree(old, ignore_errors=True)


def _merge(staging: Path, target: Path, inputs: list[Path]) -> None:
    """Move the files of ``staging`` into ``target``; delete only files redopt listed there."""
    previous = manifest_of(target) or set()
    written = _files_in(staging) - {MANIFEST}
    protected = {Path(p).resolve() for p in inputs if p is not None}
    for name in sorted(written):
        destination = target / name
        if destination.resolve() in protected:
            raise OutputError(
                f"--out {target}: redopt would write {destination}, an input of this run. "
                "Choose another result folder."
            )
        destination.parent.mkdir(parents=True, exist_ok=True)
        if destination.is_dir() and not destination.is_symlink():
            raise OutputError(f"--out {target}: {destination} is a folder; redopt writes a file.")
        os.replace(staging / name, destination)
    for name in previous - written:
        stale = target / name
        if stale.resolve() not in protected and (stale.is_file() or stale.is_symlink()):
            stale.unlink()
    records = (read_manifest(staging) or (set(), {}))[1]
    shutil.rmtree(staging, ignore_errors=True)
    write_manifest(target, {name: records.get(name, {}) for name in written})


def _cannot_write(target: Path, exc: OSError) -> OutputError:
    return OutputError(
        f"--out {target}: cannot write the results there ({exc.strerror or exc}). "
        "Choose a writable result folder."
    )


@contextmanager
def result_folder(
    target: Path, force: bool = False, inputs: Iterable[Path] = (), by: str = "plan"
) -> Iterator[Path]:
    """A staging folder whose contents become the result folder ``target`` on success.

    The rule is the module's: see :func:`check_target`. The manifest records
    every file as written by the command ``by``. A ``target`` that is a
    symbolic link to a folder is followed: the result replaces the folder it
    points to, and the link stays. On any exception
    (Ctrl-C and SIGTERM included) the staging folder is removed and the
    target is as it was.
    """
    target = resolved_target(target)
    inputs = list(inputs)
    check_target(target, force, inputs)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        clean_leftovers(target)
        staging = staging_name(target)
        staging.mkdir()
    except OSError as exc:
        raise _cannot_write(target, exc) from None
    try:
        yield staging
        write_manifest(staging, record_all(staging, _files_in(staging) - {MANIFEST}, by))
        mode = check_target(target, force, inputs)  # the target may have changed meanwhile
        if mode == "merge":
            _merge(staging, target, inputs)
        else:
            _replace(staging, target)
    except OSError as exc:
        shutil.rmtree(staging, ignore_errors=True)
        raise _cannot_write(target, exc) from None
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise


def size_text(count: float) -> str:
    """A file size for people: 812 B, 44.8 kB, 1.2 MB."""
    for unit in ("B", "kB", "MB"):
        if count < 1000 or unit == "MB":
            return f"{count:.0f} {unit}" if unit == "B" else f"{count:.1f} {unit}"
        count /= 1000
    return f"{count:.1f} MB"


class FolderLock:
    """An exclusive lock on a folder one run writes over time (a tune folder).

    A second run on the same folder gets an OutputError naming the holder's
    pid. The lock is the kernel's (``flock``): it ends with the process that
    holds it, however that process ends, so a killed run leaves no stale lock.
    """

    NAME = ".redopt-lock"

    def __init__(self, folder: Path, command: str) -> None:
        self.folder, self.command = Path(folder), command
        self._handle = None

    def __enter__(self) -> FolderLock:
        import fcntl

        if self.folder.exists() and not self.folder.is_dir():
            raise OutputError(f"--out {self.folder}: is a file; expected a folder.")
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            handle = (self.folder / self.NAME).open("a+")
        except OSError as exc:
            raise _cannot_write(self.folder, exc) from None
        try:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            holder = handle.read().strip() or "?"
            handle.close()
            raise OutputError(
                f"--out {self.folder}: another `redopt {self.command}` (pid {holder}) is "
                "writing this folder. Wait for it to finish, or choose another --out."
            ) from None
        handle.seek(0)
        handle.truncate()
        handle.write(f"{os.getpid()}\n")
        handle.flush()
        self._handle = handle
        return self

    def __exit__(self, *exc_info) -> None:
        if self._handle is not None:
            self._handle.close()  # closing the file releases the lock
            self._handle = None
