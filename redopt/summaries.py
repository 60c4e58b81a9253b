"""What summary.json holds, as typed values: one for plans, one for simulations.

The CLI's tables, ``redopt tune``'s objective and ``redopt batch``'s figures
are all read from these, so each figure is computed in one place.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, ClassVar

from redopt.results import SimResult
from redopt.version import __version__


def numeric(value: Any) -> bool:
    """Whether a summary value is a number (not a bool)."""
    return isinstance(value, int | float) and not isinstance(value, bool)


@dataclass
class Summary:
    """Fields every summary has."""

    task: str
    task_file: str | None
    robot: str
    robot_file: str | None
    method: str
    params: dict[str, Any]
    status: str
    message: str
    duration_s: float | None

    def as_dict(self) -> dict[str, Any]:
        """The JSON-ready content of summary.json."""
        return asdict(self)

    def figure(self, name: str) -> float | None:
        """A numeric field by name (None if it has no value here).

        Raises:
            KeyError: No such field.
        """
        value = self.as_dict()[name]
        return float(value) if numeric(value) else None

    def numeric_fields(self) -> list[str]:
        """The names of the numeric fields, for messages."""
        return sorted(
            name
            for name, value in self.as_dict().items()
            if numeric(value) or name in self.optional_figures
        )

    @staticmethod
    def common(problem, result, task_file: Path | None) -> dict[str, Any]:
        """The fields every summary has, of ``result`` (a run of ``problem``)."""
        return {
            "task": problem.name,
            "task_file": str(task_file) if task_file else None,
            "robot": problem.robot.name,
            "robot_file": problem.robot.source,
            "method": result.method,
            "params": result.params,
            "status": str(result.status),
            "message": result.message,
            "duration_s": result.duration_s,
        }

    #: Numeric fields that may be None (an objective may still name them).
    optional_figures: ClassVar[tuple[str, ...]] = ()


def joint_labels(robot) -> list[str]:
    """Every active joint's number (the robot file's) and URDF name."""
    return [robot.joint_label(index) for index in range(robot.n)]


def _beyond_limits(problem) -> dict[str, Any]:
    """The joint acceleration and path-point limits a plan applied (none: nothing)."""
    topp = problem.topp
    figures: dict[str, Any] = {}
    if getattr(topp, "acceleration", False):
        figures.update(
            acceleration=True,
            acceleration_scale=topp.acceleration_scale,
            acceleration_max_rad_s2=topp.acceleration_limits(problem.robot).tolist(),
        )
    for name in ("path_speed", "path_acceleration"):
        if getattr(topp, name, None) is not None:
            figures[name] = getattr(topp, name)
    if getattr(topp, "torque_rate", None) is not None:
        figures["torque_rate_nm_s"] = topp.torque_rate_limits(problem.robot).tolist()
    return figures


@dataclass
class PlanSummary(Summary):
    """summary.json of a plan (a path or a point-to-point task)."""

    q0: list[float] = field(default_factory=list)
    q0_given: list[float] = field(default_factory=list)
    initial_configuration: dict[str, Any] | None = None
    q_final: list[float] | None = None
    joint_path_length_rad: float | None = None
    ds: float | None = None
    step1_wall_s: float = 0.0
    step2_wall_s: float = 0.0
    check_wall_s: float = 0.0
    max_torque_ratio: float | None = None
    max_velocity_ratio: float | None = None
    max_path_error_m: float | None = None
    max_position_excess_rad: float | None = None
    min_range_margin_rad: float | None = None
    max_orientation_error_rad: float | None = None
    minimum_duration_s: float | None = None
    max_acceleration_ratio: float | None = None
    max_path_speed_ratio: float | None = None
    max_path_acceleration_ratio: float | None = None
    max_torque_rate_ratio: float | None = None
    check_samples: int | None = None
    s_range: list[float] | None = None
    min_s_rate: float | None = None
    limits: dict[str, Any] = field(default_factory=dict)
    topp_gridpoints: int | None = None
    topp_refinement: list[list[float]] | None = None
    topp_regrid: list[list[float]] | None = None
    joint_ranges: dict[str, float] | None = None
    notes: list[str] = field(default_factory=list)
    #: The active joints in words, "joint N (URDF name)", in the order of every array.
    joints: list[str] = field(default_factory=list)
    step1_info: dict[str, Any] = field(default_factory=dict)
    collocation: dict[str, Any] | None = None
    optimum_s: float | None = None
    gap_percent: float | None = None
    two_step_s: float | None = None
    two_step_method: str | None = None
    two_step_gap_percent: float | None = None
    optimum_start: str | None = None
    redopt_version: str = __version__

    optional_figures: ClassVar[tuple[str, ...]] = (
        "duration_s",
        "max_torque_ratio",
        "max_velocity_ratio",
        "max_path_error_m",
        "joint_path_length_rad",
        "gap_percent",
    )

    @classmethod
    def of(cls, problem, result, task_file: Path | None = None) -> PlanSummary:
        """The summary of ``result``, a plan of ``problem``.

        ``gap_percent`` is t_f's excess over the path optimum's, 100 (t_f /
        t_f,opt - 1), when the optimum is known (``result.optimum_s``, or
        the task's ``check.optimum_s``). A plan that ran every scheme (a task
        without a method) gives the best two-step plan's t_f and scheme, its
        excess over the optimum (``two_step_gap_percent``) and the scheme
        whose plan the optimum came from (``optimum_start``).
        """
        check, joint_path, topp = result.check, result.joint_path, problem.topp
        optimum = result.optimum_s or getattr(problem, "optimum_s", None)
        duration = result.duration_s if str(result.status) == "ok" else None
        gap = None if not optimum or duration is None else 100.0 * (duration / optimum - 1.0)
        return cls(
            **cls.common(problem, result, task_file),
            ds=problem.ds,
            q0=(problem.q0 if result.q0 is None else result.q0).tolist(),
            q0_given=problem.q0.tolist(),
            initial_configuration=(
                None if result.initial_search is None else result.initial_search.as_dict()
            ),
            q_final=None if joint_path is None else joint_path.q[-1].tolist(),
            joint_path_length_rad=None if joint_path is None else joint_path.joint_length(),
            step1_wall_s=result.step1_wall_s,
            step2_wall_s=result.step2_wall_s,
            check_wall_s=result.check_wall_s,
            max_torque_ratio=None if check is None else check.max_torque_ratio,
            max_velocity_ratio=None if check is None else check.max_velocity_ratio,
            max_path_error_m=None if check is None else check.max_path_error_m,
            max_position_excess_rad=None if check is None else check.max_position_excess_rad,
            min_range_margin_rad=None if check is None else check.min_range_margin_rad,
            max_orientation_error_rad=None if check is None else check.max_orientation_error_rad,
            minimum_duration_s=(None if result.timing is None else result.timing.minimum_duration),
            max_acceleration_ratio=None if check is None else check.max_acceleration_ratio,
            max_path_speed_ratio=None if check is None else check.max_path_speed_ratio,
            max_path_acceleration_ratio=(
                None if check is None else check.max_path_acceleration_ratio
            ),
            max_torque_rate_ratio=None if check is None else check.max_torque_rate_ratio,
            check_samples=None if check is None else check.samples,
            s_range=None if check is None or check.s_range is None else list(check.s_range),
            min_s_rate=None if check is None else check.min_s_rate,
            limits={
                "torque": topp.torque,
                "velocity": topp.velocity,
                "position": topp.position,
                "torque_scale": topp.torque_scale,
                "velocity_scale": topp.velocity_scale,
                "torque_max_nm": topp.torque_limits(problem.robot).tolist(),
                "velocity_max_rad_s": topp.velocity_limits(problem.robot).tolist(),
                **_beyond_limits(problem),
            },
            topp_gridpoints=None if result.timing is None else len(result.timing.grid),
            topp_refinement=(
                None
                if result.timing is None or not result.timing.refinement
                else [list(step) for step in result.timing.refinement]
            ),
            topp_regrid=[list(step) for step in result.regrid] or None,
            joint_ranges=(
                asdict(problem.joint_ranges)
                if getattr(problem, "joint_ranges", None) is not None
                else None
            ),
            notes=list(getattr(result, "notes", [])),
            joints=joint_labels(problem.robot),
            step1_info={} if joint_path is None else joint_path.info,
            collocation=result.collocation,
            optimum_s=optimum,
            gap_percent=gap,
            two_step_s=result.two_step_s,
            two_step_method=result.two_step_method,
            two_step_gap_percent=(
                None
                if not optimum or result.two_step_s is None
                else 100.0 * (result.two_step_s / optimum - 1.0)
            ),
            optimum_start=(result.collocation or {}).get("winner"),
        )

    @property
    def verification(self) -> dict[str, Any]:
        """The point-to-point verification figures (empty for a path plan)."""
        return (self.collocation or {}).get("verification", {})


@dataclass
class SimSummary(Summary):
    """summary.json of a simulation."""

    kind: str = "simulate"
    stopped_at_s: float | None = None
    mean_torque_norm: float = float("nan")
    peak_torque_norm: float = float("nan")
    final_velocity_norm: float = float("nan")
    max_velocity_norm: float = float("nan")
    max_cartesian_error_m: float = float("nan")
    final_cartesian_error_m: float = float("nan")
    max_orientation_error_rad: float | None = None
    simulated_s: float = float("nan")
    wall_s: float = 0.0
    real_time_factor: float = 0.0
    max_position_violation_rad: float | None = None
    max_velocity_ratio: float | None = None
    max_torque_ratio: float | None = None
    final_joint_velocity: list[float] | None = None
    limits: dict[str, Any] | None = None
    check: dict[str, Any] | None = None
    q0: list[float] | None = None
    start: dict[str, Any] | None = None
    notes: list[str] = field(default_factory=list)
    #: The active joints in words, "joint N (URDF name)", in the order of every array.
    joints: list[str] = field(default_factory=list)
    redopt_version: str = __version__

    optional_figures: ClassVar[tuple[str, ...]] = (
        "max_position_violation_rad",
        "max_velocity_ratio",
        "max_torque_ratio",
    )

    @classmethod
    def of(cls, problem, result, task_file: Path | None = None) -> SimSummary:
        """The summary of ``result``, a simulation of ``problem``."""
        check = result.check
        limits = problem.robot.limits
        applied = getattr(problem, "limits", None)
        figures = {}
        if check is not None:
            figures = {
                "max_position_violation_rad": check.max_position_violation_rad,
                "max_velocity_ratio": check.max_velocity_ratio,
                "max_torque_ratio": check.max_torque_ratio,
                "final_joint_velocity": check.final_joint_velocity,
                "check": {
                    "worst_position": check.worst_position,
                    "worst_velocity": check.worst_velocity,
                    "worst_torque": check.worst_torque,
                    "tolerance": check.tolerance,
                    "violations": check.violations,
                },
            }
        return cls(
            **cls.common(problem, result, task_file),
            stopped_at_s=result.stopped_at_s,
            **result.indices(),
            **figures,
            q0=[float(v) for v in problem.q0],
            start=None if getattr(problem, "start", None) is None else problem.start.as_dict(),
            notes=list(getattr(problem, "notes", ())),
            joints=joint_labels(problem.robot),
            limits={
                "position": None if applied is None else applied.position,
                "velocity": None if applied is None else applied.velocity,
                "torque": None if applied is None else applied.torque,
                # A continuous joint has no range: null (JSON has no infinity).
                "position_lower_rad": finite_or_none(limits.position_lower),
                "position_upper_rad": finite_or_none(limits.position_upper),
                "velocity_rad_s": (
                    limits.velocity * (1.0 if applied is None else applied.velocity_scale)
                ).tolist(),
                "torque_nm": (
                    limits.torque * (1.0 if applied is None else applied.torque_scale)
                ).tolist(),
            },
        )

    def as_dict(self) -> dict[str, Any]:
        """The JSON-ready content of summary.json, in the order it was always written."""
        data = asdict(self)
        order = ["task", "task_file", "kind", "robot", "robot_file", "method", "status"]
        order += ["message", "stopped_at_s", "duration_s", "params"]
        return {key: data[key] for key in order} | {
            key: value for key, value in data.items() if key not in order
        }


def finite_or_none(values) -> list[float | None]:
    """The values as a list, with None for infinite ones (JSON has no infinity)."""
    return [float(v) if math.isfinite(v) else None for v in values]


def summarize(problem: Any, result: Any, task_file: Path | str | None = None) -> Summary:
    """The typed summary (summary.json) of a plan or a simulation of ``problem``."""
    kind = SimSummary if isinstance(result, SimResult) else PlanSummary
    return kind.of(problem, result, None if task_file is None else Path(task_file))
