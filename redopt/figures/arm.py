"""Stroboscopic views of the arm along a motion (Figs. 2.4, 2.8-2.12, 3.1)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin


def joint_points(robot, q: np.ndarray, data=None) -> np.ndarray:
    """Positions of the base, the joints and the end effector [m], shape (joints + 2, 3)."""
    data = robot.model.createData() if data is None else data
    pin.framesForwardKinematics(robot.model, data, q)
    points = [data.oMi[j].translation.copy() for j in range(1, robot.model.njoints)]
    points.append(data.oMf[robot.frame_id].translation.copy())
    # The base: the first joint's placement, or the origin.
    return np.vstack([np.zeros(3), *points])


def draw(ax, robot, q: np.ndarray, *, planar: bool, snapshots: int = 12) -> None:
    """The arm at ``snapshots`` instants: first blue, last green, others faint; tip path black."""
    indices = np.unique(np.linspace(0, len(q) - 1, snapshots).round().astype(int))
    data = robot.model.createData()
    tip = np.array([joint_points(robot, row, data)[-1] for row in q[:: max(1, len(q) // 400)]])
    dims = slice(0, 2) if planar else slice(0, 3)
    for rank, index in enumerate(indices):
        points = joint_points(robot, q[index], data)[:, dims]
        if rank == 0:
            style = {"color": "tab:blue", "lw": 2.5, "alpha": 1.0, "label": "initial"}
        elif rank == len(indices) - 1:
            style = {"color": "tab:green", "lw": 2.5, "alpha": 1.0, "label": "final"}
        else:
            style = {"color": "gray", "lw": 1.0, "alpha": 0.35}
        ax.plot(*points.T, "o-", markersize=3, **style)
    ax.plot(*tip[:, dims].T, "-", color="black", lw=1.2, label="end-effector path")
    if planar:
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    else:
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        everything = np.vstack([joint_points(robot, q[i], data) for i in indices])
        centre = everything.mean(axis=0)
        radius = np.max(np.abs(everything - centre)) or 1.0
        ax.set_xlim(centre[0] - radius, centre[0] + radius)
        ax.set_ylim(centre[1] - radius, centre[1] + radius)
        ax.set_zlim(centre[2] - radius, centre[2] + radius)
    ax.legend(loc="best", fontsize=8)
