# Generated from book/quaternions.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Quaternions and their product (notes §2.5.1-2.5.2).

Kernels derived in book/quaternions.ipynb. Each takes float arrays whose trailing dimensions are
given in its ``signature`` and whose leading dimensions broadcast, and writes every output component
into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its
``out`` arrays; a guarded one returns the number of items its guard refused (0: every output is
written). Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.quaternion``. The
public, validated functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import quaternion as _loops

__all__ = [
    "quat_mul",
    "quat_mul_checked",
    "quat_conj",
    "quat_norm",
    "quat_inv",
    "quat_left",
    "quat_right",
]


def quat_mul(p, q, out_pq):
    """Hamilton product pq of two quaternions [w, x, y, z]. Notes eq. (2.58), corrected, (2.62).

    p : array, shape (..., 4)
    q : array, shape (..., 4)
    out_pq : array, shape (..., 4)
    """
    # inputs
    p_0 = p[..., 0]
    p_1 = p[..., 1]
    p_2 = p[..., 2]
    p_3 = p[..., 3]
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # outputs
    numpy.subtract(p_0 * q_0, p_1 * q_1 + p_2 * q_2 + p_3 * q_3, out=out_pq[..., 0])
    numpy.subtract(p_0 * q_1 + p_1 * q_0 + p_2 * q_3, p_3 * q_2, out=out_pq[..., 1])
    numpy.subtract(p_0 * q_2 + p_2 * q_0 + p_3 * q_1, p_1 * q_3, out=out_pq[..., 2])
    numpy.subtract(p_0 * q_3 + p_1 * q_2 + p_3 * q_0, p_2 * q_1, out=out_pq[..., 3])
    return out_pq


quat_mul.signature = {"inputs": {"p": (4,), "q": (4,)}, "outputs": {"pq": (4,)}, "guarded": False}
quat_mul.loop = _loops.quat_mul


def quat_mul_checked(p, q, out_pq):
    """Hamilton product pq of two quaternions, refusing items whose product could overflow (or with
    a NaN or an infinity). Notes eq. (2.58), corrected, (2.62).

    p : array, shape (..., 4)
    q : array, shape (..., 4)
    out_pq : array, shape (..., 4)

    Guard: (p_0**2 + p_1**2 + p_2**2 + p_3**2 <= 1.0e+300) & (q_0**2 + q_1**2 + q_2**2 + q_3**2 <=
    1.0e+300) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    p_0 = p[..., 0]
    p_1 = p[..., 1]
    p_2 = p[..., 2]
    p_3 = p[..., 3]
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        _valid = numpy.logical_and(
            numpy.less_equal(p_0**2 + p_1**2 + p_2**2 + p_3**2, 1.0e300),
            numpy.less_equal(q_0**2 + q_1**2 + q_2**2 + q_3**2, 1.0e300),
        )
        _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # outputs
    numpy.subtract(p_0 * q_0, p_1 * q_1 + p_2 * q_2 + p_3 * q_3, out=out_pq[..., 0])
    numpy.subtract(p_0 * q_1 + p_1 * q_0 + p_2 * q_3, p_3 * q_2, out=out_pq[..., 1])
    numpy.subtract(p_0 * q_2 + p_2 * q_0 + p_3 * q_1, p_1 * q_3, out=out_pq[..., 2])
    numpy.subtract(p_0 * q_3 + p_1 * q_2 + p_3 * q_0, p_2 * q_1, out=out_pq[..., 3])
    return 0


quat_mul_checked.signature = {
    "inputs": {"p": (4,), "q": (4,)},
    "outputs": {"pq": (4,)},
    "guarded": True,
}
quat_mul_checked.loop = _loops.quat_mul_checked


def quat_conj(q, out_q_conj):
    """Conjugate q* = [s, -v] of a quaternion. Notes eq. (2.64), corrected, (2.65).

    q : array, shape (..., 4)
    out_q_conj : array, shape (..., 4)
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # outputs
    out_q_conj[..., 0] = q_0
    numpy.negative(q_1, out=out_q_conj[..., 1])
    numpy.negative(q_2, out=out_q_conj[..., 2])
    numpy.negative(q_3, out=out_q_conj[..., 3])
    return out_q_conj


quat_conj.signature = {"inputs": {"q": (4,)}, "outputs": {"q_conj": (4,)}, "guarded": False}
quat_conj.loop = _loops.quat_conj


def quat_norm(q, out_norm):
    """Norm ||q|| = sqrt(q q*) of a quaternion. Notes eq. (2.46), (2.66).

    q : array, shape (..., 4)
    out_norm : array, shape (...)
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # outputs
    out_norm[...] = numpy.sqrt(q_0**2 + q_1**2 + q_2**2 + q_3**2)
    return out_norm


quat_norm.signature = {"inputs": {"q": (4,)}, "outputs": {"norm": ()}, "guarded": False}
quat_norm.loop = _loops.quat_norm


def quat_inv(q, out_q_inv):
    """Inverse q* / ||q||^2 of a non-zero quaternion (the caller checks q != 0). Notes eq. (2.68).

    q : array, shape (..., 4)
    out_q_inv : array, shape (..., 4)
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # common subexpressions
    x0 = 1 / (q_0**2 + q_1**2 + q_2**2 + q_3**2)
    # outputs
    numpy.multiply(x0, q_0, out=out_q_inv[..., 0])
    numpy.multiply(-1, q_1 * x0, out=out_q_inv[..., 1])
    numpy.multiply(-1, q_2 * x0, out=out_q_inv[..., 2])
    numpy.multiply(-1, q_3 * x0, out=out_q_inv[..., 3])
    return out_q_inv


quat_inv.signature = {"inputs": {"q": (4,)}, "outputs": {"q_inv": (4,)}, "guarded": False}
quat_inv.loop = _loops.quat_inv


def quat_left(q, out_L):
    """Left multiplication matrix L(q), with q p = L(q) p. Notes eq. (2.59).

    q : array, shape (..., 4)
    out_L : array, shape (..., 4, 4)
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # common subexpressions
    x0 = -q_1
    x1 = -q_2
    x2 = -q_3
    # outputs
    out_L[..., 0, 0] = q_0
    out_L[..., 0, 1] = x0
    out_L[..., 0, 2] = x1
    out_L[..., 0, 3] = x2
    out_L[..., 1, 0] = q_1
    out_L[..., 1, 1] = q_0
    out_L[..., 1, 2] = x2
    out_L[..., 1, 3] = q_2
    out_L[..., 2, 0] = q_2
    out_L[..., 2, 1] = q_3
    out_L[..., 2, 2] = q_0
    out_L[..., 2, 3] = x0
    out_L[..., 3, 0] = q_3
    out_L[..., 3, 1] = x1
    out_L[..., 3, 2] = q_1
    out_L[..., 3, 3] = q_0
    return out_L


quat_left.signature = {"inputs": {"q": (4,)}, "outputs": {"L": (4, 4)}, "guarded": False}
quat_left.loop = _loops.quat_left


def quat_right(q, out_R):
    """Right multiplication matrix R(q), with p q = R(q) p. Notes eq. (2.60), corrected.

    q : array, shape (..., 4)
    out_R : array, shape (..., 4, 4)
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # common subexpressions
    x0 = -q_1
    x1 = -q_2
    x2 = -q_3
    # outputs
    out_R[..., 0, 0] = q_0
    out_R[..., 0, 1] = x0
    out_R[..., 0, 2] = x1
    out_R[..., 0, 3] = x2
    out_R[..., 1, 0] = q_1
    out_R[..., 1, 1] = q_0
    out_R[..., 1, 2] = q_3
    out_R[..., 1, 3] = x1
    out_R[..., 2, 0] = q_2
    out_R[..., 2, 1] = x2
    out_R[..., 2, 2] = q_0
    out_R[..., 2, 3] = q_1
    out_R[..., 3, 0] = q_3
    out_R[..., 3, 1] = q_2
    out_R[..., 3, 2] = x0
    out_R[..., 3, 3] = q_0
    return out_R


quat_right.signature = {"inputs": {"q": (4,)}, "outputs": {"R": (4, 4)}, "guarded": False}
quat_right.loop = _loops.quat_right
