"""The figures of each kind of result folder."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from redopt.figures import style
from redopt.figures.arm import draw
from redopt.figures.data import read_csv, read_summary, robot_of, stacked


def joint_name(summary: dict, index: int) -> str:
    """Joint ``index`` (0-based) as summary.json names it, "joint N (URDF name)"."""
    joints = summary.get("joints") or []
    return joints[index] if index < len(joints) else f"joint {index + 1}"


def _title(summary: dict, what: str) -> str:
    robot, method = summary.get("robot", "?"), summary.get("method", "?")
    return f"{summary.get('task', '?')}: {what} ({robot}, {method})"


def phase_plane(folder: Path, summary: dict) -> Path | None:
    """(s, sd) with MVC_t solid, MVC_v dotted and the optimal profile (Figs. 2.1, 2.4, 2.8).

    The curves of joint acceleration and path-point limits are drawn where they apply.
    A path optimum has no MVCs (its joint path is free): its profile alone is
    drawn, from trajectory.csv.
    """
    path = folder / "phase.csv"
    if not path.is_file():
        return _optimum_phase(folder, summary)
    phase = read_csv(path)
    fig, ax = style.new()
    finite = np.concatenate([phase["sd"], phase["mvc_t"][np.isfinite(phase["mvc_t"])]])
    top = 1.3 * np.max(finite) if finite.size else 1.0
    limits = summary.get("limits") or {}
    for column, line, color, width, name, applied in (
        ("mvc_t", "-", "tab:red", 1.5, "MVC_t (torque limits", limits.get("torque", True)),
        ("mvc_v", ":", "tab:purple", 2.0, "MVC_v (velocity limits", limits.get("velocity", True)),
        ("mvc_a", "--", "tab:orange", 1.5, "MVC_a (joint acceleration limits", True),
        ("mvc_path_v", "-.", "tab:green", 1.5, "MVC_pv (path-point speed limit", True),
        ("mvc_path_a", (0, (5, 1, 1, 1)), "tab:blue", 1.5,
         "MVC_pa (path-point acceleration limit", True),
    ):  # fmt: skip
        if column in phase and np.isfinite(phase[column]).any():
            label = name + ("" if applied else ", not applied") + ")"
            curve = np.minimum(phase[column], top)
            ax.plot(phase["s"], curve, line, color=color, lw=width, label=label)
    ax.plot(phase["s"], phase["sd"], "-", color="black", lw=2.0, label="optimal s'(s)")
    ax.set_ylim(0.0, top)
    ax.set_xlabel("path parameter s [-]")
    ax.set_ylabel("path speed ds/dt [1/s]")
    ax.set_title(_title(summary, f"phase plane, t_f = {summary.get('duration_s', 0):.4f} s"))
    ax.legend()
    return style.save(fig, folder / "phase_plane.png")


def _optimum_phase(folder: Path, summary: dict) -> Path | None:
    """(s, sd) of a plan without a fixed joint path (the path optimum), or None."""
    table = folder / "trajectory.csv"
    columns = read_csv(table) if table.is_file() else {}
    if "s" not in columns:
        return None
    fig, ax = style.new()
    ax.plot(columns["s"], columns["sd"], "-", color="black", lw=2.0, label="optimal s'(s)")
    ax.set_xlabel("path parameter s [-]")
    ax.set_ylabel("path speed ds/dt [1/s]")
    what = f"phase profile, t_f = {summary.get('duration_s', 0):.4f} s (joint path free: no MVC)"
    ax.set_title(_title(summary, what))
    ax.legend()
    return style.save(fig, folder / "phase_plane.png")


def normalized_profiles(folder: Path, summary: dict, file: str = "trajectory.csv") -> Path | None:
    """qd_i / qd_i,max and tau_i / tau_i,max against t, with the +-1 limits (Figs. 2.5, 2.14)."""
    path = folder / file
    limits = summary.get("limits") or {}
    if not path.is_file() or not limits.get("torque_max_nm"):
        return None
    columns = read_csv(path)
    t = columns["t"]
    velocity = stacked(columns, "dq") / np.asarray(limits["velocity_max_rad_s"])
    torque = stacked(columns, "tau") / np.asarray(limits["torque_max_nm"])
    fig, (top, bottom) = style.new(2, 1, sharex=True)
    for ax, values, name, applied in (
        (top, velocity, "qd_i / qd_i,max", limits.get("velocity")),
        (bottom, torque, "tau_i / tau_i,max", limits.get("torque")),
    ):
        for i in range(values.shape[1]):
            ax.plot(t, values[:, i], lw=1.4, label=joint_name(summary, i))
        ax.axhline(1.0, color="black", ls="--", lw=1.0)
        ax.axhline(
            -1.0,
            color="black",
            ls="--",
            lw=1.0,
            label="limit" if applied else "limit (not applied)",
        )
        ax.set_ylabel(f"{name} [-]")
        ax.legend(loc="best", fontsize=8, ncol=4, framealpha=0.9)
    bottom.set_xlabel("time t [s]")
    top.set_title(_title(summary, "normalized joint velocities and torques"))
    return style.save(fig, folder / "profiles.png")


def stroboscopic(folder: Path, summary: dict, file: str) -> Path | None:
    """The arm along the motion; 2-D for planar robots, 3-D otherwise."""
    path = folder / file
    robot = robot_of(summary)
    if robot is None or not path.is_file():
        return None
    q = stacked(read_csv(path), "q")
    planar = robot.task == "position_xy"
    if planar:
        fig, ax = style.new()
    else:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=style.SIZE, dpi=style.DPI)
        ax = fig.add_subplot(projection="3d")
    draw(ax, robot, q, planar=planar)
    ax.set_title(_title(summary, "stroboscopic view"))
    return style.save(fig, folder / "stroboscopic.png")


def simulation_norms(folder: Path, summary: dict) -> list[Path]:
    """||qd|| and ||tau|| against t; joint positions; Cartesian error (Figs. 3.2-3.4, 3.9, 3.17)."""
    columns = read_csv(folder / "timeseries.csv")
    t = columns["t"]
    color = style.color(summary.get("method", ""))
    written = []
    fig, (top, bottom) = style.new(2, 1, sharex=True)
    top.plot(t, columns["dq_norm"], color=color)
    top.set_ylabel("||qd|| [rad/s]")
    bottom.plot(t, columns["tau_norm"], color=color)
    bottom.set_ylabel("||tau|| [Nm]")
    bottom.set_xlabel("time t [s]")
    top.set_title(_title(summary, f"joint velocity and torque norms ({summary.get('status')})"))
    written.append(style.save(fig, folder / "norms.png"))
    limits = summary.get("limits") or {}
    fig, ax = style.new()
    q = stacked(columns, "q")
    for i in range(q.shape[1]):
        (line,) = ax.plot(t, q[:, i], label=joint_name(summary, i))
        for bound in ("position_lower_rad", "position_upper_rad"):
            if limits.get(bound) and limits[bound][i] is not None:  # the range, in its colour
                ax.axhline(limits[bound][i], color=line.get_color(), linestyle=":", linewidth=0.8)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("joint position [rad] (dotted: joint ranges)")
    ax.legend(ncol=4, fontsize=8)
    ax.set_title(_title(summary, "joint positions"))
    written.append(style.save(fig, folder / "joints.png"))
    if "velocity_rad_s" in limits:
        written.append(_simulation_limits(folder, summary, columns, limits))
    oriented = "orientation_error" in columns
    fig, axes = style.new(2, 1, sharex=True) if oriented else style.new()
    ax = axes[0] if oriented else axes
    ax.semilogy(t, np.maximum(columns["error"], 1e-12), color=color)
    ax.set_ylabel("position error ||x_d - x|| [m]")
    ax.set_title(_title(summary, "Cartesian error"))
    if oriented:  # the angle between desired and reached orientation
        axes[1].semilogy(t, np.maximum(columns["orientation_error"], 1e-12), color=color)
        axes[1].set_ylabel("orientation error [rad]")
        ax = axes[1]
    ax.set_xlabel("time t [s]")
    written.append(style.save(fig, folder / "error.png"))
    if "preview" in columns:  # MBP or MBPD chose its window online
        fig, ax = style.new()
        ax.semilogy(t, columns["preview"], color=color)
        ax.set_xlabel("time t [s]")
        ax.set_ylabel("preview window T_k [s]")
        rule = (summary.get("params") or {}).get("window", "online")
        ax.set_title(_title(summary, f"preview window along the motion (window: {rule})"))
        written.append(style.save(fig, folder / "preview_window.png"))
    return written


def _simulation_limits(folder: Path, summary: dict, columns: dict, limits: dict) -> Path:
    """|qd_i| / qd_i,max and |tau_i| / tau_i,max against t, with the limit at 1."""
    t = columns["t"]
    fig, (top, bottom) = style.new(2, 1, sharex=True)
    for axis, name, key, label in (
        (top, "dq", "velocity_rad_s", "|qd_i| / qd_i,max"),
        (bottom, "tau", "torque_nm", "|tau_i| / tau_i,max"),
    ):
        values = np.abs(stacked(columns, name)) / np.asarray(limits[key], float)
        for i in range(values.shape[1]):
            axis.plot(t, values[:, i], label=joint_name(summary, i))
        axis.axhline(1.0, color="black", linestyle="--", linewidth=1.0, label="limit")
        axis.set_ylabel(label)
    top.legend(ncol=4, fontsize=8)
    bottom.set_xlabel("time t [s]")
    top.set_title(
        _title(summary, f"joint velocities and torques by their limits ({summary.get('status')})")
    )
    return style.save(fig, folder / "limits.png")


def simulation_comparison(folder: Path, methods: list[str]) -> Path:
    """The norms of several simulations on one figure (Figs. 3.3, 3.7, 3.8)."""
    fig, (top, bottom) = style.new(2, 1, sharex=True)
    task = "?"
    for method in methods:
        columns = read_csv(folder / method / "timeseries.csv")
        summary = read_summary(folder / method)
        task = summary.get("task", task)
        label = method.upper() + ("" if summary["status"] == "ok" else f" ({summary['status']})")
        top.plot(columns["t"], columns["dq_norm"], color=style.color(method), label=label)
        bottom.plot(columns["t"], columns["tau_norm"], color=style.color(method), label=label)
    top.set_ylabel("||qd|| [rad/s]")
    bottom.set_ylabel("||tau|| [Nm]")
    bottom.set_xlabel("time t [s]")
    top.legend()
    top.set_title(f"{task}: joint velocity and torque norms by method")
    return style.save(fig, folder / "norms_compare.png")


def plan_comparison(folder: Path, methods: list[str]) -> list[Path]:
    """The optimum and the two-step methods: phase planes, speeds, joint paths (Fig. 2.3).

    On a path task the optimum (along the same path) has a phase plane too,
    s-dot over s from its trajectory, and every method's joint path q(s) is
    drawn over the others, one panel per joint.
    """
    written = []
    task = read_summary(folder / methods[0]).get("task", "?") if methods else "?"
    trajectories = [m for m in methods if (folder / m / "trajectory.csv").is_file()]
    if not trajectories:  # no method found a motion: nothing to draw
        return written
    tables = {m: read_csv(folder / m / "trajectory.csv") for m in trajectories}
    along_path = [m for m in trajectories if "s" in tables[m]]
    bar = "the optimum along the path" if along_path else "the path of the global optimum"
    fig, ax = style.new()
    drawn = False
    for method in methods:
        if (folder / method / "phase.csv").is_file():
            columns = read_csv(folder / method / "phase.csv")
        elif method in along_path:
            columns = tables[method]
        else:
            continue
        ax.plot(columns["s"], columns["sd"], color=style.color(method), label=method.upper())
        drawn = True
    ax.set_xlabel("path parameter s [-]")
    ax.set_ylabel("path speed ds/dt [1/s]")
    ax.set_title(f"{task}: two-step methods and {bar}, phase planes")
    if drawn:
        ax.legend()
        written.append(style.save(fig, folder / "phase_compare.png"))
    else:
        style.close(fig)
    fig, ax = style.new()
    for method in trajectories:
        columns = tables[method]
        speed = np.linalg.norm(stacked(columns, "dq"), axis=1)
        duration = columns["t"][-1]
        ax.plot(
            columns["t"],
            speed,
            color=style.color(method),
            label=f"{method.upper()} (t_f = {duration:.4f} s)",
        )
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("||qd|| [rad/s]")
    ax.set_title(f"{task}: two-step methods and {bar}, joint velocity norm")
    ax.legend()
    written.append(style.save(fig, folder / "speed_compare.png"))
    if len(along_path) == len(trajectories):
        written.append(_joint_paths(folder, task, tables))
    return written


def _joint_paths(folder: Path, task: str, tables: dict[str, dict]) -> Path:
    """Every method's q_i(s), one panel per joint: where the optimum leaves the schemes' paths."""
    joints = stacked(next(iter(tables.values())), "q").shape[1]
    columns = min(joints, 3)
    rows = -(-joints // columns)
    fig, axes = style.new(rows, columns, squeeze=False)
    fig.set_size_inches(4 * columns, 2.6 * rows)
    for index, ax in enumerate(axes.flat):
        if index >= joints:
            ax.set_visible(False)
            continue
        for method, table in tables.items():
            ax.plot(table["s"], stacked(table, "q")[:, index], color=style.color(method),
                    label=method.upper())  # fmt: skip
        ax.set_title(f"joint {index + 1}", fontsize=9)
        ax.set_xlabel("s [-]")
        ax.set_ylabel("q [rad]")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(f"{task}: joint paths q(s) of the two-step methods and the path optimum")
    return style.save(fig, folder / "joint_paths_compare.png")


def comparison_methods(folder: Path) -> list[str]:
    """Methods of a comparison folder (compare.json), in its order."""
    rows = json.loads((folder / "compare.json").read_text())
    return [row["method"] for row in rows if (folder / row["method"]).is_dir()]
