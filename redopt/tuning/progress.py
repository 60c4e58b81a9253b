"""What a tuning run reports as it goes (grids and sampled studies alike)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class Progress:
    """What a progress display shows: counts, the stage, the best so far."""

    stage: int
    stages: int
    done: int
    total: int
    best: float | None
