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

from rigidmotion import _runner
from rigidmotion._generated import transforms as _gen
from rigidmotion._validate import as_array, batch_shape, own_errstate
from rigidmotion.dcm import ROTATION_ATOL, _check_atol, _require_rotation

__all__ = ["ROTATION_ATOL", "transform", "transform_inv", "transform_point"]

_LAST_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def _check_options(func: str, atol, check=True) -> float:
    """Validate the keywords ``check`` (a bool) and ``atol``; return ``atol`` as a float."""
    if not isinstance(check, (bool, np.bool_)):
        raise TypeError(f"{func}: argument 'check' must be a bool, got {type(check).__name__}")
    return _check_atol(atol, func)


def _require_finite_result(out: np.ndarray, func: str, what: str) -> np.ndarray:
    """Raise ValueError naming ``func`` if the computed ``out`` overflowed; else return it."""
    if not np.isfinite(out).all():
        count = int(np.count_nonzero(~np.isfinite(out).reshape(out.shape[:-1] + (-1,))
                                     .all(axis=-1)))
        raise ValueError(f"{func}: {what} overflows float64 (magnitude above ~1.8e308) in "
                         f"{count} item(s)")
    return out


def _require_last_row(T: np.ndarray, name: str, func: str, atol: float) -> None:
    """Raise ValueError unless the last row of every item of ``T`` (..., 4, 4) is [0, 0, 0, 1]."""
    dev = np.abs(T[..., 3, :] - _LAST_ROW)
    if dev.size == 0 or dev.max() <= atol:   # one reduction over the batch, the usual case
        return
    bad = np.max(dev, axis=-1) > atol
    if bad.any():
        count = int(np.count_nonzero(bad))
        raise ValueError(
            f"{func}: argument '{name}' must have the last row [0, 0, 0, 1] of a Euclidean "
            f"transform (within atol={atol:g}); {count} item(s) do not")


@own_errstate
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
        Check that every ``R`` is a rotation by the package's one rotation test,
        :func:`rigidmotion.dcm.is_rotation_matrix`: ``max |R R^T - I| <= atol`` (the six
        constraint residuals) and ``det R > 0``. A Euclidean transform needs a rotation; pass
        ``check=False`` only to skip the cost for matrices known to be rotations (the block is
        then copied as given, whatever it is).
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of the check, a real number with ``0 <= atol < 1``
        (:data:`rigidmotion.dcm.ROTATION_ATOL`).

    Returns
    -------
    ndarray, shape (..., 4, 4)
        :math:`T`, where ``...`` is the broadcast of the batch shapes of ``R`` and ``t``.

    Raises
    ------
    ValueError
        If ``R`` is not of shape (..., 3, 3) or ``t`` not of shape (..., 3), the batch shapes
        do not broadcast, a value is NaN or infinite, (with ``check``) an ``R`` is not a
        rotation within ``atol`` (the message names ``'R'``), or ``atol`` is negative, NaN,
        infinite or at least 1.
    TypeError
        If ``atol`` is not a real number or ``check`` not a bool.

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
    ValueError: transform: argument 'R' must be a rotation matrix (orthonormal within ...
    """
    atol = _check_options("transform", atol, check)
    R = as_array(R, "R", "transform", (3, 3))
    t = as_array(t, "t", "transform", (3,))
    shape = batch_shape("transform", R=(R, 2), t=(t, 1))
    if check:
        _require_rotation(R, "transform", "R", atol, "be")
    out = np.empty(shape + (4, 4))
    return _runner.call(_gen.transform, R, t, out)


@own_errstate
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
        Check that every upper-left block is a rotation by the package's one rotation test,
        :func:`rigidmotion.dcm.is_rotation_matrix` (``max |R R^T - I| <= atol`` and
        ``det R > 0``); the result is the inverse only then. The last row is always checked.
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of both checks, a real number with ``0 <= atol < 1``.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        :math:`T^{-1}`, with the last row exactly [0, 0, 0, 1].

    Raises
    ------
    ValueError
        If ``T`` is not of shape (..., 4, 4), holds NaN or infinite values, its last row is not
        [0, 0, 0, 1] within ``atol``, (with ``check``) its upper-left block is not a
        rotation within ``atol`` (the messages name ``'T'``), ``atol`` is negative, NaN,
        infinite or at least 1, or (with ``check=False`` and a huge translation) an entry of
        :math:`-R^\mathsf{T} t` overflows.
    TypeError
        If ``atol`` is not a real number or ``check`` not a bool.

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
    atol = _check_options("transform_inv", atol, check)
    T = as_array(T, "T", "transform_inv", (4, 4))
    _require_last_row(T, "T", "transform_inv", atol)
    R, t = T[..., :3, :3], T[..., :3, 3]
    if check:
        _require_rotation(R, "transform_inv", "T", atol, "have as upper-left 3x3 block")
    out = np.empty(T.shape)
    with np.errstate(over="ignore", invalid="ignore"):   # checked just below
        _runner.call(_gen.transform_inv, R, t, out)
    return _require_finite_result(out, "transform_inv", "the translation -R^T t")


@own_errstate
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
        Absolute tolerance of the last-row check, a real number with ``0 <= atol < 1``.

    Returns
    -------
    ndarray, shape (..., 3)
        The transformed points, where ``...`` is the broadcast of the batch shapes of ``T``
        and ``p``: one ``T`` applies to a whole cloud of points ``p`` of shape (n, 3).

    Raises
    ------
    ValueError
        If ``T`` is not of shape (..., 4, 4) or ``p`` not of shape (..., 3), the batch shapes
        do not broadcast, a value is NaN or infinite, the last row of ``T`` is not
        [0, 0, 0, 1] within ``atol``, ``atol`` is negative, NaN, infinite or at least 1, or an
        entry of :math:`R p + t` overflows float64 (the result would be infinite).
    TypeError
        If ``atol`` is not a real number.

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
    atol = _check_options("transform_point", atol)
    T = as_array(T, "T", "transform_point", (4, 4))
    p = as_array(p, "p", "transform_point", (3,))
    shape = batch_shape("transform_point", T=(T, 2), p=(p, 1))
    _require_last_row(T, "T", "transform_point", atol)
    out = np.empty(shape + (3,))
    with np.errstate(over="ignore", invalid="ignore"):   # checked just below
        _runner.call(_gen.transform_point, T[..., :3, :3], T[..., :3, 3], p, out)
    return _require_finite_result(out, "transform_point", "R p + t")
