"""The versions the docs' numbers are measured with: the package's, read from it.

Run: python docs/scripts/versions.py. Prints redopt's version and the major
versions of the libraries that compute its numbers. The docs test reruns
every marked output with them, so a doc's "measured with" line is this
script's output, never typed by hand.
"""

from __future__ import annotations

from importlib.metadata import version

import redopt

LIBRARIES = (("Pinocchio", "pin"), ("toppra", "toppra"), ("CasADi", "casadi"), ("numpy", "numpy"))


def major(package: str) -> str:
    """The version's first number, or its first two while it is 0.x (no stable API yet)."""
    numbers = version(package).split(".")
    return ".".join(numbers[:2] if numbers[0] == "0" else numbers[:1])


def main() -> None:
    majors = ", ".join(f"{name} {major(package)}" for name, package in LIBRARIES)
    print(f"redopt {redopt.__version__} ({majors})")


if __name__ == "__main__":
    main()
