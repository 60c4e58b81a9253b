"""Start-up: `redopt validate` and `redopt --version` beyond a bare Python.

Run: python benchmarks/startup.py [--repeat 9]. Each command runs in a new
process, interleaved with ``python -c pass``, with a Python that imports
only the CLI's libraries (numpy, pydantic, yaml, typer, rich.console), and
with the same libraries doing the least a validation does (one small
pydantic model, one Typer command, one Rich line), so that the machine's
load falls on all alike; the medians and their differences from the bare
Python are printed. The two library rows are the floor a validation built
on them stands on: this machine's speed varies by a factor of up to 1.5
from one minute to the next, and they show by how much it moved. Target for
``redopt validate tasks/thesis/ch2_3r_line.yaml``: under 0.4 s beyond the
bare Python. Measure in the install the README makes (``pip install .``): an
editable install adds its import hook (some 25 ms).
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FLOOR = "import numpy, pydantic, yaml, typer, rich.console"
#: The same libraries doing the least a validation does: one small model
#: validated, in one Typer command with a path argument, printed by Rich.
STACK = """
import sys
from pathlib import Path
from typing import Annotated
import numpy as np, typer, yaml
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat
from rich.console import Console

class Spec(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(pattern=r"^\\w+$")
    ds: PositiveFloat = Field(default=0.001, le=0.5)

app = typer.Typer()

@app.command()
def validate(file: Annotated[Path, typer.Argument()], quiet: bool = False) -> None:
    data = yaml.safe_load(file.read_text())
    spec = Spec.model_validate({"name": data["name"], "ds": data["planner"]["ds"]})
    Console().print(f"{file}: valid {spec.name}, {np.float64(spec.ds)}")

@app.callback()
def main() -> None:
    pass

app()
"""


def _redopt() -> list[str]:
    script = Path(sys.executable).parent / "redopt"
    found = script if script.is_file() else shutil.which("redopt")
    return [str(found)] if found else [sys.executable, "-m", "redopt"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=9)
    repeat = parser.parse_args().repeat
    redopt = _redopt()
    commands = {
        "python -c pass": [sys.executable, "-c", "pass"],
        "libraries alone": [sys.executable, "-c", FLOOR],
        "libraries, one model, one command": [
            sys.executable,
            "-c",
            STACK,
            "validate",
            "tasks/thesis/ch2_3r_line.yaml",
        ],
        "redopt --version": [*redopt, "--version"],
        "redopt validate ch2_3r_line": [*redopt, "validate", "tasks/thesis/ch2_3r_line.yaml"],
        "redopt validate xarm7_line (URDF)": [
            *redopt,
            "validate",
            "tasks/examples/xarm7_line.yaml",
        ],
    }
    for name, command in list(commands.items()):  # warm the file cache and the bytecode
        if subprocess.run(command, capture_output=True, cwd=ROOT).returncode != 0:
            print(f"{name}: left out (it needs pip install '.[robots]')")
            del commands[name]
    times: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(repeat):
        for name, command in commands.items():
            start = time.perf_counter()
            subprocess.run(command, capture_output=True, check=True, cwd=ROOT)
            times[name].append(time.perf_counter() - start)
    medians = {name: statistics.median(values) for name, values in times.items()}
    bare = medians["python -c pass"]
    print(f"median of {repeat}, interleaved ({' '.join(redopt)})")
    print(f"{'command':36s} {'wall [s]':>9s} {'beyond bare python [s]':>23s}")
    for name, value in medians.items():
        print(f"{name:36s} {value:9.3f} {value - bare:23.3f}")
    beyond = medians["redopt validate ch2_3r_line"] - bare
    print(f"validate ch2_3r_line beyond bare python: {beyond:.3f} s (target < 0.4 s)")


if __name__ == "__main__":
    main()
