r"""Euclidean transforms in homogeneous coordinates (book chapter "Euclidean, similarity, affine and
projective transforms").

Derived in ``book/transforms.ipynb`` from notes §2.6–2.7, eq. (2.100)–(2.104).

A Euclidean transform (rigid motion) maps a point ``a`` to ``a' = R a + t`` with a rotation ``R``
and a translation ``t`` (notes eq. 2.100). In homogeneous coordinates it is the 4x4 matrix

.. math::

    T = \begin{bmatrix} R & t \\ 0^\mathsf{T} & 1 \end{bmatrix}, \qquad
    \begin{bmatrix} a' \\ 1 \end{bmatrix} = T \begin{bmatrix} a \\ 1 \end{bmatrix}

(notes eq. 2.102, lost in the extracted text of the notes). Between two frames,
``a_1 = R_12 a_2 + t_12`` (eq. 2.101): ``T_12 = transform(R_12, t_12)`` maps frame-2
coordinates of a point to its frame-1 coordinates, ``R_12`` is the passive matrix from frame 2
to frame 1 (the ``C_12`` of :mod:`rigidmotion.dcm`), and ``t_12`` is the vector from the origin
of frame 1 to the origin of frame 2, in frame-1 components. Transforms compose right to left,
``T_13 = T_12 @ T_23`` (eq. 2.103, corrected).
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _backend
from rigidmotion._generated import transforms as _gen
from rigidmotion._validate import as_array, batch_shape

__all__ = ["ROTATION_ATOL", "transform", "transform_inv", "transform_point"]

#: Default absolute tolerance of the rotation and last-row checks. A rotation matrix that went
#: through thousands of float64 products drifts from orthonormality by about 1e-13, and one
#: stored with six or seven significant digits by about 1e-7; both pass. A matrix that visibly
#: scales, shears or reflects (entries off by 1e-5 or more, or a determinant of -1) does not.
ROTATION_ATOL = 1e-6

_LAST_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def _require_rotation(R: np.ndarray, name: str, func: str, atol: float, what: str) -> None:
    """Raise ValueError unless every item of ``R`` (..., 3, 3) is a rotation within ``atol``.

    The test is ``max |R R^T - I| <= atol`` (orthonormal rows) and ``|det R - 1| <= atol``
    (right-handed: a reflection has determinant -1 and orthonormal rows).
    """
    gram = R @ np.swapaxes(R, -1, -2)
    orth_err = np.max(np.abs(gram - np.eye(3)), axis=(-2, -1))
    det_err = np.abs(np.linalg.det(R) - 1.0)
    bad = (orth_err > atol) | (det_err > atol)
    if bad.any():
        count = int(np.count_nonzero(bad))
        raise ValueError(
            f"{func}: argument '{name}' must {what} a rotation matrix (orthonormal, determinant +1,"
            f" within atol={atol:g}); {count} item(s) are not: largest |R R^T - I| = "
            f"{float(np.max(orth_err)):.3g}, largest |det R - 1| = {float(np.max(det_err)):.3g}")


def _require_last_row(T: np.ndarray, name: str, func: str, atol: float) -> None:
    """Raise ValueError unless the last row of every item of ``T`` (..., 4, 4) is [0, 0, 0, 1]."""
    err = np.max(np.abs(T[..., 3, :] - _LAST_ROW), axis=-1)
    bad = err > atol
    if bad.any():
        count = int(np.count_nonzero(bad))
        raise ValueError(
            f"{func}: argument '{name}' must have the last row [0, 0, 0, 1] of a Euclidean "
            f"transform (within atol={atol:g}); {count} item(s) do not")


def transform(R, t, *, check=True, atol=ROTATION_ATOL):
    r"""Homogeneous 4x4 matrix of the Euclidean transform :math:`a' = R a + t`.

    .. math::

        T = \begin{bmatrix} R & t \\ 0^\mathsf{T} & 1 \end{bmatrix}, \qquad
        \begin{bmatrix} a' \\ 1 \end{bmatrix} = T \begin{bmatrix} a \\ 1 \end{bmatrix}

    Notes eq. (2.100)–(2.102); derived in the chapter on transforms as the matrix of the
    homogenised map :math:`[a; w] \mapsto [R a + w t; w]`. For two frames,
    ``transform(R_12, t_12)`` is :math:`T_{12}` of eq. (2.101): it maps frame-2 coordinates of
    a point to frame-1 coordinates; ``R_12`` takes frame-2 components to frame-1 components and
    ``t_12`` is the vector from origin 1 to origin 2 in frame-1 components.

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Rotation matrix (orthonormal, determinant +1).
    t : array-like, shape (..., 3)
        Translation vector.
    check : bool, default True
        Check that every ``R`` is a rotation: ``max |R R^T - I| <= atol`` and
        ``|det R - 1| <= atol``. A Euclidean transform needs a rotation; pass ``check=False``
        only to skip the cost for matrices known to be rotations (the block is then copied
        as given, whatever it is).
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of the check.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        :math:`T`, where ``...`` is the broadcast of the batch shapes of ``R`` and ``t``.

    Raises
    ------
    ValueError
        If ``R`` is not of shape (..., 3, 3) or ``t`` not of shape (..., 3), the batch shapes
        do not broadcast, a value is NaN or infinite, or (with ``check``) an ``R`` is not a
        rotation within ``atol`` (the message names ``'R'``).

    See Also
    --------
    transform_inv : the inverse transform, eq. (2.104).
    transform_point : apply a transform to points.

    Examples
    --------
    A quarter turn about z followed by a shift along x:

    >>> R = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    >>> transform(R, [1.0, 0.0, 0.0])
    array([[ 0., -1.,  0.,  1.],
           [ 1.,  0.,  0.,  0.],
           [ 0.,  0.,  1.,  0.],
           [ 0.,  0.,  0.,  1.]])

    A scaled matrix is not a rotation:

    >>> transform(2.0 * np.eye(3), [0.0, 0.0, 0.0])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: transform: argument 'R' must be a rotation matrix (orthonormal, determinant +1, ...
    """
    R = as_array(R, "R", "transform", (3, 3))
    t = as_array(t, "t", "transform", (3,))
    shape = batch_shape("transform", R=(R, 2), t=(t, 1))
    if check:
        _require_rotation(R, "R", "transform", atol, "be")
    out = np.empty(shape + (4, 4))
    return _backend.run(_gen.transform, R, t, out)


def transform_inv(T, *, check=True, atol=ROTATION_ATOL):
    r"""Inverse of a Euclidean transform in homogeneous form.

    .. math::

        T^{-1} = \begin{bmatrix} R^\mathsf{T} & -R^\mathsf{T} t \\ 0^\mathsf{T} & 1
        \end{bmatrix}

    Notes eq. (2.104); derived in the chapter on transforms by solving :math:`T X = I` with the
    orthonormality of :math:`R`. For two frames, ``transform_inv(T_12)`` is :math:`T_{21}`:
    :math:`R_{21} = R_{12}^\mathsf{T}` and :math:`t_{21} = -R_{12}^\mathsf{T} t_{12}`, which is
    not :math:`-t_{12}` unless :math:`t_{12}` lies on the rotation axis.

    Parameters
    ----------
    T : array-like, shape (..., 4, 4)
        Euclidean transform: last row [0, 0, 0, 1] and a rotation as upper-left 3x3 block.
    check : bool, default True
        Check that every upper-left block is a rotation (``max |R R^T - I| <= atol`` and
        ``|det R - 1| <= atol``); the result is the inverse only then. The last row is always
        checked.
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of both checks.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        :math:`T^{-1}`, with the last row exactly [0, 0, 0, 1].

    Raises
    ------
    ValueError
        If ``T`` is not of shape (..., 4, 4), holds NaN or infinite values, its last row is not
        [0, 0, 0, 1] within ``atol``, or (with ``check``) its upper-left block is not a
        rotation within ``atol``. The messages name ``'T'``.

    See Also
    --------
    transform : build :math:`T` from :math:`R` and :math:`t`.

    Examples
    --------
    >>> T = transform([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], [1.0, 0.0, 0.0])
    >>> transform_inv(T) + 0.0
    array([[ 0.,  1.,  0.,  0.],
           [-1.,  0.,  0.,  1.],
           [ 0.,  0.,  1.,  0.],
           [ 0.,  0.,  0.,  1.]])
    >>> transform_inv(T) @ T
    array([[1., 0., 0., 0.],
           [0., 1., 0., 0.],
           [0., 0., 1., 0.],
           [0., 0., 0., 1.]])
    """
    T = as_array(T, "T", "transform_inv", (4, 4))
    _require_last_row(T, "T", "transform_inv", atol)
    R, t = T[..., :3, :3], T[..., :3, 3]
    if check:
        _require_rotation(R, "T", "transform_inv", atol, "have as upper-left 3x3 block")
    out = np.empty(T.shape)
    return _backend.run(_gen.transform_inv, R, t, out)


def transform_point(T, p, *, atol=ROTATION_ATOL):
    r"""Apply a transform to points: :math:`R p + t`.

    .. math::

        \begin{bmatrix} p' \\ 1 \end{bmatrix} = T \begin{bmatrix} p \\ 1 \end{bmatrix},
        \qquad p' = R p + t

    Notes eq. (2.100) and (2.102). For two frames, ``transform_point(T_12, p_2)`` is
    :math:`p_1 = R_{12} p_2 + t_{12}`, eq. (2.101). The argument is a *point* (a position):
    a free vector such as a direction or a difference of points is only rotated,
    ``R @ d``, since its homogeneous coordinate is 0.

    The upper-left block is not checked: any ``T`` whose last row is [0, 0, 0, 1] is applied,
    so a similarity or affine transform (eq. 2.105–2.106) works as well. A projective ``T``
    (eq. 2.107) would need a division by the last homogeneous coordinate and is refused.

    Parameters
    ----------
    T : array-like, shape (..., 4, 4)
        Transform with last row [0, 0, 0, 1].
    p : array-like, shape (..., 3)
        Points (coordinates in the source frame).
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of the last-row check.

    Returns
    -------
    ndarray, shape (..., 3)
        The transformed points, where ``...`` is the broadcast of the batch shapes of ``T``
        and ``p``: one ``T`` applies to a whole cloud of points ``p`` of shape (n, 3).

    Raises
    ------
    ValueError
        If ``T`` is not of shape (..., 4, 4) or ``p`` not of shape (..., 3), the batch shapes
        do not broadcast, a value is NaN or infinite, or the last row of ``T`` is not
        [0, 0, 0, 1] within ``atol``.

    See Also
    --------
    transform, transform_inv

    Examples
    --------
    >>> T = transform([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], [1.0, 0.0, 0.0])
    >>> transform_point(T, [[1.0, 0.0, 0.0], [0.0, 0.0, 2.0]]) + 0.0
    array([[1., 1., 0.],
           [1., 0., 2.]])
    """
    T = as_array(T, "T", "transform_point", (4, 4))
    p = as_array(p, "p", "transform_point", (3,))
    shape = batch_shape("transform_point", T=(T, 2), p=(p, 1))
    _require_last_row(T, "T", "transform_point", atol)
    out = np.empty(shape + (3,))
    return _backend.run(_gen.transform_point, T[..., :3, :3], T[..., :3, 3], p, out)
