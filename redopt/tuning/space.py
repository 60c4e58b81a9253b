"""The search space of a sampled tune: each task field's Optuna distribution."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Dimension:
    """One field of the search space.

    Attributes:
        key: The dotted task field.
        form: ``float``, ``int``, ``log`` or ``categorical``.
        low, high: The interval (numeric forms).
        step: The integer step (``int``).
        choices: The values (``categorical``).
    """

    key: str
    form: str
    low: float | None = None
    high: float | None = None
    step: int | None = None
    choices: tuple[Any, ...] = ()

    def distribution(self):
        """The Optuna distribution of this field."""
        from optuna.distributions import (
            CategoricalDistribution,
            FloatDistribution,
            IntDistribution,
        )

        if self.form == "categorical":
            return CategoricalDistribution(list(self.choices))
        if self.form == "int":
            return IntDistribution(int(self.low), int(self.high), step=self.step or 1)
        return FloatDistribution(self.low, self.high, log=self.form == "log")

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready, for the study's record of its space."""
        return {
            "key": self.key,
            "form": self.form,
            "low": self.low,
            "high": self.high,
            "step": self.step,
            "choices": list(self.choices),
        }


def space_of(stages: list[list[tuple[str, list[Any]]]]) -> list[Dimension]:
    """The search space of every stage's fields (:mod:`redopt.tuning.study`, its notes)."""
    space = []
    for stage in stages:
        for key, values in stage:
            form = getattr(values, "form", "list")
            if form == "list" or len(values) < 2:
                choices = tuple(dict.fromkeys(values))  # in order, once each
                space.append(Dimension(key, "categorical", choices=choices))
                continue
            low, high = min(values), max(values)
            step = abs(values.step) if form == "linear" else None
            if form == "linear" and float(low).is_integer() and float(step).is_integer():
                space.append(Dimension(key, "int", int(low), int(high), step=int(step)))
            else:
                space.append(Dimension(key, "log" if form == "log" else "float", low, high))
    return space
