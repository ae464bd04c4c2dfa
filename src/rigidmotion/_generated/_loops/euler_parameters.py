# Generated from book/euler_parameters.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler parameters and the direction cosine matrix (notes §2.5.4). Loop variant.

The kernels of ``rigidmotion._generated.euler_parameters``, derived in book/euler_parameters.ipynb, printed from
the same common-subexpression-eliminated scalar expressions as loops over a flattened
batch: every argument has its batch flattened into the first axis, all of the same
length, followed by the trailing dimensions given in the docstrings.
:mod:`rigidmotion._backend` flattens and broadcasts the arguments, and compiles these
functions with ``numba.njit(cache=True, error_model="numpy")`` when numba is installed.
"""

import math

__all__ = ["rotation_matrix_from_quat", "dcm_from_quat", "quat_from_dcm", "quat_from_rotation_matrix", "rotvec_from_rotation_matrix", "quat_from_dcm_pivots", "quat_from_dcm_branch0", "quat_from_dcm_branch1", "quat_from_dcm_branch2", "quat_from_dcm_branch3"]


def rotation_matrix_from_quat(q, out_R):
    """Active rotation matrix R_ba(q/|q|) of a non-zero quaternion q = [q0, q1, q2, q3]. Notes eq. (2.86).

    q : array, shape (..., 4)
    out_R : array, shape (..., 3, 3)

    Guard: the sum of the inputs is finite, and (q_0**2 + q_1**2 + q_2**2 + q_3**2 >= 1.0e-280) & (q_0**2 + q_1**2 + q_2**2 + q_3**2 <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    _failed = 0
    for _i in range(out_R.shape[0]):
        q_0 = q[_i, 0]
        q_1 = q[_i, 1]
        q_2 = q[_i, 2]
        q_3 = q[_i, 3]
        x0 = q_2**2
        x2 = q_3**2
        x4 = q_1**2
        x5 = q_0**2 + x0 + x2 + x4
        if not (math.isfinite(q_0 + q_1 + q_2 + q_3) and (x5 >= 1.0e-280) and (x5 <= 1.0e+290)):
            _failed += 1
            continue
        x1 = 2*x0
        x3 = 2*x2
        x6 = 1/x5
        x7 = 2*q_0
        x8 = q_3*x7
        x9 = q_2*x7
        x10 = 2*q_1
        x11 = 2*x4
        x12 = q_1*x7
        out_R[_i, 0, 0] = x6*(-x1 - x3) + 1
        out_R[_i, 0, 1] = x6*(2*q_1*q_2 - x8)
        out_R[_i, 0, 2] = x6*(q_3*x10 + x9)
        out_R[_i, 1, 0] = x6*(q_2*x10 + x8)
        out_R[_i, 1, 1] = x6*(-x11 - x3) + 1
        out_R[_i, 1, 2] = x6*(2*q_2*q_3 - x12)
        out_R[_i, 2, 0] = x6*(2*q_1*q_3 - x9)
        out_R[_i, 2, 1] = x6*(2*q_2*q_3 + x12)
        out_R[_i, 2, 2] = x6*(-x1 - x11) + 1
    return _failed


def dcm_from_quat(q, out_C):
    """Direction cosine matrix C_ba(q/|q|) = R_ba(q/|q|)^T of a non-zero quaternion. Notes eq. (2.87).

    q : array, shape (..., 4)
    out_C : array, shape (..., 3, 3)

    Guard: the sum of the inputs is finite, and (q_0**2 + q_1**2 + q_2**2 + q_3**2 >= 1.0e-280) & (q_0**2 + q_1**2 + q_2**2 + q_3**2 <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    _failed = 0
    for _i in range(out_C.shape[0]):
        q_0 = q[_i, 0]
        q_1 = q[_i, 1]
        q_2 = q[_i, 2]
        q_3 = q[_i, 3]
        x0 = q_2**2
        x2 = q_3**2
        x4 = q_1**2
        x5 = q_0**2 + x0 + x2 + x4
        if not (math.isfinite(q_0 + q_1 + q_2 + q_3) and (x5 >= 1.0e-280) and (x5 <= 1.0e+290)):
            _failed += 1
            continue
        x1 = 2*x0
        x3 = 2*x2
        x6 = 1/x5
        x7 = 2*q_0
        x8 = q_3*x7
        x9 = 2*q_1
        x10 = q_2*x7
        x11 = 2*x4
        x12 = q_1*x7
        out_C[_i, 0, 0] = x6*(-x1 - x3) + 1
        out_C[_i, 0, 1] = x6*(q_2*x9 + x8)
        out_C[_i, 0, 2] = x6*(2*q_1*q_3 - x10)
        out_C[_i, 1, 0] = x6*(2*q_1*q_2 - x8)
        out_C[_i, 1, 1] = x6*(-x11 - x3) + 1
        out_C[_i, 1, 2] = x6*(2*q_2*q_3 + x12)
        out_C[_i, 2, 0] = x6*(q_3*x9 + x10)
        out_C[_i, 2, 1] = x6*(2*q_2*q_3 - x12)
        out_C[_i, 2, 2] = x6*(-x1 - x11) + 1
    return _failed


def quat_from_dcm(C, out_q):
    """Unit quaternion (w >= 0) of C by the column of K(C) of the largest pivot. Notes eq. (2.91)-(2.96).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and the condition ``_valid`` below
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    _failed = 0
    for _i in range(out_q.shape[0]):
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        x0 = C_00 + C_11
        x1 = C_22 + x0
        x2 = x1 + 1
        x3 = -C_22
        x4 = x0 + x3
        x5 = C_00 - C_11
        x6 = C_22 + x5
        x7 = -C_00 + C_11 + C_22
        x8 = (x1 >= -x4) and (x1 >= -x6) and (x1 >= -x7)
        x9 = C_12 - C_21
        x10 = (x7 <= x4) and (x7 <= x6)
        x11 = C_02 - C_20
        x12 = -x11
        x13 = (x6 <= x4)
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
        x27 = ((x2**2) if x8 else (x15) if x10 else (x16) if x13 else (x17)) + ((x15 + x16 + x17) if x8 else (x19 + x21 + x22**2) if x10 else (x19 + x24 + x25**2) if x13 else (x21 + x24 + x26**2))
        if not (math.isfinite(C_00 + C_01 + C_02 + C_10 + C_11 + C_12 + C_20 + C_21 + C_22) and (x27 >= 1.0e-280) and (x27 <= 1.0e+290)):
            _failed += 1
            continue
        x28 = ((-1) if (((x1 < -1)) if x8 else ((((x9 < 0)) if x10 else ((((x11 > 0)) if x13 else ((x14 < 0))))))) else (1))/math.sqrt(x27)
        out_q[_i, 0] = x28*((x2) if x8 else (x9) if x10 else (x12) if x13 else (x14))
        out_q[_i, 1] = x28*((x9) if x8 else (x22) if x10 else (x18) if x13 else (x20))
        out_q[_i, 2] = x28*((x12) if x8 else (x18) if x10 else (x25) if x13 else (x23))
        out_q[_i, 3] = x28*((x14) if x8 else (x20) if x10 else (x23) if x13 else (x26))
    return _failed


def quat_from_rotation_matrix(R, out_q):
    """Unit quaternion (w >= 0) of an active R = C^T by the column of K of the largest pivot. Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)

    Guard: the sum of the inputs is finite, and the condition ``_valid`` below
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    _failed = 0
    for _i in range(out_q.shape[0]):
        R_00 = R[_i, 0, 0]
        R_01 = R[_i, 0, 1]
        R_02 = R[_i, 0, 2]
        R_10 = R[_i, 1, 0]
        R_11 = R[_i, 1, 1]
        R_12 = R[_i, 1, 2]
        R_20 = R[_i, 2, 0]
        R_21 = R[_i, 2, 1]
        R_22 = R[_i, 2, 2]
        x0 = R_00 + R_11
        x1 = R_22 + x0
        x2 = x1 + 1
        x3 = -R_22
        x4 = x0 + x3
        x5 = R_00 - R_11
        x6 = R_22 + x5
        x7 = -R_00 + R_11 + R_22
        x8 = (x1 >= -x4) and (x1 >= -x6) and (x1 >= -x7)
        x9 = R_12 - R_21
        x10 = -x9
        x11 = (x7 <= x4) and (x7 <= x6)
        x12 = R_02 - R_20
        x13 = (x6 <= x4)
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
        x28 = ((x2**2) if x8 else (x16) if x11 else (x17) if x13 else (x18)) + ((x16 + x17 + x18) if x8 else (x20 + x22 + x23**2) if x11 else (x20 + x25 + x26**2) if x13 else (x22 + x25 + x27**2))
        if not (math.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22) and (x28 >= 1.0e-280) and (x28 <= 1.0e+290)):
            _failed += 1
            continue
        x29 = ((-1) if (((x1 < -1)) if x8 else ((((x9 > 0)) if x11 else ((((x12 < 0)) if x13 else ((x14 > 0))))))) else (1))/math.sqrt(x28)
        out_q[_i, 0] = x29*((x2) if x8 else (x10) if x11 else (x12) if x13 else (x15))
        out_q[_i, 1] = x29*((x10) if x8 else (x23) if x11 else (x19) if x13 else (x21))
        out_q[_i, 2] = x29*((x12) if x8 else (x19) if x11 else (x26) if x13 else (x24))
        out_q[_i, 3] = x29*((x15) if x8 else (x21) if x11 else (x24) if x13 else (x27))
    return _failed


def rotvec_from_rotation_matrix(R, out_r):
    """Rotation vector (angle in [0, pi]) of an active R from the column of K of the largest pivot. Notes eq. (2.91)-(2.96).

    R : array, shape (..., 3, 3)
    out_r : array, shape (..., 3)

    Guard: the sum of the inputs is finite, and the condition ``_valid`` below
    Returns the number of items where the guard fails (0: every output
    is written; otherwise the outputs are not valid).
    """
    _failed = 0
    for _i in range(out_r.shape[0]):
        R_00 = R[_i, 0, 0]
        R_01 = R[_i, 0, 1]
        R_02 = R[_i, 0, 2]
        R_10 = R[_i, 1, 0]
        R_11 = R[_i, 1, 1]
        R_12 = R[_i, 1, 2]
        R_20 = R[_i, 2, 0]
        R_21 = R[_i, 2, 1]
        R_22 = R[_i, 2, 2]
        x0 = R_12 - R_21
        x1 = -x0
        x2 = R_00 + R_11
        x3 = R_22 + x2
        x4 = -R_22
        x5 = x2 + x4
        x6 = R_00 - R_11
        x7 = R_22 + x6
        x8 = -R_00 + R_11 + R_22
        x9 = (x3 >= -x5) and (x3 >= -x7) and (x3 >= -x8)
        x10 = x4 + x6 + 1
        x11 = (x8 <= x5) and (x8 <= x7)
        x12 = R_01 + R_10
        x13 = (x7 <= x5)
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
        x32 = ((x15**2) if x9 else (x16) if x11 else (x18) if x13 else (x21)) + ((x22) if x9 else (x25) if x11 else (x29) if x13 else (x31))
        if not (math.isfinite(R_00 + R_01 + R_02 + R_10 + R_11 + R_12 + R_20 + R_21 + R_22) and (x32 >= 1.0e-280) and (x32 <= 1.0e+290)):
            _failed += 1
            continue
        x33 = 2*((-1) if (((x3 < -1)) if x9 else ((((x0 > 0)) if x11 else ((((x17 < 0)) if x13 else ((x19 > 0))))))) else (1))/(math.sqrt(x32)*(math.sin(math.atan2(((math.sqrt(x22)) if x9 else (math.sqrt(x25)) if x11 else (math.sqrt(x29)) if x13 else (math.sqrt(x31))), ((abs(x15)) if x9 else (abs(x0)) if x11 else (abs(x17)) if x13 else (abs(x19)))))/(math.atan2(((math.sqrt(x22)) if x9 else (math.sqrt(x25)) if x11 else (math.sqrt(x29)) if x13 else (math.sqrt(x31))), ((abs(x15)) if x9 else (abs(x0)) if x11 else (abs(x17)) if x13 else (abs(x19))))) if (math.atan2(((math.sqrt(x22)) if x9 else (math.sqrt(x25)) if x11 else (math.sqrt(x29)) if x13 else (math.sqrt(x31))), ((abs(x15)) if x9 else (abs(x0)) if x11 else (abs(x17)) if x13 else (abs(x19))))) != 0 else 1.0))
        out_r[_i, 0] = x33*((x1) if x9 else (x10) if x11 else (x12) if x13 else (x14))
        out_r[_i, 1] = x33*((x17) if x9 else (x12) if x11 else (x28) if x13 else (x26))
        out_r[_i, 2] = x33*((x20) if x9 else (x14) if x11 else (x26) if x13 else (x30))
    return _failed


def quat_from_dcm_pivots(C, out_t):
    """The four pivots 4 q_i^2 of a direction cosine matrix (diagonal of K(C)). Notes eq. (2.96).

    C : array, shape (..., 3, 3)
    out_t : array, shape (..., 4)
    """
    for _i in range(out_t.shape[0]):
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        x0 = C_00 + 1
        x1 = -C_11
        x2 = -C_22
        x3 = C_00 - 1
        out_t[_i, 0] = C_11 + C_22 + x0
        out_t[_i, 1] = x0 + x1 + x2
        out_t[_i, 2] = -C_22 - x1 - x3
        out_t[_i, 3] = -C_11 - x2 - x3
    return out_t


def quat_from_dcm_branch0(C, out_q):
    """Quaternion of C by the formula with pivot q_0, with q_0 >= 0. Notes eq. (2.92).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in range(out_q.shape[0]):
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        x0 = math.sqrt(C_00 + C_11 + C_22 + 1)
        x1 = (1/2)/x0
        out_q[_i, 0] = (1/2)*x0
        out_q[_i, 1] = x1*(C_12 - C_21)
        out_q[_i, 2] = x1*(-C_02 + C_20)
        out_q[_i, 3] = x1*(C_01 - C_10)
    return out_q


def quat_from_dcm_branch1(C, out_q):
    """Quaternion of C by the formula with pivot q_1, with q_0 >= 0. Notes eq. (2.93).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in range(out_q.shape[0]):
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        x0 = C_12 - C_21
        x1 = math.sqrt(C_00 - C_11 - C_22 + 1)
        x2 = (1/2)*((-1) if (x0 < 0) else (1))
        x3 = x2/x1
        out_q[_i, 0] = x0*x3
        out_q[_i, 1] = x1*x2
        out_q[_i, 2] = x3*(C_01 + C_10)
        out_q[_i, 3] = x3*(C_02 + C_20)
    return out_q


def quat_from_dcm_branch2(C, out_q):
    """Quaternion of C by the formula with pivot q_2, with q_0 >= 0. Notes eq. (2.94).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in range(out_q.shape[0]):
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        x0 = C_02 - C_20
        x1 = math.sqrt(-C_00 + C_11 - C_22 + 1)
        x2 = (1/2)*((-1) if (x0 > 0) else (1))
        x3 = x2/x1
        out_q[_i, 0] = -x0*x3
        out_q[_i, 1] = x3*(C_01 + C_10)
        out_q[_i, 2] = x1*x2
        out_q[_i, 3] = x3*(C_12 + C_21)
    return out_q


def quat_from_dcm_branch3(C, out_q):
    """Quaternion of C by the formula with pivot q_3, with q_0 >= 0. Notes eq. (2.95).

    C : array, shape (..., 3, 3)
    out_q : array, shape (..., 4)
    """
    for _i in range(out_q.shape[0]):
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        x0 = C_01 - C_10
        x1 = math.sqrt(-C_00 - C_11 + C_22 + 1)
        x2 = (1/2)*((-1) if (x0 < 0) else (1))
        x3 = x2/x1
        out_q[_i, 0] = x0*x3
        out_q[_i, 1] = x3*(C_02 + C_20)
        out_q[_i, 2] = x3*(C_12 + C_21)
        out_q[_i, 3] = x1*x2
    return out_q
