# Generated from book/dcm.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Direction cosine matrices (notes §2.2).

Kernels derived in book/dcm.ipynb. Each takes float arrays whose trailing dimensions are given in
its ``signature`` and whose leading dimensions broadcast, and writes every output component into the
preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its ``out``
arrays; a guarded one returns the number of items its guard refused (0: every output is written).
Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.dcm``. The public, validated
functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import dcm as _loops

__all__ = ["dcm_constraints", "dcm_det"]


def dcm_constraints(C, out_r):
    """The six constraint residuals of a direction cosine matrix. Notes eq. (2.14)-(2.15).

    C : array, shape (..., 3, 3)
    out_r : array, shape (..., 6)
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
    # outputs
    numpy.subtract(C_00**2 + C_01**2 + C_02**2, 1, out=out_r[..., 0])
    numpy.subtract(C_10**2 + C_11**2 + C_12**2, 1, out=out_r[..., 1])
    numpy.subtract(C_20**2 + C_21**2 + C_22**2, 1, out=out_r[..., 2])
    numpy.add(C_00 * C_10 + C_01 * C_11, C_02 * C_12, out=out_r[..., 3])
    numpy.add(C_00 * C_20 + C_01 * C_21, C_02 * C_22, out=out_r[..., 4])
    numpy.add(C_10 * C_20 + C_11 * C_21, C_12 * C_22, out=out_r[..., 5])
    return out_r


dcm_constraints.signature = {"inputs": {"C": (3, 3)}, "outputs": {"r": (6,)}, "guarded": False}
dcm_constraints.loop = _loops.dcm_constraints


def dcm_det(C, out_d):
    """The determinant of a direction cosine matrix, the triple product of its rows.
    Notes eq. (2.18)-(2.19).

    C : array, shape (..., 3, 3)
    out_d : array, shape (...)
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
    # outputs
    numpy.add(
        C_20 * (C_01 * C_12 - C_02 * C_11) + C_21 * (C_02 * C_10 - C_00 * C_12),
        C_22 * (C_00 * C_11 - C_01 * C_10),
        out=out_d[...],
    )
    return out_d


dcm_det.signature = {"inputs": {"C": (3, 3)}, "outputs": {"d": ()}, "guarded": False}
dcm_det.loop = _loops.dcm_det
