"""index.html: a result folder's figures and summary, to open in a browser."""

from __future__ import annotations

import html
import json
from pathlib import Path

from redopt.file_output import write_file
from redopt.folders import size_text

_FIGURES_FIRST = ("phase_plane", "profiles", "stroboscopic", "norms", "joints", "error")

#: What each figure shows, as its alt text (a screen reader's, or a broken image's).
_ALT_TEXTS = {
    "phase_plane": "Phase plane: the path velocity s-dot along s, under the maximum "
    "velocity curves of the torque and velocity limits",
    "profiles": "Joint velocities and torques over time, each against its limit",
    "stroboscopic": "The arm drawn at instants along the motion, with the path",
    "norms": "Norms of the joint velocity and of the torque over time, one curve per method",
    "joints": "Joint positions over time, one panel per joint",
    "error": "Task error over time",
    "limits": "Joint velocities and torques over time, each divided by its limit",
    "norms_compare": "Joint velocity and torque norms over time, one curve per method",
    "preview_window": "The preview window T_k that MBP or MBPD chose online at each step "
    "(simulation.mbp.window: null_space or predictive)",
    "phase_compare": "Phase planes of the two-step methods and the optimum",
    "joint_paths_compare": "Joint paths q(s) of the two-step methods and the path optimum",
    "speed_compare": "Joint velocity norm over time: the global optimum and the two-step methods",
    "heatmap_stage": "Objective over a stage's two tuned parameters (a heat map)",
    "line_stage": "Objective against a stage's tuned parameter",
    "trials": "Each trial's objective and the best so far (a sampled search)",
}


def _table(rows: list[dict]) -> str:
    if not rows:
        return ""
    columns = list(rows[0])
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in columns)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(_cell(row.get(c)))}</td>" for c in columns) + "</tr>"
        for row in rows
    )
    return f"<table><tr>{head}</tr>{body}</table>"


#: Significant digits of the numbers a page shows (summary.json, linked, has them all).
DIGITS = 4


def _cell(value) -> str:
    if isinstance(value, bool) or value is None:
        return "" if value is None else str(value)
    if isinstance(value, float):
        return f"{value:.{DIGITS}g}"
    if isinstance(value, list):
        return "[" + ", ".join(_cell(item) for item in value) + "]"
    if isinstance(value, dict):
        return json.dumps(value)
    return str(value)


def _alt_text(stem: str, title: str) -> str:
    """What the figure ``stem`` shows (stage figures carry their stage's number)."""
    kind = stem.rstrip("0123456789")
    text = _ALT_TEXTS.get(stem) or _ALT_TEXTS.get(kind)
    if text is None:
        return f"Figure {stem} of {title}"
    return f"{text}, stage {stem[len(kind) :]}" if kind != stem else text


def summary_rows(folder: Path) -> list[dict]:
    """The table shown: compare.json's rows, or summary.json's scalar fields, or best.json."""
    for name in ("compare.json", "batch.json"):
        if (folder / name).is_file():
            return json.loads((folder / name).read_text())
    if (folder / "summary.json").is_file():
        data = json.loads((folder / "summary.json").read_text())
        return [{"field": k, "value": v} for k, v in data.items() if not isinstance(v, dict)]
    if (folder / "best.json").is_file():
        best = json.loads((folder / "best.json").read_text()).get("best") or {}
        return [{"field": k, "value": v} for k, v in best.items()]
    return []


def write_index(folder: Path, title: str) -> Path:
    """index.html in ``folder``, showing its PNGs, its summary, and links to sub-results."""
    folder = Path(folder)
    pngs = sorted(
        folder.glob("*.png"),
        key=lambda p: (_FIGURES_FIRST.index(p.stem) if p.stem in _FIGURES_FIRST else 99, p.name),
    )
    subfolders = sorted(p for p in folder.iterdir() if p.is_dir() and (p / "index.html").is_file())
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>{html.escape(title)}</title>",
        "<style>body{font-family:sans-serif;margin:2em;max-width:1000px}"
        "img{max-width:100%;border:1px solid #ddd;margin:0.5em 0}"
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
        "font-size:90%}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
        _table(summary_rows(folder)),
    ]
    if subfolders:
        links = "".join(
            f"<li><a href='{html.escape(p.name)}/index.html'>{html.escape(p.name)}</a></li>"
            for p in subfolders
        )
        parts.append(f"<h2>Results</h2><ul>{links}</ul>")
    data = sorted(
        p for p in folder.iterdir()
        if p.is_file() and p.suffix in (".csv", ".json", ".yaml") and not p.name.startswith(".")
    )  # fmt: skip
    # A rosbag2 export is a folder: linked by its metadata.yaml.
    bags = sorted(p / "metadata.yaml" for p in folder.iterdir() if (p / "metadata.yaml").is_file())
    if data or bags:
        links = "".join(
            f"<li><a href='{html.escape(p.relative_to(folder).as_posix())}'>"
            f"{html.escape(p.relative_to(folder).as_posix())}</a> "
            f"({size_text(p.stat().st_size)})</li>"
            for p in [*data, *bags]
        )
        parts.append(f"<h2>Files</h2><ul>{links}</ul>")
    for png in pngs:
        alt = html.escape(_alt_text(png.stem, title), quote=True)
        parts.append(
            f"<h2>{html.escape(png.stem)}</h2><img src='{html.escape(png.name)}' alt='{alt}'>"
        )
    parts.append("</body></html>")
    path = folder / "index.html"
    write_file(path, "\n".join(parts) + "\n")
    return path
