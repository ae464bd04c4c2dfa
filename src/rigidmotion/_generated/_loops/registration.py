# Generated from book/absolute_orientation.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Rotation and pose from matched points (beyond the notes: Horn's closed form). Loop variant.

The kernels of ``rigidmotion._generated.registration``, derived in book/absolute_orientation.ipynb,
printed from the same common-subexpression-eliminated scalar expressions as loops over a flattened
batch: every argument has its batch flattened into the first axis, all of the same length, followed
by the trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.registration.<kernel>.signature``). :mod:`rigidmotion._backend` flattens
and broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

prange = range

__all__ = ["horn_matrix"]


def horn_matrix(M, out_N):
    """Horn's symmetric 4x4 matrix N(M) of a cross-covariance matrix M = sum w a' b'^T.
    Notes eq. (2.59)-(2.60), book: ao-horn-blocks.

    M : array, shape (..., 3, 3)
    out_N : array, shape (..., 4, 4)
    """
    for _i in prange(out_N.shape[0]):
        # inputs
        M_00 = M[_i, 0, 0]
        M_01 = M[_i, 0, 1]
        M_02 = M[_i, 0, 2]
        M_10 = M[_i, 1, 0]
        M_11 = M[_i, 1, 1]
        M_12 = M[_i, 1, 2]
        M_20 = M[_i, 2, 0]
        M_21 = M[_i, 2, 1]
        M_22 = M[_i, 2, 2]
        # common subexpressions
        x0 = M_11 + M_22
        x1 = M_12 - M_21
        x2 = M_20 - M_02
        x3 = M_01 - M_10
        x4 = M_01 + M_10
        x5 = M_02 + M_20
        x6 = M_12 + M_21
        # outputs
        out_N[_i, 0, 0] = x0 + M_00
        out_N[_i, 0, 1] = x1
        out_N[_i, 0, 2] = x2
        out_N[_i, 0, 3] = x3
        out_N[_i, 1, 0] = x1
        out_N[_i, 1, 1] = M_00 - x0
        out_N[_i, 1, 2] = x4
        out_N[_i, 1, 3] = x5
        out_N[_i, 2, 0] = x2
        out_N[_i, 2, 1] = x4
        out_N[_i, 2, 2] = M_11 - M_00 - M_22
        out_N[_i, 2, 3] = x6
        out_N[_i, 3, 0] = x3
        out_N[_i, 3, 1] = x5
        out_N[_i, 3, 2] = x6
        out_N[_i, 3, 3] = M_22 - M_00 - M_11
    return out_N
