# Generated from book/euler_parameters.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler parameters and the direction cosine matrix (notes §2.5.4).

Kernels derived in book/euler_parameters.ipynb. Each takes float arrays whose trailing
dimensions are given in its docstring and whose leading dimensions broadcast,
writes every output component into the preallocated ``out`` arrays, and returns
them. The public, validated functions that call these kernels live in the
modules of :mod:`rigidmotion`.
"""

import numpy

__all__ = ["rotation_matrix_from_quat", "dcm_from_quat", "quat_from_dcm", "quat_from_rotation_matrix", "rotvec_from_rotation_matrix", "quat_from_dcm_pivots", "quat_from_dcm_branch0", "quat_from_dcm_branch1", "quat_from_dcm_branch2", "quat_from_dcm_branch3"]


def rotation_matrix_from_quat(q, out_R):
    """Active rotation matrix R_ba(q/|q|) of a non-zero quaternion q = [q0, q1, q2, q3]. Notes eq. (2.86).

    q : array, shape (..., 4)
    out_R : array, shape (..., 3, 3)

    Guard: the sum of the inputs is finite, and (q_0**2 + q_1**2 + q_2**2 + q_3**2 >= 1.0e-280) & (q_0**2 + q_1**2 + q_2**2 + q_3**2 <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = q_2**2
        x2 = q_3**2
        x4 = q_1**2
        x5 = q_0**2 + x0 + x2 + x4
        _valid = numpy.logical_and(numpy.isfinite(q_0 + q_1 + q_2 + q_3), numpy.logical_and.reduce((numpy.greater_equal(x5, 1.0e-280),numpy.less_equal(x5, 1.0e+290))))
    _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    x1 = 2*x0
    x3 = 2*x2
    x6 = x5**(-1.0)
    x7 = 2*q_0
    x8 = q_3*x7
    x9 = q_2*x7
    x10 = 2*q_1
    x11 = 2*x4
    x12 = q_1*x7
    out_R[..., 0, 0] = x6*(-x1 - x3) + 1
    out_R[..., 0, 1] = x6*(2*q_1*q_2 - x8)
    out_R[..., 0, 2] = x6*(q_3*x10 + x9)
    out_R[..., 1, 0] = x6*(q_2*x10 + x8)
    out_R[..., 1, 1] = x6*(-x11 - x3) + 1
    out_R[..., 1, 2] = x6*(2*q_2*q_3 - x12)
    out_R[..., 2, 0] = x6*(2*q_1*q_3 - x9)
    out_R[..., 2, 1] = x6*(2*q_2*q_3 + x12)
    out_R[..., 2, 2] = x6*(-x1 - x11) + 1
    return 0


def dcm_from_quat(q, out_C):
    """Direction cosine matrix C_ba(q/|q|) = R_ba(q/|q|)^T of a non-zero quaternion. Notes eq. (2.87).

    q : array, shape (..., 4)
    out_C : array, shape (..., 3, 3)

    Guard: the sum of the inputs is finite, and (q_0**2 + q_1**2 + q_2**2 + q_3**2 >= 1.0e-280) & (q_0**2 + q_1**2 + q_2**2 + q_3**2 <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = q_2**2
        x2 = q_3**2
        x4 = q_1**2
        x5 = q_0**2 + x0 + x2 + x4
        _valid = numpy.logical_and(numpy.isfinite(q_0 + q_1 + q_2 + q_3), numpy.logical_and.reduce((numpy.greater_equal(x5, 1.0e-280),numpy.less_equal(x5, 1.0e+290))))
    _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    x1 = 2*x0
    x3 = 2*x2
    x6 = x5**(-1.0)
    x7 = 2*q_0
    x8 = q_3*x7
    x9 = 2*q_1
    x10 = q_2*x7
    x11 = 2*x4
    x12 = q_1*x7
    out_C[..., 0, 0] = x6*(-x1 - x3) + 1
    out_C[..., 0, 1] = x6*(q_2*x9 + x8)
    out_C[..., 0, 2] = x6*(2*q_1*q_3 - x10)
    out_C[..., 1, 0] = x6*(2*q_1*q_2 - x8)
    out_C[..., 1, 1] = x6*(-x11 - x3) + 1
    out_C[..., 1, 2] = x6*(2*q_2*q_3 + x12)
    out_C[..., 2, 0] = x6*(q_3*x9 + x10)
    out_C[..., 2, 1] = x6*(2*q_2*q_3 - x12)
    out_C[..., 2, 2] = x6*(-x1 - x11) + 1
    return 0


def quat_from_dcm(C, out_q):
    """Unit quaternion (w >= 0) of C by the column of K(C) of the largest pivot. Notes eq. (2.91)-(2.96).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and the condition ``_valid`` below
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = C_00 + C_11
        x1 = C_22 + x0
        x2 = x1 + 1
        x3 = -C_22
        x4 = x0 + x3
        x5 = C_00 - C_11
        x6 = C_22 + x5
        x7 = -C_00 + C_11 + C_22
        x8 = numpy.logical_and.reduce((numpy.greater_equal(x1, -x4),numpy.greater_equal(x1, -x6),numpy.greater_equal(x1, -x7)))
        x9 = C_12 - C_21
        x10 = numpy.logical_and.reduce((numpy.less_equal(x7, x4),numpy.less_equal(x7, x6)))
        x11 = C_02 - C_20
        x12 = -x11
        x13 = numpy.less_equal(x6, x4)
        x14 = C_01 - C_10
        x15 = x9**2
        x16 = x12**2
        x17 = x14**2
        x18 = C_01 + C_10
        x19 = x18**2
        x20 = C_02 + C_20
        x21 = x20**2
        x22 = x3 + x5 + 1
        x23 = C_12 + C_21
        x24 = x23**2
        x25 = 1 - x6
        x26 = 1 - x4
        x27 = numpy.where(x8, x2**2, numpy.where(x10, x15, numpy.where(x13, x16, x17))) + numpy.where(x8, x15 + x16 + x17, numpy.where(x10, x19 + x21 + x22**2, numpy.where(x13, x19 + x24 + x25**2, x21 + x24 + x26**2)))
        _valid = numpy.logical_and(numpy.isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22), numpy.logical_and.reduce((numpy.greater_equal(x27, 1.0e-280),numpy.less_equal(x27, 1.0e+290))))
    _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    x28 = numpy.where(numpy.where(x8, numpy.less(x1, -1), numpy.where(x10, numpy.less(x9, 0), numpy.where(x13, numpy.greater(x11, 0), numpy.less(x14, 0)))), -1, 1)/numpy.sqrt(x27)
    out_q[..., 0] = x28*numpy.where(x8, x2, numpy.where(x10, x9, numpy.where(x13, x12, x14)))
    out_q[..., 1] = x28*numpy.where(x8, x9, numpy.where(x10, x22, numpy.where(x13, x18, x20)))
    out_q[..., 2] = x28*numpy.where(x8, x12, numpy.where(x10, x18, numpy.where(x13, x25, x23)))
    out_q[..., 3] = x28*numpy.where(x8, x14, numpy.where(x10, x20, numpy.where(x13, x23, x26)))
    return 0


def quat_from_rotation_matrix(R, out_q):
    """Unit quaternion (w >= 0) of an active R = C^T by the column of K of the largest pivot. Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and the condition ``_valid`` below
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    R_00 = R[..., 0, 0]
    R_01 = R[..., 0, 1]
    R_02 = R[..., 0, 2]
    R_10 = R[..., 1, 0]
    R_11 = R[..., 1, 1]
    R_12 = R[..., 1, 2]
    R_20 = R[..., 2, 0]
    R_21 = R[..., 2, 1]
    R_22 = R[..., 2, 2]
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = R_00 + R_11
        x1 = R_22 + x0
        x2 = x1 + 1
        x3 = -R_22
        x4 = x0 + x3
        x5 = R_00 - R_11
        x6 = R_22 + x5
        x7 = -R_00 + R_11 + R_22
        x8 = numpy.logical_and.reduce((numpy.greater_equal(x1, -x4),numpy.greater_equal(x1, -x6),numpy.greater_equal(x1, -x7)))
        x9 = R_12 - R_21
        x10 = -x9
        x11 = numpy.logical_and.reduce((numpy.less_equal(x7, x4),numpy.less_equal(x7, x6)))
        x12 = R_02 - R_20
        x13 = numpy.less_equal(x6, x4)
        x14 = R_01 - R_10
        x15 = -x14
        x16 = x10**2
        x17 = x12**2
        x18 = x15**2
        x19 = R_01 + R_10
        x20 = x19**2
        x21 = R_02 + R_20
        x22 = x21**2
        x23 = x3 + x5 + 1
        x24 = R_12 + R_21
        x25 = x24**2
        x26 = 1 - x6
        x27 = 1 - x4
        x28 = numpy.where(x8, x2**2, numpy.where(x11, x16, numpy.where(x13, x17, x18))) + numpy.where(x8, x16 + x17 + x18, numpy.where(x11, x20 + x22 + x23**2, numpy.where(x13, x20 + x25 + x26**2, x22 + x25 + x27**2)))
        _valid = numpy.logical_and(numpy.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22), numpy.logical_and.reduce((numpy.greater_equal(x28, 1.0e-280),numpy.less_equal(x28, 1.0e+290))))
    _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    x29 = numpy.where(numpy.where(x8, numpy.less(x1, -1), numpy.where(x11, numpy.greater(x9, 0), numpy.where(x13, numpy.less(x12, 0), numpy.greater(x14, 0)))), -1, 1)/numpy.sqrt(x28)
    out_q[..., 0] = x29*numpy.where(x8, x2, numpy.where(x11, x10, numpy.where(x13, x12, x15)))
    out_q[..., 1] = x29*numpy.where(x8, x10, numpy.where(x11, x23, numpy.where(x13, x19, x21)))
    out_q[..., 2] = x29*numpy.where(x8, x12, numpy.where(x11, x19, numpy.where(x13, x26, x24)))
    out_q[..., 3] = x29*numpy.where(x8, x15, numpy.where(x11, x21, numpy.where(x13, x24, x27)))
    return 0


def rotvec_from_rotation_matrix(R, out_r):
    """Rotation vector (angle in [0, pi]) of an active R from the column of K of the largest pivot. Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_r : array, shape (..., 3)

    Guard: the sum of the inputs is finite, and the condition ``_valid`` below
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    R_00 = R[..., 0, 0]
    R_01 = R[..., 0, 1]
    R_02 = R[..., 0, 2]
    R_10 = R[..., 1, 0]
    R_11 = R[..., 1, 1]
    R_12 = R[..., 1, 2]
    R_20 = R[..., 2, 0]
    R_21 = R[..., 2, 1]
    R_22 = R[..., 2, 2]
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = R_12 - R_21
        x1 = -x0
        x2 = R_00 + R_11
        x3 = R_22 + x2
        x4 = -R_22
        x5 = x2 + x4
        x6 = R_00 - R_11
        x7 = R_22 + x6
        x8 = -R_00 + R_11 + R_22
        x9 = numpy.logical_and.reduce((numpy.greater_equal(x3, -x5),numpy.greater_equal(x3, -x7),numpy.greater_equal(x3, -x8)))
        x10 = x4 + x6 + 1
        x11 = numpy.logical_and.reduce((numpy.less_equal(x8, x5),numpy.less_equal(x8, x7)))
        x12 = R_01 + R_10
        x13 = numpy.less_equal(x7, x5)
        x14 = R_02 + R_20
        x15 = x3 + 1
        x16 = x1**2
        x17 = R_02 - R_20
        x18 = x17**2
        x19 = R_01 - R_10
        x20 = -x19
        x21 = x20**2
        x22 = x16 + x18 + x21
        x23 = x12**2
        x24 = x14**2
        x25 = x10**2 + x23 + x24
        x26 = R_12 + R_21
        x27 = x26**2
        x28 = 1 - x7
        x29 = x23 + x27 + x28**2
        x30 = 1 - x5
        x31 = x24 + x27 + x30**2
        x32 = numpy.where(x9, x15**2, numpy.where(x11, x16, numpy.where(x13, x18, x21))) + numpy.where(x9, x22, numpy.where(x11, x25, numpy.where(x13, x29, x31)))
        _valid = numpy.logical_and(numpy.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22), numpy.logical_and.reduce((numpy.greater_equal(x32, 1.0e-280),numpy.less_equal(x32, 1.0e+290))))
    _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    x33 = 2*numpy.where(numpy.where(x9, numpy.less(x3, -1), numpy.where(x11, numpy.greater(x0, 0), numpy.where(x13, numpy.less(x17, 0), numpy.greater(x19, 0)))), -1, 1)/(numpy.sqrt(x32)*numpy.sinc(numpy.arctan2(numpy.where(x9, numpy.sqrt(x22), numpy.where(x11, numpy.sqrt(x25), numpy.where(x13, numpy.sqrt(x29), numpy.sqrt(x31)))), numpy.where(x9, abs(x15), numpy.where(x11, abs(x0), numpy.where(x13, abs(x17), abs(x19)))))/numpy.pi))
    out_r[..., 0] = x33*numpy.where(x9, x1, numpy.where(x11, x10, numpy.where(x13, x12, x14)))
    out_r[..., 1] = x33*numpy.where(x9, x17, numpy.where(x11, x12, numpy.where(x13, x28, x26)))
    out_r[..., 2] = x33*numpy.where(x9, x20, numpy.where(x11, x14, numpy.where(x13, x26, x30)))
    return 0


def quat_from_dcm_pivots(C, out_t):
    """The four pivots 4 q_i^2 of a direction cosine matrix (diagonal of K(C)). Notes eq. (2.96).

    C : array, shape (..., 3, 3)
    out_t : array, shape (..., 4)
    """
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    x0 = C_00 + 1
    x1 = -C_11
    x2 = -C_22
    x3 = C_00 - 1
    out_t[..., 0] = C_11 + C_22 + x0
    out_t[..., 1] = x0 + x1 + x2
    out_t[..., 2] = -C_22 - x1 - x3
    out_t[..., 3] = -C_11 - x2 - x3
    return out_t


def quat_from_dcm_branch0(C, out_q):
    """Quaternion of C by the formula with pivot q_0, with q_0 >= 0. Notes eq. (2.92).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    x0 = numpy.sqrt(C_00 + C_11 + C_22 + 1)
    x1 = (1/2)/x0
    out_q[..., 0] = (1/2)*x0
    out_q[..., 1] = x1*(C_12 - C_21)
    out_q[..., 2] = x1*(-C_02 + C_20)
    out_q[..., 3] = x1*(C_01 - C_10)
    return out_q


def quat_from_dcm_branch1(C, out_q):
    """Quaternion of C by the formula with pivot q_1, with q_0 >= 0. Notes eq. (2.93).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    x0 = C_12 - C_21
    x1 = numpy.sqrt(C_00 - C_11 - C_22 + 1)
    x2 = (1/2)*numpy.where(numpy.less(x0, 0), -1, 1)
    x3 = x2/x1
    out_q[..., 0] = x0*x3
    out_q[..., 1] = x1*x2
    out_q[..., 2] = x3*(C_01 + C_10)
    out_q[..., 3] = x3*(C_02 + C_20)
    return out_q


def quat_from_dcm_branch2(C, out_q):
    """Quaternion of C by the formula with pivot q_2, with q_0 >= 0. Notes eq. (2.94).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    x0 = C_02 - C_20
    x1 = numpy.sqrt(-C_00 + C_11 - C_22 + 1)
    x2 = (1/2)*numpy.where(numpy.greater(x0, 0), -1, 1)
    x3 = x2/x1
    out_q[..., 0] = -x0*x3
    out_q[..., 1] = x3*(C_01 + C_10)
    out_q[..., 2] = x1*x2
    out_q[..., 3] = x3*(C_12 + C_21)
    return out_q


def quat_from_dcm_branch3(C, out_q):
    """Quaternion of C by the formula with pivot q_3, with q_0 >= 0. Notes eq. (2.95).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    x0 = C_01 - C_10
    x1 = numpy.sqrt(-C_00 - C_11 + C_22 + 1)
    x2 = (1/2)*numpy.where(numpy.less(x0, 0), -1, 1)
    x3 = x2/x1
    out_q[..., 0] = x0*x3
    out_q[..., 1] = x3*(C_02 + C_20)
    out_q[..., 2] = x3*(C_12 + C_21)
    out_q[..., 3] = x1*x2
    return out_q
