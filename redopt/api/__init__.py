"""The Python API: what the command line calls, for scripts and notebooks.

    import redopt

    problem = redopt.load_task("tasks/thesis/ch2_3r_line.yaml", {"planner.method": "wpv"})
    result = redopt.plan(problem)
    print(result.status, result.duration_s)

Every function returns typed results (:class:`~redopt.results.PlanResult`,
:class:`~redopt.results.SimResult`, ...) and reports expected failures as a
status; bad input raises :class:`~redopt.errors.InputError`. See docs/api.md.
"""

from redopt.api.files import (
    check_export,
    check_out,
    check_out_file,
    draw,
    export_plan,
    export_text,
    files_in,
    optimum_of,
    summarize,
    track_plan,
    write,
    write_text_file,
)
from redopt.api.runs import (
    batch,
    compare,
    missing_expected,
    plan,
    simulate,
    simulate_all,
    tune,
    write_batch,
)
from redopt.api.tasks import (
    MAX_ANGLE_RAD,
    describe_file,
    expect,
    inspect,
    load_robot,
    load_task,
    parse_grid,
    read_expected,
    read_task,
    robot_from_model,
    robot_from_urdf,
    schema_text,
    tune_block,
    unused_overrides,
)

__all__ = [
    "MAX_ANGLE_RAD",
    "batch",
    "check_export",
    "check_out",
    "check_out_file",
    "compare",
    "describe_file",
    "draw",
    "expect",
    "export_plan",
    "export_text",
    "files_in",
    "inspect",
    "load_robot",
    "load_task",
    "missing_expected",
    "optimum_of",
    "parse_grid",
    "plan",
    "read_expected",
    "read_task",
    "robot_from_model",
    "robot_from_urdf",
    "schema_text",
    "simulate",
    "simulate_all",
    "summarize",
    "track_plan",
    "tune",
    "tune_block",
    "unused_overrides",
    "write",
    "write_batch",
    "write_text_file",
]
