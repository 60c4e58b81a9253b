"""The constraint Jacobian and the Lagrangian's Hessian of a separable NLP, from its pieces.

A collocation NLP's constraints are a few small functions repeated over the
mesh: c_k(y_k), where y_k gathers some of the variables (a knot's, an
interval's), each times a constant. The Jacobian's rows of instance k are
dc_k/dy_k at y_k's variables, and the Hessian of the Lagrangian is the sum of
the pieces' Hessians, sum_k d^2 (lambda_k^T c_k) / dy_k^2, placed likewise.
Each piece comes with its value, its Jacobian and the Hessian of its
weighted sum (differentiated once, in SX, and compiled to C where a library
is there: :mod:`.path_pieces`); they are mapped over the instances, and a
constant sparse matrix puts the blocks in place (adding where they
overlap). CasADi's own derivatives of the same MX graph (through the maps)
cost two to three times as much per evaluation on a 7-joint arm, and
expanding the graph into SX instead costs 10-30 s to build.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.sparse


@dataclass(frozen=True)
class Piece:
    """One constraint function and where its instances sit in the NLP.

    Attributes:
        functions: ``value`` (y, p) -> c (r); ``jacobian`` (y, p) -> (c, dc/dy);
            ``hessian`` (y, p, lam) -> the upper triangle of d^2 (lam^T c) / dy^2.
        columns: (count, ny) the NLP variable of each input of each instance.
        factors: (count, ny) y = factors * x[columns] (the variables' units).
        rows: (count, r) the constraint (multiplier) of each output of each instance.
        parameters: p, the same for every instance.
    """

    functions: dict[str, ca.Function]
    columns: np.ndarray
    factors: np.ndarray
    rows: np.ndarray
    parameters: np.ndarray


def lagrangian_hessian(variables: int, constraints: int, pieces: list[Piece]) -> ca.Function:
    """IPOPT's ``hess_lag``: (x, p, lam_f, lam_g) -> the upper triangle of the Hessian.

    The objective must be linear (minimum time: its Hessian is zero).
    """
    x = ca.MX.sym("x", variables)
    lam_g = ca.MX.sym("lam_g", constraints)
    values, triplets = [], []
    offset = 0
    for piece in pieces:
        count = piece.columns.shape[0]
        blocks = piece.functions["hessian"]
        local_rows, local_cols = (np.asarray(i, int) for i in blocks.sparsity_out(0).get_triplet())
        inputs = _gather(x, piece.columns, piece.factors)
        multipliers = _gather(lam_g, piece.rows, np.ones(piece.rows.shape))
        mapped = blocks.map(count)(inputs, ca.DM(piece.parameters), multipliers)
        values.append(ca.vec(_nonzeros(mapped, count)))
        nonzeros = len(local_rows)
        first, second = piece.columns[:, local_rows], piece.columns[:, local_cols]
        weight = piece.factors[:, local_rows] * piece.factors[:, local_cols]
        # An off-diagonal local entry on one global variable is its two halves.
        weight = np.where((first == second) & (local_rows != local_cols), 2 * weight, weight)
        value_index = offset + np.arange(count * nonzeros).reshape(count, nonzeros)
        triplets.append((np.minimum(first, second), np.maximum(first, second), value_index, weight))
        offset += count * nonzeros
    upper_row, upper_col, value_index, weight = (
        np.concatenate([t[i].ravel() for t in triplets]) for i in range(4)
    )
    # Nonzeros in CasADi's order (by column, then row).
    pairs, position = np.unique(
        upper_col.astype(np.int64) * variables + upper_row, return_inverse=True
    )
    rows, cols = (pairs % variables).astype(int), (pairs // variables).astype(int)
    sparsity = ca.Sparsity.triplet(variables, variables, rows.tolist(), cols.tolist())
    matrix = _assembly(position, value_index, weight, len(pairs), offset)
    hessian = ca.MX(sparsity, ca.mtimes(matrix, ca.vertcat(*values)))
    p, lam_f = ca.MX.sym("p", 0, 1), ca.MX.sym("lam_f")
    return ca.Function(
        "nlp_hess_l", [x, p, lam_f, lam_g], [hessian],
        ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"],
    )  # fmt: skip


def constraint_jacobian(variables: int, constraints: int, pieces: list[Piece]) -> ca.Function:
    """IPOPT's ``jac_g``: (x, p) -> (g, dg/dx), g in the order of the pieces' ``rows``."""
    x = ca.MX.sym("x", variables)
    outputs, blocks, g_rows, triplets = [], [], [], []
    offset = 0
    for piece in pieces:
        count = piece.columns.shape[0]
        function = piece.functions["jacobian"]
        sparsity = function.sparsity_out(1)
        local_rows, local_cols = (np.asarray(i, int) for i in sparsity.get_triplet())
        values, entries = function.map(count)(
            _gather(x, piece.columns, piece.factors), ca.DM(piece.parameters)
        )
        outputs.append(ca.vec(values))
        blocks.append(ca.vec(_nonzeros(entries, count)))
        g_rows.append(piece.rows.ravel())  # instance by instance, as vec() stacks them
        nonzeros = len(local_rows)
        value_index = offset + np.arange(count * nonzeros).reshape(count, nonzeros)
        weight = piece.factors[:, local_cols]
        triplets.append((piece.rows[:, local_rows], piece.columns[:, local_cols], value_index,
                         weight))  # fmt: skip
        offset += count * nonzeros
    row, col, value_index, weight = (
        np.concatenate([t[i].ravel() for t in triplets]) for i in range(4)
    )
    pairs, position = np.unique(col.astype(np.int64) * constraints + row, return_inverse=True)
    rows, cols = (pairs % constraints).astype(int), (pairs // constraints).astype(int)
    sparsity = ca.Sparsity.triplet(constraints, variables, rows.tolist(), cols.tolist())
    jacobian = ca.MX(sparsity, ca.mtimes(_assembly(position, value_index, weight, len(pairs),
                                                   offset), ca.vertcat(*blocks)))  # fmt: skip
    order = np.concatenate(g_rows)
    g = ca.vertcat(*outputs)[np.argsort(order).tolist()]
    p = ca.MX.sym("p", 0, 1)
    return ca.Function("nlp_jac_g", [x, p], [g, jacobian], ["x", "p"], ["g", "jac_g_x"])


def constraint_values(variables: int, pieces: list[Piece]) -> ca.MX:
    """g(x) of the pieces, in the order of their ``rows``, and the symbol x."""
    x = ca.MX.sym("x", variables)
    outputs, g_rows = [], []
    for piece in pieces:
        count = piece.columns.shape[0]
        value = piece.functions["value"].map(count)
        outputs.append(ca.vec(value(_gather(x, piece.columns, piece.factors),
                                    ca.DM(piece.parameters))))  # fmt: skip
        g_rows.append(piece.rows.ravel())
    return x, ca.vertcat(*outputs)[np.argsort(np.concatenate(g_rows)).tolist()]


def _nonzeros(blocks: ca.MX, count: int) -> ca.MX:
    """The nonzeros of ``count`` side-by-side sparse blocks, instance by instance."""
    return blocks.nz[:]


def _assembly(position, value_index, weight, rows: int, columns: int) -> ca.DM:
    """The constant sparse matrix that adds each block value to its nonzero."""
    matrix = scipy.sparse.csc_matrix((weight, (position, value_index)), shape=(rows, columns))
    matrix.sum_duplicates()
    return ca.DM(ca.Sparsity(rows, columns, matrix.indptr.tolist(), matrix.indices.tolist()),
                 matrix.data)  # fmt: skip


def _gather(vector: ca.MX, index: np.ndarray, factors: np.ndarray) -> ca.MX:
    """The (ny, count) matrix factors * vector[index], one instance per column."""
    count, width = index.shape
    picked = vector[index.T.ravel(order="F").tolist()]
    return ca.reshape(picked, width, count) * ca.DM(factors.T)
