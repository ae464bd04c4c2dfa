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

__all__ = ["dcm_from_quat", "quat_from_dcm", "quat_from_rotation_matrix",
           "rotation_matrix_from_quat", "rotvec_from_rotation_matrix"]

# The four branches of (2.92)-(2.95), in the order of the pivots 4 q_0^2, ..., 4 q_3^2.
_BRANCHES = ("quat_from_dcm_branch0", "quat_from_dcm_branch1", "quat_from_dcm_branch2",
             "quat_from_dcm_branch3")


_ZERO_Q = "zero norm (a rotation needs a non-zero quaternion)"


def _matrix_of_quat(kernel, q, out, func):
    """Validate ``q`` (..., 4) and evaluate the normalising ``kernel`` (eq. ep-R-fused).

    One guarded pass: the kernel divides by ``q.q`` inside the closed form. If any item has
    ``q.q`` outside [1e-280, 1e290] (zero, tiny or huge quaternions), the careful path runs
    instead, chunk by chunk: each chunk is normalised (dividing by the largest magnitude first
    where the sum of squares could underflow or overflow) and the same kernel, whose guard the
    unit rows pass, turns it into matrices; a zero quaternion raises.
    """
    # NaN and infinity are checked by the guarded kernel in its one pass over the data; only
    # if it refuses an item is ``q`` checked again here, which raises for them.
    q = as_array(q, "q", func, (4,), finite=False)
    out = _backend.check_out(out, q.shape[:-1] + (3, 3), func)
    if not _backend.run_guarded(kernel, q, out):
        return out
    as_array(q, "q", func, (4,))
    flat_q = q.reshape((-1, 4))
    flat = _backend.flat_out(out, 2)
    zeros = 0
    for part in _backend.chunks(flat_q.shape[0]):
        unit, zero = _backend.unit_rows(flat_q[part])
        zeros += 0 if zero is None else int(np.count_nonzero(zero))
        if not zeros:
            _backend.run_guarded(kernel, unit, flat[part])   # |unit| = 1: inside the guard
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
    takes the four pivots of (2.96),

    .. math::

        4 q_0^2 = 1 + C_{11} + C_{22} + C_{33}, \quad
        4 q_1^2 = 1 + C_{11} - C_{22} - C_{33}, \quad \ldots,

    and uses the formula of the largest one, :math:`b`: its result is proportional to column
    :math:`b` of :math:`K = 4 q q^T`, so it is computed in one pass as that column divided by
    its norm (see :func:`quat_from_rotation_matrix`). The pivots sum to 4, so the largest is
    at least 1 and the result is accurate to machine precision for every rotation. Of the two
    quaternions ``q`` and ``-q`` of a rotation, the one with ``w >= 0`` is returned. Matrices
    with huge entries, where the squared norm of the column could overflow, take the branch
    path (pivots, then each formula on its items, then a normalisation).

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
    quat_from_rotation_matrix : the same for an active matrix ``R = C^T``.

    Examples
    --------
    >>> quat_from_dcm([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    array([0.5, 0.5, 0.5, 0.5])

    A half turn about the x axis (:math:`q_0 = 0`, where formula (2.92) is singular):

    >>> quat_from_dcm([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
    array([0., 1., 0., 0.])
    """
    C = as_array(C, "C", "quat_from_dcm", (3, 3), finite=False)   # the kernel checks NaN, inf
    out = _backend.check_out(out, C.shape[:-2] + (4,), "quat_from_dcm")
    if not _backend.run_guarded(_gen.quat_from_dcm, C, out):
        return out
    as_array(C, "C", "quat_from_dcm", (3, 3))                        # raises for NaN, inf
    return _quat_by_branches(C, out)


def _quat_by_branches(C, out):
    """The branch path of Shepperd's method, for matrices the fused kernel refuses.

    Pivots first, then each formula (2.92)-(2.95) on the items whose largest pivot it has, then
    a normalisation; valid for every finite matrix (huge entries included).
    """
    flat_C = C.reshape((-1, 3, 3))
    flat = _backend.flat_out(out, 1)
    for part in _backend.chunks(flat_C.shape[0]):
        _quat_from_dcm_chunk(flat_C[part], flat[part])
    return _backend.copy_back(flat, out)


def quat_from_rotation_matrix(R, *, out=None):
    r"""Unit quaternion of an active rotation matrix :math:`R_{ba}`, by Shepperd's method.

    The same as :func:`quat_from_dcm` applied to :math:`C_{ba} = R_{ba}^T`, in one pass: the
    symmetric matrix :math:`K = 4 q q^T` is linear in the entries of ``R`` (notes eq. 2.91 with
    :math:`C = R^T`), its diagonal holds the pivots (2.96), and with :math:`b` the largest
    pivot the column :math:`n = K e_b = 4 q_b q` gives

    .. math::

        q = \sigma \frac{n}{|n|}, \qquad \sigma = -1 \text{ if } n_0 < 0 \text{ else } 1,

    the quaternion with ``w >= 0`` (the largest pivot is at least 1, so :math:`|n| \ge 1`).

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Active rotation matrices (``b = R @ a``), assumed orthonormal with determinant +1. For
        any other matrix the result is a unit quaternion, the normalised output of the formula
        with the largest pivot, not in general that of the nearest rotation.
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions, Hamilton convention, scalar first ``[w, x, y, z]``, with ``w >= 0``,
        such that ``rotation_matrix_from_quat(quat_from_rotation_matrix(R))`` is ``R``.

    Raises
    ------
    ValueError
        If ``R`` does not have shape (..., 3, 3) or holds NaN or infinite values.

    See Also
    --------
    quat_from_dcm : the same for the passive matrix :math:`C_{ba} = R_{ba}^T`.
    rotation_matrix_from_quat : the inverse map.
    rotvec_from_rotation_matrix : the rotation vector of ``R``.

    Examples
    --------
    A third of a turn about :math:`(1, 1, 1)`, x to y to z:

    >>> quat_from_rotation_matrix([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    array([0.5, 0.5, 0.5, 0.5])
    """
    R = as_array(R, "R", "quat_from_rotation_matrix", (3, 3), finite=False)
    out = _backend.check_out(out, R.shape[:-2] + (4,), "quat_from_rotation_matrix")
    if not _backend.run_guarded(_gen.quat_from_rotation_matrix, R, out):
        return out
    as_array(R, "R", "quat_from_rotation_matrix", (3, 3))            # raises for NaN, inf
    return _quat_by_branches(np.swapaxes(R, -1, -2), out)


def rotvec_from_rotation_matrix(R, *, out=None):
    r"""Rotation vector :math:`r = \Phi e` of an active rotation matrix, angle in :math:`[0, \pi]`.

    From the column :math:`n = K e_b` of Shepperd's method (see
    :func:`quat_from_rotation_matrix`; notes eq. (2.91)–(2.96)), with
    :math:`\mathbf n = [n_1, n_2, n_3]`, the half angle
    :math:`h = \operatorname{atan2}(|\mathbf n|, |n_0|)` and

    .. math::

        r = \frac{2 \sigma \mathbf n}{|n| \operatorname{sinc} h}
          = 2 h \frac{\mathbf q}{|\mathbf q|} , \qquad
        \operatorname{sinc} h = \frac{\sin h}{h} ,

    which is :math:`\Phi e` for :math:`q = [\cos\frac{\Phi}{2}, e \sin\frac{\Phi}{2}]`
    (notes eq. (2.78)) with :math:`q_0 \ge 0`. The sinc form has no small divisor: it is exact
    at :math:`\Phi = 0` and accurate near :math:`\pi`, where the largest pivot is a vector
    component. At :math:`\Phi = \pi` both :math:`r` and :math:`-r` are valid; one of them is
    returned. ``R @ a`` turns ``a`` by :math:`\Phi = |r|` about :math:`e = r / |r|`
    (right-handed).

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Active rotation matrices (``b = R @ a``), assumed orthonormal with determinant +1. For
        any other matrix the result is the rotation vector of the unit quaternion that
        :func:`quat_from_rotation_matrix` returns.
    out : ndarray, shape (..., 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3)
        Rotation vectors :math:`\Phi e` with :math:`0 \le \Phi \le \pi`.

    Raises
    ------
    ValueError
        If ``R`` does not have shape (..., 3, 3) or holds NaN or infinite values.

    See Also
    --------
    quat_from_rotation_matrix : the unit quaternion of ``R``.
    rigidmotion.axis_angle.axis_angle_from_dcm : axis and angle of a passive matrix.

    Examples
    --------
    A half turn about z:

    >>> rotvec_from_rotation_matrix([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]])
    array([0.        , 0.        , 3.14159265])
    """
    R = as_array(R, "R", "rotvec_from_rotation_matrix", (3, 3), finite=False)
    out = _backend.check_out(out, R.shape[:-2] + (3,), "rotvec_from_rotation_matrix")
    if not _backend.run_guarded(_gen.rotvec_from_rotation_matrix, R, out):
        return out
    as_array(R, "R", "rotvec_from_rotation_matrix", (3, 3))          # raises for NaN, inf
    # Refused (huge entries): the unit quaternion by the branch path, then its matrix, which
    # the kernel accepts; a rotation matrix built from q has the same rotation vector.
    q = _quat_by_branches(np.swapaxes(R, -1, -2), np.empty(R.shape[:-2] + (4,)))
    unit = rotation_matrix_from_quat(q)
    failed = _backend.run_guarded(_gen.rotvec_from_rotation_matrix, unit, out)
    assert not failed, "a matrix of a unit quaternion is inside the guard"
    return out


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
