"""A result folder's manifest: what redopt wrote there, and a fingerprint of each file.

``.redopt-result.json`` lists every file redopt wrote in its folder
(``files``) and, since 0.8, a record of each (``records``): its size in
bytes, its number of lines, its SHA-256 and the command that wrote it
(``plan``, ``export``, ``track``, ``plot``, ...). A command that reads a
result checks the files it uses against their records first
(:func:`verify_files`), so a file cut off, edited or replaced since is an
input error that names it, not numbers computed from half a table. A
record is written once, when the file is written: adding files later
(figures, exports) never blesses an edited one.
"""

from __future__ import annotations

import hashlib
import json
import os
import secrets
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from redopt.errors import InputError
from redopt.version import __version__

#: The manifest of a result folder: the files redopt wrote in it.
MANIFEST = ".redopt-result.json"

#: How many folders up a file's result folder is looked for.
_DEPTH = 4


def staging_name(target: Path) -> Path:
    """A hidden sibling of ``target`` that names this process, for staging."""
    return target.with_name(f".{target.name}.redopt-{os.getpid()}-{secrets.token_hex(4)}")


def fingerprint(path: Path, by: str) -> dict[str, Any]:
    """The record of one file: bytes, lines, SHA-256 and the command that wrote it."""
    digest, size, lines = hashlib.sha256(), 0, 0
    with Path(path).open("rb") as stream:
        for block in iter(lambda: stream.read(1 << 20), b""):
            digest.update(block)
            size += len(block)
            lines += block.count(b"\n")
    return {"bytes": size, "lines": lines, "sha256": digest.hexdigest(), "by": by}


def _safe(name: Any) -> bool:
    # A manifest never names anything outside its folder.
    return isinstance(name, str) and not name.startswith("/") and ".." not in Path(name).parts


def read_manifest(folder: Path) -> tuple[set[str], dict[str, dict]] | None:
    """The names and records of ``folder``'s manifest, or None if it has none."""
    path = Path(folder) / MANIFEST
    try:
        if not path.is_file():
            return None
        data = json.loads(path.read_text())
        listed = {name for name in data.get("files", []) if _safe(name)}
        records = data.get("records") or {}
    except (OSError, ValueError, AttributeError, TypeError):
        return None
    if not isinstance(records, dict):
        records = {}
    return listed, {k: v for k, v in records.items() if k in listed and isinstance(v, dict)}


def manifest_of(folder: Path) -> set[str] | None:
    """The files redopt wrote in ``folder``, or None if it is not a redopt result folder."""
    found = read_manifest(folder)
    return None if found is None else found[0]


def write_manifest(folder: Path, records: dict[str, dict]) -> None:
    """Write ``folder``'s manifest atomically: these files, with these records."""
    data = {
        "redopt": __version__,
        "files": sorted(records),
        "records": dict(sorted(records.items())),
    }
    staging = staging_name(Path(folder) / MANIFEST)
    staging.write_text(json.dumps(data, indent=1) + "\n")
    os.replace(staging, Path(folder) / MANIFEST)


def record_all(folder: Path, names: Iterable[str], by: str) -> dict[str, dict]:
    """Records of ``names`` in ``folder``, all written by the command ``by``."""
    return {name: fingerprint(Path(folder) / name, by) for name in names}


def result_folder_of(path: Path) -> Path | None:
    """The nearest folder above ``path`` (up to four levels) that has a manifest."""
    path = Path(os.path.abspath(path))
    for folder in list(path.parents)[:_DEPTH]:
        if (folder / MANIFEST).is_file():
            return folder
    return None


def own(files: Iterable[Path], by: str) -> None:
    """Add ``files``, written into result folders afterwards, to their manifests.

    Each file goes to the manifest of the nearest folder above it that has
    one, recorded as written by the command ``by``. The records of the files
    already listed are kept as they were.
    """
    by_folder: dict[Path, list[Path]] = {}
    for file in files:
        folder = result_folder_of(file)
        if folder is not None:
            by_folder.setdefault(folder, []).append(Path(os.path.abspath(file)))
    for folder, added in by_folder.items():
        found = read_manifest(folder)
        if found is None:
            continue
        listed, records = found
        merged = {name: records.get(name, {}) for name in listed}
        for file in added:
            merged[file.relative_to(folder).as_posix()] = fingerprint(file, by)
        write_manifest(folder, merged)


def writer_of(path: Path) -> str | None:
    """The command that wrote ``path`` per its result folder's manifest ("" if unrecorded).

    None if no result folder's manifest lists it.
    """
    folder = result_folder_of(path)
    if folder is None:
        return None
    found = read_manifest(folder)
    if found is None:
        return None
    name = Path(os.path.abspath(path)).relative_to(folder).as_posix()
    if name not in found[0]:
        return None
    return str(found[1].get(name, {}).get("by", ""))


def verify_files(folder: Path, names: Iterable[str], rerun: str | None = None) -> None:
    """An InputError if a file of ``folder`` differs from its manifest's record.

    Files without a record (results of redopt before 0.8, folders without a
    manifest) are not checked here; their readers still check their values.
    ``rerun`` says how to make the file again (default: the command that wrote it).
    """
    folder = Path(folder)
    found = read_manifest(folder)
    if found is None:
        return
    records = found[1]
    for name in dict.fromkeys(names):
        record = records.get(name)
        if not record or "sha256" not in record:
            continue
        path = folder / name
        again = rerun or (f"`redopt {record['by']}`" if record.get("by") else "its command")
        if not path.is_file():
            raise InputError(
                f"{path}: missing, though the result's manifest lists it: the result was "
                f"edited; run {again} again."
            )
        now = fingerprint(path, "")
        if now["sha256"] == record["sha256"]:
            continue
        if now["lines"] != record.get("lines") or now["bytes"] != record.get("bytes"):
            what = (
                f"has {now['lines']} lines ({now['bytes']} bytes), the manifest says "
                f"{record.get('lines')} ({record.get('bytes')} bytes)"
            )
        else:
            what = "has the same size as when it was written but other contents"
        raise InputError(f"{path}: {what}: the result was cut off or edited; run {again} again.")
