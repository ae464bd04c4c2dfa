# Generated from book/euler_angles.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler angles: elementary rotations and the twelve sequences (notes §2.3).

Kernels derived in book/euler_angles.ipynb. Each takes float arrays whose trailing dimensions are
given in its ``signature`` and whose leading dimensions broadcast, and writes every output component
into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its
``out`` arrays; a guarded one returns the number of items its guard refused (0: every output is
written). Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.euler``. The public,
validated functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import euler as _loops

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


def dcm_x(angle, out_C):
    """Elementary direction cosine matrix C_x(angle): frame turned about its x axis (passive).
    Notes eq. (2.21).

    angle : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angle = angle[...]
    # common subexpressions
    x0 = numpy.cos(angle)
    x1 = numpy.sin(angle)
    # outputs
    out_C[..., 0, 0] = 1
    out_C[..., 0, 1] = 0
    out_C[..., 0, 2] = 0
    out_C[..., 1, 0] = 0
    out_C[..., 1, 1] = x0
    out_C[..., 1, 2] = x1
    out_C[..., 2, 0] = 0
    numpy.negative(x1, out=out_C[..., 2, 1])
    out_C[..., 2, 2] = x0
    return out_C


dcm_x.signature = {"inputs": {"angle": ()}, "outputs": {"C": (3, 3)}, "guarded": False}
dcm_x.loop = _loops.dcm_x


def dcm_y(angle, out_C):
    """Elementary direction cosine matrix C_y(angle): frame turned about its y axis (passive). Notes
    (2.21) prints sin for the (3, 3) entry; it is cos. Notes eq. (2.21), corrected.

    angle : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angle = angle[...]
    # common subexpressions
    x0 = numpy.cos(angle)
    x1 = numpy.sin(angle)
    # outputs
    out_C[..., 0, 0] = x0
    out_C[..., 0, 1] = 0
    numpy.negative(x1, out=out_C[..., 0, 2])
    out_C[..., 1, 0] = 0
    out_C[..., 1, 1] = 1
    out_C[..., 1, 2] = 0
    out_C[..., 2, 0] = x1
    out_C[..., 2, 1] = 0
    out_C[..., 2, 2] = x0
    return out_C


dcm_y.signature = {"inputs": {"angle": ()}, "outputs": {"C": (3, 3)}, "guarded": False}
dcm_y.loop = _loops.dcm_y


def dcm_z(angle, out_C):
    """Elementary direction cosine matrix C_z(angle): frame turned about its z axis (passive).
    Notes eq. (2.21).

    angle : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angle = angle[...]
    # common subexpressions
    x0 = numpy.cos(angle)
    x1 = numpy.sin(angle)
    # outputs
    out_C[..., 0, 0] = x0
    out_C[..., 0, 1] = x1
    out_C[..., 0, 2] = 0
    numpy.negative(x1, out=out_C[..., 1, 0])
    out_C[..., 1, 1] = x0
    out_C[..., 1, 2] = 0
    out_C[..., 2, 0] = 0
    out_C[..., 2, 1] = 0
    out_C[..., 2, 2] = 1
    return out_C


dcm_z.signature = {"inputs": {"angle": ()}, "outputs": {"C": (3, 3)}, "guarded": False}
dcm_z.loop = _loops.dcm_z


def dcm_from_euler_zxz(angles, out_C):
    """C_ba = C_z(a3) C_x(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_0)
    x1 = numpy.cos(angles_2)
    x2 = numpy.cos(angles_1)
    x3 = numpy.sin(angles_0)
    x4 = numpy.sin(angles_2)
    x5 = x3 * x4
    x6 = x1 * x3
    x7 = x0 * x4
    x8 = numpy.sin(angles_1)
    # outputs
    numpy.subtract(x0 * x1, x2 * x5, out=out_C[..., 0, 0])
    numpy.add(x6, x2 * x7, out=out_C[..., 0, 1])
    numpy.multiply(x4, x8, out=out_C[..., 0, 2])
    numpy.subtract(0, x7 + x2 * x6, out=out_C[..., 1, 0])
    numpy.subtract(x0 * x1 * x2, x5, out=out_C[..., 1, 1])
    numpy.multiply(x1, x8, out=out_C[..., 1, 2])
    numpy.multiply(x3, x8, out=out_C[..., 2, 0])
    numpy.multiply(-1, x0 * x8, out=out_C[..., 2, 1])
    out_C[..., 2, 2] = x2
    return out_C


dcm_from_euler_zxz.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_zxz.loop = _loops.dcm_from_euler_zxz


def dcm_from_euler_xyx(angles, out_C):
    """C_ba = C_x(a3) C_y(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_1)
    x1 = numpy.sin(angles_0)
    x2 = numpy.sin(angles_1)
    x3 = numpy.cos(angles_0)
    x4 = numpy.sin(angles_2)
    x5 = numpy.cos(angles_2)
    x6 = x1 * x4
    x7 = x1 * x5
    x8 = x3 * x4
    # outputs
    out_C[..., 0, 0] = x0
    numpy.multiply(x1, x2, out=out_C[..., 0, 1])
    numpy.multiply(-1, x2 * x3, out=out_C[..., 0, 2])
    numpy.multiply(x2, x4, out=out_C[..., 1, 0])
    numpy.subtract(x3 * x5, x0 * x6, out=out_C[..., 1, 1])
    numpy.add(x7, x0 * x8, out=out_C[..., 1, 2])
    numpy.multiply(x2, x5, out=out_C[..., 2, 0])
    numpy.subtract(0, x8 + x0 * x7, out=out_C[..., 2, 1])
    numpy.subtract(x0 * x3 * x5, x6, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_xyx.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_xyx.loop = _loops.dcm_from_euler_xyx


def dcm_from_euler_yzy(angles, out_C):
    """C_ba = C_y(a3) C_z(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.sin(angles_0)
    x1 = numpy.sin(angles_2)
    x2 = x0 * x1
    x3 = numpy.cos(angles_0)
    x4 = numpy.cos(angles_1)
    x5 = numpy.cos(angles_2)
    x6 = numpy.sin(angles_1)
    x7 = x1 * x3
    x8 = x0 * x5
    # outputs
    numpy.subtract(x3 * x4 * x5, x2, out=out_C[..., 0, 0])
    numpy.multiply(x5, x6, out=out_C[..., 0, 1])
    numpy.subtract(0, x7 + x4 * x8, out=out_C[..., 0, 2])
    numpy.multiply(-1, x3 * x6, out=out_C[..., 1, 0])
    out_C[..., 1, 1] = x4
    numpy.multiply(x0, x6, out=out_C[..., 1, 2])
    numpy.add(x8, x4 * x7, out=out_C[..., 2, 0])
    numpy.multiply(x1, x6, out=out_C[..., 2, 1])
    numpy.subtract(x3 * x5, x2 * x4, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_yzy.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_yzy.loop = _loops.dcm_from_euler_yzy


def dcm_from_euler_zyz(angles, out_C):
    """C_ba = C_z(a3) C_y(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.sin(angles_0)
    x1 = numpy.sin(angles_2)
    x2 = x0 * x1
    x3 = numpy.cos(angles_0)
    x4 = numpy.cos(angles_1)
    x5 = numpy.cos(angles_2)
    x6 = x1 * x3
    x7 = x0 * x5
    x8 = numpy.sin(angles_1)
    # outputs
    numpy.subtract(x3 * x4 * x5, x2, out=out_C[..., 0, 0])
    numpy.add(x6, x4 * x7, out=out_C[..., 0, 1])
    numpy.multiply(-1, x5 * x8, out=out_C[..., 0, 2])
    numpy.subtract(0, x7 + x4 * x6, out=out_C[..., 1, 0])
    numpy.subtract(x3 * x5, x2 * x4, out=out_C[..., 1, 1])
    numpy.multiply(x1, x8, out=out_C[..., 1, 2])
    numpy.multiply(x3, x8, out=out_C[..., 2, 0])
    numpy.multiply(x0, x8, out=out_C[..., 2, 1])
    out_C[..., 2, 2] = x4
    return out_C


dcm_from_euler_zyz.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_zyz.loop = _loops.dcm_from_euler_zyz


def dcm_from_euler_xzx(angles, out_C):
    """C_ba = C_x(a3) C_z(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_1)
    x1 = numpy.sin(angles_1)
    x2 = numpy.cos(angles_0)
    x3 = numpy.sin(angles_0)
    x4 = numpy.cos(angles_2)
    x5 = numpy.sin(angles_2)
    x6 = x3 * x5
    x7 = x2 * x5
    x8 = x3 * x4
    # outputs
    out_C[..., 0, 0] = x0
    numpy.multiply(x1, x2, out=out_C[..., 0, 1])
    numpy.multiply(x1, x3, out=out_C[..., 0, 2])
    numpy.multiply(-1, x1 * x4, out=out_C[..., 1, 0])
    numpy.subtract(x0 * x2 * x4, x6, out=out_C[..., 1, 1])
    numpy.add(x7, x0 * x8, out=out_C[..., 1, 2])
    numpy.multiply(x1, x5, out=out_C[..., 2, 0])
    numpy.subtract(0, x8 + x0 * x7, out=out_C[..., 2, 1])
    numpy.subtract(x2 * x4, x0 * x6, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_xzx.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_xzx.loop = _loops.dcm_from_euler_xzx


def dcm_from_euler_yxy(angles, out_C):
    """C_ba = C_y(a3) C_x(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_0)
    x1 = numpy.cos(angles_2)
    x2 = numpy.cos(angles_1)
    x3 = numpy.sin(angles_0)
    x4 = numpy.sin(angles_2)
    x5 = x3 * x4
    x6 = numpy.sin(angles_1)
    x7 = x1 * x3
    x8 = x0 * x4
    # outputs
    numpy.subtract(x0 * x1, x2 * x5, out=out_C[..., 0, 0])
    numpy.multiply(x4, x6, out=out_C[..., 0, 1])
    numpy.subtract(0, x7 + x2 * x8, out=out_C[..., 0, 2])
    numpy.multiply(x3, x6, out=out_C[..., 1, 0])
    out_C[..., 1, 1] = x2
    numpy.multiply(x0, x6, out=out_C[..., 1, 2])
    numpy.add(x8, x2 * x7, out=out_C[..., 2, 0])
    numpy.multiply(-1, x1 * x6, out=out_C[..., 2, 1])
    numpy.subtract(x0 * x1 * x2, x5, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_yxy.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_yxy.loop = _loops.dcm_from_euler_yxy


def dcm_from_euler_xyz(angles, out_C):
    """C_ba = C_z(a3) C_y(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_1)
    x1 = numpy.cos(angles_2)
    x2 = numpy.sin(angles_2)
    x3 = numpy.cos(angles_0)
    x4 = x2 * x3
    x5 = numpy.sin(angles_1)
    x6 = numpy.sin(angles_0)
    x7 = x1 * x6
    x8 = x2 * x6
    # outputs
    numpy.multiply(x0, x1, out=out_C[..., 0, 0])
    numpy.add(x4, x5 * x7, out=out_C[..., 0, 1])
    numpy.subtract(x8, x1 * x3 * x5, out=out_C[..., 0, 2])
    numpy.multiply(-1, x0 * x2, out=out_C[..., 1, 0])
    numpy.subtract(x1 * x3, x5 * x8, out=out_C[..., 1, 1])
    numpy.add(x7, x4 * x5, out=out_C[..., 1, 2])
    out_C[..., 2, 0] = x5
    numpy.multiply(-1, x0 * x6, out=out_C[..., 2, 1])
    numpy.multiply(x0, x3, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_xyz.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_xyz.loop = _loops.dcm_from_euler_xyz


def dcm_from_euler_yzx(angles, out_C):
    """C_ba = C_x(a3) C_z(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_0)
    x1 = numpy.cos(angles_1)
    x2 = numpy.sin(angles_1)
    x3 = numpy.sin(angles_0)
    x4 = numpy.sin(angles_2)
    x5 = x3 * x4
    x6 = numpy.cos(angles_2)
    x7 = x0 * x4
    x8 = x3 * x6
    # outputs
    numpy.multiply(x0, x1, out=out_C[..., 0, 0])
    out_C[..., 0, 1] = x2
    numpy.multiply(-1, x1 * x3, out=out_C[..., 0, 2])
    numpy.subtract(x5, x0 * x2 * x6, out=out_C[..., 1, 0])
    numpy.multiply(x1, x6, out=out_C[..., 1, 1])
    numpy.add(x7, x2 * x8, out=out_C[..., 1, 2])
    numpy.add(x8, x2 * x7, out=out_C[..., 2, 0])
    numpy.multiply(-1, x1 * x4, out=out_C[..., 2, 1])
    numpy.subtract(x0 * x6, x2 * x5, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_yzx.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_yzx.loop = _loops.dcm_from_euler_yzx


def dcm_from_euler_zxy(angles, out_C):
    """C_ba = C_y(a3) C_x(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_0)
    x1 = numpy.cos(angles_2)
    x2 = numpy.sin(angles_1)
    x3 = numpy.sin(angles_0)
    x4 = numpy.sin(angles_2)
    x5 = x3 * x4
    x6 = x1 * x3
    x7 = x0 * x4
    x8 = numpy.cos(angles_1)
    # outputs
    numpy.subtract(x0 * x1, x2 * x5, out=out_C[..., 0, 0])
    numpy.add(x6, x2 * x7, out=out_C[..., 0, 1])
    numpy.multiply(-1, x4 * x8, out=out_C[..., 0, 2])
    numpy.multiply(-1, x3 * x8, out=out_C[..., 1, 0])
    numpy.multiply(x0, x8, out=out_C[..., 1, 1])
    out_C[..., 1, 2] = x2
    numpy.add(x7, x2 * x6, out=out_C[..., 2, 0])
    numpy.subtract(x5, x0 * x1 * x2, out=out_C[..., 2, 1])
    numpy.multiply(x1, x8, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_zxy.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_zxy.loop = _loops.dcm_from_euler_zxy


def dcm_from_euler_xzy(angles, out_C):
    """C_ba = C_y(a3) C_z(a2) C_x(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_1)
    x1 = numpy.cos(angles_2)
    x2 = numpy.sin(angles_0)
    x3 = numpy.sin(angles_2)
    x4 = x2 * x3
    x5 = numpy.sin(angles_1)
    x6 = numpy.cos(angles_0)
    x7 = x1 * x6
    x8 = x1 * x2
    # outputs
    numpy.multiply(x0, x1, out=out_C[..., 0, 0])
    numpy.add(x4, x5 * x7, out=out_C[..., 0, 1])
    numpy.subtract(x5 * x8, x3 * x6, out=out_C[..., 0, 2])
    numpy.negative(x5, out=out_C[..., 1, 0])
    numpy.multiply(x0, x6, out=out_C[..., 1, 1])
    numpy.multiply(x0, x2, out=out_C[..., 1, 2])
    numpy.multiply(x0, x3, out=out_C[..., 2, 0])
    numpy.subtract(x3 * x5 * x6, x8, out=out_C[..., 2, 1])
    numpy.add(x7, x4 * x5, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_xzy.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_xzy.loop = _loops.dcm_from_euler_xzy


def dcm_from_euler_zyx(angles, out_C):
    """C_ba = C_x(a3) C_y(a2) C_z(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_0)
    x1 = numpy.cos(angles_1)
    x2 = numpy.sin(angles_0)
    x3 = numpy.sin(angles_1)
    x4 = numpy.cos(angles_2)
    x5 = x2 * x4
    x6 = numpy.sin(angles_2)
    x7 = x0 * x4
    x8 = x2 * x6
    # outputs
    numpy.multiply(x0, x1, out=out_C[..., 0, 0])
    numpy.multiply(x1, x2, out=out_C[..., 0, 1])
    numpy.negative(x3, out=out_C[..., 0, 2])
    numpy.subtract(x0 * x3 * x6, x5, out=out_C[..., 1, 0])
    numpy.add(x7, x3 * x8, out=out_C[..., 1, 1])
    numpy.multiply(x1, x6, out=out_C[..., 1, 2])
    numpy.add(x8, x3 * x7, out=out_C[..., 2, 0])
    numpy.subtract(x3 * x5, x0 * x6, out=out_C[..., 2, 1])
    numpy.multiply(x1, x4, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_zyx.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_zyx.loop = _loops.dcm_from_euler_zyx


def dcm_from_euler_yxz(angles, out_C):
    """C_ba = C_z(a3) C_x(a2) C_y(a1), angles in the order applied (moving axes).
    Notes eq. (2.20)-(2.24).

    angles : array, shape (..., 3)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    angles_0 = angles[..., 0]
    angles_1 = angles[..., 1]
    angles_2 = angles[..., 2]
    # common subexpressions
    x0 = numpy.cos(angles_0)
    x1 = numpy.cos(angles_2)
    x2 = x0 * x1
    x3 = numpy.sin(angles_1)
    x4 = numpy.sin(angles_0)
    x5 = numpy.sin(angles_2)
    x6 = x4 * x5
    x7 = numpy.cos(angles_1)
    x8 = x1 * x4
    # outputs
    numpy.add(x2, x3 * x6, out=out_C[..., 0, 0])
    numpy.multiply(x5, x7, out=out_C[..., 0, 1])
    numpy.subtract(x0 * x3 * x5, x8, out=out_C[..., 0, 2])
    numpy.subtract(x3 * x8, x0 * x5, out=out_C[..., 1, 0])
    numpy.multiply(x1, x7, out=out_C[..., 1, 1])
    numpy.add(x6, x2 * x3, out=out_C[..., 1, 2])
    numpy.multiply(x4, x7, out=out_C[..., 2, 0])
    numpy.negative(x3, out=out_C[..., 2, 1])
    numpy.multiply(x0, x7, out=out_C[..., 2, 2])
    return out_C


dcm_from_euler_yxz.signature = {
    "inputs": {"angles": (3,)},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_euler_yxz.loop = _loops.dcm_from_euler_yxz


def euler_from_dcm_zxz(C, out_angles, out_first_locked):
    """Regular zxz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_20, -C_21)
    out_angles[..., 1] = numpy.arctan2(numpy.sqrt(C_20**2 + C_21**2), C_22)
    out_angles[..., 2] = numpy.arctan2(C_02, C_12)
    out_first_locked[...] = numpy.arctan2(C_01, C_00)
    return out_angles, out_first_locked


euler_from_dcm_zxz.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_zxz.loop = _loops.euler_from_dcm_zxz


def euler_from_dcm_xyx(C, out_angles, out_first_locked):
    """Regular xyx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_01, -C_02)
    out_angles[..., 1] = numpy.arctan2(numpy.sqrt(C_01**2 + C_02**2), C_00)
    out_angles[..., 2] = numpy.arctan2(C_10, C_20)
    out_first_locked[...] = numpy.arctan2(C_12, C_11)
    return out_angles, out_first_locked


euler_from_dcm_xyx.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_xyx.loop = _loops.euler_from_dcm_xyx


def euler_from_dcm_yzy(C, out_angles, out_first_locked):
    """Regular yzy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_01 = C[..., 0, 1]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_12, -C_10)
    out_angles[..., 1] = numpy.arctan2(numpy.sqrt(C_10**2 + C_12**2), C_11)
    out_angles[..., 2] = numpy.arctan2(C_21, C_01)
    out_first_locked[...] = numpy.arctan2(C_20, C_22)
    return out_angles, out_first_locked


euler_from_dcm_yzy.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_yzy.loop = _loops.euler_from_dcm_yzy


def euler_from_dcm_zyz(C, out_angles, out_first_locked):
    """Regular zyz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_21, C_20)
    out_angles[..., 1] = numpy.arctan2(numpy.sqrt(C_20**2 + C_21**2), C_22)
    out_angles[..., 2] = numpy.arctan2(C_12, -C_02)
    out_first_locked[...] = numpy.arctan2(-C_10, C_11)
    return out_angles, out_first_locked


euler_from_dcm_zyz.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_zyz.loop = _loops.euler_from_dcm_zyz


def euler_from_dcm_xzx(C, out_angles, out_first_locked):
    """Regular xzx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_02, C_01)
    out_angles[..., 1] = numpy.arctan2(numpy.sqrt(C_01**2 + C_02**2), C_00)
    out_angles[..., 2] = numpy.arctan2(C_20, -C_10)
    out_first_locked[...] = numpy.arctan2(-C_21, C_22)
    return out_angles, out_first_locked


euler_from_dcm_xzx.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_xzx.loop = _loops.euler_from_dcm_xzx


def euler_from_dcm_yxy(C, out_angles, out_first_locked):
    """Regular yxy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_21 = C[..., 2, 1]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_10, C_12)
    out_angles[..., 1] = numpy.arctan2(numpy.sqrt(C_10**2 + C_12**2), C_11)
    out_angles[..., 2] = numpy.arctan2(C_01, -C_21)
    out_first_locked[...] = numpy.arctan2(-C_02, C_00)
    return out_angles, out_first_locked


euler_from_dcm_yxy.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_yxy.loop = _loops.euler_from_dcm_yxy


def euler_from_dcm_xyz(C, out_angles, out_first_locked):
    """Regular xyz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(-C_21, C_22)
    out_angles[..., 1] = numpy.arctan2(C_20, numpy.sqrt(C_21**2 + C_22**2))
    out_angles[..., 2] = numpy.arctan2(-C_10, C_00)
    out_first_locked[...] = numpy.arctan2(C_12, C_11)
    return out_angles, out_first_locked


euler_from_dcm_xyz.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_xyz.loop = _loops.euler_from_dcm_xyz


def euler_from_dcm_yzx(C, out_angles, out_first_locked):
    """Regular yzx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_11 = C[..., 1, 1]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(-C_02, C_00)
    out_angles[..., 1] = numpy.arctan2(C_01, numpy.sqrt(C_00**2 + C_02**2))
    out_angles[..., 2] = numpy.arctan2(-C_21, C_11)
    out_first_locked[...] = numpy.arctan2(C_20, C_22)
    return out_angles, out_first_locked


euler_from_dcm_yzx.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_yzx.loop = _loops.euler_from_dcm_yzx


def euler_from_dcm_zxy(C, out_angles, out_first_locked):
    """Regular zxy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(-C_10, C_11)
    out_angles[..., 1] = numpy.arctan2(C_12, numpy.sqrt(C_10**2 + C_11**2))
    out_angles[..., 2] = numpy.arctan2(-C_02, C_22)
    out_first_locked[...] = numpy.arctan2(C_01, C_00)
    return out_angles, out_first_locked


euler_from_dcm_zxy.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_zxy.loop = _loops.euler_from_dcm_zxy


def euler_from_dcm_xzy(C, out_angles, out_first_locked):
    """Regular xzy angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_12, C_11)
    out_angles[..., 1] = numpy.arctan2(-C_10, numpy.sqrt(C_11**2 + C_12**2))
    out_angles[..., 2] = numpy.arctan2(C_20, C_00)
    out_first_locked[...] = numpy.arctan2(-C_21, C_22)
    return out_angles, out_first_locked


euler_from_dcm_xzy.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_xzy.loop = _loops.euler_from_dcm_xzy


def euler_from_dcm_zyx(C, out_angles, out_first_locked):
    """Regular zyx angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_01, C_00)
    out_angles[..., 1] = numpy.arctan2(-C_02, numpy.sqrt(C_00**2 + C_01**2))
    out_angles[..., 2] = numpy.arctan2(C_12, C_22)
    out_first_locked[...] = numpy.arctan2(-C_10, C_11)
    return out_angles, out_first_locked


euler_from_dcm_zyx.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_zyx.loop = _loops.euler_from_dcm_zyx


def euler_from_dcm_yxz(C, out_angles, out_first_locked):
    """Regular yxz angles by atan2, and the first angle at gimbal lock with the third set to 0
    (notes (2.23), (2.25) corrected: atan2 for the quadrant; in (2.25) theta and phi swapped back
    and a sign restored). Notes eq. (2.23), (2.25), corrected.

    C : array, shape (..., 3, 3)
    out_angles : array, shape (..., 3)
    out_first_locked : array, shape (...)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_11 = C[..., 1, 1]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
    # outputs
    out_angles[..., 0] = numpy.arctan2(C_20, C_22)
    out_angles[..., 1] = numpy.arctan2(-C_21, numpy.sqrt(C_20**2 + C_22**2))
    out_angles[..., 2] = numpy.arctan2(C_01, C_11)
    out_first_locked[...] = numpy.arctan2(-C_02, C_00)
    return out_angles, out_first_locked


euler_from_dcm_yxz.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"angles": (3,), "first_locked": ()},
    "guarded": False,
}
euler_from_dcm_yxz.loop = _loops.euler_from_dcm_yxz
