# Generated from book/euler_angles.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler angles: elementary rotations and the twelve sequences (notes §2.3). Loop variant.

The kernels of ``rigidmotion._generated.euler``, derived in book/euler_angles.ipynb, printed from
the same common-subexpression-eliminated scalar expressions as loops over a flattened batch: every
argument has its batch flattened into the first axis, all of the same length, followed by the
trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.euler.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = [
    "dcm_x",
    "dcm_y",
    "dcm_z",
    "dcm_from_euler_zxz",
    "dcm_from_euler_xyx",
    "dcm_from_euler_yzy",
    "dcm_from_euler_zyz",
    "dcm_from_euler_xzx",
    "dcm_from_euler_yxy",
    "dcm_from_euler_xyz",
    "dcm_from_euler_yzx",
    "dcm_from_euler_zxy",
    "dcm_from_euler_xzy",
    "dcm_from_euler_zyx",
    "dcm_from_euler_yxz",
    "euler_from_dcm_zxz",
    "euler_from_dcm_xyx",
    "euler_from_dcm_yzy",
    "euler_from_dcm_zyz",
    "euler_from_dcm_xzx",
    "euler_from_dcm_yxy",
    "euler_from_dcm_xyz",
    "euler_from_dcm_yzx",
    "euler_from_dcm_zxy",
    "euler_from_dcm_xzy",
    "euler_from_dcm_zyx",
    "euler_from_dcm_yxz",
]


def dcm_x(angle_all, out_C):
    """Elementary direction cosine matrix C_x(angle): frame turned about its x axis (passive).
    Notes eq. (2.21).

    angle : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angle = angle_all[_i]
        # common subexpressions
        x0 = math.cos(angle)
        x1 = math.sin(angle)
        # outputs
        _out_C[9 * _i] = 1
        _out_C[9 * _i + 1] = 0
        _out_C[9 * _i + 2] = 0
        _out_C[9 * _i + 3] = 0
        _out_C[9 * _i + 4] = x0
        _out_C[9 * _i + 5] = x1
        _out_C[9 * _i + 6] = 0
        _out_C[9 * _i + 7] = -x1
        _out_C[9 * _i + 8] = x0
    return out_C


def dcm_y(angle_all, out_C):
    """Elementary direction cosine matrix C_y(angle): frame turned about its y axis (passive). Notes
    (2.21) prints sin for the (3, 3) entry; it is cos. Notes eq. (2.21), corrected.

    angle : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angle = angle_all[_i]
        # common subexpressions
        x0 = math.cos(angle)
        x1 = math.sin(angle)
        # outputs
        _out_C[9 * _i] = x0
        _out_C[9 * _i + 1] = 0
        _out_C[9 * _i + 2] = -x1
        _out_C[9 * _i + 3] = 0
        _out_C[9 * _i + 4] = 1
        _out_C[9 * _i + 5] = 0
        _out_C[9 * _i + 6] = x1
        _out_C[9 * _i + 7] = 0
        _out_C[9 * _i + 8] = x0
    return out_C


def dcm_z(angle_all, out_C):
    """Elementary direction cosine matrix C_z(angle): frame turned about its z axis (passive).
    Notes eq. (2.21).

    angle : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angle = angle_all[_i]
        # common subexpressions
        x0 = math.cos(angle)
        x1 = math.sin(angle)
        # outputs
        _out_C[9 * _i] = x0
        _out_C[9 * _i + 1] = x1
        _out_C[9 * _i + 2] = 0
        _out_C[9 * _i + 3] = -x1
        _out_C[9 * _i + 4] = x0
        _out_C[9 * _i + 5] = 0
        _out_C[9 * _i + 6] = 0
        _out_C[9 * _i + 7] = 0
        _out_C[9 * _i + 8] = 1
    return out_C


def dcm_from_euler_zxz(angles, out_C):
    """C_ba = C_z(a3) C_x(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_0)
        x1 = math.cos(angles_2)
        x2 = math.cos(angles_1)
        x3 = math.sin(angles_0)
        x4 = math.sin(angles_2)
        x5 = x3 * x4
        x6 = x1 * x3
        x7 = x0 * x4
        x8 = math.sin(angles_1)
        # outputs
        _out_C[9 * _i] = x0 * x1 - x2 * x5
        _out_C[9 * _i + 1] = x6 + x2 * x7
        _out_C[9 * _i + 2] = x4 * x8
        _out_C[9 * _i + 3] = 0 - (x7 + x2 * x6)
        _out_C[9 * _i + 4] = x0 * x1 * x2 - x5
        _out_C[9 * _i + 5] = x1 * x8
        _out_C[9 * _i + 6] = x3 * x8
        _out_C[9 * _i + 7] = -x0 * x8
        _out_C[9 * _i + 8] = x2
    return out_C


def dcm_from_euler_xyx(angles, out_C):
    """C_ba = C_x(a3) C_y(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_1)
        x1 = math.sin(angles_0)
        x2 = math.sin(angles_1)
        x3 = math.cos(angles_0)
        x4 = math.sin(angles_2)
        x5 = math.cos(angles_2)
        x6 = x1 * x4
        x7 = x1 * x5
        x8 = x3 * x4
        # outputs
        _out_C[9 * _i] = x0
        _out_C[9 * _i + 1] = x1 * x2
        _out_C[9 * _i + 2] = -x2 * x3
        _out_C[9 * _i + 3] = x2 * x4
        _out_C[9 * _i + 4] = x3 * x5 - x0 * x6
        _out_C[9 * _i + 5] = x7 + x0 * x8
        _out_C[9 * _i + 6] = x2 * x5
        _out_C[9 * _i + 7] = 0 - (x8 + x0 * x7)
        _out_C[9 * _i + 8] = x0 * x3 * x5 - x6
    return out_C


def dcm_from_euler_yzy(angles, out_C):
    """C_ba = C_y(a3) C_z(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.sin(angles_0)
        x1 = math.sin(angles_2)
        x2 = x0 * x1
        x3 = math.cos(angles_0)
        x4 = math.cos(angles_1)
        x5 = math.cos(angles_2)
        x6 = math.sin(angles_1)
        x7 = x1 * x3
        x8 = x0 * x5
        # outputs
        _out_C[9 * _i] = x3 * x4 * x5 - x2
        _out_C[9 * _i + 1] = x5 * x6
        _out_C[9 * _i + 2] = 0 - (x7 + x4 * x8)
        _out_C[9 * _i + 3] = -x3 * x6
        _out_C[9 * _i + 4] = x4
        _out_C[9 * _i + 5] = x0 * x6
        _out_C[9 * _i + 6] = x8 + x4 * x7
        _out_C[9 * _i + 7] = x1 * x6
        _out_C[9 * _i + 8] = x3 * x5 - x2 * x4
    return out_C


def dcm_from_euler_zyz(angles, out_C):
    """C_ba = C_z(a3) C_y(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.sin(angles_0)
        x1 = math.sin(angles_2)
        x2 = x0 * x1
        x3 = math.cos(angles_0)
        x4 = math.cos(angles_1)
        x5 = math.cos(angles_2)
        x6 = x1 * x3
        x7 = x0 * x5
        x8 = math.sin(angles_1)
        # outputs
        _out_C[9 * _i] = x3 * x4 * x5 - x2
        _out_C[9 * _i + 1] = x6 + x4 * x7
        _out_C[9 * _i + 2] = -x5 * x8
        _out_C[9 * _i + 3] = 0 - (x7 + x4 * x6)
        _out_C[9 * _i + 4] = x3 * x5 - x2 * x4
        _out_C[9 * _i + 5] = x1 * x8
        _out_C[9 * _i + 6] = x3 * x8
        _out_C[9 * _i + 7] = x0 * x8
        _out_C[9 * _i + 8] = x4
    return out_C


def dcm_from_euler_xzx(angles, out_C):
    """C_ba = C_x(a3) C_z(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_1)
        x1 = math.sin(angles_1)
        x2 = math.cos(angles_0)
        x3 = math.sin(angles_0)
        x4 = math.cos(angles_2)
        x5 = math.sin(angles_2)
        x6 = x3 * x5
        x7 = x2 * x5
        x8 = x3 * x4
        # outputs
        _out_C[9 * _i] = x0
        _out_C[9 * _i + 1] = x1 * x2
        _out_C[9 * _i + 2] = x1 * x3
        _out_C[9 * _i + 3] = -x1 * x4
        _out_C[9 * _i + 4] = x0 * x2 * x4 - x6
        _out_C[9 * _i + 5] = x7 + x0 * x8
        _out_C[9 * _i + 6] = x1 * x5
        _out_C[9 * _i + 7] = 0 - (x8 + x0 * x7)
        _out_C[9 * _i + 8] = x2 * x4 - x0 * x6
    return out_C


def dcm_from_euler_yxy(angles, out_C):
    """C_ba = C_y(a3) C_x(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_0)
        x1 = math.cos(angles_2)
        x2 = math.cos(angles_1)
        x3 = math.sin(angles_0)
        x4 = math.sin(angles_2)
        x5 = x3 * x4
        x6 = math.sin(angles_1)
        x7 = x1 * x3
        x8 = x0 * x4
        # outputs
        _out_C[9 * _i] = x0 * x1 - x2 * x5
        _out_C[9 * _i + 1] = x4 * x6
        _out_C[9 * _i + 2] = 0 - (x7 + x2 * x8)
        _out_C[9 * _i + 3] = x3 * x6
        _out_C[9 * _i + 4] = x2
        _out_C[9 * _i + 5] = x0 * x6
        _out_C[9 * _i + 6] = x8 + x2 * x7
        _out_C[9 * _i + 7] = -x1 * x6
        _out_C[9 * _i + 8] = x0 * x1 * x2 - x5
    return out_C


def dcm_from_euler_xyz(angles, out_C):
    """C_ba = C_z(a3) C_y(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_1)
        x1 = math.cos(angles_2)
        x2 = math.sin(angles_2)
        x3 = math.cos(angles_0)
        x4 = x2 * x3
        x5 = math.sin(angles_1)
        x6 = math.sin(angles_0)
        x7 = x1 * x6
        x8 = x2 * x6
        # outputs
        _out_C[9 * _i] = x0 * x1
        _out_C[9 * _i + 1] = x4 + x5 * x7
        _out_C[9 * _i + 2] = x8 - x1 * x3 * x5
        _out_C[9 * _i + 3] = -x0 * x2
        _out_C[9 * _i + 4] = x1 * x3 - x5 * x8
        _out_C[9 * _i + 5] = x7 + x4 * x5
        _out_C[9 * _i + 6] = x5
        _out_C[9 * _i + 7] = -x0 * x6
        _out_C[9 * _i + 8] = x0 * x3
    return out_C


def dcm_from_euler_yzx(angles, out_C):
    """C_ba = C_x(a3) C_z(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_0)
        x1 = math.cos(angles_1)
        x2 = math.sin(angles_1)
        x3 = math.sin(angles_0)
        x4 = math.sin(angles_2)
        x5 = x3 * x4
        x6 = math.cos(angles_2)
        x7 = x0 * x4
        x8 = x3 * x6
        # outputs
        _out_C[9 * _i] = x0 * x1
        _out_C[9 * _i + 1] = x2
        _out_C[9 * _i + 2] = -x1 * x3
        _out_C[9 * _i + 3] = x5 - x0 * x2 * x6
        _out_C[9 * _i + 4] = x1 * x6
        _out_C[9 * _i + 5] = x7 + x2 * x8
        _out_C[9 * _i + 6] = x8 + x2 * x7
        _out_C[9 * _i + 7] = -x1 * x4
        _out_C[9 * _i + 8] = x0 * x6 - x2 * x5
    return out_C


def dcm_from_euler_zxy(angles, out_C):
    """C_ba = C_y(a3) C_x(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_0)
        x1 = math.cos(angles_2)
        x2 = math.sin(angles_1)
        x3 = math.sin(angles_0)
        x4 = math.sin(angles_2)
        x5 = x3 * x4
        x6 = x1 * x3
        x7 = x0 * x4
        x8 = math.cos(angles_1)
        # outputs
        _out_C[9 * _i] = x0 * x1 - x2 * x5
        _out_C[9 * _i + 1] = x6 + x2 * x7
        _out_C[9 * _i + 2] = -x4 * x8
        _out_C[9 * _i + 3] = -x3 * x8
        _out_C[9 * _i + 4] = x0 * x8
        _out_C[9 * _i + 5] = x2
        _out_C[9 * _i + 6] = x7 + x2 * x6
        _out_C[9 * _i + 7] = x5 - x0 * x1 * x2
        _out_C[9 * _i + 8] = x1 * x8
    return out_C


def dcm_from_euler_xzy(angles, out_C):
    """C_ba = C_y(a3) C_z(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_1)
        x1 = math.cos(angles_2)
        x2 = math.sin(angles_0)
        x3 = math.sin(angles_2)
        x4 = x2 * x3
        x5 = math.sin(angles_1)
        x6 = math.cos(angles_0)
        x7 = x1 * x6
        x8 = x1 * x2
        # outputs
        _out_C[9 * _i] = x0 * x1
        _out_C[9 * _i + 1] = x4 + x5 * x7
        _out_C[9 * _i + 2] = x5 * x8 - x3 * x6
        _out_C[9 * _i + 3] = -x5
        _out_C[9 * _i + 4] = x0 * x6
        _out_C[9 * _i + 5] = x0 * x2
        _out_C[9 * _i + 6] = x0 * x3
        _out_C[9 * _i + 7] = x3 * x5 * x6 - x8
        _out_C[9 * _i + 8] = x7 + x4 * x5
    return out_C


def dcm_from_euler_zyx(angles, out_C):
    """C_ba = C_x(a3) C_y(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_0)
        x1 = math.cos(angles_1)
        x2 = math.sin(angles_0)
        x3 = math.sin(angles_1)
        x4 = math.cos(angles_2)
        x5 = x2 * x4
        x6 = math.sin(angles_2)
        x7 = x0 * x4
        x8 = x2 * x6
        # outputs
        _out_C[9 * _i] = x0 * x1
        _out_C[9 * _i + 1] = x1 * x2
        _out_C[9 * _i + 2] = -x3
        _out_C[9 * _i + 3] = x0 * x3 * x6 - x5
        _out_C[9 * _i + 4] = x7 + x3 * x8
        _out_C[9 * _i + 5] = x1 * x6
        _out_C[9 * _i + 6] = x8 + x3 * x7
        _out_C[9 * _i + 7] = x3 * x5 - x0 * x6
        _out_C[9 * _i + 8] = x1 * x4
    return out_C


def dcm_from_euler_yxz(angles, out_C):
    """C_ba = C_z(a3) C_x(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _angles = angles.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        angles_0 = _angles[3 * _i]
        angles_1 = _angles[3 * _i + 1]
        angles_2 = _angles[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(angles_0)
        x1 = math.cos(angles_2)
        x2 = x0 * x1
        x3 = math.sin(angles_1)
        x4 = math.sin(angles_0)
        x5 = math.sin(angles_2)
        x6 = x4 * x5
        x7 = math.cos(angles_1)
        x8 = x1 * x4
        # outputs
        _out_C[9 * _i] = x2 + x3 * x6
        _out_C[9 * _i + 1] = x5 * x7
        _out_C[9 * _i + 2] = x0 * x3 * x5 - x8
        _out_C[9 * _i + 3] = x3 * x8 - x0 * x5
        _out_C[9 * _i + 4] = x1 * x7
        _out_C[9 * _i + 5] = x6 + x2 * x3
        _out_C[9 * _i + 6] = x4 * x7
        _out_C[9 * _i + 7] = -x3
        _out_C[9 * _i + 8] = x0 * x7
    return out_C


def euler_from_dcm_zxz(C, out_angles, out_first_locked):
    """Regular zxz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(C_20, -C_21)
        out_angles[_i, 1] = math.atan2(math.sqrt(C_20**2 + C_21**2), C_22)
        out_angles[_i, 2] = math.atan2(C_02, C_12)
        out_first_locked[_i] = math.atan2(C_01, C_00)
    return out_angles, out_first_locked


def euler_from_dcm_xyx(C, out_angles, out_first_locked):
    """Regular xyx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        # outputs
        out_angles[_i, 0] = math.atan2(C_01, -C_02)
        out_angles[_i, 1] = math.atan2(math.sqrt(C_01**2 + C_02**2), C_00)
        out_angles[_i, 2] = math.atan2(C_10, C_20)
        out_first_locked[_i] = math.atan2(C_12, C_11)
    return out_angles, out_first_locked


def euler_from_dcm_yzy(C, out_angles, out_first_locked):
    """Regular yzy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_01 = C[_i, 0, 1]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(C_12, -C_10)
        out_angles[_i, 1] = math.atan2(math.sqrt(C_10**2 + C_12**2), C_11)
        out_angles[_i, 2] = math.atan2(C_21, C_01)
        out_first_locked[_i] = math.atan2(C_20, C_22)
    return out_angles, out_first_locked


def euler_from_dcm_zyz(C, out_angles, out_first_locked):
    """Regular zyz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(C_21, C_20)
        out_angles[_i, 1] = math.atan2(math.sqrt(C_20**2 + C_21**2), C_22)
        out_angles[_i, 2] = math.atan2(C_12, -C_02)
        out_first_locked[_i] = math.atan2(-C_10, C_11)
    return out_angles, out_first_locked


def euler_from_dcm_xzx(C, out_angles, out_first_locked):
    """Regular xzx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(C_02, C_01)
        out_angles[_i, 1] = math.atan2(math.sqrt(C_01**2 + C_02**2), C_00)
        out_angles[_i, 2] = math.atan2(C_20, -C_10)
        out_first_locked[_i] = math.atan2(-C_21, C_22)
    return out_angles, out_first_locked


def euler_from_dcm_yxy(C, out_angles, out_first_locked):
    """Regular yxy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_21 = C[_i, 2, 1]
        # outputs
        out_angles[_i, 0] = math.atan2(C_10, C_12)
        out_angles[_i, 1] = math.atan2(math.sqrt(C_10**2 + C_12**2), C_11)
        out_angles[_i, 2] = math.atan2(C_01, -C_21)
        out_first_locked[_i] = math.atan2(-C_02, C_00)
    return out_angles, out_first_locked


def euler_from_dcm_xyz(C, out_angles, out_first_locked):
    """Regular xyz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(-C_21, C_22)
        out_angles[_i, 1] = math.atan2(C_20, math.sqrt(C_21**2 + C_22**2))
        out_angles[_i, 2] = math.atan2(-C_10, C_00)
        out_first_locked[_i] = math.atan2(C_12, C_11)
    return out_angles, out_first_locked


def euler_from_dcm_yzx(C, out_angles, out_first_locked):
    """Regular yzx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_11 = C[_i, 1, 1]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(-C_02, C_00)
        out_angles[_i, 1] = math.atan2(C_01, math.sqrt(C_00**2 + C_02**2))
        out_angles[_i, 2] = math.atan2(-C_21, C_11)
        out_first_locked[_i] = math.atan2(C_20, C_22)
    return out_angles, out_first_locked


def euler_from_dcm_zxy(C, out_angles, out_first_locked):
    """Regular zxy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(-C_10, C_11)
        out_angles[_i, 1] = math.atan2(C_12, math.sqrt(C_10**2 + C_11**2))
        out_angles[_i, 2] = math.atan2(-C_02, C_22)
        out_first_locked[_i] = math.atan2(C_01, C_00)
    return out_angles, out_first_locked


def euler_from_dcm_xzy(C, out_angles, out_first_locked):
    """Regular xzy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(C_12, C_11)
        out_angles[_i, 1] = math.atan2(-C_10, math.sqrt(C_11**2 + C_12**2))
        out_angles[_i, 2] = math.atan2(C_20, C_00)
        out_first_locked[_i] = math.atan2(-C_21, C_22)
    return out_angles, out_first_locked


def euler_from_dcm_zyx(C, out_angles, out_first_locked):
    """Regular zyx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(C_01, C_00)
        out_angles[_i, 1] = math.atan2(-C_02, math.sqrt(C_00**2 + C_01**2))
        out_angles[_i, 2] = math.atan2(C_12, C_22)
        out_first_locked[_i] = math.atan2(-C_10, C_11)
    return out_angles, out_first_locked


def euler_from_dcm_yxz(C, out_angles, out_first_locked):
    """Regular yxz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    for _i in prange(out_angles.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_11 = C[_i, 1, 1]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # outputs
        out_angles[_i, 0] = math.atan2(C_20, C_22)
        out_angles[_i, 1] = math.atan2(-C_21, math.sqrt(C_20**2 + C_22**2))
        out_angles[_i, 2] = math.atan2(C_01, C_11)
        out_first_locked[_i] = math.atan2(-C_02, C_00)
    return out_angles, out_first_locked
