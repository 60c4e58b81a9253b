"""Command-line interface: load, call one library function, write.

Exit codes: 0 success; 2 bad input (files, fields, values, options);
3 the plan is infeasible, singular, or fails its independent check, or a
simulation diverged or lost rank;
1 an unexpected internal error (run with --debug for the traceback).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from redopt import __version__
from redopt.errors import InputError, PlanFailure, RedoptError

app = typer.Typer(
    name="redopt",
    help="Optimal redundancy control of robot manipulators: minimum-time planning "
    "along Cartesian paths (PGV, WPV, ACC + TOPP-RA), global point-to-point minimum "
    "time (collocation), and torque-control simulation (MTN, MTND, MBP, MBPD).",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
)
#: Options several commands share.
PlotOption = Annotated[
    bool, typer.Option("--plot", help="Also draw the figures and index.html in the result folder.")
]
SetOption = Annotated[
    list[str] | None,
    typer.Option("--set", "-s", help="Override a task field: KEY=VALUE (read as YAML)."),
]

console = Console()
error_console = Console(stderr=True)
_state = {"debug": False}


def _version(value: bool) -> None:
    if value:
        console.print(f"redopt {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Print version.")
    ] = False,
    debug: Annotated[bool, typer.Option("--debug", help="Show tracebacks of errors.")] = False,
) -> None:
    _state["debug"] = debug


def _fail(exc: Exception) -> None:
    """Print an error as one paragraph and exit with its code."""
    if _state["debug"]:
        raise exc
    if isinstance(exc, RedoptError):
        error_console.print(
            f"[bold red]error:[/] {escape(str(exc))}", highlight=False, soft_wrap=True
        )
        raise typer.Exit(exc.exit_code)
    error_console.print(
        f"[bold red]internal error:[/] {type(exc).__name__}: {escape(str(exc))}. "
        "Run again with --debug for the traceback, and report it.",
        highlight=False,
        soft_wrap=True,
    )
    raise typer.Exit(1)


def _format(value: float | None, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def _ratio(value: float | None, applied: bool) -> str:
    return _format(value, ".4f") + ("" if applied or value is None else " (not applied)")


def _compact(value) -> str:
    """A parameter for the summary table: a list of equal values as one number."""
    if isinstance(value, list) and value and all(v == value[0] for v in value):
        value = value[0]
    return format(value, "g") if isinstance(value, float) else str(value)


@app.command()
def plan(
    task: Annotated[Path, typer.Argument(help="Task file (YAML).")],
    method: Annotated[
        str | None,
        typer.Option("--method", "-m", help="Method: pgv, wpv, acc, or collocation (goal tasks)."),
    ] = None,
    set_: Annotated[
        list[str] | None,
        typer.Option("--set", "-s", help="Override a task field: KEY=VALUE, e.g. planner.delta=0."),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option("--out", "-o", help="Result folder [default: <task output>/<method>]."),
    ] = None,
    plot_figures: PlotOption = False,
) -> None:
    """Plan the minimum-time motion along the task's Cartesian path."""
    from redopt.config import load_task
    from redopt.output import write_plan
    from redopt.planner import plan as make_plan
    from redopt.results import PlanStatus

    try:
        task_file, problem = load_task(task, set_ or [], method)
        unused = _unused_overrides(problem.method, set_ or [])
        if unused:
            error_console.print(
                f"note: {', '.join(unused)} set on the command line but not used by "
                f"{problem.method}.",
                highlight=False,
            )
        with console.status(f"planning {problem.name} with {problem.method} ...") as status:
            result = make_plan(problem, lambda text: status.console.print(escape(text)))
        folder = out if out is not None else task_file.output_folder() / problem.method
        write_plan(folder, problem, result, task)
        if plot_figures:
            _plot(folder)
    except Exception as exc:  # noqa: BLE001 - every error is reported, never a traceback
        _fail(exc)
        return

    check = result.check
    table = Table(title=f"{problem.name}: {problem.robot.name}, {problem.method}")
    table.add_column("figure")
    table.add_column("value", justify="right")
    parameters = ", ".join(f"{key}={_compact(value)}" for key, value in result.params.items())
    rows = [
        ("status", str(result.status)),
        ("parameters", parameters),
        ("minimum time t_f [s]", _format(result.duration_s, ".4f")),
        ("step 1 wall time [s]", f"{result.step1_wall_s:.3f}"),
        ("step 2 wall time [s]", f"{result.step2_wall_s:.3f}"),
        ("max |tau_i| / tau_i,max", _ratio(check and check.max_torque_ratio, problem.topp.torque)),
        (
            "max |qd_i| / qd_i,max",
            _ratio(check and check.max_velocity_ratio, problem.topp.velocity),
        ),
        ("max path error [m]", _format(check and check.max_path_error_m, ".2e")),
    ]
    if problem.method == "collocation":
        verification = (result.collocation or {}).get("verification", {})
        rows[3] = ("solve wall time [s]", f"{result.step2_wall_s:.3f}")
        rows[4] = (
            "TOPP on the optimal path [s]",
            _format(verification.get("topp_duration_s"), ".4f"),
        )
        rows[7] = ("terminal error", _format(verification.get("terminal_error"), ".2e"))
    for name, value in rows:
        table.add_row(escape(name), escape(value))
    console.print(table)
    console.print(f"results in {escape(str(folder))}")
    if result.status is not PlanStatus.OK:
        _fail(PlanFailure(result.message))


def _unused_overrides(method: str, overrides: list[str]) -> list[str]:
    """Planner parameters set with --set that the chosen method ignores."""
    from redopt.config.task import METHOD_FIELDS

    shared = {"method", "ds", "min_singular_value", method}
    unused = []
    for text in overrides:
        key = text.partition("=")[0].strip()
        section, _, name = key.partition(".")
        first = name.partition(".")[0]  # planner.gamma, or planner.acc.gamma
        if section == "planner" and first not in shared and first not in METHOD_FIELDS[method]:
            unused.append(key)
    return unused


@app.command()
def compare(
    task: Annotated[Path, typer.Argument(help="Point-to-point task (goal, collocation).")],
    set_: SetOption = None,
    out: Annotated[
        Path | None,
        typer.Option("--out", "-o", help="Result folder [default: <task output>/compare]."),
    ] = None,
    plot_figures: PlotOption = False,
) -> None:
    """Fig. 2.3: global minimum time by collocation vs PGV, WPV, ACC on its path."""
    from redopt.compare import compare as run_compare
    from redopt.config import load_task
    from redopt.output import atomic_folder, write_comparison

    try:
        task_file, _ = load_task(task, set_ or [], "collocation")
        folder = out if out is not None else task_file.output_folder() / "compare"
        with atomic_folder(folder) as staging:
            with console.status(f"comparing {task_file.name} ...") as status:
                comparison = run_compare(
                    task, set_ or [], staging, lambda text: status.console.print(escape(text))
                )
            write_comparison(staging, comparison, task)
        rows = comparison.rows()
        if plot_figures:
            _plot(folder)
    except Exception as exc:  # noqa: BLE001
        _fail(exc)
        return
    table = Table(title=f"{task_file.name}: global optimum vs two-step methods (Fig. 2.3)")
    for column in ("method", "status", "t_f [s]", "above optimum [%]"):
        table.add_column(escape(column), justify="right")
    for row in rows:
        above = row["above_optimum_percent"]
        table.add_row(
            row["method"],
            row["status"],
            _format(row["duration_s"], ".4f"),
            "-" if above is None else f"{above:+.1f}",
        )
    console.print(table)
    console.print(f"results in {escape(str(folder))}")
    if comparison.collocation.status != "ok":
        _fail(PlanFailure(comparison.collocation.message))


def _simulation_table(title: str, results: dict) -> Table:
    table = Table(
        title=title,
        caption=escape(
            "tau: torque norm ||tau|| [Nm]; qd: joint velocity norm ||qd|| [rad/s]; "
            "error: Cartesian error [m]; RTF: simulated s per wall s"
        ),
    )
    columns = (
        "method",
        "status",
        "mean tau",
        "peak tau",
        "final qd",
        "max qd",
        "max error",
        "RTF",
    )
    for column in columns:
        table.add_column(escape(column), justify="right")
    for method, result in results.items():
        figures = result.indices()
        table.add_row(
            method,
            str(result.status),
            f"{figures['mean_torque_norm']:.4f}",
            f"{figures['peak_torque_norm']:.4f}",
            f"{figures['final_velocity_norm']:.4f}",
            f"{figures['max_velocity_norm']:.4f}",
            f"{figures['max_cartesian_error_m']:.2e}",
            f"{figures['real_time_factor']:.1f}",
        )
    return table


@app.command()
def simulate(
    task: Annotated[Path, typer.Argument(help="Simulation task file (YAML, with 'simulation').")],
    method: Annotated[
        str | None,
        typer.Option("--method", "-m", help="Controller: mtn, mtnd, mbp or mbpd."),
    ] = None,
    set_: Annotated[
        list[str] | None,
        typer.Option(
            "--set", "-s", help="Override a task field: KEY=VALUE, e.g. simulation.mbp.T=0.05."
        ),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option(
            "--out", "-o", help="Result folder [default: <task output>/<method> or /compare]."
        ),
    ] = None,
    compare_all: Annotated[
        bool, typer.Option("--compare", help="Run MTN, MTND, MBP and MBPD and print one table.")
    ] = False,
    plot_figures: PlotOption = False,
) -> None:
    """Simulate torque control along the task's timed Cartesian path (Chapter 3)."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    from redopt.config import load_simulation
    from redopt.output import write_simulation, write_simulation_comparison
    from redopt.results import SimStatus
    from redopt.simulation import METHODS, run_simulation

    try:
        if compare_all and method is not None:
            raise InputError("--compare runs every method: leave out --method.")
        task_file, problem = load_simulation(task, set_ or [], method)
        methods = METHODS if compare_all else (problem.method,)
        results = {}
        with Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            TextColumn("{task.percentage:>3.0f} %"),
            TimeRemainingColumn(),
            console=error_console,
            transient=True,
        ) as bar:
            for name in methods:
                job = bar.add_task(f"{problem.name}: {name}", total=1.0)
                results[name] = run_simulation(
                    problem, name, lambda done, job=job: bar.update(job, completed=done)
                )
                bar.update(job, completed=1.0)
        if compare_all:
            folder = out if out is not None else task_file.output_folder() / "compare"
            write_simulation_comparison(folder, problem, results, task)
        else:
            folder = out if out is not None else task_file.output_folder() / problem.method
            write_simulation(folder, problem, results[problem.method], task)
        if plot_figures:
            _plot(folder)
    except Exception as exc:  # noqa: BLE001
        _fail(exc)
        return
    title = f"{problem.name}: {problem.robot.name}, t_f = {problem.law.duration:.4f} s"
    console.print(_simulation_table(title, results))
    console.print(f"results in {escape(str(folder))}")
    failed = [(name, r) for name, r in results.items() if r.status is not SimStatus.OK]
    if failed:
        _fail(PlanFailure("; ".join(f"{name} {r.status}: {r.message}" for name, r in failed) + "."))


@app.command()
def tune(
    task: Annotated[Path, typer.Argument(help="Task file (plan or simulation).")],
    grid: Annotated[
        list[str] | None,
        typer.Option(
            "--grid",
            "-g",
            help="KEY=SPEC: a task field and its values: a,b,c | start:stop:step | "
            "log:start:stop:count. Several --grid make one stage (their product).",
        ),
    ] = None,
    stage: Annotated[
        list[str] | None,
        typer.Option(
            "--stage",
            help='One stage as "KEY=SPEC KEY=SPEC"; stages run in order, each fixing '
            "the best values of the ones before.",
        ),
    ] = None,
    method: Annotated[
        str | None, typer.Option("--method", "-m", help="Method or controller.")
    ] = None,
    objective: Annotated[
        str | None,
        typer.Option(
            "--objective",
            help="Numeric summary field to minimize [default: duration_s for plans, "
            "mean_torque_norm for simulations].",
        ),
    ] = None,
    jobs: Annotated[
        int | None,
        typer.Option("--jobs", "-j", min=1, help="Parallel evaluations [default: cores]."),
    ] = None,
    set_: SetOption = None,
    out: Annotated[
        Path | None, typer.Option("--out", "-o", help="Folder [default: <task output>/tune].")
    ] = None,
    backend: Annotated[
        str, typer.Option("--backend", help="local (processes) or dask (an existing cluster).")
    ] = "local",
    scheduler: Annotated[
        str | None,
        typer.Option("--scheduler", help="Dask scheduler address (with --backend dask)."),
    ] = None,
    plot_figures: PlotOption = False,
) -> None:
    """Grid search over task fields (§2.4): parallel, resumable, staged."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from redopt.config.loader import read_task_data
    from redopt.tuning import Backend, default_jobs, parse_grid_option, stages_from_task
    from redopt.tuning import tune as run_tune

    try:
        stages = []
        if grid:
            stages.append([parse_grid_option(text) for text in grid])
        for text in stage or []:
            stages.append([parse_grid_option(item) for item in text.split()])
        task_method, task_objective = None, None
        if not stages:
            stages, task_method, task_objective = stages_from_task(task)
        data = read_task_data(task)
        name = data.get("name", task.stem)
        folder = out if out is not None else Path(data.get("output") or f"results/{name}") / "tune"
        settings = Backend(backend, jobs or default_jobs(), scheduler)
        with Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[rate]}"),
            TimeElapsedColumn(),
            TextColumn("ETA"),
            TimeRemainingColumn(),
            TextColumn("best {task.fields[best]}"),
            console=error_console,
        ) as bar:
            jobs_bar = {}
            started = {}

            def show(state) -> None:
                import time

                if state.stage not in jobs_bar:
                    jobs_bar[state.stage] = bar.add_task(
                        f"stage {state.stage}/{state.stages}", total=state.total, rate="", best="-"
                    )
                    started[state.stage] = (time.perf_counter(), state.done)
                clock, first = started[state.stage]
                elapsed = time.perf_counter() - clock
                rate = (state.done - first) / elapsed if elapsed > 0 else 0.0
                best = "-" if state.best is None else f"{state.best:.6g}"
                bar.update(
                    jobs_bar[state.stage], completed=state.done, rate=f"{rate:.1f}/s", best=best
                )

            result = run_tune(
                task,
                stages,
                folder,
                settings,
                method or task_method,
                objective or task_objective,
                set_ or [],
                show,
            )
        if plot_figures:
            _plot(result.folder)
    except KeyboardInterrupt:
        error_console.print(
            f"interrupted: the finished evaluations are in {escape(str(folder))}/grid.csv; "
            "run the same command again to resume."
        )
        raise typer.Exit(130) from None
    except Exception as exc:  # noqa: BLE001
        _fail(exc)
        return
    table = Table(title=f"{name}: best {result.objective}")
    table.add_column("stage", justify="right")
    table.add_column("values")
    table.add_column(escape(result.objective), justify="right")
    for number, row in enumerate(result.stage_best, start=1):
        values = (
            "-"
            if row is None
            else ", ".join(
                f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                for k, v in row["values"].items()
            )
        )
        table.add_row(str(number), escape(values), "-" if row is None else f"{row['value']:.6g}")
    console.print(table)
    console.print(
        f"{result.evaluated} evaluated, {result.skipped} already in grid.csv; "
        f"results in {escape(str(result.folder))}"
    )
    if result.best is None:
        from collections import Counter

        rows = _grid_rows(result.folder)
        counts = Counter(row["status"] for row in rows)
        sample = next((row["message"] for row in rows if row["message"]), "")
        _fail(
            PlanFailure(
                "No evaluation of the grid was feasible ("
                + ", ".join(f"{n} {status}" for status, n in counts.most_common())
                + (f"; for example: {sample}" if sample else "")
                + "); see grid.csv for each row."
            )
        )


def _grid_rows(folder: Path) -> list[dict[str, str]]:
    import csv

    with (Path(folder) / "grid.csv").open() as handle:
        return list(csv.DictReader(handle))


@app.command()
def batch(
    paths: Annotated[
        list[Path], typer.Argument(help="Task files or folders (searched recursively).")
    ],
    expect: Annotated[
        Path | None,
        typer.Option(
            "--expect", help="JSON of expected figures per task name; exit 1 on a regression."
        ),
    ] = None,
    out: Annotated[
        Path, typer.Option("--out", "-o", help="Folder for batch.csv and batch.json.")
    ] = Path("results/batch"),
    jobs: Annotated[
        int | None, typer.Option("--jobs", "-j", min=1, help="Parallel tasks [default: cores].")
    ] = None,
    write_expected: Annotated[
        Path | None,
        typer.Option(
            "--write-expected", help="Write the figures measured as an expectations file."
        ),
    ] = None,
) -> None:
    """Run every task found (plan or simulate, by its kind) and check regressions."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from redopt.tuning import Backend, default_jobs
    from redopt.tuning.batch import (
        expectations_from,
        find_tasks,
        read_expected,
        run_batch,
        write_batch,
    )

    try:
        tasks = find_tasks(paths)
        if not tasks:
            raise InputError(f"no task files in {', '.join(str(p) for p in paths)}.")
        expected = read_expected(expect) if expect is not None else None
        with Progress(
            TextColumn("batch"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            TextColumn("{task.fields[last]}"),
            console=error_console,
        ) as bar:
            job = bar.add_task("batch", total=len(tasks), last="")
            rows = run_batch(
                tasks,
                Backend("local", jobs or default_jobs()),
                expected,
                lambda row: bar.update(job, advance=1, last=f"{row.name}: {row.status}"),
            )
        write_batch(out, rows)
        if write_expected is not None:
            import json

            from redopt.output import atomic_file

            atomic_file(write_expected, json.dumps(expectations_from(rows), indent=2) + "\n")
    except Exception as exc:  # noqa: BLE001
        _fail(exc)
        return
    table = Table(title=f"batch: {len(rows)} tasks")
    for column in ("task", "status", "figure", "wall [s]", "check"):
        justify = "right" if column in ("figure", "wall [s]") else "left"
        # Fold long names and figures onto two lines rather than cut them.
        table.add_column(escape(column), justify=justify, overflow="fold")
    for row in rows:
        key = "duration_s" if row.kind == "plan" else "mean_torque_norm"
        value = row.figures.get(key)
        if expected is None:
            check = ""
        elif row.name not in expected:
            check = "no expectation"
        else:
            check = (
                "REGRESSION: " + "; ".join(row.regressions) if row.regressions else "as expected"
            )
        table.add_row(
            escape(row.name),
            row.status,
            "-" if value is None else f"{key}={value:.6g}",
            f"{row.wall_s:.2f}",
            escape(check),
        )
    console.print(table)
    console.print(f"results in {escape(str(out))}")
    if expected is not None:
        failed = [row for row in rows if row.regressions]
        if failed:
            error_console.print(
                "[bold red]regression:[/] "
                + escape("; ".join(f"{r.name}: {', '.join(r.regressions)}" for r in failed)),
                highlight=False,
                soft_wrap=True,
            )
            raise typer.Exit(1)
    elif any(row.status != "ok" for row in rows):
        bad = ", ".join(f"{r.name} ({r.status})" for r in rows if r.status != "ok")
        _fail(PlanFailure(f"not every task succeeded: {bad}."))


def _plot(folder: Path) -> None:
    from redopt.figures import plot_folder

    plot_folder(folder)
    figures = len(list(Path(folder).rglob("*.png")))
    noun = "figure" if figures == 1 else "figures"
    console.print(f"{figures} {noun}, shown by {escape(str(folder))}/index.html")


@app.command()
def plot(
    folder: Annotated[Path, typer.Argument(help="A result folder written by redopt.")],
) -> None:
    """Draw the figures of a result folder (PNG) and its index.html."""
    try:
        _plot(folder)
    except Exception as exc:  # noqa: BLE001
        _fail(exc)


@app.command()
def validate(
    file: Annotated[Path, typer.Argument(help="Task or robot file (YAML).")],
) -> None:
    """Check a task or robot file against its schema, and its robot and start point."""
    from redopt.config import load_robot, load_simulation, load_task, task_kind
    from redopt.config.loader import read_yaml

    try:
        if "kinematics" in read_yaml(file):
            robot = load_robot(file)
            console.print(
                f"{file}: valid robot file: {robot.name}, {robot.n} active joints, "
                f"task {robot.task} (m = {robot.m})."
            )
        elif task_kind(file) == "simulate":
            _, sim = load_simulation(file)
            console.print(
                f"{file}: valid simulation task file: {sim.name} on {sim.robot.name} "
                f"(n = {sim.robot.n}, m = {sim.robot.m}), method {sim.method}, "
                f"t_f = {sim.law.duration:.4f} s."
            )
        else:
            _, problem = load_task(file)
            console.print(
                f"{file}: valid task file: {problem.name} on {problem.robot.name} "
                f"(n = {problem.robot.n}, m = {problem.robot.m}), method {problem.method}."
            )
    except Exception as exc:  # noqa: BLE001
        _fail(exc)


def main() -> None:
    """Console-script entry point."""
    try:
        app()
    except Exception as exc:  # noqa: BLE001 - e.g. a broken install failing at import
        try:
            _fail(exc)
        except typer.Exit as exit_:
            sys.exit(exit_.exit_code)
