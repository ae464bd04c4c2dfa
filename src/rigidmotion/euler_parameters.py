"""Euler parameters and the direction cosine matrix (book chapter "Euler parameters and the
direction cosine matrix").

Derived in ``book/euler_parameters.ipynb`` from notes §2.5.4, eq. (2.83)–(2.99): the rotation
matrices of a unit quaternion (theorems 2.8 and 2.9) and the quaternion of a direction cosine
matrix by the largest of the four pivots (2.92)–(2.96), Shepperd's method.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _backend
from rigidmotion._generated import euler_parameters as _gen
from rigidmotion._validate import as_array, require_nonzero

__all__ = ["dcm_from_quat", "quat_from_dcm", "rotation_matrix_from_quat"]

# The four branches of (2.92)-(2.95), in the order of the pivots 4 q_0^2, ..., 4 q_3^2.
_BRANCHES = ("quat_from_dcm_branch0", "quat_from_dcm_branch1", "quat_from_dcm_branch2",
             "quat_from_dcm_branch3")


_ZERO_Q = "zero norm (a rotation needs a non-zero quaternion)"


def _matrix_of_quat(kernel, q, out, func):
    """Validate ``q`` (..., 4) and evaluate ``kernel`` on the normalised quaternions.

    Chunk by chunk: each chunk is normalised (dividing by the largest magnitude first where
    the sum of squares could underflow or overflow, so tiny or huge but non-zero quaternions
    are normalised correctly) and turned into matrices while it is in cache.
    """
    q = as_array(q, "q", func, (4,))
    out = _backend.check_out(out, q.shape[:-1] + (3, 3), func)
    flat_q = q.reshape((-1, 4))
    flat = _backend.flat_out(out, 2)
    zeros = 0
    for part in _backend.chunks(flat_q.shape[0]):
        unit, zero = _backend.unit_rows(flat_q[part])
        zeros += 0 if zero is None else int(np.count_nonzero(zero))
        if not zeros:
            _backend.run(kernel, unit, flat[part])
    if zeros:
        require_nonzero(np.zeros(zeros), "q", func, _ZERO_Q)
    return _backend.copy_back(flat, out)


def rotation_matrix_from_quat(q, *, out=None):
    r"""Active vector rotation matrix :math:`R_{ba}(q)` of a quaternion.

    .. math::

        R_{ba}(q) = \begin{bmatrix}
        1 - 2(q_2^2 + q_3^2) & 2(q_1 q_2 - q_3 q_0) & 2(q_1 q_3 + q_2 q_0) \\
        2(q_1 q_2 + q_3 q_0) & 1 - 2(q_1^2 + q_3^2) & 2(q_2 q_3 - q_1 q_0) \\
        2(q_3 q_1 - q_2 q_0) & 2(q_2 q_3 + q_1 q_0) & 1 - 2(q_1^2 + q_2^2)
        \end{bmatrix}

    Notes eq. (2.86) (theorem 2.8): the lower-right block of :math:`L(q) R(q^*)`, so that
    ``R @ a`` is the vector part of the Hamilton product :math:`q\,[0, a]\,q^*` (2.78), the
    vector ``a`` turned by the angle :math:`\Phi` about the axis :math:`e` when
    :math:`q = [\cos\frac{\Phi}{2}, e \sin\frac{\Phi}{2}]`. It is the transpose of
    :func:`dcm_from_quat`; ``q`` and ``-q`` give the same matrix.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions, Hamilton convention, scalar first ``[w, x, y, z]``. A quaternion that is
        not of unit norm is normalised first.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation matrices (orthogonal, determinant +1).

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4), holds NaN or infinite values, or has an item
        equal to zero.

    See Also
    --------
    dcm_from_quat : the passive matrix :math:`C_{ba} = R_{ba}^T`.
    quat_from_dcm : the inverse map.

    Examples
    --------
    A third of a turn about :math:`(1, 1, 1)`, given as a quaternion of norm 2:

    >>> rotation_matrix_from_quat([1.0, 1.0, 1.0, 1.0])
    array([[0., 0., 1.],
           [1., 0., 0.],
           [0., 1., 0.]])
    """
    return _matrix_of_quat(_gen.rotation_matrix_from_quat, q, out, "rotation_matrix_from_quat")


def dcm_from_quat(q, *, out=None):
    r"""Direction cosine matrix :math:`C_{ba}(q)` of a quaternion (passive).

    .. math::

        C_{ba}(q) = (1 - 2 \mathbf{q}^T \mathbf{q}) E_3 + 2 \mathbf{q} \mathbf{q}^T
        - 2 q_0 \mathbf{q}^\times = R_{ba}(q)^T

    Notes eq. (2.87) (theorem 2.9) and (2.90), with :math:`q = [q_0, \mathbf{q}]`. It maps the
    components of a fixed vector in frame a to its components in frame b,
    ``u_b = C @ u_a``, which is the vector part of :math:`q^*\,[0, u_a]\,q` (2.88). The
    quaternion ``q`` is the one of the rotation that carries the axes of frame a onto those of
    frame b; ``q`` and ``-q`` give the same matrix.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions, Hamilton convention, scalar first ``[w, x, y, z]``. A quaternion that is
        not of unit norm is normalised first.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The direction cosine matrices (orthogonal, determinant +1).

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4), holds NaN or infinite values, or has an item
        equal to zero.

    See Also
    --------
    rotation_matrix_from_quat : the active matrix :math:`R_{ba} = C_{ba}^T`.
    quat_from_dcm : the inverse map.

    Notes
    -----
    With this (Hamilton, passive) convention, composition reverses the order of the product:
    ``dcm_from_quat(quat_mul(p, q))`` equals ``dcm_from_quat(q) @ dcm_from_quat(p)``. So for
    frames, :math:`C_{ca} = C_{cb} C_{ba}` belongs to :math:`q_{ca} = q_{ba} q_{cb}`, the reverse
    of the order stated in the notes after eq. (2.98); see the book chapter for the derivation.

    Examples
    --------
    >>> dcm_from_quat([1.0, 1.0, 1.0, 1.0])
    array([[0., 1., 0.],
           [0., 0., 1.],
           [1., 0., 0.]])
    """
    return _matrix_of_quat(_gen.dcm_from_quat, q, out, "dcm_from_quat")


def quat_from_dcm(C, *, out=None):
    r"""Unit quaternion (Euler parameters) of a direction cosine matrix, by Shepperd's method.

    The entries of :math:`C_{ba}` determine every product :math:`4 q_i q_j` linearly
    (notes eq. 2.91), which gives the four formulas (2.92)–(2.95). Formula :math:`i` divides
    by :math:`4 q_i` and is singular where :math:`q_i = 0`. For each matrix this function
    computes the four pivots of (2.96),

    .. math::

        4 q_0^2 = 1 + C_{11} + C_{22} + C_{33}, \quad
        4 q_1^2 = 1 + C_{11} - C_{22} - C_{33}, \quad \ldots,

    and evaluates only the formula of the largest one. The pivots sum to 4, so the largest is
    at least 1 and the divisor :math:`4 |q_i|` at least 2: the result is accurate to machine
    precision for every rotation. Of the two quaternions ``q`` and ``-q`` of a rotation, the
    one with ``w >= 0`` is returned.

    Parameters
    ----------
    C : array-like, shape (..., 3, 3)
        Direction cosine matrices :math:`C_{ba}` (passive, ``u_b = C @ u_a``). They are
        assumed to be rotation matrices (orthonormal, determinant +1). For any other matrix
        the result is the normalised output of the formula with the largest pivot: a unit
        quaternion, but not in general that of the nearest rotation.
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, Hamilton convention, scalar first ``[w, x, y, z]``, with ``w >= 0``,
        such that ``dcm_from_quat(quat_from_dcm(C))`` is ``C``.

    Raises
    ------
    ValueError
        If ``C`` does not have shape (..., 3, 3) or holds NaN or infinite values.

    See Also
    --------
    dcm_from_quat : the inverse map.
    rotation_matrix_from_quat : for an active matrix ``R``, use ``quat_from_dcm(R.T)``.

    Examples
    --------
    >>> quat_from_dcm([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    array([0.5, 0.5, 0.5, 0.5])

    A half turn about the x axis (:math:`q_0 = 0`, where formula (2.92) is singular):

    >>> quat_from_dcm([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
    array([0., 1., 0., 0.])
    """
    C = as_array(C, "C", "quat_from_dcm", (3, 3))
    out = _backend.check_out(out, C.shape[:-2] + (4,), "quat_from_dcm")
    flat_C = C.reshape((-1, 3, 3))
    flat = _backend.flat_out(out, 1)
    for part in _backend.chunks(flat_C.shape[0]):
        _quat_from_dcm_chunk(flat_C[part], flat[part])
    return _backend.copy_back(flat, out)


def _quat_from_dcm_chunk(C, q):
    """Shepperd's method on one chunk: matrices ``C`` (n, 3, 3) into quaternions ``q`` (n, 4)."""
    n = C.shape[0]
    pivots = _backend.run(_gen.quat_from_dcm_pivots, C, np.empty((n, 4)))
    choice = np.argmax(pivots, axis=-1)
    # One vectorised call per formula on the items that use it (at most four calls, never a
    # loop over items). The other formulas are not evaluated, so their singularities cannot
    # produce warnings or NaNs.
    for branch, name in enumerate(_BRANCHES):
        if n == 1:
            items = slice(None) if choice[0] == branch else None
        else:
            items = np.flatnonzero(choice == branch)
            items = items if items.size else None
            if items is not None and items.size == n:
                items = slice(None)
        if items is not None:
            sub = C[items]
            q[items] = _backend.run(getattr(_gen, name), sub, np.empty((sub.shape[0], 4)))
    # For a rotation matrix the norm is already 1 to rounding; for any other matrix this makes
    # the result a unit quaternion.
    q /= np.sqrt(np.einsum("...i,...i->...", q, q))[..., None]
