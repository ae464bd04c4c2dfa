# Generated from book/vectors.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Vectors and the cross-product matrix (notes §2.1). Loop variant.

The kernels of ``rigidmotion._generated.vectors``, derived in book/vectors.ipynb, printed from the
same common-subexpression-eliminated scalar expressions as loops over a flattened batch: every
argument has its batch flattened into the first axis, all of the same length, followed by the
trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.vectors.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

prange = range

__all__ = ["skew", "vee"]


def skew(u, out_S):
    """Cross-product matrix u^x of u, so that u^x v = u x v. Notes eq. (2.5).

    u : array, shape (..., 3)
    out_S : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _u = u.ravel()
    _out_S = out_S.reshape(-1)
    for _i in prange(out_S.shape[0]):
        # inputs
        u_0 = _u[3 * _i]
        u_1 = _u[3 * _i + 1]
        u_2 = _u[3 * _i + 2]
        # outputs
        _out_S[9 * _i] = 0
        _out_S[9 * _i + 1] = -u_2
        _out_S[9 * _i + 2] = u_1
        _out_S[9 * _i + 3] = u_2
        _out_S[9 * _i + 4] = 0
        _out_S[9 * _i + 5] = -u_0
        _out_S[9 * _i + 6] = -u_1
        _out_S[9 * _i + 7] = u_0
        _out_S[9 * _i + 8] = 0
    return out_S


def vee(S, out_u):
    """Vector of the skew-symmetric part (S - S^T)/2 of S; the inverse of skew.
    Notes eq. (2.5)-(2.6).

    S : array, shape (..., 3, 3)
    out_u : array, shape (..., 3)
    """
    for _i in prange(out_u.shape[0]):
        # inputs
        S_01 = S[_i, 0, 1]
        S_02 = S[_i, 0, 2]
        S_10 = S[_i, 1, 0]
        S_12 = S[_i, 1, 2]
        S_20 = S[_i, 2, 0]
        S_21 = S[_i, 2, 1]
        # outputs
        out_u[_i, 0] = (1 / 2) * S_21 - (1 / 2) * S_12
        out_u[_i, 1] = (1 / 2) * S_02 - (1 / 2) * S_20
        out_u[_i, 2] = (1 / 2) * S_10 - (1 / 2) * S_01
    return out_u
