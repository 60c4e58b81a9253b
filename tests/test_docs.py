"""The Python example of docs/api.md runs as printed."""

import re

import pytest

from tests.conftest import ROOT


@pytest.mark.slow
def test_the_api_example_runs(tmp_path, monkeypatch):
    text = (ROOT / "docs" / "api.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    for name in ("tasks", "robots", "schemas"):
        (tmp_path / name).symlink_to(ROOT / name)
    monkeypatch.chdir(tmp_path)
    import redopt.export  # noqa: F401 - as another test would: the module must not shadow the API

    scope: dict = {}
    exec(compile(code, "docs/api.md", "exec"), scope)  # noqa: S102 - our own docs
    assert scope["result"].status == "ok" and scope["tuned"].best is not None
    assert scope["tpe"].best["value"] <= 0.6 and scope["file"].name == "trajectory_1000hz_ros.yaml"
    assert (tmp_path / "results" / "wpv" / "trajectory_1000hz_ros.yaml").is_file()
