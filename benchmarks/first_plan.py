"""The first plan on a new robot, and step 1 against step 2 in new processes.

Run: python benchmarks/first_plan.py [--repeat N]. Two figures, each from
whole ``redopt plan ... --json`` commands in new processes:

1. A 7-joint arm's first ACC plan with an empty cache (a fresh
   REDOPT_CACHE_DIR, the default REDOPT_COMPILE=auto: step 1 runs in
   CasADi's virtual machine while the compiler builds in the background),
   then, once the background build is done, the same plan with the cache
   warm (the compiled step): the wall times, their difference (target <= 3 s)
   and step 1's time in each.
2. With the cache warm, step 1 and step 2 of each scheme on the UR10 and
   LWR lines (median of --repeat new processes; target step 1 <= 2 x step 2).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FIRST = [
    ("xarm7_pose_line (xArm 7, n = 7)", ROOT / "tasks" / "examples" / "xarm7_pose_line.yaml"),
]
LINES = [ROOT / "tasks" / "thesis" / f"{name}.yaml" for name in ("ch2_ur10_line", "ch2_lwr_line")]


def run(task: Path, method: str, cache: str, out: str) -> tuple[float, dict]:
    """Wall time [s] of one ``redopt plan`` command, and its summary."""
    environment = {**os.environ, "REDOPT_CACHE_DIR": cache}
    environment.pop("REDOPT_COMPILE", None)
    start = time.perf_counter()
    done = subprocess.run(
        ["redopt", "plan", str(task), "-m", method, "--json", "--out", out, "--force"],
        capture_output=True, text=True, env=environment, check=True,
    )  # fmt: skip
    return time.perf_counter() - start, json.loads(done.stdout)


def wait_for_builds(cache: str, seconds: float = 900.0) -> float:
    """Seconds until no library is being built in ``cache``."""
    start = time.perf_counter()
    while list(Path(cache).glob("*/*.lock")) and time.perf_counter() - start < seconds:
        time.sleep(0.5)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    out = tempfile.mkdtemp(prefix="redopt-bench-out-")
    print("1. First ACC plan, empty cache, against the same plan with the cache warm")
    for label, task in FIRST:
        cache = tempfile.mkdtemp(prefix="redopt-bench-cache-")
        cold, cold_summary = run(task, "acc", cache, out + "/p")
        built = wait_for_builds(cache)
        warm_runs = [run(task, "acc", cache, out + "/p") for _ in range(args.repeat)]
        warm = statistics.median(wall for wall, _ in warm_runs)
        warm_step1 = statistics.median(summary["step1_wall_s"] for _, summary in warm_runs)
        print(
            f"   {label}: cold {cold:.2f} s (step 1 {cold_summary['step1_wall_s']:.3f} s), "
            f"warm {warm:.2f} s (step 1 {warm_step1:.3f} s): {cold - warm:+.2f} s "
            f"(target <= 3 s); the background build took {built:.0f} s more"
        )
    print("2. Step 1 / step 2 in new processes, cache warm (median of", args.repeat, "runs)")
    cache = tempfile.mkdtemp(prefix="redopt-bench-cache-")
    for task in LINES:
        for method in ("pgv", "wpv", "acc"):
            run(task, method, cache, out + "/p")
            wait_for_builds(cache)
            runs = [run(task, method, cache, out + "/p")[1] for _ in range(args.repeat)]
            step1 = statistics.median(summary["step1_wall_s"] for summary in runs)
            step2 = statistics.median(summary["step2_wall_s"] for summary in runs)
            print(
                f"   {task.stem:<14} {method:<4} step 1 {step1:.3f} s, step 2 {step2:.3f} s: "
                f"ratio {step1 / step2:.2f} (target <= 2)"
            )


if __name__ == "__main__":
    main()
