"""Parameter grids (`redopt tune`): staged, parallel, resumable."""

from redopt.executor import BACKENDS, Backend, default_jobs
from redopt.tuning.progress import Progress
from redopt.tuning.spec import parse_grid_option, parse_values
from redopt.tuning.tune import TuneResult, stages_from_task, stages_of, tune

__all__ = [
    "BACKENDS",
    "Backend",
    "Progress",
    "TuneResult",
    "default_jobs",
    "parse_grid_option",
    "parse_values",
    "stages_from_task",
    "stages_of",
    "tune",
]
