# Generated from book/quaternions.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Quaternions and their product (notes §2.5.1-2.5.2). Loop variant.

The kernels of ``rigidmotion._generated.quaternion``, derived in book/quaternions.ipynb, printed
from the same common-subexpression-eliminated scalar expressions as loops over a flattened batch:
every argument has its batch flattened into the first axis, all of the same length, followed by the
trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.quaternion.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = [
    "quat_mul",
    "quat_mul_checked",
    "quat_conj",
    "quat_norm",
    "quat_inv",
    "quat_left",
    "quat_right",
]


def quat_mul(p, q, out_pq):
    """Hamilton product pq of two quaternions [w, x, y, z]. Notes eq. (2.58), corrected, (2.62).

    p : array, shape (..., 4)
    q : array, shape (..., 4)
    out_pq : array, shape (..., 4)
    """
    # flat views of the arrays of items
    _p = p.ravel()
    _q = q.ravel()
    _out_pq = out_pq.reshape(-1)
    for _i in prange(out_pq.shape[0]):
        # inputs
        p_0 = _p[4 * _i]
        p_1 = _p[4 * _i + 1]
        p_2 = _p[4 * _i + 2]
        p_3 = _p[4 * _i + 3]
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # outputs
        _out_pq[4 * _i] = p_0 * q_0 - p_1 * q_1 - p_2 * q_2 - p_3 * q_3
        _out_pq[4 * _i + 1] = p_0 * q_1 + p_1 * q_0 + p_2 * q_3 - p_3 * q_2
        _out_pq[4 * _i + 2] = p_0 * q_2 + p_2 * q_0 + p_3 * q_1 - p_1 * q_3
        _out_pq[4 * _i + 3] = p_0 * q_3 + p_1 * q_2 + p_3 * q_0 - p_2 * q_1
    return out_pq


def quat_mul_checked(p, q, out_pq):
    """Hamilton product pq of two quaternions, refusing items whose product could overflow (or with
    a NaN or an infinity). Notes eq. (2.58), corrected, (2.62).

    p : array, shape (..., 4)
    q : array, shape (..., 4)
    out_pq : array, shape (..., 4)

    Guard: (p_0**2 + p_1**2 + p_2**2 + p_3**2 <= 1.0e+300) & (q_0**2 + q_1**2 + q_2**2 + q_3**2 <=
    1.0e+300) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _p = p.ravel()
    _q = q.ravel()
    _out_pq = out_pq.reshape(-1)
    _failed = 0
    for _i in prange(out_pq.shape[0]):
        # inputs
        p_0 = _p[4 * _i]
        p_1 = _p[4 * _i + 1]
        p_2 = _p[4 * _i + 2]
        p_3 = _p[4 * _i + 3]
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # guard
        if not (
            (p_0**2 + p_1**2 + p_2**2 + p_3**2 <= 1.0e300)
            & (q_0**2 + q_1**2 + q_2**2 + q_3**2 <= 1.0e300)
        ):
            _failed += 1
            continue
        # outputs
        _out_pq[4 * _i] = p_0 * q_0 - p_1 * q_1 - p_2 * q_2 - p_3 * q_3
        _out_pq[4 * _i + 1] = p_0 * q_1 + p_1 * q_0 + p_2 * q_3 - p_3 * q_2
        _out_pq[4 * _i + 2] = p_0 * q_2 + p_2 * q_0 + p_3 * q_1 - p_1 * q_3
        _out_pq[4 * _i + 3] = p_0 * q_3 + p_1 * q_2 + p_3 * q_0 - p_2 * q_1
    return _failed


def quat_conj(q, out_q_conj):
    """Conjugate q* = [s, -v] of a quaternion. Notes eq. (2.64), corrected, (2.65).

    q : array, shape (..., 4)
    out_q_conj : array, shape (..., 4)
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_q_conj = out_q_conj.reshape(-1)
    for _i in prange(out_q_conj.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # outputs
        _out_q_conj[4 * _i] = q_0
        _out_q_conj[4 * _i + 1] = -q_1
        _out_q_conj[4 * _i + 2] = -q_2
        _out_q_conj[4 * _i + 3] = -q_3
    return out_q_conj


def quat_norm(q, out_norm):
    """Norm ||q|| = sqrt(q q*) of a quaternion. Notes eq. (2.46), (2.66).

    q : array, shape (..., 4)
    out_norm : array, shape (...)
    """
    # flat views of the arrays of items
    _q = q.ravel()
    for _i in prange(out_norm.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # outputs
        out_norm[_i] = math.sqrt(q_0**2 + q_1**2 + q_2**2 + q_3**2)
    return out_norm


def quat_inv(q, out_q_inv):
    """Inverse q* / ||q||^2 of a non-zero quaternion (the caller checks q != 0). Notes eq. (2.68).

    q : array, shape (..., 4)
    out_q_inv : array, shape (..., 4)
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_q_inv = out_q_inv.reshape(-1)
    for _i in prange(out_q_inv.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # common subexpressions
        x0 = 1 / (q_0**2 + q_1**2 + q_2**2 + q_3**2)
        # outputs
        _out_q_inv[4 * _i] = q_0 * x0
        _out_q_inv[4 * _i + 1] = -q_1 * x0
        _out_q_inv[4 * _i + 2] = -q_2 * x0
        _out_q_inv[4 * _i + 3] = -q_3 * x0
    return out_q_inv


def quat_left(q, out_L):
    """Left multiplication matrix L(q), with q p = L(q) p. Notes eq. (2.59).

    q : array, shape (..., 4)
    out_L : array, shape (..., 4, 4)
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_L = out_L.reshape(-1)
    for _i in prange(out_L.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # common subexpressions
        x0 = -q_1
        x1 = -q_2
        x2 = -q_3
        # outputs
        _out_L[16 * _i] = q_0
        _out_L[16 * _i + 1] = x0
        _out_L[16 * _i + 2] = x1
        _out_L[16 * _i + 3] = x2
        _out_L[16 * _i + 4] = q_1
        _out_L[16 * _i + 5] = q_0
        _out_L[16 * _i + 6] = x2
        _out_L[16 * _i + 7] = q_2
        _out_L[16 * _i + 8] = q_2
        _out_L[16 * _i + 9] = q_3
        _out_L[16 * _i + 10] = q_0
        _out_L[16 * _i + 11] = x0
        _out_L[16 * _i + 12] = q_3
        _out_L[16 * _i + 13] = x1
        _out_L[16 * _i + 14] = q_1
        _out_L[16 * _i + 15] = q_0
    return out_L


def quat_right(q, out_R):
    """Right multiplication matrix R(q), with p q = R(q) p. Notes eq. (2.60), corrected.

    q : array, shape (..., 4)
    out_R : array, shape (..., 4, 4)
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_R = out_R.reshape(-1)
    for _i in prange(out_R.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # common subexpressions
        x0 = -q_1
        x1 = -q_2
        x2 = -q_3
        # outputs
        _out_R[16 * _i] = q_0
        _out_R[16 * _i + 1] = x0
        _out_R[16 * _i + 2] = x1
        _out_R[16 * _i + 3] = x2
        _out_R[16 * _i + 4] = q_1
        _out_R[16 * _i + 5] = q_0
        _out_R[16 * _i + 6] = q_3
        _out_R[16 * _i + 7] = x1
        _out_R[16 * _i + 8] = q_2
        _out_R[16 * _i + 9] = x2
        _out_R[16 * _i + 10] = q_0
        _out_R[16 * _i + 11] = q_1
        _out_R[16 * _i + 12] = q_3
        _out_R[16 * _i + 13] = q_2
        _out_R[16 * _i + 14] = x0
        _out_R[16 * _i + 15] = q_0
    return out_R
