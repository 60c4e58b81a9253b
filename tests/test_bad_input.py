"""The bad-input corpus: every case is a clean error, in bounded time and memory.

Each file in tests/bad_input/ is one case: the files to set up (a shipped
task or robot with fields changed, text, or bytes), commands to run before,
the command, and the exit code and message expected. For every case: the
exit code; a message and no traceback or "internal error"; nothing that was
there before is deleted or changed; a rejected input (exit 2) creates
nothing at all; no staging leftovers; the process stays under 1 GiB of
address space (``resource.setrlimit``) and a time bound.

Each case is one test; pytest-xdist runs them in parallel.
"""

import os
import resource
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml

from redopt.config.files import set_fields
from redopt.config.source import TaskSource
from tests.conftest import ROOT, fast_few

CASES = sorted((Path(__file__).parent / "bad_input").glob("*.yaml"))
MEMORY_BYTES = 2**30
TIME_BOUND_S = 30.0  # generous for a loaded CI machine; the closing note gives the times


def _fill(value, tmp):
    if isinstance(value, str):
        return value.replace("{tmp}", str(tmp))
    if isinstance(value, list):
        return [_fill(v, tmp) for v in value]
    if isinstance(value, dict):
        return {k: _fill(v, tmp) for k, v in value.items()}
    return value


def _content(spec, tmp) -> bytes:
    if isinstance(spec, str):
        return _fill(spec, tmp).encode()
    if "hex" in spec:
        return bytes.fromhex(spec["hex"])
    if "chain" in spec:
        return _chain_urdf(**spec["chain"]).encode()
    changes = _fill(spec.get("set", {}), tmp)
    if "task" in spec:
        found = list((ROOT / "tasks").rglob(f"{spec['task']}.yaml"))
        return TaskSource.from_file(found[0]).with_overrides(changes).to_yaml().encode()
    data = yaml.safe_load((ROOT / "robots" / f"{spec['robot']}.yaml").read_text())
    return yaml.safe_dump(set_fields(data, changes), sort_keys=False).encode()


def _chain_urdf(joints: int, mass: float = 1.0, ixy: float = 0.0, mimic: bool = False) -> str:
    """A serial chain of revolute joints about z, each link a body of ``mass`` [kg]."""
    parts = ['<robot name="chain">', '<link name="base"/>']
    for i in range(joints):
        parts.append(
            f'<link name="l{i}"><inertial><mass value="{mass}"/><origin xyz="0.05 0 0"/>'
            f'<inertia ixx="0.01" ixy="{ixy}" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>'
            "</inertial></link>"
        )
        parent = "base" if i == 0 else f"l{i - 1}"
        follows = f'<mimic joint="j{i - 1}"/>' if mimic and i == joints - 1 else ""
        parts.append(
            f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
            '<origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>'
            f'<limit lower="-3" upper="3" velocity="2" effort="50"/>{follows}</joint>'
        )
    return "\n".join([*parts, "</robot>"])


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))


def _redopt(args, cwd):
    """Run redopt; exit code, output, peak resident memory [bytes] and wall time [s]."""
    start = time.perf_counter()
    process = subprocess.Popen(
        [sys.executable, "-m", "redopt", *map(str, args)],
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        preexec_fn=_limit_memory,
        env={**os.environ, "COLUMNS": "200"},
    )
    chunks = []
    reader = threading.Thread(target=lambda: chunks.append(process.stdout.read()))
    reader.start()
    while True:  # wait4 gives this child's own peak memory
        pid, status, usage = os.wait4(process.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() - start > TIME_BOUND_S:
            process.kill()
        time.sleep(0.01)
    process.returncode = os.waitstatus_to_exitcode(status)
    reader.join()
    process.stdout.close()
    output = b"".join(chunks).decode(errors="replace")
    return process.returncode, output, usage.ru_maxrss * 1024, time.perf_counter() - start


def _snapshot(tmp):
    return {
        p.relative_to(tmp).as_posix(): (p.read_bytes() if p.is_file() else None)
        for p in sorted(tmp.rglob("*"))
    }


def _run_case(path, tmp):
    case = yaml.safe_load(path.read_text())
    tmp.mkdir(parents=True)
    for name, spec in (case.get("files") or {}).items():
        target = tmp / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(_content(spec, tmp))
    for step in case.get("before", []):
        if step[0] == "write":
            (tmp / step[1]).write_text(step[2])
        elif step[0] == "symlink":
            (tmp / step[1]).symlink_to(step[2])
        elif step[0] == "edit":  # replace text in a file, keeping everything else
            path = tmp / step[1]
            path.write_text(path.read_text().replace(step[2], step[3], 1))
        elif step[0] == "truncate":
            with (tmp / step[1]).open("r+b") as handle:
                handle.truncate(step[2])
        else:
            code, output, _, _ = _redopt(step, tmp)
            assert code == 0, output
    before = _snapshot(tmp)
    code, output, peak, wall = _redopt(_fill(case["args"], tmp), tmp)
    return case, before, _snapshot(tmp), code, output, peak, wall


#: A case of each kind runs by default; .ci/run runs the whole corpus (-m slow).
FAST_CASES = {
    "unknown_field",
    "yaml_alias_bomb",
    "task_is_dev_zero",
    "out_is_a_users_folder",
    "simulate_breaks_limits_3r",
    "duplicate_keys",
}


@pytest.mark.parametrize("path", fast_few(CASES, FAST_CASES, [path.stem for path in CASES]))
def test_bad_input_is_a_clean_error(path, tmp_path):
    name = path.stem
    case, before, after, code, output, peak, wall = _run_case(path, tmp_path / name)
    text = " ".join(output.split())
    assert code == case["exit"], output
    assert "Traceback" not in output and "internal error" not in output, output
    assert case["message"] in text, output
    for fragment in case.get("not_in_output", []):
        assert fragment not in output, output
    for name_before, content in before.items():
        assert after.get(name_before, "gone") == content, f"{name_before} was changed or deleted"
    if code == 2:
        assert sorted(after) == sorted(before), "a rejected input created files"
    assert not [n for n in after if ".redopt-" in n and not n.endswith(".redopt-result.json")]
    for link in case.get("links", []):
        assert (tmp_path / name / link).is_symlink(), f"{link} is no longer a symbolic link"
    for pattern in case.get("absent", []):
        assert pattern not in after, f"{pattern} was written"
    for file, fields in case.get("summary", {}).items():
        summary = yaml.safe_load(after[file])
        for key, value in fields.items():
            assert summary[key] == value
    assert peak < MEMORY_BYTES
    assert wall < TIME_BOUND_S
    if os.environ.get("REDOPT_CORPUS_REPORT"):
        first = next((line for line in output.splitlines() if "error" in line), "")
        with open(os.environ["REDOPT_CORPUS_REPORT"], "a") as report:
            report.write(f"{name}\t{code}\t{wall:.2f}\t{peak / 2**20:.0f}\t{first.strip()}\n")
