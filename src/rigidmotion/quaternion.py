"""Quaternions and their product (book chapter "Quaternions and their product").

Derived in ``book/quaternions.ipynb`` from notes §2.5.1–2.5.2, eq. (2.42)–(2.71).

Every quaternion is an array of shape ``(..., 4)`` holding ``[w, x, y, z]``, scalar first, for
:math:`q = w + x i + y j + z k` with Hamilton's rules :math:`i^2 = j^2 = k^2 = ijk = -1`.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _backend
from rigidmotion._generated import quaternion as _gen
from rigidmotion._validate import as_array, batch_shape, require_nonzero

__all__ = ["quat_conj", "quat_inv", "quat_left", "quat_mul", "quat_norm", "quat_right"]


def _power_of_two_scale(q: np.ndarray) -> np.ndarray:
    """A power of two per quaternion that brings its largest component into [0.5, 1).

    The norm and the inverse square the components: for a quaternion with components near
    1e-160 or 1e+160 the squared norm under- or overflows although the norm and the inverse
    are perfectly representable. Both are homogeneous (``||c q|| = c ||q||`` and
    ``(c q)^-1 = q^-1 / c`` for c > 0), so the kernels run on ``q * scale`` and the result is
    scaled back. A power of two makes both multiplications exact. The exponent is clamped so
    that the scale itself stays a finite normal number (this only matters for subnormal
    input); a zero quaternion gets scale 1.
    """
    largest = np.max(np.abs(q), axis=-1)
    _, exponent = np.frexp(largest)
    return np.ldexp(1.0, -np.clip(exponent, -1020, 1020))


def quat_mul(p, q, *, out=None):
    r"""Hamilton product :math:`pq` of two quaternions.

    .. math::

        [s, \mathbf{v}]\,[t, \mathbf{u}]
        = [st - \mathbf{v}\cdot\mathbf{u},\ s\mathbf{u} + t\mathbf{v} + \mathbf{v}\times\mathbf{u}]

    Notes eq. (2.58) in components (whose printed signs are wrong in the notes; the chapter
    derives the correct ones) and eq. (2.62), the Grassmann product. The product is
    associative but not commutative: ``quat_mul(p, q)`` multiplies ``q`` by ``p`` from the left.

    Parameters
    ----------
    p, q : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]``, scalar first. The batch dimensions broadcast.
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4)
        The product ``pq``, equal to ``quat_left(p) @ q`` and to ``quat_right(q) @ p``.

    Raises
    ------
    ValueError
        If an argument does not have shape (..., 4), holds NaN or infinite values, or the
        batch shapes do not broadcast.

    See Also
    --------
    quat_left, quat_right : the product as a matrix times a vector.
    quat_conj, quat_inv

    Examples
    --------
    >>> i, j = [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]
    >>> quat_mul(i, j)                      # i j = k
    array([0., 0., 0., 1.])
    >>> quat_mul(j, i)                      # j i = -k
    array([ 0.,  0.,  0., -1.])
    >>> quat_mul([1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0])
    array([-60.,  12.,  30.,  24.])
    """
    # NaN and infinity are checked by the guarded kernel in its one pass over the data; only
    # if it refuses an item are the inputs checked again here, which raises for them.
    p = as_array(p, "p", "quat_mul", (4,), finite=False)
    q = as_array(q, "q", "quat_mul", (4,), finite=False)
    shape = q.shape[:-1]
    if p.shape[:-1] != shape:  # (equal batch shapes need no broadcasting)
        shape = batch_shape("quat_mul", p=(p, 1), q=(q, 1))
    out = _backend.check_out(out, shape + (4,), "quat_mul")
    if _backend.run_guarded(_gen.quat_mul_checked, p, q, out):
        as_array(p, "p", "quat_mul", (4,))
        as_array(q, "q", "quat_mul", (4,))
        _backend.run(_gen.quat_mul, p, q, out)  # finite, but the guard's sum overflowed
    return out


def quat_conj(q):
    r"""Conjugate :math:`q^* = [s, -\mathbf{v}]` of a quaternion.

    Notes eq. (2.64)–(2.65) (the notes print :math:`ci` for :math:`cj` in (2.64)). For every
    quaternion :math:`q q^* = q^* q = \lVert q \rVert^2` (eq. 2.66–2.67) and
    :math:`(pq)^* = q^* p^*`.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]``, scalar first.

    Returns
    -------
    ndarray, shape (..., 4)
        ``[w, -x, -y, -z]``.

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4) or holds NaN or infinite values.

    See Also
    --------
    quat_inv : equal to the conjugate for a unit quaternion.

    Examples
    --------
    >>> quat_conj([1.0, 2.0, 3.0, 4.0])
    array([ 1., -2., -3., -4.])
    """
    q = as_array(q, "q", "quat_conj", (4,))
    out = np.empty(q.shape)
    return _backend.run(_gen.quat_conj, q, out)


def quat_norm(q):
    r"""Norm :math:`\lVert q \rVert = \sqrt{w^2 + x^2 + y^2 + z^2} = \sqrt{q q^*}`.

    Notes eq. (2.46)–(2.47) and (2.66). The norm is multiplicative,
    ``quat_norm(quat_mul(p, q)) == quat_norm(p) * quat_norm(q)``. Components far from 1 in
    magnitude are scaled by a power of two first, so the result neither under- nor
    overflows unless the norm itself does.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]``, scalar first.

    Returns
    -------
    ndarray, shape (...)
        The norms; a numpy float for a single quaternion of shape (4,).

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4) or holds NaN or infinite values.

    See Also
    --------
    quat_inv

    Examples
    --------
    >>> float(quat_norm([1.0, 2.0, 2.0, 4.0]))
    5.0
    >>> quat_norm([[1.0, 0.0, 0.0, 0.0], [0.0, 3.0, 0.0, 4.0]])
    array([1., 5.])
    """
    q = as_array(q, "q", "quat_norm", (4,))
    scale = _power_of_two_scale(q)
    out = np.empty(q.shape[:-1])
    _backend.run(_gen.quat_norm, q * scale[..., None], out)
    return (out / scale)[()]


def quat_inv(q):
    r"""Inverse :math:`q^{-1} = q^* / \lVert q \rVert^2` of a non-zero quaternion.

    Notes eq. (2.68), derived in the chapter by solving :math:`q\,q^{-1} = 1`; it is an inverse
    from both sides, :math:`q q^{-1} = q^{-1} q = 1` (eq. 2.63). For a unit quaternion it is
    the conjugate (eq. 2.69). Components far from 1 in magnitude are scaled by a power of two
    first, so that the squared norm neither under- nor overflows.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]``, scalar first, none of them zero.

    Returns
    -------
    ndarray, shape (..., 4)
        ``quat_mul(q, quat_inv(q))`` and ``quat_mul(quat_inv(q), q)`` are ``[1, 0, 0, 0]``
        up to rounding.

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4), holds NaN or infinite values, or any item is
        the zero quaternion, which has no inverse.

    See Also
    --------
    quat_conj, quat_norm

    Examples
    --------
    >>> quat_inv([1.0, 1.0, 1.0, 1.0])      # q* / ||q||^2 with ||q||^2 = 4
    array([ 0.25, -0.25, -0.25, -0.25])
    >>> q = [1.0, 2.0, 3.0, 4.0]
    >>> bool(np.allclose(quat_mul(q, quat_inv(q)), [1.0, 0.0, 0.0, 0.0]))
    True
    """
    q = as_array(q, "q", "quat_inv", (4,))
    scale = _power_of_two_scale(q)
    require_nonzero(np.max(np.abs(q), axis=-1), "q", "quat_inv",
                    "zero norm (the zero quaternion has no inverse)")
    out = np.empty(q.shape)
    _backend.run(_gen.quat_inv, q * scale[..., None], out)
    out *= scale[..., None]
    return out


def quat_left(q):
    r"""Left multiplication matrix :math:`L(q)`, with :math:`q p = L(q)\, p`.

    .. math::

        L(q) = \begin{bmatrix} w & -x & -y & -z \\ x & w & -z & y \\
        y & z & w & -x \\ z & -y & x & w \end{bmatrix}
        = \begin{bmatrix} s & -\mathbf{v}^T \\ \mathbf{v} & s E_3 + \mathbf{v}^\times
        \end{bmatrix}

    Notes eq. (2.59); derived in the chapter as the Jacobian of :math:`qp` with respect to
    :math:`p`. :math:`L(q)^T L(q) = \lVert q \rVert^2 E_4`, and left and right
    multiplications commute, ``quat_left(p) @ quat_right(q) == quat_right(q) @ quat_left(p)``.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]``, scalar first.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        ``quat_left(q) @ p == quat_mul(q, p)``.

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4) or holds NaN or infinite values.

    See Also
    --------
    quat_right, quat_mul

    Examples
    --------
    >>> quat_left([1.0, 2.0, 3.0, 4.0])
    array([[ 1., -2., -3., -4.],
           [ 2.,  1., -4.,  3.],
           [ 3.,  4.,  1., -2.],
           [ 4., -3.,  2.,  1.]])
    """
    q = as_array(q, "q", "quat_left", (4,))
    out = np.empty(q.shape + (4,))
    return _backend.run(_gen.quat_left, q, out)


def quat_right(q):
    r"""Right multiplication matrix :math:`R(q)`, with :math:`p q = R(q)\, p`.

    .. math::

        R(q) = \begin{bmatrix} w & -x & -y & -z \\ x & w & z & -y \\
        y & -z & w & x \\ z & y & -x & w \end{bmatrix}
        = \begin{bmatrix} s & -\mathbf{v}^T \\ \mathbf{v} & s E_3 - \mathbf{v}^\times
        \end{bmatrix}

    Notes eq. (2.60), corrected: the notes print the entry in row 2, column 4 as :math:`+y`
    (their :math:`c`); it is :math:`-y`. Derived in the chapter as the Jacobian of
    :math:`pq` with respect to :math:`p`.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]``, scalar first.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        ``quat_right(q) @ p == quat_mul(p, q)``.

    Raises
    ------
    ValueError
        If ``q`` does not have shape (..., 4) or holds NaN or infinite values.

    See Also
    --------
    quat_left, quat_mul

    Examples
    --------
    >>> quat_right([1.0, 2.0, 3.0, 4.0])
    array([[ 1., -2., -3., -4.],
           [ 2.,  1.,  4., -3.],
           [ 3., -4.,  1.,  2.],
           [ 4.,  3., -2.,  1.]])
    """
    q = as_array(q, "q", "quat_right", (4,))
    out = np.empty(q.shape + (4,))
    return _backend.run(_gen.quat_right, q, out)
