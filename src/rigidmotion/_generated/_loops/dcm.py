# Generated from book/dcm.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Direction cosine matrices (notes §2.2). Loop variant.

The kernels of ``rigidmotion._generated.dcm``, derived in book/dcm.ipynb, printed from the same
common-subexpression-eliminated scalar expressions as loops over a flattened batch: every argument
has its batch flattened into the first axis, all of the same length, followed by the trailing
dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.dcm.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

prange = range

__all__ = ["dcm_constraints", "dcm_det"]


def dcm_constraints(C, out_r):
    """The six constraint residuals of a direction cosine matrix. Notes eq. (2.14)-(2.15).

    C : array, shape (..., 3, 3)
    out_r : array, shape (..., 6)
    """
    for _i in prange(out_r.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_r[_i, 0] = C_00**2 + C_01**2 + C_02**2 - 1
        out_r[_i, 1] = C_10**2 + C_11**2 + C_12**2 - 1
        out_r[_i, 2] = C_20**2 + C_21**2 + C_22**2 - 1
        out_r[_i, 3] = C_00 * C_10 + C_01 * C_11 + C_02 * C_12
        out_r[_i, 4] = C_00 * C_20 + C_01 * C_21 + C_02 * C_22
        out_r[_i, 5] = C_10 * C_20 + C_11 * C_21 + C_12 * C_22
    return out_r


def dcm_det(C, out_d):
    """The determinant of a direction cosine matrix, the triple product of its rows.
    Notes eq. (2.18)-(2.19).

    C : array, shape (..., 3, 3)
    out_d : array, shape (...)
    """
    for _i in prange(out_d.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_d[_i] = (
            C_20 * (C_01 * C_12 - C_02 * C_11)
            + C_21 * (C_02 * C_10 - C_00 * C_12)
            + C_22 * (C_00 * C_11 - C_01 * C_10)
        )
    return out_d
