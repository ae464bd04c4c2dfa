"""Extended-precision references of the rotation formulas, shared by the tests and the benchmark.

Each function evaluates one textbook formula in ``numpy.longdouble`` (a 64-bit significand on
x86-64, eleven more bits than float64), written out here from its definition, and returns a
longdouble array: the error of a float64 result against it is the float64 result's own error,
to within about 2**-63 relative. Nothing here imports rigidmotion or any library under
comparison, so that a reference cannot share a mistake with the code it checks.

Every function takes batches (any leading shape, broadcast where there are two arguments) and
the scalar-first quaternions ``[w, x, y, z]`` and *active* matrices of the package.

Why here: ``tests/`` is on ``sys.path`` in every pytest run of this repository (the directory
has no ``__init__.py``, so pytest's default import mode prepends it, which is also how
``test_mutation.py`` imports the other test modules), so a test module imports this one as
``reference`` with no path set up. The benchmark (``benchmarks/rmbench``) and a notebook put
``tests/`` on the path once. It is not part of the package: the references must not ship with,
or depend on, the code they check. The file is not named ``test_*.py``, so pytest does not
collect it; ``test_reference.py`` checks the references against each other and against scipy.
"""

from __future__ import annotations

import numpy as np

LD = np.longdouble

__all__ = ["LD", "matrix_from_quat", "matrix_from_rotvec", "quat_product", "rotate",
           "rotvec_from_matrix", "skew", "unit"]


def unit(x):
    """``x / |x|`` along the last axis, in longdouble."""
    x = np.asarray(x, dtype=LD)
    return x / np.sqrt(np.sum(x * x, axis=-1, keepdims=True))


def skew(v):
    """The cross-product matrix ``[v]x`` (``[v]x u = v x u``) of vectors (..., 3)."""
    v = np.asarray(v, dtype=LD)
    z = np.zeros(v.shape[:-1], dtype=LD)
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1),
                     np.stack([-y, x, z], -1)], -2)


def matrix_from_quat(q):
    """Active ``R(q) = (w^2 - v.v) I + 2 v v^T + 2 w [v]x`` of the normalised ``q`` (..., 4)."""
    q = unit(q)
    w, v = q[..., 0], q[..., 1:]
    eye = np.eye(3, dtype=LD)
    return ((w * w - np.sum(v * v, -1))[..., None, None] * eye
            + 2 * v[..., :, None] * v[..., None, :] + 2 * w[..., None, None] * skew(v))


def matrix_from_rotvec(r):
    """Rodrigues: ``R = cos t I + 2 sin^2(t/2) e e^T + sin t [e]x``, ``t = |r|``, ``e = r/t``.

    ``2 sin^2(t/2)`` rather than ``1 - cos t``, which would lose every digit at tiny angles;
    at ``r = 0`` any axis gives the identity.
    """
    r = np.asarray(r, dtype=LD)
    t = np.sqrt(np.sum(r * r, -1))
    e = r / np.where(t == 0, 1, t)[..., None]
    eye = np.eye(3, dtype=LD)
    return (np.cos(t)[..., None, None] * eye
            + (2 * np.sin(t / 2) ** 2)[..., None, None] * e[..., :, None] * e[..., None, :]
            + np.sin(t)[..., None, None] * skew(e))


def quat_product(p, q):
    """Hamilton product ``[s, v][t, u] = [s t - v.u, s u + t v + v x u]``."""
    p, q = np.asarray(p, dtype=LD), np.asarray(q, dtype=LD)
    s, v, t, u = p[..., 0], p[..., 1:], q[..., 0], q[..., 1:]
    w = s * t - np.sum(v * u, -1)
    vec = s[..., None] * u + t[..., None] * v + np.cross(v, u)
    return np.concatenate([w[..., None], vec], -1)


def rotate(q, v):
    """Vector part of ``q v q* / (q.q)``: ``((w^2 - qv.qv) v + 2 (qv.v) qv + 2 w qv x v) / q.q``.

    ``q`` need not be a unit quaternion; ``q`` (..., 4) and ``v`` (..., 3) broadcast.
    """
    q, v = np.asarray(q, dtype=LD), np.asarray(v, dtype=LD)
    w, qv = q[..., :1], q[..., 1:]
    n2 = np.sum(q * q, axis=-1, keepdims=True)
    return ((w * w - np.sum(qv * qv, -1, keepdims=True)) * v
            + 2 * np.sum(qv * v, -1, keepdims=True) * qv + 2 * w * np.cross(qv, v)) / n2


def rotvec_from_matrix(R):
    """Minimal rotation vectors (angle in ``[0, pi]``) of active matrices (..., 3, 3).

    A route of its own: the symmetric 4x4 matrix ``K`` whose every column is a multiple of the
    quaternion (``K = 4 q q^T`` for an exact rotation), the column of its largest diagonal
    entry (the best conditioned), ``w >= 0``, then ``angle = 2 atan2(|qv|, w)``. The matrix is
    taken as given (rounded matrices are not re-orthogonalised); the zero vector where
    ``qv = 0``.
    """
    R = np.asarray(R, dtype=LD)
    tr = R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2]
    K = np.empty(R.shape[:-2] + (4, 4), dtype=LD)
    K[..., 0, 0] = 1 + tr
    for i in range(3):
        K[..., i + 1, i + 1] = 1 + 2 * R[..., i, i] - tr
    K[..., 0, 1] = K[..., 1, 0] = R[..., 2, 1] - R[..., 1, 2]
    K[..., 0, 2] = K[..., 2, 0] = R[..., 0, 2] - R[..., 2, 0]
    K[..., 0, 3] = K[..., 3, 0] = R[..., 1, 0] - R[..., 0, 1]
    K[..., 1, 2] = K[..., 2, 1] = R[..., 0, 1] + R[..., 1, 0]
    K[..., 1, 3] = K[..., 3, 1] = R[..., 0, 2] + R[..., 2, 0]
    K[..., 2, 3] = K[..., 3, 2] = R[..., 1, 2] + R[..., 2, 1]
    b = np.argmax(np.diagonal(K, axis1=-2, axis2=-1), axis=-1)
    n = np.take_along_axis(K, b[..., None, None], axis=-1)[..., 0]
    n = n * np.where(n[..., :1] < 0, -1, 1)
    nv = np.sqrt(np.sum(n[..., 1:] ** 2, axis=-1))
    angle = 2 * np.arctan2(nv, n[..., 0])
    scale = angle / np.where(nv == 0, 1, nv)
    return np.where((nv == 0)[..., None], LD(0), n[..., 1:] * scale[..., None])
