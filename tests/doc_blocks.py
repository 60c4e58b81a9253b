"""Numbers a doc prints, and the commands that print them (used by tests/test_docs.py).

A doc marks what a command printed::

    <!-- output of: python docs/scripts/simulation_defaults.py (rel 0.002) -->
    | arm | ... |
    <!-- end of output -->

A script whose output several blocks show prints ``<!-- part: NAME -->``
before each part, and a block names it: ``<!-- output of: python
docs/scripts/table_2_1.py, part wpv -->``; the command runs once for all
its blocks. A code example marks what a ``print`` shows by a comment ending in
``...``: ``print(result.status, result.duration_s)  # ok 0.4352...``. The
tests rerun both and compare: words exactly, numbers to the block's
relative tolerance (default 1e-3).
"""

from __future__ import annotations

import argparse
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

BLOCK = re.compile(
    r"<!-- output of: (?P<command>.+?)(?:, part (?P<part>[\w-]+))?"
    r"(?: \(rel (?P<rel>[0-9.e-]+)\))? -->\n"
    r"(?P<text>.*?)<!-- end of output -->",
    re.S,
)
#: A line a script prints before each part of its output that a doc shows apart.
PART = re.compile(r"^<!-- part: (?P<name>[\w-]+) -->$", re.M)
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
    part: str | None = None


def blocks(doc: Path) -> list[Block]:
    """Every marked output in ``doc``."""
    return [
        Block(doc, m["command"], m["text"], float(m["rel"] or 1e-3), m["part"])
        for m in BLOCK.finditer(doc.read_text())
    ]


def parts(output: str) -> dict[str | None, str]:
    """A command's output by part (``<!-- part: NAME -->`` lines); None: the whole of it."""
    found: dict[str | None, str] = {None: output}
    marks = list(PART.finditer(output))
    for index, mark in enumerate(marks):
        end = marks[index + 1].start() if index + 1 < len(marks) else len(output)
        found[mark["name"]] = output[mark.end() : end]
    return found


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


def refresh(doc: Path, root: Path, only: str = "") -> int:
    """Rewrite every marked output of ``doc`` with what its command prints today.

    Each distinct command runs once (in ``root``); with ``only``, just the
    commands that contain it, the other blocks kept. Returns the number of
    blocks rewritten. For a maintainer who changed the code on purpose: the
    diff then shows what moved, and the docs test holds the new text.
    """
    text = doc.read_text()
    outputs: dict[str, dict[str | None, str]] = {}
    for block in blocks(doc):
        if only not in block.command:
            continue
        if block.command not in outputs:
            words = shlex.split(block.command)
            done = subprocess.run(
                [sys.executable, *words[1:]], cwd=root, capture_output=True, text=True, check=True
            )
            outputs[block.command] = parts(done.stdout)

    def replace(match: re.Match) -> str:
        if match["command"] not in outputs:
            return match.group(0)
        whole, offset = match.group(0), match.start()
        start, end = match.start("text") - offset, match.end("text") - offset
        produced = outputs[match["command"]][match["part"]].strip("\n") + "\n"
        return whole[:start] + produced + whole[end:]

    rewritten = BLOCK.sub(replace, text)
    doc.write_text(rewritten)
    return len(blocks(doc))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Rewrite the docs' marked outputs.")
    parser.add_argument("docs", nargs="+", type=Path)
    parser.add_argument("--only", default="", help="rerun only the commands containing this")
    args = parser.parse_args()
    for path in args.docs:
        print(f"{path}: {refresh(path, Path(__file__).resolve().parents[1], args.only)} blocks")
