"""grid.csv: one row per finished evaluation, appended at once, read back to resume."""

from __future__ import annotations

import csv
import io
import math
import os
from collections import Counter
from pathlib import Path
from typing import Any

from redopt.errors import InputError

#: Columns after the parameter columns.
TAIL = ("status", "wall_s", "task_hash", "message")
#: The status of a row whose evaluation was stopped by Ctrl-C or SIGTERM: a
#: record of what was under way, not a result (a later run evaluates it again).
INTERRUPTED = "interrupted"


class GridStore:
    """The rows of a grid in ``folder/grid.csv``.

    Every row is written whole, flushed and synced before the next one, so a
    killed run loses at most the row being written; a torn last line is
    dropped when the file is opened again.

    Args:
        folder: The tuning folder.
        keys: The parameter columns (dotted task fields).
        objective: The objective's name (its column).
    """

    def __init__(self, folder: Path, keys: list[str], objective: str) -> None:
        self.path = Path(folder) / "grid.csv"
        self.header = ["stage", *keys, objective, *TAIL]
        self.keys, self.objective = keys, objective
        self.rows: list[dict[str, str]] = []
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self.path.exists():
            self._load()
        else:
            self._write_text(",".join(self.header) + "\n")
        self._handle = self.path.open("a", newline="")
        self._writer = csv.writer(self._handle)

    def _write_text(self, text: str) -> None:
        with self.path.open("w", newline="") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())

    def _load(self) -> None:
        raw = self.path.read_bytes()
        if raw and not raw.endswith(b"\n"):
            # A run killed while writing a row: keep the complete lines only.
            raw = raw[: raw.rfind(b"\n") + 1]
            with self.path.open("r+b") as handle:
                handle.truncate(len(raw))
        lines = list(csv.reader(io.StringIO(raw.decode())))
        if not lines or (len(lines) == 1 and lines[0] != self.header):
            # Empty, or a header without rows (a run that stopped before its
            # first evaluation): nothing to keep.
            self._write_text(",".join(self.header) + "\n")
            return
        if lines[0] != self.header:
            raise InputError(
                f"{self.path}: written for another grid or objective (columns "
                f"{', '.join(lines[0])}; this run has {', '.join(self.header)}). Give "
                "another --out, or remove the file to start again."
            )
        self.rows = [
            dict(zip(self.header, line, strict=True))
            for line in lines[1:]
            if len(line) == len(self.header) and line[self.header.index("status")] != INTERRUPTED
        ]

    def append(self, row: dict[str, Any]) -> None:
        """Write one row now (flushed and synced); an interrupted one is not among ``rows``."""
        text_row = {key: _text(row.get(key)) for key in self.header}
        self._writer.writerow([text_row[key] for key in self.header])
        self._handle.flush()
        os.fsync(self._handle.fileno())
        if text_row["status"] != INTERRUPTED:
            self.rows.append(text_row)

    def close(self) -> None:
        """Close the file."""
        self._handle.close()

    def parsed(self, row: dict[str, str], values: dict[str, Any] | None = None) -> dict[str, Any]:
        """A grid.csv row as values: parameters, objective, status, wall time."""
        if values is None:
            values = {k: _value_of(row[k]) for k in self.keys if row.get(k, "") != ""}
        text = row[self.objective]
        return {
            "values": values,
            "task_hash": row["task_hash"],
            "value": float(text) if _finite(text) else None,
            "status": row["status"],
            "wall_s": float(row["wall_s"] or 0.0),
            "message": row["message"],
            "stage": int(row["stage"]),
        }

    def all_parsed(self) -> list[dict[str, Any]]:
        """Every row, with its parameter values read back."""
        return [self.parsed(row) for row in self.rows]

    def failure_summary(self) -> str:
        """The statuses of the rows counted, and one message quoted, for an error."""
        counts = Counter(row["status"] for row in self.rows)
        sample = next((row["message"] for row in self.rows if row["message"]), "")
        text = ", ".join(f"{n} {status}" for status, n in counts.most_common())
        return text + (f"; for example: {sample}" if sample else "")


def best_row(rows: list[dict[str, Any]]) -> dict[str, Any] | None:
    """The feasible row of least objective (None if none is feasible)."""
    feasible = [r for r in rows if r.get("status") == "ok" and r.get("value") is not None]
    return min(feasible, key=lambda r: r["value"]) if feasible else None


def _finite(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def _value_of(text: str) -> Any:
    try:
        return float(text)
    except ValueError:
        return text


def _text(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value).replace("\n", " ")
