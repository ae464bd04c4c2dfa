# Generated from book/euler_parameters.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler parameters and the direction cosine matrix (notes §2.5.4). Loop variant.

The kernels of ``rigidmotion._generated.euler_parameters``, derived in book/euler_parameters.ipynb,
printed from the same common-subexpression-eliminated scalar expressions as loops over a flattened
batch: every argument has its batch flattened into the first axis, all of the same length, followed
by the trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.euler_parameters.<kernel>.signature``). :mod:`rigidmotion._backend`
flattens and broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = [
    "rotation_matrix_from_quat",
    "dcm_from_quat",
    "quat_from_dcm",
    "quat_from_rotation_matrix",
    "rotvec_from_rotation_matrix",
    "quat_from_dcm_and_det",
    "quat_from_rotation_matrix_and_det",
    "rotvec_from_rotation_matrix_and_det",
    "quat_from_dcm_pivots",
    "quat_from_dcm_branch0",
    "quat_from_dcm_branch1",
    "quat_from_dcm_branch2",
    "quat_from_dcm_branch3",
]


def rotation_matrix_from_quat(q, out_R):
    """Active rotation matrix R_ba(q/|q|) of a non-zero quaternion q = [q0, q1, q2, q3].
    Notes eq. (2.86).

    q : array, shape (..., 4)
    out_R : array, shape (..., 3, 3)

    Guard: (n2 >= 1.0e-280) & (n2 <= 1.0e+290) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_R = out_R.reshape(-1)
    _failed = 0
    for _i in prange(out_R.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # guard
        n2 = q_0**2 + q_1**2 + q_2**2 + q_3**2
        if not ((n2 >= 1.0e-280) & (n2 <= 1.0e290)):
            _failed += 1
            continue
        # steps and common subexpressions
        s = 2 / n2
        u_1 = q_1 * s
        u_2 = q_2 * s
        u_3 = q_3 * s
        p_22 = q_2 * u_2
        p_33 = q_3 * u_3
        x0 = p_33 - 1
        p_03 = q_0 * u_3
        p_12 = q_1 * u_2
        p_02 = q_0 * u_2
        p_13 = q_1 * u_3
        p_11 = q_1 * u_1
        p_01 = q_0 * u_1
        p_23 = q_2 * u_3
        # outputs
        _out_R[9 * _i] = 0 - (x0 + p_22)
        _out_R[9 * _i + 1] = p_12 - p_03
        _out_R[9 * _i + 2] = p_02 + p_13
        _out_R[9 * _i + 3] = p_03 + p_12
        _out_R[9 * _i + 4] = 0 - (x0 + p_11)
        _out_R[9 * _i + 5] = p_23 - p_01
        _out_R[9 * _i + 6] = p_13 - p_02
        _out_R[9 * _i + 7] = p_01 + p_23
        _out_R[9 * _i + 8] = 1 - p_11 - p_22
    return _failed


def dcm_from_quat(q, out_C):
    """Direction cosine matrix C_ba(q/|q|) = R_ba(q/|q|)^T of a non-zero quaternion.
    Notes eq. (2.87).

    q : array, shape (..., 4)
    out_C : array, shape (..., 3, 3)

    Guard: (n2 >= 1.0e-280) & (n2 <= 1.0e+290) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_C = out_C.reshape(-1)
    _failed = 0
    for _i in prange(out_C.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # guard
        n2 = q_0**2 + q_1**2 + q_2**2 + q_3**2
        if not ((n2 >= 1.0e-280) & (n2 <= 1.0e290)):
            _failed += 1
            continue
        # steps and common subexpressions
        s = 2 / n2
        u_1 = q_1 * s
        u_2 = q_2 * s
        u_3 = q_3 * s
        p_22 = q_2 * u_2
        p_33 = q_3 * u_3
        x0 = p_33 - 1
        p_03 = q_0 * u_3
        p_12 = q_1 * u_2
        p_02 = q_0 * u_2
        p_13 = q_1 * u_3
        p_11 = q_1 * u_1
        p_01 = q_0 * u_1
        p_23 = q_2 * u_3
        # outputs
        _out_C[9 * _i] = 0 - (x0 + p_22)
        _out_C[9 * _i + 1] = p_03 + p_12
        _out_C[9 * _i + 2] = p_13 - p_02
        _out_C[9 * _i + 3] = p_12 - p_03
        _out_C[9 * _i + 4] = 0 - (x0 + p_11)
        _out_C[9 * _i + 5] = p_01 + p_23
        _out_C[9 * _i + 6] = p_02 + p_13
        _out_C[9 * _i + 7] = p_23 - p_01
        _out_C[9 * _i + 8] = 1 - p_11 - p_22
    return _failed


def quat_from_dcm(C, out_q):
    """Unit quaternion (w >= 0) of C by the column of K(C) of the largest pivot.
    Notes eq. (2.91)-(2.96).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    _failed = 0
    for _i in prange(out_q.shape[0]):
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
        # guard
        x0 = C_00 + C_11
        x1 = x0 + C_22
        x2 = -C_22
        x3 = x0 + x2
        x4 = C_00 - C_11
        x5 = x4 + C_22
        x6 = C_11 + C_22 - C_00
        x7 = (x1 >= -x3) & (x1 >= -x5) & (x1 >= -x6)
        x8 = C_12 - C_21
        x9 = (x6 <= x3) & (x6 <= x5)
        x10 = C_20 - C_02
        x11 = x5 <= x3
        x12 = C_01 - C_10
        x13 = C_01 + C_10
        x14 = C_02 + C_20
        x15 = C_12 + C_21
        n_0 = x12
        n_0 = x10 if x11 else n_0
        n_0 = x8 if x9 else n_0
        n_0 = 1 + x1 if x7 else n_0
        n_1 = x14
        n_1 = x13 if x11 else n_1
        n_1 = 1 + x2 + x4 if x9 else n_1
        n_1 = x8 if x7 else n_1
        n_2 = x15
        n_2 = 1 - x5 if x11 else n_2
        n_2 = x13 if x9 else n_2
        n_2 = x10 if x7 else n_2
        n_3 = 1 - x3
        n_3 = x15 if x11 else n_3
        n_3 = x14 if x9 else n_3
        n_3 = x12 if x7 else n_3
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        if not (
            math.isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22)
            and ((n_sq >= 1.0e-280) & (n_sq <= 1.0e290))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        x16 = ((-1) if (n_0 < 0) else (1)) / math.sqrt(n_sq)
        # outputs
        out_q[_i, 0] = n_0 * x16
        out_q[_i, 1] = n_1 * x16
        out_q[_i, 2] = n_2 * x16
        out_q[_i, 3] = n_3 * x16
    return _failed


def quat_from_rotation_matrix(R, out_q):
    """Unit quaternion (w >= 0) of an active R = C^T by the column of K of the largest pivot.
    Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    _failed = 0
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
        # guard
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = (x1 >= -x3) & (x1 >= -x5) & (x1 >= -x6)
        x8 = R_21 - R_12
        x9 = (x6 <= x3) & (x6 <= x5)
        x10 = R_02 - R_20
        x11 = x5 <= x3
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = x12
        n_0 = x10 if x11 else n_0
        n_0 = x8 if x9 else n_0
        n_0 = 1 + x1 if x7 else n_0
        n_1 = x14
        n_1 = x13 if x11 else n_1
        n_1 = 1 + x2 + x4 if x9 else n_1
        n_1 = x8 if x7 else n_1
        n_2 = x15
        n_2 = 1 - x5 if x11 else n_2
        n_2 = x13 if x9 else n_2
        n_2 = x10 if x7 else n_2
        n_3 = 1 - x3
        n_3 = x15 if x11 else n_3
        n_3 = x14 if x9 else n_3
        n_3 = x12 if x7 else n_3
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        if not (
            math.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
            and ((n_sq >= 1.0e-280) & (n_sq <= 1.0e290))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        x16 = ((-1) if (n_0 < 0) else (1)) / math.sqrt(n_sq)
        # outputs
        out_q[_i, 0] = n_0 * x16
        out_q[_i, 1] = n_1 * x16
        out_q[_i, 2] = n_2 * x16
        out_q[_i, 3] = n_3 * x16
    return _failed


def rotvec_from_rotation_matrix(R, out_r):
    """Rotation vector (angle in [0, pi]) of an active R from the column of K of the largest pivot.
    Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_r : array, shape (..., 3)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    _failed = 0
    for _i in prange(out_r.shape[0]):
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
        # guard
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = (x1 >= -x3) & (x1 >= -x5) & (x1 >= -x6)
        x8 = R_21 - R_12
        x9 = (x6 <= x3) & (x6 <= x5)
        x10 = R_02 - R_20
        x11 = x5 <= x3
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = x12
        n_0 = x10 if x11 else n_0
        n_0 = x8 if x9 else n_0
        n_0 = 1 + x1 if x7 else n_0
        n_1 = x14
        n_1 = x13 if x11 else n_1
        n_1 = 1 + x2 + x4 if x9 else n_1
        n_1 = x8 if x7 else n_1
        n_2 = x15
        n_2 = 1 - x5 if x11 else n_2
        n_2 = x13 if x9 else n_2
        n_2 = x10 if x7 else n_2
        n_3 = 1 - x3
        n_3 = x15 if x11 else n_3
        n_3 = x14 if x9 else n_3
        n_3 = x12 if x7 else n_3
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        if not (
            math.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
            and ((n_sq >= 1.0e-280) & (n_sq <= 1.0e290))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        x16 = abs(n_0)
        x17 = nv_sq > 0
        nv = math.sqrt(nv_sq)
        h = math.atan2(nv, x16)
        f_num = 1
        f_num = h if x17 else f_num
        f_den = x16
        f_den = nv if x17 else f_den
        x18 = 2 * f_num * ((-1) if (n_0 < 0) else (1)) / f_den
        # outputs
        out_r[_i, 0] = n_1 * x18
        out_r[_i, 1] = n_2 * x18
        out_r[_i, 2] = n_3 * x18
    return _failed


def quat_from_dcm_and_det(C, out_q, out_d):
    """quat_from_dcm, and det C for the window (ep-det-window). Notes eq. (2.18), (2.91)-(2.96).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    out_d : array, shape (...)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    _failed = 0
    for _i in prange(out_q.shape[0]):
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
        # guard
        x0 = C_00 + C_11
        x1 = x0 + C_22
        x2 = -C_22
        x3 = x0 + x2
        x4 = C_00 - C_11
        x5 = x4 + C_22
        x6 = C_11 + C_22 - C_00
        x7 = (x1 >= -x3) & (x1 >= -x5) & (x1 >= -x6)
        x8 = C_12 - C_21
        x9 = (x6 <= x3) & (x6 <= x5)
        x10 = C_20 - C_02
        x11 = x5 <= x3
        x12 = C_01 - C_10
        x13 = C_01 + C_10
        x14 = C_02 + C_20
        x15 = C_12 + C_21
        n_0 = x12
        n_0 = x10 if x11 else n_0
        n_0 = x8 if x9 else n_0
        n_0 = 1 + x1 if x7 else n_0
        n_1 = x14
        n_1 = x13 if x11 else n_1
        n_1 = 1 + x2 + x4 if x9 else n_1
        n_1 = x8 if x7 else n_1
        n_2 = x15
        n_2 = 1 - x5 if x11 else n_2
        n_2 = x13 if x9 else n_2
        n_2 = x10 if x7 else n_2
        n_3 = 1 - x3
        n_3 = x15 if x11 else n_3
        n_3 = x14 if x9 else n_3
        n_3 = x12 if x7 else n_3
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        if not (
            math.isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22)
            and ((n_sq >= 1.0e-280) & (n_sq <= 1.0e290))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        x16 = ((-1) if (n_0 < 0) else (1)) / math.sqrt(n_sq)
        det_C = (
            C_20 * (C_01 * C_12 - C_02 * C_11)
            + C_21 * (C_02 * C_10 - C_00 * C_12)
            + C_22 * (C_00 * C_11 - C_01 * C_10)
        )
        # outputs
        out_q[_i, 0] = n_0 * x16
        out_q[_i, 1] = n_1 * x16
        out_q[_i, 2] = n_2 * x16
        out_q[_i, 3] = n_3 * x16
        out_d[_i] = det_C
    return _failed


def quat_from_rotation_matrix_and_det(R, out_q, out_d):
    """quat_from_rotation_matrix, and det R for the window (ep-det-window). Notes eq. (2.18),
    (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    out_d : array, shape (...)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    _failed = 0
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
        # guard
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = (x1 >= -x3) & (x1 >= -x5) & (x1 >= -x6)
        x8 = R_21 - R_12
        x9 = (x6 <= x3) & (x6 <= x5)
        x10 = R_02 - R_20
        x11 = x5 <= x3
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = x12
        n_0 = x10 if x11 else n_0
        n_0 = x8 if x9 else n_0
        n_0 = 1 + x1 if x7 else n_0
        n_1 = x14
        n_1 = x13 if x11 else n_1
        n_1 = 1 + x2 + x4 if x9 else n_1
        n_1 = x8 if x7 else n_1
        n_2 = x15
        n_2 = 1 - x5 if x11 else n_2
        n_2 = x13 if x9 else n_2
        n_2 = x10 if x7 else n_2
        n_3 = 1 - x3
        n_3 = x15 if x11 else n_3
        n_3 = x14 if x9 else n_3
        n_3 = x12 if x7 else n_3
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        if not (
            math.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
            and ((n_sq >= 1.0e-280) & (n_sq <= 1.0e290))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        x16 = ((-1) if (n_0 < 0) else (1)) / math.sqrt(n_sq)
        det_C = (
            R_20 * (R_01 * R_12 - R_02 * R_11)
            + R_21 * (R_02 * R_10 - R_00 * R_12)
            + R_22 * (R_00 * R_11 - R_01 * R_10)
        )
        # outputs
        out_q[_i, 0] = n_0 * x16
        out_q[_i, 1] = n_1 * x16
        out_q[_i, 2] = n_2 * x16
        out_q[_i, 3] = n_3 * x16
        out_d[_i] = det_C
    return _failed


def rotvec_from_rotation_matrix_and_det(R, out_r, out_d):
    """rotvec_from_rotation_matrix, and det R for the window (ep-det-window). Notes eq. (2.18),
    (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_r : array, shape (..., 3)
    out_d : array, shape (...)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    _failed = 0
    for _i in prange(out_r.shape[0]):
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
        # guard
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = (x1 >= -x3) & (x1 >= -x5) & (x1 >= -x6)
        x8 = R_21 - R_12
        x9 = (x6 <= x3) & (x6 <= x5)
        x10 = R_02 - R_20
        x11 = x5 <= x3
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = x12
        n_0 = x10 if x11 else n_0
        n_0 = x8 if x9 else n_0
        n_0 = 1 + x1 if x7 else n_0
        n_1 = x14
        n_1 = x13 if x11 else n_1
        n_1 = 1 + x2 + x4 if x9 else n_1
        n_1 = x8 if x7 else n_1
        n_2 = x15
        n_2 = 1 - x5 if x11 else n_2
        n_2 = x13 if x9 else n_2
        n_2 = x10 if x7 else n_2
        n_3 = 1 - x3
        n_3 = x15 if x11 else n_3
        n_3 = x14 if x9 else n_3
        n_3 = x12 if x7 else n_3
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        if not (
            math.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
            and ((n_sq >= 1.0e-280) & (n_sq <= 1.0e290))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        x16 = abs(n_0)
        x17 = nv_sq > 0
        nv = math.sqrt(nv_sq)
        h = math.atan2(nv, x16)
        f_num = 1
        f_num = h if x17 else f_num
        f_den = x16
        f_den = nv if x17 else f_den
        x18 = 2 * f_num * ((-1) if (n_0 < 0) else (1)) / f_den
        det_C = (
            R_20 * (R_01 * R_12 - R_02 * R_11)
            + R_21 * (R_02 * R_10 - R_00 * R_12)
            + R_22 * (R_00 * R_11 - R_01 * R_10)
        )
        # outputs
        out_r[_i, 0] = n_1 * x18
        out_r[_i, 1] = n_2 * x18
        out_r[_i, 2] = n_3 * x18
        out_d[_i] = det_C
    return _failed


def quat_from_dcm_pivots(C, out_t):
    """The four pivots 4 q_i^2 of a direction cosine matrix (diagonal of K(C)). Notes eq. (2.96).

    C : array, shape (..., 3, 3)
    out_t : array, shape (..., 4)
    """
    for _i in prange(out_t.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_11 = C[_i, 1, 1]
        C_22 = C[_i, 2, 2]
        # common subexpressions
        x0 = 1 + C_00
        x1 = -C_11
        x2 = -C_22
        x3 = C_00 - 1
        # outputs
        out_t[_i, 0] = x0 + C_11 + C_22
        out_t[_i, 1] = x0 + x1 + x2
        out_t[_i, 2] = 0 - (x1 + x3 + C_22)
        out_t[_i, 3] = 0 - (x2 + x3 + C_11)
    return out_t


def quat_from_dcm_branch0(C, out_q):
    """Quaternion of C by the formula with pivot q_0, with q_0 >= 0. Notes eq. (2.92).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in prange(out_q.shape[0]):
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
        # common subexpressions
        x0 = math.sqrt(1 + C_00 + C_11 + C_22)
        x1 = (1 / 2) / x0
        # outputs
        out_q[_i, 0] = (1 / 2) * x0
        out_q[_i, 1] = x1 * (C_12 - C_21)
        out_q[_i, 2] = x1 * (C_20 - C_02)
        out_q[_i, 3] = x1 * (C_01 - C_10)
    return out_q


def quat_from_dcm_branch1(C, out_q):
    """Quaternion of C by the formula with pivot q_1, with q_0 >= 0. Notes eq. (2.93).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in prange(out_q.shape[0]):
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
        # common subexpressions
        x0 = C_12 - C_21
        x1 = math.sqrt(1 + C_00 - C_11 - C_22)
        x2 = (1 / 2) * ((-1) if (x0 < 0) else (1))
        x3 = x2 / x1
        # outputs
        out_q[_i, 0] = x0 * x3
        out_q[_i, 1] = x1 * x2
        out_q[_i, 2] = x3 * (C_01 + C_10)
        out_q[_i, 3] = x3 * (C_02 + C_20)
    return out_q


def quat_from_dcm_branch2(C, out_q):
    """Quaternion of C by the formula with pivot q_2, with q_0 >= 0. Notes eq. (2.94).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in prange(out_q.shape[0]):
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
        # common subexpressions
        x0 = C_02 - C_20
        x1 = math.sqrt(1 + C_11 - C_00 - C_22)
        x2 = (1 / 2) * ((-1) if (x0 > 0) else (1))
        x3 = x2 / x1
        # outputs
        out_q[_i, 0] = -x0 * x3
        out_q[_i, 1] = x3 * (C_01 + C_10)
        out_q[_i, 2] = x1 * x2
        out_q[_i, 3] = x3 * (C_12 + C_21)
    return out_q


def quat_from_dcm_branch3(C, out_q):
    """Quaternion of C by the formula with pivot q_3, with q_0 >= 0. Notes eq. (2.95).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in prange(out_q.shape[0]):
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
        # common subexpressions
        x0 = C_01 - C_10
        x1 = math.sqrt(1 + C_22 - C_00 - C_11)
        x2 = (1 / 2) * ((-1) if (x0 < 0) else (1))
        x3 = x2 / x1
        # outputs
        out_q[_i, 0] = x0 * x3
        out_q[_i, 1] = x3 * (C_02 + C_20)
        out_q[_i, 2] = x3 * (C_12 + C_21)
        out_q[_i, 3] = x1 * x2
    return out_q
