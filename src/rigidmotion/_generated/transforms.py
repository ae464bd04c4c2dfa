# Generated from book/transforms.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euclidean transforms in homogeneous coordinates (notes §2.6).

Kernels derived in book/transforms.ipynb. Each takes float arrays whose trailing dimensions are
given in its ``signature`` and whose leading dimensions broadcast, and writes every output component
into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its
``out`` arrays; a guarded one returns the number of items its guard refused (0: every output is
written). Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.transforms``. The
public, validated functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import transforms as _loops

__all__ = ["transform", "transform_inv", "transform_point"]


def transform(R, t, out_T):
    """Homogeneous matrix T = [[R, t], [0^T, 1]] of the transform a' = R a + t.
    Notes eq. (2.100)-(2.102).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    out_T : array, shape (..., 4, 4)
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
    t_0 = t[..., 0]
    t_1 = t[..., 1]
    t_2 = t[..., 2]
    # outputs
    out_T[..., 0, 0] = R_00
    out_T[..., 0, 1] = R_01
    out_T[..., 0, 2] = R_02
    out_T[..., 0, 3] = t_0
    out_T[..., 1, 0] = R_10
    out_T[..., 1, 1] = R_11
    out_T[..., 1, 2] = R_12
    out_T[..., 1, 3] = t_1
    out_T[..., 2, 0] = R_20
    out_T[..., 2, 1] = R_21
    out_T[..., 2, 2] = R_22
    out_T[..., 2, 3] = t_2
    out_T[..., 3, 0] = 0
    out_T[..., 3, 1] = 0
    out_T[..., 3, 2] = 0
    out_T[..., 3, 3] = 1
    return out_T


transform.signature = {
    "inputs": {"R": (3, 3), "t": (3,)},
    "outputs": {"T": (4, 4)},
    "guarded": False,
}
transform.loop = _loops.transform


def transform_inv(R, t, out_T_inv):
    """Inverse [[R^T, -R^T t], [0^T, 1]] of the transform with rotation R and translation t.
    Notes eq. (2.104).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    out_T_inv : array, shape (..., 4, 4)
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
    t_0 = t[..., 0]
    t_1 = t[..., 1]
    t_2 = t[..., 2]
    # outputs
    out_T_inv[..., 0, 0] = R_00
    out_T_inv[..., 0, 1] = R_10
    out_T_inv[..., 0, 2] = R_20
    numpy.subtract(0, R_00 * t_0 + R_10 * t_1 + R_20 * t_2, out=out_T_inv[..., 0, 3])
    out_T_inv[..., 1, 0] = R_01
    out_T_inv[..., 1, 1] = R_11
    out_T_inv[..., 1, 2] = R_21
    numpy.subtract(0, R_01 * t_0 + R_11 * t_1 + R_21 * t_2, out=out_T_inv[..., 1, 3])
    out_T_inv[..., 2, 0] = R_02
    out_T_inv[..., 2, 1] = R_12
    out_T_inv[..., 2, 2] = R_22
    numpy.subtract(0, R_02 * t_0 + R_12 * t_1 + R_22 * t_2, out=out_T_inv[..., 2, 3])
    out_T_inv[..., 3, 0] = 0
    out_T_inv[..., 3, 1] = 0
    out_T_inv[..., 3, 2] = 0
    out_T_inv[..., 3, 3] = 1
    return out_T_inv


transform_inv.signature = {
    "inputs": {"R": (3, 3), "t": (3,)},
    "outputs": {"T_inv": (4, 4)},
    "guarded": False,
}
transform_inv.loop = _loops.transform_inv


def transform_point(R, t, p, out_q):
    """The point R p + t, the first three rows of T [p; 1]. Notes eq. (2.100), (2.102).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    p : array, shape (..., 3)
    out_q : array, shape (..., 3)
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
    t_0 = t[..., 0]
    t_1 = t[..., 1]
    t_2 = t[..., 2]
    p_0 = p[..., 0]
    p_1 = p[..., 1]
    p_2 = p[..., 2]
    # outputs
    numpy.add(t_0 + R_00 * p_0 + R_01 * p_1, R_02 * p_2, out=out_q[..., 0])
    numpy.add(t_1 + R_10 * p_0 + R_11 * p_1, R_12 * p_2, out=out_q[..., 1])
    numpy.add(t_2 + R_20 * p_0 + R_21 * p_1, R_22 * p_2, out=out_q[..., 2])
    return out_q


transform_point.signature = {
    "inputs": {"R": (3, 3), "t": (3,), "p": (3,)},
    "outputs": {"q": (3,)},
    "guarded": False,
}
transform_point.loop = _loops.transform_point
