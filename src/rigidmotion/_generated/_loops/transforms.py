# Generated from book/transforms.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euclidean transforms in homogeneous coordinates (notes §2.6). Loop variant.

The kernels of ``rigidmotion._generated.transforms``, derived in book/transforms.ipynb, printed from
the same common-subexpression-eliminated scalar expressions as loops over a flattened batch: every
argument has its batch flattened into the first axis, all of the same length, followed by the
trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.transforms.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

prange = range

__all__ = ["transform", "transform_inv", "transform_point"]


def transform(R, t, out_T):
    """Homogeneous matrix T = [[R, t], [0^T, 1]] of the transform a' = R a + t.
    Notes eq. (2.100)-(2.102).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    out_T : array, shape (..., 4, 4)
    """
    for _i in prange(out_T.shape[0]):
        # inputs
        R_00 = R[_i, 0, 0]
        R_01 = R[_i, 0, 1]
        R_02 = R[_i, 0, 2]
        R_10 = R[_i, 1, 0]
        R_11 = R[_i, 1, 1]
        R_12 = R[_i, 1, 2]
        R_20 = R[_i, 2, 0]
        R_21 = R[_i, 2, 1]
        R_22 = R[_i, 2, 2]
        t_0 = t[_i, 0]
        t_1 = t[_i, 1]
        t_2 = t[_i, 2]
        # outputs
        out_T[_i, 0, 0] = R_00
        out_T[_i, 0, 1] = R_01
        out_T[_i, 0, 2] = R_02
        out_T[_i, 0, 3] = t_0
        out_T[_i, 1, 0] = R_10
        out_T[_i, 1, 1] = R_11
        out_T[_i, 1, 2] = R_12
        out_T[_i, 1, 3] = t_1
        out_T[_i, 2, 0] = R_20
        out_T[_i, 2, 1] = R_21
        out_T[_i, 2, 2] = R_22
        out_T[_i, 2, 3] = t_2
        out_T[_i, 3, 0] = 0
        out_T[_i, 3, 1] = 0
        out_T[_i, 3, 2] = 0
        out_T[_i, 3, 3] = 1
    return out_T


def transform_inv(R, t, out_T_inv):
    """Inverse [[R^T, -R^T t], [0^T, 1]] of the transform with rotation R and translation t.
    Notes eq. (2.104).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    out_T_inv : array, shape (..., 4, 4)
    """
    for _i in prange(out_T_inv.shape[0]):
        # inputs
        R_00 = R[_i, 0, 0]
        R_01 = R[_i, 0, 1]
        R_02 = R[_i, 0, 2]
        R_10 = R[_i, 1, 0]
        R_11 = R[_i, 1, 1]
        R_12 = R[_i, 1, 2]
        R_20 = R[_i, 2, 0]
        R_21 = R[_i, 2, 1]
        R_22 = R[_i, 2, 2]
        t_0 = t[_i, 0]
        t_1 = t[_i, 1]
        t_2 = t[_i, 2]
        # outputs
        out_T_inv[_i, 0, 0] = R_00
        out_T_inv[_i, 0, 1] = R_10
        out_T_inv[_i, 0, 2] = R_20
        out_T_inv[_i, 0, 3] = 0 - (R_00 * t_0 + R_10 * t_1 + R_20 * t_2)
        out_T_inv[_i, 1, 0] = R_01
        out_T_inv[_i, 1, 1] = R_11
        out_T_inv[_i, 1, 2] = R_21
        out_T_inv[_i, 1, 3] = 0 - (R_01 * t_0 + R_11 * t_1 + R_21 * t_2)
        out_T_inv[_i, 2, 0] = R_02
        out_T_inv[_i, 2, 1] = R_12
        out_T_inv[_i, 2, 2] = R_22
        out_T_inv[_i, 2, 3] = 0 - (R_02 * t_0 + R_12 * t_1 + R_22 * t_2)
        out_T_inv[_i, 3, 0] = 0
        out_T_inv[_i, 3, 1] = 0
        out_T_inv[_i, 3, 2] = 0
        out_T_inv[_i, 3, 3] = 1
    return out_T_inv


def transform_point(R, t, p, out_q):
    """The point R p + t, the first three rows of T [p; 1]. Notes eq. (2.100), (2.102).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    p : array, shape (..., 3)
    out_q : array, shape (..., 3)
    """
    for _i in prange(out_q.shape[0]):
        # inputs
        R_00 = R[_i, 0, 0]
        R_01 = R[_i, 0, 1]
        R_02 = R[_i, 0, 2]
        R_10 = R[_i, 1, 0]
        R_11 = R[_i, 1, 1]
        R_12 = R[_i, 1, 2]
        R_20 = R[_i, 2, 0]
        R_21 = R[_i, 2, 1]
        R_22 = R[_i, 2, 2]
        t_0 = t[_i, 0]
        t_1 = t[_i, 1]
        t_2 = t[_i, 2]
        p_0 = p[_i, 0]
        p_1 = p[_i, 1]
        p_2 = p[_i, 2]
        # outputs
        out_q[_i, 0] = t_0 + R_00 * p_0 + R_01 * p_1 + R_02 * p_2
        out_q[_i, 1] = t_1 + R_10 * p_0 + R_11 * p_1 + R_12 * p_2
        out_q[_i, 2] = t_2 + R_20 * p_0 + R_21 * p_1 + R_22 * p_2
    return out_q
