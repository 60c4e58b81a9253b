"""The parameter sections of the step-1 schemes (``planner.pgv``, ``planner.wpv``, ``planner.acc``).

Each section validates one scheme's parameters as a task file gives them;
:data:`SCHEME_SECTIONS` is where the task schema finds them.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Literal

from pydantic import Field, NonNegativeFloat, PositiveFloat, create_model, model_validator

from redopt.catalog import SCHEMES
from redopt.config.common import Number, StrictModel

DiagonalGain = NonNegativeFloat | list[NonNegativeFloat]


class PGVSection(StrictModel):
    """PGV, eq. (2.12): ``delta`` per path sample (each step moves -delta (I - J# J) grad k)."""

    delta: NonNegativeFloat = 0.0


QGammaReading = Literal["matrix", "entrywise"]


class _WeightedSection(StrictModel):
    """A scheme weighted by Q_gamma of eq. (2.17): ``gamma``, and how Q_gamma is computed.

    ``q_gamma: matrix`` (default) is the matrix power exp(gamma logm Q) that the
    text of (2.17) states; ``entrywise`` is sign(Q_ij) |Q_ij|^gamma, entry by
    entry, an emulation of what the thesis's code apparently computed (it
    reproduces Table 2.1). Entrywise, gamma = 0 gives the all-ones matrix
    (singular), so it is refused.
    """

    gamma: NonNegativeFloat = 1.0
    q_gamma: QGammaReading = "matrix"

    @model_validator(mode="after")
    def _invertible(self):
        if self.q_gamma == "entrywise" and self.gamma == 0:
            raise ValueError(
                "gamma = 0 with q_gamma: entrywise gives the all-ones matrix, which is "
                "singular; use q_gamma: matrix (gamma = 0 is then the plain pseudoinverse, "
                "eq. 2.11) or a gamma > 0"
            )
        return self


class WPVSection(_WeightedSection):
    """WPV, eq. (2.15): ``gamma``, the exponent of Q_gamma (2.17), and ``q_gamma``."""


class ACCSection(_WeightedSection):
    """ACC, eqs. (2.24)-(2.28), (2.30): gains on derivatives with respect to s in [0, 1].

    The defaults (gamma = 0; D, kp, kd and fallback_D from the step ds:
    D = 1/ds, kp = (0.5/ds)^2, kd = 1/ds) are for arms the thesis did not tune:
    docs/files.md, "ACC's defaults", says why. ``None`` means "from ds".
    """

    gamma: NonNegativeFloat = 0.0
    delta2: float = Field(default=0.1, ge=0.0, le=1.0)
    delta1_max: NonNegativeFloat = 100.0
    D: DiagonalGain | None = None
    kp: DiagonalGain | None = None
    kd: DiagonalGain | None = None
    initial_delta: NonNegativeFloat = 0.0
    #: Stronger dampings D = d I tried in turn if step 1 loses the path with D
    #: ([] for none; the thesis tasks and tune grids use none; None: [1/ds]).
    fallback_D: list[PositiveFloat] | None = None  # noqa: N815 - the thesis writes D


def section_from_params(name: str, params: type) -> type[StrictModel]:
    """A task-file section derived from a scheme's parameter dataclass.

    One field per dataclass field, of its default's type (a number for a
    float default, a number or a list of numbers for a list), with its default:
    enough for a scheme whose parameters are plain numbers and strings.
    """
    fields: dict[str, Any] = {}
    for item in dataclasses.fields(params):
        if item.default is not dataclasses.MISSING:
            default = item.default
        elif item.default_factory is not dataclasses.MISSING:
            default = item.default_factory()
        else:
            raise TypeError(f"{params.__name__}.{item.name} needs a default to be a task field")
        kind = {bool: bool, int: Number, float: Number, str: str}.get(type(default), Any)
        if isinstance(default, list | tuple):
            kind = list[Number]
        if default is None:
            kind = Number | list[Number] | None
        fields[item.name] = (kind, default)
    return create_model(f"{name.upper()}Section", __base__=StrictModel, **fields)


def scheme_sections() -> dict[str, type[StrictModel]]:
    """The section of each registered step-1 scheme: its parameters have this one home."""
    sections = {}
    for name, entry in SCHEMES.entries.items():
        section = entry.load_section()
        sections[name] = section or section_from_params(name, entry.load_params())
    return sections


#: The section of each step-1 scheme, by name (from the catalog).
SCHEME_SECTIONS: dict[str, type[StrictModel]] = scheme_sections()
