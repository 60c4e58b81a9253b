"""`redopt tune`: a staged, parallel, resumable grid over task fields (§2.4)."""

from __future__ import annotations

import time
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from redopt.cli.common import (
    JsonOption,
    PlotOption,
    QuietOption,
    SetOption,
    VerboseOption,
    console,
    emit,
    interrupted,
    note,
    out_option,
    plot,
    progress_bars,
    reported,
    results_in,
    table,
)
from redopt.errors import TuneFailure


class BackendName(StrEnum):
    """Where evaluations run."""

    local = "local"
    dask = "dask"


@reported
def tune(
    context: typer.Context,
    task: Annotated[Path, typer.Argument(metavar="TASK", help="Task file (plan or simulation).")],
    grid: Annotated[
        list[str] | None,
        typer.Option(
            "--grid",
            "-g",
            metavar="KEY=SPEC",
            help="KEY=SPEC: a task field and its values: a,b,c | start:stop:step | "
            "log:start:stop:count. Several --grid make one stage (their product).",
        ),
    ] = None,
    stage: Annotated[
        list[str] | None,
        typer.Option(
            "--stage",
            metavar='"KEY=SPEC ..."',
            help='One stage as "KEY=SPEC KEY=SPEC"; stages run in order, each fixing '
            "the best values of the ones before.",
        ),
    ] = None,
    method: Annotated[
        str | None,
        typer.Option("--method", "-m", metavar="METHOD", help="Planner method or controller."),
    ] = None,
    objective: Annotated[
        str | None,
        typer.Option(
            "--objective",
            metavar="FIELD",
            help="Numeric summary field to minimize \\[default: duration_s for plans, "
            "mean_torque_norm for simulations]; gap: a path plan's gap to the path optimum "
            "[%], planned once first unless check.optimum_s is set.",
        ),
    ] = None,
    jobs: Annotated[
        int | None,
        typer.Option(
            "--jobs", "-j", min=1, metavar="N", help="Parallel evaluations \\[default: cores]."
        ),
    ] = None,
    set_: SetOption = None,
    out: out_option("<task output>/tune") = None,
    backend: Annotated[
        BackendName,
        typer.Option(
            "--backend", metavar="local|dask", help="local (processes) or dask (a cluster)."
        ),
    ] = BackendName.local,
    scheduler: Annotated[
        str | None,
        typer.Option(
            "--scheduler", metavar="ADDRESS", help="Dask scheduler address (with --backend dask)."
        ),
    ] = None,
    plot_figures: PlotOption = False,
    max_points: Annotated[
        int | None,
        typer.Option(
            "--max-points",
            min=1,
            metavar="N",
            help="Allow a grid of more points \\[default: 100000].",
        ),
    ] = None,
    sampler: Annotated[
        str,
        typer.Option(
            "--sampler",
            metavar="grid|tpe|random",
            help="grid (every point, staged), or tpe / random: --trials points of the "
            "same fields, each stage one study, with Optuna (pip install 'redopt\\[tune]').",
            autocompletion=lambda: ["grid", "tpe", "random"],
        ),
    ] = "grid",
    trials: Annotated[
        int | None,
        typer.Option("--trials", "-n", metavar="N", help="Evaluations the study holds when done."),
    ] = None,
    storage: Annotated[
        str | None,
        typer.Option(
            "--storage",
            metavar="URL",
            help="Optuna storage; an RDB URL shares the study between machines "
            "\\[default: sqlite:///<out>/study.db].",
        ),
    ] = None,
    seed: Annotated[
        int | None, typer.Option("--seed", metavar="N", help="The sampler's seed.")
    ] = None,
    study: Annotated[
        str | None,
        typer.Option(
            "--study", metavar="NAME", help="Study name \\[default: <task name>-<sampler>]."
        ),
    ] = None,
    quiet: QuietOption = False,
    verbose: VerboseOption = False,
    json_out: JsonOption = False,
) -> None:
    """Grid search over task fields (§2.4): parallel, resumable, staged; or TPE / random."""
    from redopt import api

    source = api.read_task(task)
    stages = [[api.parse_grid(text) for text in grid]] if grid else []
    stages += [[api.parse_grid(item) for item in text.split()] for text in stage or []]
    if not stages:
        stages, method_of_task, objective_of_task = api.tune_block(source)
        method, objective = method or method_of_task, objective or objective_of_task
    source = source.with_overrides(set_).with_method(method)
    folder = out if out is not None else source.output_folder() / "tune"
    try:
        with _StageBars() as (bar, show):
            result = api.tune(
                source,
                stages,
                folder,
                backend.value,
                jobs,
                scheduler,
                objective,
                show,
                max_points,
                sampler,
                trials,
                storage,
                seed,
                study,
            )
    except KeyboardInterrupt as exc:
        interrupted(
            exc,
            f"the finished evaluations are in {escape(str(folder))}/grid.csv"
            + (" and the study's storage" if sampler != "grid" else "")
            + "; run the same command again to resume.",
        )
    if plot_figures:
        plot(result.folder)
    shown = table(
        f"{source.name}: best {result.objective}",
        [("stage", "right"), ("values", "left"), (result.objective, "right")],
    )
    for number, row in enumerate(result.stage_best, start=1):
        values = "-" if row is None else ", ".join(_setting(k, v) for k, v in row["values"].items())
        shown.add_row(str(number), escape(values), "-" if row is None else f"{row['value']:.6g}")
    console.print(shown)
    console.print(f"{result.evaluated} evaluated, {result.skipped} already in grid.csv")
    if result.info:
        console.print(
            f"study {escape(result.info['study'])} in {escape(result.info['storage'])}",
            soft_wrap=True,
        )
    for warning in result.warnings:
        note(warning)
    results_in(result.folder)
    emit(
        {
            "task": source.name,
            "objective": result.objective,
            "best": result.best,
            "stage_best": result.stage_best,
            "evaluated": result.evaluated,
            "skipped": result.skipped,
            "warnings": result.warnings,
            "folder": str(result.folder),
            **result.info,
        }
    )
    if result.best is None:
        raise TuneFailure(
            f"No evaluation of the grid was feasible ({result.statuses}); see grid.csv for "
            "each row."
        )


def _setting(key: str, value) -> str:
    return f"{key}={value:g}" if isinstance(value, float) else f"{key}={value}"


class _StageBars:
    """A progress bar per stage, and the callback that moves it."""

    def __enter__(self):
        self.progress = progress_bars(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[rate]}"),
            TimeElapsedColumn(),
            TextColumn("ETA"),
            TimeRemainingColumn(),
            TextColumn("best {task.fields[best]}"),
        )
        self.progress.__enter__()
        self.bars, self.started = {}, {}
        return self.progress, self.show

    def __exit__(self, *exc_info):
        return self.progress.__exit__(*exc_info)

    def show(self, state) -> None:
        if state.stage not in self.bars:
            self.bars[state.stage] = self.progress.add_task(
                f"stage {state.stage}/{state.stages}", total=state.total, rate="", best="-"
            )
            self.started[state.stage] = (time.perf_counter(), state.done)
        clock, first = self.started[state.stage]
        elapsed = time.perf_counter() - clock
        rate = (state.done - first) / elapsed if elapsed > 0 else 0.0
        best = "-" if state.best is None else f"{state.best:.6g}"
        self.progress.update(
            self.bars[state.stage], completed=state.done, rate=f"{rate:.1f}/s", best=best
        )
