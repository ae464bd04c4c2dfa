# Generated from book/euler_parameters.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler parameters and the direction cosine matrix (notes §2.5.4).

Kernels derived in book/euler_parameters.ipynb. Each takes float arrays whose trailing dimensions
are given in its ``signature`` and whose leading dimensions broadcast, and writes every output
component into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded
returns its ``out`` arrays; a guarded one returns the number of items its guard refused (0: every
output is written). Each kernel's ``loop`` is its twin in
``rigidmotion._generated._loops.euler_parameters``. The public, validated functions that call these
kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import euler_parameters as _loops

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
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        n2 = q_0**2 + q_1**2 + q_2**2 + q_3**2
        _failed = 0
        if not (
            numpy.size(n2) == 0
            or (
                1e-280 <= numpy.minimum.reduce(n2, axis=None)
                and numpy.maximum.reduce(n2, axis=None) <= 1e290
            )
        ):
            _valid = numpy.logical_and(
                numpy.greater_equal(n2, 1.0e-280), numpy.less_equal(n2, 1.0e290)
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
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
    numpy.subtract(0, x0 + p_22, out=out_R[..., 0, 0])
    numpy.subtract(p_12, p_03, out=out_R[..., 0, 1])
    numpy.add(p_02, p_13, out=out_R[..., 0, 2])
    numpy.add(p_03, p_12, out=out_R[..., 1, 0])
    numpy.subtract(0, x0 + p_11, out=out_R[..., 1, 1])
    numpy.subtract(p_23, p_01, out=out_R[..., 1, 2])
    numpy.subtract(p_13, p_02, out=out_R[..., 2, 0])
    numpy.add(p_01, p_23, out=out_R[..., 2, 1])
    numpy.subtract(1, p_11 + p_22, out=out_R[..., 2, 2])
    return 0


rotation_matrix_from_quat.signature = {
    "inputs": {"q": (4,)},
    "outputs": {"R": (3, 3)},
    "guarded": True,
}
rotation_matrix_from_quat.loop = _loops.rotation_matrix_from_quat


def dcm_from_quat(q, out_C):
    """Direction cosine matrix C_ba(q/|q|) = R_ba(q/|q|)^T of a non-zero quaternion.
    Notes eq. (2.87).

    q : array, shape (..., 4)
    out_C : array, shape (..., 3, 3)

    Guard: (n2 >= 1.0e-280) & (n2 <= 1.0e+290) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        n2 = q_0**2 + q_1**2 + q_2**2 + q_3**2
        _failed = 0
        if not (
            numpy.size(n2) == 0
            or (
                1e-280 <= numpy.minimum.reduce(n2, axis=None)
                and numpy.maximum.reduce(n2, axis=None) <= 1e290
            )
        ):
            _valid = numpy.logical_and(
                numpy.greater_equal(n2, 1.0e-280), numpy.less_equal(n2, 1.0e290)
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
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
    numpy.subtract(0, x0 + p_22, out=out_C[..., 0, 0])
    numpy.add(p_03, p_12, out=out_C[..., 0, 1])
    numpy.subtract(p_13, p_02, out=out_C[..., 0, 2])
    numpy.subtract(p_12, p_03, out=out_C[..., 1, 0])
    numpy.subtract(0, x0 + p_11, out=out_C[..., 1, 1])
    numpy.add(p_01, p_23, out=out_C[..., 1, 2])
    numpy.add(p_02, p_13, out=out_C[..., 2, 0])
    numpy.subtract(p_23, p_01, out=out_C[..., 2, 1])
    numpy.subtract(1, p_11 + p_22, out=out_C[..., 2, 2])
    return 0


dcm_from_quat.signature = {"inputs": {"q": (4,)}, "outputs": {"C": (3, 3)}, "guarded": True}
dcm_from_quat.loop = _loops.dcm_from_quat


def quat_from_dcm(C, out_q):
    """Unit quaternion (w >= 0) of C by the column of K(C) of the largest pivot.
    Notes eq. (2.91)-(2.96).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = C_00 + C_11
        x1 = x0 + C_22
        x2 = -C_22
        x3 = x0 + x2
        x4 = C_00 - C_11
        x5 = x4 + C_22
        x6 = C_11 + C_22 - C_00
        x7 = numpy.logical_and(
            numpy.logical_and(numpy.greater_equal(x1, -x3), numpy.greater_equal(x1, -x5)),
            numpy.greater_equal(x1, -x6),
        )
        x8 = C_12 - C_21
        x9 = numpy.logical_and(numpy.less_equal(x6, x3), numpy.less_equal(x6, x5))
        x10 = C_20 - C_02
        x11 = numpy.less_equal(x5, x3)
        x12 = C_01 - C_10
        x13 = C_01 + C_10
        x14 = C_02 + C_20
        x15 = C_12 + C_21
        n_0 = numpy.where(x7, 1 + x1, numpy.where(x9, x8, numpy.where(x11, x10, x12)))
        n_1 = numpy.where(x7, x8, numpy.where(x9, 1 + x2 + x4, numpy.where(x11, x13, x14)))
        n_2 = numpy.where(x7, x10, numpy.where(x9, x13, numpy.where(x11, 1 - x5, x15)))
        n_3 = numpy.where(x7, x12, numpy.where(x9, x14, numpy.where(x11, x15, 1 - x3)))
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        _failed = 0
        if not (
            numpy.size(n_sq) == 0
            or (
                (
                    1e-280 <= numpy.minimum.reduce(n_sq, axis=None)
                    and numpy.maximum.reduce(n_sq, axis=None) <= 1e290
                )
                and numpy.isfinite(
                    numpy.sum(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22)
                )
            )
        ):
            _valid = numpy.logical_and(
                numpy.isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22),
                numpy.logical_and(
                    numpy.greater_equal(n_sq, 1.0e-280), numpy.less_equal(n_sq, 1.0e290)
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x16 = numpy.where(numpy.less(n_0, 0), -1, 1) / numpy.sqrt(n_sq)
    # outputs
    numpy.multiply(x16, n_0, out=out_q[..., 0])
    numpy.multiply(x16, n_1, out=out_q[..., 1])
    numpy.multiply(x16, n_2, out=out_q[..., 2])
    numpy.multiply(x16, n_3, out=out_q[..., 3])
    return 0


quat_from_dcm.signature = {"inputs": {"C": (3, 3)}, "outputs": {"q": (4,)}, "guarded": True}
quat_from_dcm.loop = _loops.quat_from_dcm


def quat_from_rotation_matrix(R, out_q):
    """Unit quaternion (w >= 0) of an active R = C^T by the column of K of the largest pivot.
    Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    R_00 = R[..., 0, 0]
    R_01 = R[..., 0, 1]
    R_02 = R[..., 0, 2]
    R_10 = R[..., 1, 0]
    R_11 = R[..., 1, 1]
    R_12 = R[..., 1, 2]
    R_20 = R[..., 2, 0]
    R_21 = R[..., 2, 1]
    R_22 = R[..., 2, 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = numpy.logical_and(
            numpy.logical_and(numpy.greater_equal(x1, -x3), numpy.greater_equal(x1, -x5)),
            numpy.greater_equal(x1, -x6),
        )
        x8 = R_21 - R_12
        x9 = numpy.logical_and(numpy.less_equal(x6, x3), numpy.less_equal(x6, x5))
        x10 = R_02 - R_20
        x11 = numpy.less_equal(x5, x3)
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = numpy.where(x7, 1 + x1, numpy.where(x9, x8, numpy.where(x11, x10, x12)))
        n_1 = numpy.where(x7, x8, numpy.where(x9, 1 + x2 + x4, numpy.where(x11, x13, x14)))
        n_2 = numpy.where(x7, x10, numpy.where(x9, x13, numpy.where(x11, 1 - x5, x15)))
        n_3 = numpy.where(x7, x12, numpy.where(x9, x14, numpy.where(x11, x15, 1 - x3)))
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        _failed = 0
        if not (
            numpy.size(n_sq) == 0
            or (
                (
                    1e-280 <= numpy.minimum.reduce(n_sq, axis=None)
                    and numpy.maximum.reduce(n_sq, axis=None) <= 1e290
                )
                and numpy.isfinite(
                    numpy.sum(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
                )
            )
        ):
            _valid = numpy.logical_and(
                numpy.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22),
                numpy.logical_and(
                    numpy.greater_equal(n_sq, 1.0e-280), numpy.less_equal(n_sq, 1.0e290)
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x16 = numpy.where(numpy.less(n_0, 0), -1, 1) / numpy.sqrt(n_sq)
    # outputs
    numpy.multiply(x16, n_0, out=out_q[..., 0])
    numpy.multiply(x16, n_1, out=out_q[..., 1])
    numpy.multiply(x16, n_2, out=out_q[..., 2])
    numpy.multiply(x16, n_3, out=out_q[..., 3])
    return 0


quat_from_rotation_matrix.signature = {
    "inputs": {"R": (3, 3)},
    "outputs": {"q": (4,)},
    "guarded": True,
}
quat_from_rotation_matrix.loop = _loops.quat_from_rotation_matrix


def rotvec_from_rotation_matrix(R, out_r):
    """Rotation vector (angle in [0, pi]) of an active R from the column of K of the largest pivot.
    Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_r : array, shape (..., 3)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    R_00 = R[..., 0, 0]
    R_01 = R[..., 0, 1]
    R_02 = R[..., 0, 2]
    R_10 = R[..., 1, 0]
    R_11 = R[..., 1, 1]
    R_12 = R[..., 1, 2]
    R_20 = R[..., 2, 0]
    R_21 = R[..., 2, 1]
    R_22 = R[..., 2, 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = numpy.logical_and(
            numpy.logical_and(numpy.greater_equal(x1, -x3), numpy.greater_equal(x1, -x5)),
            numpy.greater_equal(x1, -x6),
        )
        x8 = R_21 - R_12
        x9 = numpy.logical_and(numpy.less_equal(x6, x3), numpy.less_equal(x6, x5))
        x10 = R_02 - R_20
        x11 = numpy.less_equal(x5, x3)
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = numpy.where(x7, 1 + x1, numpy.where(x9, x8, numpy.where(x11, x10, x12)))
        n_1 = numpy.where(x7, x8, numpy.where(x9, 1 + x2 + x4, numpy.where(x11, x13, x14)))
        n_2 = numpy.where(x7, x10, numpy.where(x9, x13, numpy.where(x11, 1 - x5, x15)))
        n_3 = numpy.where(x7, x12, numpy.where(x9, x14, numpy.where(x11, x15, 1 - x3)))
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        _failed = 0
        if not (
            numpy.size(n_sq) == 0
            or (
                (
                    1e-280 <= numpy.minimum.reduce(n_sq, axis=None)
                    and numpy.maximum.reduce(n_sq, axis=None) <= 1e290
                )
                and numpy.isfinite(
                    numpy.sum(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
                )
            )
        ):
            _valid = numpy.logical_and(
                numpy.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22),
                numpy.logical_and(
                    numpy.greater_equal(n_sq, 1.0e-280), numpy.less_equal(n_sq, 1.0e290)
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x16 = abs(n_0)
    x17 = numpy.greater(nv_sq, 0)
    nv = numpy.sqrt(nv_sq)
    h = numpy.arctan2(nv, x16)
    f_num = numpy.where(x17, h, 1)
    f_den = numpy.where(x17, nv, x16)
    x18 = 2 * f_num * numpy.where(numpy.less(n_0, 0), -1, 1) / f_den
    # outputs
    numpy.multiply(x18, n_1, out=out_r[..., 0])
    numpy.multiply(x18, n_2, out=out_r[..., 1])
    numpy.multiply(x18, n_3, out=out_r[..., 2])
    return 0


rotvec_from_rotation_matrix.signature = {
    "inputs": {"R": (3, 3)},
    "outputs": {"r": (3,)},
    "guarded": True,
}
rotvec_from_rotation_matrix.loop = _loops.rotvec_from_rotation_matrix


def quat_from_dcm_and_det(C, out_q, out_d):
    """quat_from_dcm, and det C for the window (ep-det-window). Notes eq. (2.18), (2.91)-(2.96).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    out_d : array, shape (...)

    Guard: the sum of the inputs is finite, and (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = C_00 + C_11
        x1 = x0 + C_22
        x2 = -C_22
        x3 = x0 + x2
        x4 = C_00 - C_11
        x5 = x4 + C_22
        x6 = C_11 + C_22 - C_00
        x7 = numpy.logical_and(
            numpy.logical_and(numpy.greater_equal(x1, -x3), numpy.greater_equal(x1, -x5)),
            numpy.greater_equal(x1, -x6),
        )
        x8 = C_12 - C_21
        x9 = numpy.logical_and(numpy.less_equal(x6, x3), numpy.less_equal(x6, x5))
        x10 = C_20 - C_02
        x11 = numpy.less_equal(x5, x3)
        x12 = C_01 - C_10
        x13 = C_01 + C_10
        x14 = C_02 + C_20
        x15 = C_12 + C_21
        n_0 = numpy.where(x7, 1 + x1, numpy.where(x9, x8, numpy.where(x11, x10, x12)))
        n_1 = numpy.where(x7, x8, numpy.where(x9, 1 + x2 + x4, numpy.where(x11, x13, x14)))
        n_2 = numpy.where(x7, x10, numpy.where(x9, x13, numpy.where(x11, 1 - x5, x15)))
        n_3 = numpy.where(x7, x12, numpy.where(x9, x14, numpy.where(x11, x15, 1 - x3)))
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        _failed = 0
        if not (
            numpy.size(n_sq) == 0
            or (
                (
                    1e-280 <= numpy.minimum.reduce(n_sq, axis=None)
                    and numpy.maximum.reduce(n_sq, axis=None) <= 1e290
                )
                and numpy.isfinite(
                    numpy.sum(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22)
                )
            )
        ):
            _valid = numpy.logical_and(
                numpy.isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22),
                numpy.logical_and(
                    numpy.greater_equal(n_sq, 1.0e-280), numpy.less_equal(n_sq, 1.0e290)
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x16 = numpy.where(numpy.less(n_0, 0), -1, 1) / numpy.sqrt(n_sq)
    det_C = (
        C_20 * (C_01 * C_12 - C_02 * C_11)
        + C_21 * (C_02 * C_10 - C_00 * C_12)
        + C_22 * (C_00 * C_11 - C_01 * C_10)
    )
    # outputs
    numpy.multiply(x16, n_0, out=out_q[..., 0])
    numpy.multiply(x16, n_1, out=out_q[..., 1])
    numpy.multiply(x16, n_2, out=out_q[..., 2])
    numpy.multiply(x16, n_3, out=out_q[..., 3])
    out_d[...] = det_C
    return 0


quat_from_dcm_and_det.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"q": (4,), "d": ()},
    "guarded": True,
}
quat_from_dcm_and_det.loop = _loops.quat_from_dcm_and_det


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
    # inputs
    R_00 = R[..., 0, 0]
    R_01 = R[..., 0, 1]
    R_02 = R[..., 0, 2]
    R_10 = R[..., 1, 0]
    R_11 = R[..., 1, 1]
    R_12 = R[..., 1, 2]
    R_20 = R[..., 2, 0]
    R_21 = R[..., 2, 1]
    R_22 = R[..., 2, 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = numpy.logical_and(
            numpy.logical_and(numpy.greater_equal(x1, -x3), numpy.greater_equal(x1, -x5)),
            numpy.greater_equal(x1, -x6),
        )
        x8 = R_21 - R_12
        x9 = numpy.logical_and(numpy.less_equal(x6, x3), numpy.less_equal(x6, x5))
        x10 = R_02 - R_20
        x11 = numpy.less_equal(x5, x3)
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = numpy.where(x7, 1 + x1, numpy.where(x9, x8, numpy.where(x11, x10, x12)))
        n_1 = numpy.where(x7, x8, numpy.where(x9, 1 + x2 + x4, numpy.where(x11, x13, x14)))
        n_2 = numpy.where(x7, x10, numpy.where(x9, x13, numpy.where(x11, 1 - x5, x15)))
        n_3 = numpy.where(x7, x12, numpy.where(x9, x14, numpy.where(x11, x15, 1 - x3)))
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        _failed = 0
        if not (
            numpy.size(n_sq) == 0
            or (
                (
                    1e-280 <= numpy.minimum.reduce(n_sq, axis=None)
                    and numpy.maximum.reduce(n_sq, axis=None) <= 1e290
                )
                and numpy.isfinite(
                    numpy.sum(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
                )
            )
        ):
            _valid = numpy.logical_and(
                numpy.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22),
                numpy.logical_and(
                    numpy.greater_equal(n_sq, 1.0e-280), numpy.less_equal(n_sq, 1.0e290)
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x16 = numpy.where(numpy.less(n_0, 0), -1, 1) / numpy.sqrt(n_sq)
    det_C = (
        R_20 * (R_01 * R_12 - R_02 * R_11)
        + R_21 * (R_02 * R_10 - R_00 * R_12)
        + R_22 * (R_00 * R_11 - R_01 * R_10)
    )
    # outputs
    numpy.multiply(x16, n_0, out=out_q[..., 0])
    numpy.multiply(x16, n_1, out=out_q[..., 1])
    numpy.multiply(x16, n_2, out=out_q[..., 2])
    numpy.multiply(x16, n_3, out=out_q[..., 3])
    out_d[...] = det_C
    return 0


quat_from_rotation_matrix_and_det.signature = {
    "inputs": {"R": (3, 3)},
    "outputs": {"q": (4,), "d": ()},
    "guarded": True,
}
quat_from_rotation_matrix_and_det.loop = _loops.quat_from_rotation_matrix_and_det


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
    # inputs
    R_00 = R[..., 0, 0]
    R_01 = R[..., 0, 1]
    R_02 = R[..., 0, 2]
    R_10 = R[..., 1, 0]
    R_11 = R[..., 1, 1]
    R_12 = R[..., 1, 2]
    R_20 = R[..., 2, 0]
    R_21 = R[..., 2, 1]
    R_22 = R[..., 2, 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = R_00 + R_11
        x1 = x0 + R_22
        x2 = -R_22
        x3 = x0 + x2
        x4 = R_00 - R_11
        x5 = x4 + R_22
        x6 = R_11 + R_22 - R_00
        x7 = numpy.logical_and(
            numpy.logical_and(numpy.greater_equal(x1, -x3), numpy.greater_equal(x1, -x5)),
            numpy.greater_equal(x1, -x6),
        )
        x8 = R_21 - R_12
        x9 = numpy.logical_and(numpy.less_equal(x6, x3), numpy.less_equal(x6, x5))
        x10 = R_02 - R_20
        x11 = numpy.less_equal(x5, x3)
        x12 = R_10 - R_01
        x13 = R_01 + R_10
        x14 = R_02 + R_20
        x15 = R_12 + R_21
        n_0 = numpy.where(x7, 1 + x1, numpy.where(x9, x8, numpy.where(x11, x10, x12)))
        n_1 = numpy.where(x7, x8, numpy.where(x9, 1 + x2 + x4, numpy.where(x11, x13, x14)))
        n_2 = numpy.where(x7, x10, numpy.where(x9, x13, numpy.where(x11, 1 - x5, x15)))
        n_3 = numpy.where(x7, x12, numpy.where(x9, x14, numpy.where(x11, x15, 1 - x3)))
        nv_sq = n_1**2 + n_2**2 + n_3**2
        n_sq = nv_sq + n_0**2
        _failed = 0
        if not (
            numpy.size(n_sq) == 0
            or (
                (
                    1e-280 <= numpy.minimum.reduce(n_sq, axis=None)
                    and numpy.maximum.reduce(n_sq, axis=None) <= 1e290
                )
                and numpy.isfinite(
                    numpy.sum(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22)
                )
            )
        ):
            _valid = numpy.logical_and(
                numpy.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22),
                numpy.logical_and(
                    numpy.greater_equal(n_sq, 1.0e-280), numpy.less_equal(n_sq, 1.0e290)
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x16 = abs(n_0)
    x17 = numpy.greater(nv_sq, 0)
    nv = numpy.sqrt(nv_sq)
    h = numpy.arctan2(nv, x16)
    f_num = numpy.where(x17, h, 1)
    f_den = numpy.where(x17, nv, x16)
    x18 = 2 * f_num * numpy.where(numpy.less(n_0, 0), -1, 1) / f_den
    det_C = (
        R_20 * (R_01 * R_12 - R_02 * R_11)
        + R_21 * (R_02 * R_10 - R_00 * R_12)
        + R_22 * (R_00 * R_11 - R_01 * R_10)
    )
    # outputs
    numpy.multiply(x18, n_1, out=out_r[..., 0])
    numpy.multiply(x18, n_2, out=out_r[..., 1])
    numpy.multiply(x18, n_3, out=out_r[..., 2])
    out_d[...] = det_C
    return 0


rotvec_from_rotation_matrix_and_det.signature = {
    "inputs": {"R": (3, 3)},
    "outputs": {"r": (3,), "d": ()},
    "guarded": True,
}
rotvec_from_rotation_matrix_and_det.loop = _loops.rotvec_from_rotation_matrix_and_det


def quat_from_dcm_pivots(C, out_t):
    """The four pivots 4 q_i^2 of a direction cosine matrix (diagonal of K(C)). Notes eq. (2.96).

    C : array, shape (..., 3, 3)
    out_t : array, shape (..., 4)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_11 = C[..., 1, 1]
    C_22 = C[..., 2, 2]
    # common subexpressions
    x0 = 1 + C_00
    x1 = -C_11
    x2 = -C_22
    x3 = C_00 - 1
    # outputs
    numpy.add(x0 + C_11, C_22, out=out_t[..., 0])
    numpy.add(x0 + x1, x2, out=out_t[..., 1])
    numpy.subtract(0, x1 + x3 + C_22, out=out_t[..., 2])
    numpy.subtract(0, x2 + x3 + C_11, out=out_t[..., 3])
    return out_t


quat_from_dcm_pivots.signature = {"inputs": {"C": (3, 3)}, "outputs": {"t": (4,)}, "guarded": False}
quat_from_dcm_pivots.loop = _loops.quat_from_dcm_pivots


def quat_from_dcm_branch0(C, out_q):
    """Quaternion of C by the formula with pivot q_0, with q_0 >= 0. Notes eq. (2.92).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # common subexpressions
    x0 = numpy.sqrt(1 + C_00 + C_11 + C_22)
    x1 = (1 / 2) / x0
    # outputs
    numpy.multiply(1 / 2, x0, out=out_q[..., 0])
    numpy.multiply(x1, C_12 - C_21, out=out_q[..., 1])
    numpy.multiply(x1, C_20 - C_02, out=out_q[..., 2])
    numpy.multiply(x1, C_01 - C_10, out=out_q[..., 3])
    return out_q


quat_from_dcm_branch0.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"q": (4,)},
    "guarded": False,
}
quat_from_dcm_branch0.loop = _loops.quat_from_dcm_branch0


def quat_from_dcm_branch1(C, out_q):
    """Quaternion of C by the formula with pivot q_1, with q_0 >= 0. Notes eq. (2.93).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # common subexpressions
    x0 = C_12 - C_21
    x1 = numpy.sqrt(1 + C_00 - C_11 - C_22)
    x2 = (1 / 2) * numpy.where(numpy.less(x0, 0), -1, 1)
    x3 = x2 / x1
    # outputs
    numpy.multiply(x0, x3, out=out_q[..., 0])
    numpy.multiply(x1, x2, out=out_q[..., 1])
    numpy.multiply(x3, C_01 + C_10, out=out_q[..., 2])
    numpy.multiply(x3, C_02 + C_20, out=out_q[..., 3])
    return out_q


quat_from_dcm_branch1.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"q": (4,)},
    "guarded": False,
}
quat_from_dcm_branch1.loop = _loops.quat_from_dcm_branch1


def quat_from_dcm_branch2(C, out_q):
    """Quaternion of C by the formula with pivot q_2, with q_0 >= 0. Notes eq. (2.94).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # common subexpressions
    x0 = C_02 - C_20
    x1 = numpy.sqrt(1 + C_11 - C_00 - C_22)
    x2 = (1 / 2) * numpy.where(numpy.greater(x0, 0), -1, 1)
    x3 = x2 / x1
    # outputs
    numpy.multiply(-1, x0 * x3, out=out_q[..., 0])
    numpy.multiply(x3, C_01 + C_10, out=out_q[..., 1])
    numpy.multiply(x1, x2, out=out_q[..., 2])
    numpy.multiply(x3, C_12 + C_21, out=out_q[..., 3])
    return out_q


quat_from_dcm_branch2.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"q": (4,)},
    "guarded": False,
}
quat_from_dcm_branch2.loop = _loops.quat_from_dcm_branch2


def quat_from_dcm_branch3(C, out_q):
    """Quaternion of C by the formula with pivot q_3, with q_0 >= 0. Notes eq. (2.95).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # common subexpressions
    x0 = C_01 - C_10
    x1 = numpy.sqrt(1 + C_22 - C_00 - C_11)
    x2 = (1 / 2) * numpy.where(numpy.less(x0, 0), -1, 1)
    x3 = x2 / x1
    # outputs
    numpy.multiply(x0, x3, out=out_q[..., 0])
    numpy.multiply(x3, C_02 + C_20, out=out_q[..., 1])
    numpy.multiply(x3, C_12 + C_21, out=out_q[..., 2])
    numpy.multiply(x1, x2, out=out_q[..., 3])
    return out_q


quat_from_dcm_branch3.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"q": (4,)},
    "guarded": False,
}
quat_from_dcm_branch3.loop = _loops.quat_from_dcm_branch3
