"""Grid SPECs: the values one task field takes in a parameter grid."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from redopt.config.common import evaluate_expression
from redopt.errors import InputError

#: Largest number of values one SPEC may give.
MAX_VALUES = 100_000


class SpecValues(list):
    """A SPEC's values, and the range they come from (for samplers, :mod:`.study`).

    Attributes:
        form: ``list`` (the values as given), ``linear`` (start:stop:step) or ``log``.
        low, high: The range's ends (the first and the last value).
        step: The linear step (None for the other forms).
    """

    def __init__(self, values, form: str = "list", step: float | None = None) -> None:
        super().__init__(values)
        self.form, self.step = form, step
        self.low, self.high = (values[0], values[-1]) if form != "list" else (None, None)


def _number(text: str, spec: str) -> float:
    try:
        return float(evaluate_expression(text))
    except ValueError:
        raise InputError(f"grid SPEC {spec!r}: {text!r} is not a number.") from None


def parse_values(spec: Any) -> list[Any]:
    """The values of a SPEC, in order.

    Forms:
        ``0.5,1,5`` (or a YAML list): those values; items that are not numbers
            stay strings (e.g. method names).
        ``start:stop:step``: start, start + step, ... up to stop, which is
            included when it lands on the grid (to 1e-9 of a step).
        ``log:start:stop:count``: ``count`` values evenly spaced in log10
            from start to stop (both > 0), both included.

    Raises:
        InputError: The SPEC is malformed (with what is expected).
    """
    if isinstance(spec, (list, tuple)):
        values = [v if not isinstance(v, str) else _item(v) for v in spec]
        if not values:
            raise InputError("grid SPEC []: give at least one value.")
        return values
    if isinstance(spec, (int, float)) and not isinstance(spec, bool):
        return [float(spec)]
    if not isinstance(spec, str) or not spec.strip():
        raise InputError(
            f"grid SPEC {spec!r}: expected a list a,b,c, start:stop:step, or log:start:stop:count."
        )
    text = spec.strip()
    if text.startswith("log:"):
        parts = text[4:].split(":")
        if len(parts) != 3:
            raise InputError(
                f"grid SPEC {spec!r}: expected log:start:stop:count, e.g. log:10:1e4:7."
            )
        start, stop = _number(parts[0], spec), _number(parts[1], spec)
        try:
            count = int(parts[2])
        except ValueError:
            raise InputError(f"grid SPEC {spec!r}: count {parts[2]!r} is not an integer.") from None
        if start <= 0 or stop <= 0:
            raise InputError(f"grid SPEC {spec!r}: a log grid needs start and stop > 0.")
        if not 1 <= count <= MAX_VALUES:
            raise InputError(f"grid SPEC {spec!r}: count must be 1 to {MAX_VALUES}.")
        if count == 1:
            return [start]
        values = np.logspace(math.log10(start), math.log10(stop), count)
        # 12 significant digits: 1e-05, not 9.999999999999999e-06.
        return SpecValues([float(f"{v:.12g}") for v in values], "log")
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise InputError(f"grid SPEC {spec!r}: expected start:stop:step, e.g. 0:1:0.25.")
        start, stop, step = (_number(p, spec) for p in parts)
        if step == 0 or (stop - start) * step < 0:
            raise InputError(
                f"grid SPEC {spec!r}: the step must be non-zero and go from start toward stop."
            )
        count = math.floor((stop - start) / step + 1e-9) + 1
        if count > MAX_VALUES:
            raise InputError(f"grid SPEC {spec!r}: {count} values, more than {MAX_VALUES}.")
        # start + i step, rounded so that 0.1 steps print as 0.3, not 0.30000000000000004.
        values = [float(round(start + i * step, 12)) for i in range(count)]
        return SpecValues(values, "linear", step) if count > 1 else values
    values = [_item(item.strip()) for item in text.split(",")]
    if any(v == "" for v in values):
        raise InputError(f"grid SPEC {spec!r}: an empty item between commas.")
    return values


def _item(text: str) -> Any:
    try:
        return float(evaluate_expression(text))
    except ValueError:
        return text


def parse_grid_option(text: str) -> tuple[str, list[Any]]:
    """``KEY=SPEC`` from the command line into the key and its values."""
    key, sep, spec = text.partition("=")
    key = key.strip()
    if not sep or not key or not spec.strip():
        raise InputError(f"--grid {text!r}: expected KEY=SPEC, e.g. --grid planner.gamma=0:2:0.1.")
    return key, parse_values(spec)
