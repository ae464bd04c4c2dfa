# Generated from book/vectors.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Vectors and the cross-product matrix (notes §2.1).

Kernels derived in book/vectors.ipynb. Each takes float arrays whose trailing dimensions are given
in its ``signature`` and whose leading dimensions broadcast, and writes every output component into
the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its ``out``
arrays; a guarded one returns the number of items its guard refused (0: every output is written).
Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.vectors``. The public,
validated functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import vectors as _loops

__all__ = ["skew", "vee"]


def skew(u, out_S):
    """Cross-product matrix u^x of u, so that u^x v = u x v. Notes eq. (2.5).

    u : array, shape (..., 3)
    out_S : array, shape (..., 3, 3)
    """
    # inputs
    u_0 = u[..., 0]
    u_1 = u[..., 1]
    u_2 = u[..., 2]
    # outputs
    out_S[..., 0, 0] = 0
    numpy.negative(u_2, out=out_S[..., 0, 1])
    out_S[..., 0, 2] = u_1
    out_S[..., 1, 0] = u_2
    out_S[..., 1, 1] = 0
    numpy.negative(u_0, out=out_S[..., 1, 2])
    numpy.negative(u_1, out=out_S[..., 2, 0])
    out_S[..., 2, 1] = u_0
    out_S[..., 2, 2] = 0
    return out_S


skew.signature = {"inputs": {"u": (3,)}, "outputs": {"S": (3, 3)}, "guarded": False}
skew.loop = _loops.skew


def vee(S, out_u):
    """Vector of the skew-symmetric part (S - S^T)/2 of S; the inverse of skew.
    Notes eq. (2.5)-(2.6).

    S : array, shape (..., 3, 3)
    out_u : array, shape (..., 3)
    """
    # inputs
    S_01 = S[..., 0, 1]
    S_02 = S[..., 0, 2]
    S_10 = S[..., 1, 0]
    S_12 = S[..., 1, 2]
    S_20 = S[..., 2, 0]
    S_21 = S[..., 2, 1]
    # outputs
    numpy.subtract((1 / 2) * S_21, (1 / 2) * S_12, out=out_u[..., 0])
    numpy.subtract((1 / 2) * S_02, (1 / 2) * S_20, out=out_u[..., 1])
    numpy.subtract((1 / 2) * S_10, (1 / 2) * S_01, out=out_u[..., 2])
    return out_u


vee.signature = {"inputs": {"S": (3, 3)}, "outputs": {"u": (3,)}, "guarded": False}
vee.loop = _loops.vee
