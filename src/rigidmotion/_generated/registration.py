# Generated from book/absolute_orientation.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Rotation and pose from matched points (beyond the notes: Horn's closed form).

Kernels derived in book/absolute_orientation.ipynb. Each takes float arrays whose trailing
dimensions are given in its ``signature`` and whose leading dimensions broadcast, and writes every
output component into the preallocated ``out`` arrays. A kernel whose signature says it is not
guarded returns its ``out`` arrays; a guarded one returns the number of items its guard refused (0:
every output is written). Each kernel's ``loop`` is its twin in
``rigidmotion._generated._loops.registration``. The public, validated functions that call these
kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import registration as _loops

__all__ = ["horn_matrix"]


def horn_matrix(M, out_N):
    """Horn's symmetric 4x4 matrix N(M) of a cross-covariance matrix M = sum w a' b'^T.
    Notes eq. (2.59)-(2.60), book: ao-horn-blocks.

    M : array, shape (..., 3, 3)
    out_N : array, shape (..., 4, 4)
    """
    # inputs
    M_00 = M[..., 0, 0]
    M_01 = M[..., 0, 1]
    M_02 = M[..., 0, 2]
    M_10 = M[..., 1, 0]
    M_11 = M[..., 1, 1]
    M_12 = M[..., 1, 2]
    M_20 = M[..., 2, 0]
    M_21 = M[..., 2, 1]
    M_22 = M[..., 2, 2]
    # common subexpressions
    x0 = M_11 + M_22
    x1 = M_12 - M_21
    x2 = M_20 - M_02
    x3 = M_01 - M_10
    x4 = M_01 + M_10
    x5 = M_02 + M_20
    x6 = M_12 + M_21
    # outputs
    numpy.add(x0, M_00, out=out_N[..., 0, 0])
    out_N[..., 0, 1] = x1
    out_N[..., 0, 2] = x2
    out_N[..., 0, 3] = x3
    out_N[..., 1, 0] = x1
    numpy.subtract(M_00, x0, out=out_N[..., 1, 1])
    out_N[..., 1, 2] = x4
    out_N[..., 1, 3] = x5
    out_N[..., 2, 0] = x2
    out_N[..., 2, 1] = x4
    numpy.subtract(M_11, M_00 + M_22, out=out_N[..., 2, 2])
    out_N[..., 2, 3] = x6
    out_N[..., 3, 0] = x3
    out_N[..., 3, 1] = x5
    out_N[..., 3, 2] = x6
    numpy.subtract(M_22, M_00 + M_11, out=out_N[..., 3, 3])
    return out_N


horn_matrix.signature = {"inputs": {"M": (3, 3)}, "outputs": {"N": (4, 4)}, "guarded": False}
horn_matrix.loop = _loops.horn_matrix
