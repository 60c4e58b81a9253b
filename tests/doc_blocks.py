"""Numbers a doc prints, and the commands that print them (used by tests/test_docs.py).

A doc marks what a command printed::

    <!-- output of: python docs/scripts/simulation_defaults.py (rel 0.002) -->
    | arm | ... |
    <!-- end of output -->

and a code example marks what a ``print`` shows by a comment ending in
``...``: ``print(result.status, result.duration_s)  # ok 0.4352...``. The
tests rerun both and compare: words exactly, numbers to the block's
relative tolerance (default 1e-3).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

BLOCK = re.compile(
    r"<!-- output of: (?P<command>.+?)(?: \(rel (?P<rel>[0-9.e-]+)\))? -->\n"
    r"(?P<text>.*?)<!-- end of output -->",
    re.S,
)
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")
EXPECTED_PRINT = re.compile(r"^\s*print\(.*\)\s*#\s*(?P<expected>.+?)\.\.\.\s*$", re.M)
#: ``redopt plan ...  # ... 0.5535 s ...`` in a bash block: the plan's t_f, as printed.
PLAN_LINE = re.compile(r"^(?P<command>redopt plan [^#\n]+?)\s+#[^\n]*?(?P<t_f>\d+\.\d+) s\b", re.M)


@dataclass(frozen=True)
class Block:
    """A command's output as a doc prints it."""

    doc: Path
    command: str
    text: str
    rel: float


def blocks(doc: Path) -> list[Block]:
    """Every marked output in ``doc``."""
    return [
        Block(doc, m["command"], m["text"], float(m["rel"] or 1e-3))
        for m in BLOCK.finditer(doc.read_text())
    ]


def differences(printed: str, produced: str, rel: float = 1e-3) -> list[str]:
    """Where ``produced`` differs from ``printed``: words exactly, numbers to ``rel``."""
    found = []
    old_lines = [line for line in printed.strip().splitlines() if line.strip()]
    new_lines = [line for line in produced.strip().splitlines() if line.strip()]
    if len(old_lines) != len(new_lines):
        found.append(f"{len(old_lines)} lines printed, {len(new_lines)} produced")
    for number, (old, new) in enumerate(zip(old_lines, new_lines, strict=False), 1):
        if NUMBER.sub("#", old) != NUMBER.sub("#", new):
            found.append(f"line {number}: {old!r} is now {new!r}")
            continue
        for a, b in zip(NUMBER.findall(old), NUMBER.findall(new), strict=True):
            x, y = float(a), float(b)
            if abs(x - y) > rel * max(abs(x), abs(y)) and a != b:
                found.append(f"line {number}: {a} is now {b} (rel {rel:g}): {new!r}")
    return found


def commented_plans(text: str) -> list[tuple[str, float]]:
    """The ``redopt plan`` lines of a doc's bash blocks and the t_f [s] their comments print."""
    found = []
    for block in re.findall(r"```bash\n(.*?)```", text, re.S):
        found += [(m["command"].strip(), float(m["t_f"])) for m in PLAN_LINE.finditer(block)]
    return found


def expected_prints(code: str) -> list[str]:
    """What the ``# ...`` comments of a code example say its prints show."""
    return [m["expected"] for m in EXPECTED_PRINT.finditer(code)]


def unmatched(expected: list[str], output: str, rel: float = 1e-3) -> list[str]:
    """The expected prints that no line of ``output`` starts with (numbers to ``rel``)."""
    lines = output.splitlines()
    missing = []
    for text in expected:
        width = len(text.split())
        if not any(not differences(text, " ".join(line.split()[:width]), rel) for line in lines):
            missing.append(text)
    return missing
