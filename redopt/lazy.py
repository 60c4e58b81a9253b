"""Package namespaces whose names load on first use (PEP 562).

A package's ``__init__`` that imported every module would make each command
pay for all of them at start-up (Pinocchio, every schema, every result type);
``redopt validate`` needs a few. Importing ``package.module`` runs the
package's ``__init__``, so the re-exports there must cost nothing until used.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any


def lazy_names(package: str, homes: Mapping[str, str]) -> Callable[[str], Any]:
    """A module-level ``__getattr__`` importing each name from its module on first use.

    Args:
        package: The package (``__name__`` of its ``__init__``).
        homes: Each public name and the submodule that defines it (``"dh"``).
    """

    def attribute(name: str) -> Any:
        if name in homes:
            return getattr(importlib.import_module(f"{package}.{homes[name]}"), name)
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    return attribute
