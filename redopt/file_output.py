"""Single-file outputs (``export --out FILE``, ``schema --out FILE``, track's files): one rule.

:func:`check_file_target` is the rule every command that writes one file
follows (docs/files.md, "Result folders"):

* never the command's own input, never a folder, never through a symbolic link;
* inside a result folder, only the command's own files in its own folder
  (``home``: export and track write into the plan folder they read): a file
  another command wrote there (``summary.json``, ``joint_path.csv``) or any
  file of another result folder is refused, ``--force`` or not;
* elsewhere, an existing file only with ``--force`` (redopt cannot tell it
  wrote it);
* at most one missing folder level is created: a mistyped parent is an error,
  not a tree of new folders.

:func:`write_owned_file` writes through a temporary sibling and a rename, so a
killed run never leaves a partial file under the target's name, and adds the
file to its result folder's manifest.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable, Iterable
from contextlib import suppress
from pathlib import Path

from redopt.errors import OutputError
from redopt.folders import check_path_length, clean_leftovers
from redopt.manifest import own, result_folder_of, staging_name, writer_of


def _same(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def check_file_target(
    target: Path | str,
    command: str,
    force: bool = False,
    inputs: Iterable[Path] = (),
    home: Path | None = None,
) -> Path:
    """The absolute path ``command`` may write, or an OutputError saying why not.

    Args:
        target: The file asked for.
        command: The command writing it (``export``, ``schema``, ``track``), as
            recorded in manifests.
        force: Replace an existing file outside result folders.
        inputs: The command's own inputs: never written over.
        home: The result folder the command reads and may add its own files to.
    """
    target = Path(os.path.abspath(target))
    check_path_length(target)
    try:
        if target.is_symlink():
            raise OutputError(
                f"{target}: is a symbolic link; redopt writes files, not through links. "
                "Give the path of the file itself."
            )
        if target.is_dir():
            raise OutputError(f"{target}: is a folder; expected a file to write.")
        for given in inputs:
            if given is not None and _same(target, Path(given)):
                raise OutputError(
                    f"{target}: is an input of this `redopt {command}`; writing it would destroy "
                    "what the command reads. Choose another file."
                )
        folder = result_folder_of(target)
        if folder is not None:
            _check_in_result(target, folder, command, home, force)
        elif target.exists() and not force:
            raise OutputError(
                f"{target}: exists, and redopt did not write it (no result folder's manifest lists "
                "it); choose another file, or add --force to replace it."
            )
        _check_parent(target)
    except OSError as exc:
        raise OutputError(f"{target}: cannot be written ({exc.strerror or exc}).") from None
    return target


def _check_parent(target: Path) -> None:
    """An OutputError unless ``target``'s folder exists or is the one missing level."""
    parent = target.parent
    if not parent.exists() and not parent.parent.is_dir():
        raise OutputError(
            f"{target}: its folder {parent} does not exist, nor does {parent.parent}; redopt "
            "creates at most one missing folder. Check the path, or create the folders first."
        )
    if parent.exists() and not parent.is_dir():
        raise OutputError(f"{target}: {parent} is a file, not a folder.")


def _check_in_result(
    target: Path, folder: Path, command: str, home: Path | None, force: bool
) -> None:
    ours = home is not None and _same(folder, Path(home))
    if not ours:
        which = "a result folder" if home is None else "another result"
        raise OutputError(
            f"{target}: is inside the result folder {folder}, which redopt wrote; a "
            f"`redopt {command}` output may not go into {which} (--force does not change "
            "that). Write it outside result folders."
        )
    writer = writer_of(target)
    if writer is not None and writer != command:
        by = f"`redopt {writer}`" if writer else "the command that made the result"
        raise OutputError(
            f"{target}: is part of the result in {folder} (written by {by}); "
            f"`redopt {command}` never writes over a result's files (--force does not change "
            "that). Choose another file name."
        )
    if writer is None and target.exists() and not force:
        raise OutputError(
            f"{target}: exists, and redopt did not write it (the manifest of {folder} does not "
            "list it); choose another file, or add --force to replace it."
        )


def write_file(target: Path, text: str) -> None:
    """Write ``text`` to ``target`` through a temporary sibling and a rename."""
    target = Path(target)
    if target.is_dir():
        raise OutputError(f"{target}: is a folder; expected a file to write.")
    staging = staging_name(target)
    try:
        target.parent.mkdir(exist_ok=True)
        clean_leftovers(target)
        with staging.open("w") as stream:
            stream.write(text)
        os.replace(staging, target)
    except BaseException as exc:
        with suppress(OSError):
            staging.unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise OutputError(f"{target}: cannot be written ({exc.strerror or exc}).") from None
        raise


def write_owned_file(
    target: Path | str,
    text: str,
    command: str,
    force: bool = False,
    inputs: Iterable[Path] = (),
    home: Path | None = None,
) -> Path:
    """Check ``target`` by the rule, write it atomically, and list it in its result's manifest."""
    target = check_file_target(target, command, force, inputs, home)
    write_file(target, text)
    own([target], command)
    return target


def check_folder_target(
    target: Path | str, command: str, inputs: Iterable[Path] = (), home: Path | None = None
) -> Path:
    """The absolute folder path ``command`` may write (a rosbag2 bag), or an OutputError.

    The rule of :func:`check_file_target`, for a folder: an existing ``target``
    is replaced only when it lies in ``home`` and every file in it is one that
    ``command`` wrote there (its manifest says so); any other existing path is
    refused, ``--force`` or not, since redopt never deletes what it cannot show
    it wrote.
    """
    target = Path(os.path.abspath(target))
    check_path_length(target)
    if target.is_symlink():
        raise OutputError(
            f"{target}: is a symbolic link; redopt writes folders, not through links. "
            "Give the path of the folder itself."
        )
    if target.exists() and not target.is_dir():
        raise OutputError(f"{target}: exists and is not a folder; choose another name.")
    for given in inputs:
        if given is not None and _same(target, Path(given)):
            raise OutputError(f"{target}: is an input of this `redopt {command}`.")
    folder = result_folder_of(target)
    if folder is not None and not (home is not None and _same(folder, Path(home))):
        raise OutputError(
            f"{target}: is inside the result folder {folder}; a `redopt {command}` output may "
            "not go into another result. Write it outside result folders."
        )
    old = sorted(p for p in target.rglob("*") if p.is_file()) if target.exists() else []
    if target.exists() and (folder is None or any(writer_of(p) != command for p in old)):
        raise OutputError(
            f"{target}: exists, and redopt cannot show it wrote everything in it; choose a new "
            "folder name (redopt never deletes a folder it did not write)."
        )
    _check_parent(target)
    return target


def write_owned_folder(
    target: Path | str,
    fill: Callable[[Path], None],
    command: str,
    inputs: Iterable[Path] = (),
    home: Path | None = None,
) -> list[Path]:
    """A folder output, checked by :func:`check_folder_target`, built in a staging sibling.

    ``fill(folder)`` writes the contents; the folder is then renamed into
    place. Returns the files written, which join their result folder's manifest.
    """
    target = check_folder_target(target, command, inputs, home)
    # Built under its own name inside a hidden staging folder: a bag's files are
    # named after its folder, and must not carry the staging name.
    staging = staging_name(target)
    built, retired = staging / target.name, staging / f"{target.name}.replaced"
    try:
        target.parent.mkdir(exist_ok=True)
        clean_leftovers(target)
        staging.mkdir()
        fill(built)
        if target.exists():
            os.replace(target, retired)
        os.replace(built, target)
    except BaseException as exc:
        shutil.rmtree(staging, ignore_errors=True)
        if isinstance(exc, OSError):
            raise OutputError(f"{target}: cannot be written ({exc.strerror or exc}).") from None
        raise
    shutil.rmtree(staging, ignore_errors=True)
    written = sorted(p for p in target.rglob("*") if p.is_file())
    own(written, command)
    return written
