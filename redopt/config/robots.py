"""Robot files: find them (a path or a shipped name), validate them, build the model."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from redopt.config.files import read_yaml, validate
from redopt.config.robot import RobotFile
from redopt.errors import InputError
from redopt.model.dh_chain import DHChain


def shipped_robots() -> dict[str, Path]:
    """Robot files that ship with redopt, by name.

    An installed redopt carries the repository's ``robots/`` folder as the
    package ``redopt.shipped_robots``; run from a source tree, it is read in place.
    """
    try:
        folder = Path(str(resources.files("redopt.shipped_robots")))
    except ModuleNotFoundError:
        folder = Path(__file__).resolve().parents[2] / "robots"
    return {path.stem: path for path in sorted(folder.glob("*.yaml"))}


def resolve_robot_reference(reference: str, task_path: Path) -> Path:
    """The robot file a task names: a path relative to the task, or a shipped name."""
    candidate = (task_path.parent / reference).resolve()
    if candidate.is_file():
        return candidate
    shipped = shipped_robots()
    if reference in shipped:
        return shipped[reference]
    raise InputError(
        f"{task_path}: field 'robot' = {reference!r}: no such robot file (looked for "
        f"{candidate}) and no shipped robot of that name; shipped robots are "
        f"{', '.join(sorted(shipped))}."
    )


def load_robot_file(path: Path | str) -> RobotFile:
    """Validated robot file."""
    path = Path(path)
    return validate(RobotFile, read_yaml(path), path)


def example_robot_data_folder() -> Path | None:
    """The robots folder of the example-robot-data package, if it is installed."""
    import importlib.metadata  # a tenth of a second: only for URDF robots of that package

    try:
        files = importlib.metadata.files("example-robot-data") or []
    except importlib.metadata.PackageNotFoundError:
        return None
    marker = "share/example-robot-data/robots/"
    for file in files:
        location = str(file.locate())
        if marker in location:
            return Path(location[: location.index(marker) + len(marker)])
    return None


def resolve_urdf(spec: RobotFile, path: Path) -> Path | None:
    """The URDF file of a URDF robot, or an InputError naming the field."""
    urdf = spec.kinematics.urdf
    if urdf is None:
        return None
    if urdf.file is not None:
        candidate = (path.parent / urdf.file).resolve()
        if not candidate.is_file():
            raise InputError(
                f"{path}: field 'kinematics.urdf.file' = {urdf.file!r}: no such file (looked "
                f"for {candidate})."
            )
        return candidate
    folder = example_robot_data_folder()
    if folder is None:
        raise InputError(
            f"{path}: field 'kinematics.urdf.example_robot_data' = {urdf.example_robot_data!r}: "
            "the example-robot-data package is not installed (pip install example-robot-data, "
            "or pip install 'redopt[robots]')."
        )
    candidate = folder / urdf.example_robot_data
    if not candidate.is_file():
        raise InputError(
            f"{path}: field 'kinematics.urdf.example_robot_data' = {urdf.example_robot_data!r}: "
            f"no such file in example-robot-data (looked for {candidate})."
        )
    return candidate


def load_robot(path: Path | str, spec: RobotFile | None = None):
    """The :class:`redopt.model.Robot` built from a robot file (``spec``: the file, read)."""
    from redopt.model import build_robot

    path = Path(path)
    spec = spec or load_robot_file(path)
    description = spec.to_description(resolve_urdf(spec, path))
    try:
        robot = build_robot(description)
    except ValueError as exc:
        raise InputError(f"{path}: the model cannot be built: {exc}.") from None
    robot.source = str(path.resolve())
    return robot


def load_dh_chain(path: Path | str, spec: RobotFile | None = None):
    """A DH robot file's :class:`~redopt.model.dh_chain.DHChain` (no model built), or None.

    None for a URDF robot: its kinematics need the model. ``spec``: the file, read.
    """
    path = Path(path)
    spec = spec or load_robot_file(path)
    if spec.kinematics.dh is None:
        return None
    try:
        chain = DHChain(spec.to_description())
    except ValueError as exc:
        raise InputError(f"{path}: the model cannot be built: {exc}.") from None
    chain.source = str(path.resolve())
    return chain


def robot_store() -> Path:
    """Where robots given as data are kept as files: ``REDOPT_CACHE_DIR/robots``.

    A robot given as data (a mapping of a robot file's fields, or a URDF's
    text) is written here under the hash of its content, so that a plan's
    result can name its robot file as every other result does. The folder is
    not pruned with the cache's functions; with the cache off it is a
    temporary folder of the process.
    """
    from redopt.cache import cache_root  # on use: the module loads CasADi, validation needs none

    root = cache_root()
    return _session_store() if root is None else root / "robots"


@cache
def _session_store() -> Path:
    return Path(tempfile.mkdtemp(prefix="redopt-robots-"))


def stored_file(text: str, suffix: str) -> Path:
    """``text`` in the robot store, named by its SHA-256 (written once, atomically).

    A store that cannot be written (a read-only cache) gives way to this
    process's temporary one.
    """
    import hashlib  # on use: loading OpenSSL costs each start-up a few ms

    name = f"{hashlib.sha256(text.encode()).hexdigest()[:20]}{suffix}"
    for folder in (robot_store(), _session_store()):
        path = folder / name
        if path.is_file():
            return path
        try:
            folder.mkdir(parents=True, exist_ok=True)
            handle, temporary = tempfile.mkstemp(dir=folder, suffix=".tmp")
            with os.fdopen(handle, "w") as file:
                file.write(text)
            os.replace(temporary, path)
        except OSError:
            continue
        return path
    raise InputError(
        f"cannot write the robot given as data to {robot_store()} or a temporary folder."
    )


def store_robot_data(data: Mapping[str, Any]) -> Path:
    """A robot file's fields given as data, as a file of the robot store (its path)."""
    return stored_file(yaml.safe_dump(dict(data), sort_keys=False), ".yaml")
