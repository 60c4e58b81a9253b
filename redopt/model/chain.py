"""Forward kinematics of many configurations at once, in numpy.

The independent check places the end effector at tens of thousands of
samples; one Pinocchio call per sample costs a few microseconds of Python
overhead each. Here the chain from the root to the frame is composed for all
samples together, from the Pinocchio model's joint placements. It is a third
implementation, beside Pinocchio's and the symbolic one that step 1 uses, and
is tested against Pinocchio at random states.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

#: Joint kinds by Pinocchio's short name: (revolute?, fixed axis or None for "read it").
_KINDS = {
    "JointModelRX": (True, (1.0, 0.0, 0.0)),
    "JointModelRY": (True, (0.0, 1.0, 0.0)),
    "JointModelRZ": (True, (0.0, 0.0, 1.0)),
    "JointModelRevoluteUnaligned": (True, None),
    "JointModelPX": (False, (1.0, 0.0, 0.0)),
    "JointModelPY": (False, (0.0, 1.0, 0.0)),
    "JointModelPZ": (False, (0.0, 0.0, 1.0)),
    "JointModelPrismaticUnaligned": (False, None),
}


@dataclass(frozen=True)
class _Link:
    """One joint of the chain: where it sits on its parent, its axis and its q index."""

    parent_rotation: np.ndarray
    parent_translation: np.ndarray
    axis: np.ndarray
    revolute: bool
    index: int


class ChainKinematics:
    """The placement of one frame, batched over configurations."""

    def __init__(self, links: list[_Link], frame: pin.SE3) -> None:
        self._links, self._frame = links, frame

    @classmethod
    def of(cls, model: pin.Model, frame_id: int) -> ChainKinematics | None:
        """The chain to ``frame_id``, or None if it holds a joint kind not covered here."""
        frame = model.frames[frame_id]
        links = []
        for joint_id in list(model.supports[frame.parentJoint])[1:]:
            joint = model.joints[joint_id]
            kind = _KINDS.get(joint.shortname())
            if kind is None or joint.nq != 1:
                return None
            revolute, axis = kind
            if axis is None:
                axis = np.asarray(joint.extract().axis, float)
            placement = model.jointPlacements[joint_id]
            links.append(
                _Link(
                    placement.rotation.copy(),
                    placement.translation.copy(),
                    np.asarray(axis, float),
                    revolute,
                    joint.idx_q,
                )
            )
        return cls(links, frame.placement)

    def poses(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions (N, 3) [m] and rotations (N, 3, 3) of the frame at the rows of q."""
        q = np.atleast_2d(np.asarray(q, float))
        # Entry by entry, each entry a number or an array over the samples:
        # numpy is several times faster so than on (N, 3, 3) stacks, and the
        # exact zeros and ones of axis-aligned placements cost nothing.
        rotation: _Matrix = [[1.0 if i == k else 0.0 for k in range(3)] for i in range(3)]
        position: list = [0.0, 0.0, 0.0]
        for link in self._links:
            position = _plus(position, _apply(rotation, link.parent_translation))
            rotation = _times(rotation, link.parent_rotation.tolist())
            value = q[:, link.index]
            if link.revolute:
                rotation = _times(rotation, _axis_rotations(link.axis, value))
            else:
                position = _plus(position, [e * value for e in _apply(rotation, link.axis)])
        position = _plus(position, _apply(rotation, self._frame.translation))
        rotation = _times(rotation, self._frame.rotation.tolist())
        count = len(q)
        positions = np.stack([np.broadcast_to(e, count) for e in position], axis=1)
        rotations = np.stack(
            [np.stack([np.broadcast_to(e, count) for e in row], axis=1) for row in rotation], axis=1
        )
        return positions, rotations


#: A 3x3 matrix as rows of entries, each a number or an array over the samples.
_Matrix = list[list]


def _product(a, b):
    """The product of two entries, skipping exact zeros and ones (placements, axes)."""
    if isinstance(a, float) and a in (0.0, 1.0):
        return b if a == 1.0 else 0.0
    if isinstance(b, float) and b in (0.0, 1.0):
        return a if b == 1.0 else 0.0
    return a * b


def _sum(terms):
    total = 0.0
    for term in terms:
        if not (isinstance(term, float) and term == 0.0):
            total = term if isinstance(total, float) and total == 0.0 else total + term
    return total


def _times(left: _Matrix, right: _Matrix) -> _Matrix:
    return [
        [_sum(_product(left[i][j], right[j][k]) for j in range(3)) for k in range(3)]
        for i in range(3)
    ]


def _apply(matrix: _Matrix, vector: np.ndarray) -> list:
    return [_sum(_product(matrix[i][j], float(vector[j])) for j in range(3)) for i in range(3)]


def _plus(a: list, b: list) -> list:
    return [_sum((x, y)) for x, y in zip(a, b, strict=True)]


def _axis_rotations(axis: np.ndarray, angles: np.ndarray) -> _Matrix:
    """Rotations about a unit axis by each angle (Rodrigues): I + sin K + (1 - cos) K^2."""
    skew = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    square, sine, versine = skew @ skew, np.sin(angles), 1.0 - np.cos(angles)
    return [
        [
            _sum(
                (
                    1.0 if i == k else 0.0,
                    _product(float(skew[i, k]), sine),
                    _product(float(square[i, k]), versine),
                )
            )
            for k in range(3)
        ]
        for i in range(3)
    ]
