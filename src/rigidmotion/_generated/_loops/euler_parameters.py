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

__all__ = ["rotation_matrix_from_quat", "dcm_from_quat", "quat_from_dcm_pivots", "quat_from_dcm_branch0", "quat_from_dcm_branch1", "quat_from_dcm_branch2", "quat_from_dcm_branch3"]


def rotation_matrix_from_quat(q, out_R):
    """Active rotation matrix R_ba(q) of a unit quaternion q = [q0, q1, q2, q3]. Notes eq. (2.86).

    q : array, shape (..., 4)
    out_R : array, shape (..., 3, 3)
    """
    for _i in range(out_R.shape[0]):
        q_0 = q[_i, 0]
        q_1 = q[_i, 1]
        q_2 = q[_i, 2]
        q_3 = q[_i, 3]
        x0 = 2*q_2**2
        x1 = 2*q_3**2 - 1
        x2 = 2*q_0
        x3 = q_3*x2
        x4 = q_2*x2
        x5 = 2*q_1
        x6 = 2*q_1**2
        x7 = q_1*x2
        out_R[_i, 0, 0] = -x0 - x1
        out_R[_i, 0, 1] = 2*q_1*q_2 - x3
        out_R[_i, 0, 2] = q_3*x5 + x4
        out_R[_i, 1, 0] = q_2*x5 + x3
        out_R[_i, 1, 1] = -x1 - x6
        out_R[_i, 1, 2] = 2*q_2*q_3 - x7
        out_R[_i, 2, 0] = 2*q_1*q_3 - x4
        out_R[_i, 2, 1] = 2*q_2*q_3 + x7
        out_R[_i, 2, 2] = -x0 - x6 + 1
    return out_R


def dcm_from_quat(q, out_C):
    """Direction cosine matrix C_ba(q) = R_ba(q)^T of a unit quaternion. Notes eq. (2.87).

    q : array, shape (..., 4)
    out_C : array, shape (..., 3, 3)
    """
    for _i in range(out_C.shape[0]):
        q_0 = q[_i, 0]
        q_1 = q[_i, 1]
        q_2 = q[_i, 2]
        q_3 = q[_i, 3]
        x0 = 2*q_2**2
        x1 = 2*q_3**2 - 1
        x2 = 2*q_0
        x3 = q_3*x2
        x4 = 2*q_1
        x5 = q_2*x2
        x6 = 2*q_1**2
        x7 = q_1*x2
        out_C[_i, 0, 0] = -x0 - x1
        out_C[_i, 0, 1] = q_2*x4 + x3
        out_C[_i, 0, 2] = 2*q_1*q_3 - x5
        out_C[_i, 1, 0] = 2*q_1*q_2 - x3
        out_C[_i, 1, 1] = -x1 - x6
        out_C[_i, 1, 2] = 2*q_2*q_3 + x7
        out_C[_i, 2, 0] = q_3*x4 + x5
        out_C[_i, 2, 1] = 2*q_2*q_3 - x7
        out_C[_i, 2, 2] = -x0 - x6 + 1
    return out_C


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
