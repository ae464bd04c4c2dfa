"""Quaternions and their product (book chapter "Quaternions and their product").

Derived in ``book/quaternions.ipynb`` from notes §2.5.1–2.5.2, eq. (2.42)–(2.71).

Every quaternion is an array of shape ``(..., 4)`` holding ``[w, x, y, z]``, scalar first, for
:math:`q = w + x i + y j + z k` with Hamilton's rules :math:`i^2 = j^2 = k^2 = ijk = -1`.

Finite inputs of any magnitude: every finite input, from the smallest subnormal number to the
largest float, gives a finite result correct to a few units in the last place relative to the
norm of the result (a result that underflows rounds to the nearest subnormal number or zero),
or a ValueError whose message starts with the function's name where the true result is not
representable in float64: a product, a norm or an inverse beyond about 1.8e308. The
conjugate and the multiplication matrices only move and negate components: they are exact.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import quaternion as _gen
from rigidmotion._validate import as_array, batch_shape, own_errstate, require_nonzero
from rigidmotion.numerics import exponent_of_largest

__all__ = ["quat_conj", "quat_inv", "quat_left", "quat_mul", "quat_norm", "quat_right"]


# The norm, the inverse and the product square or multiply components: for components near
# 1e-160 or 1e+160 a square under- or overflows although the result is representable. All
# three are homogeneous (||c q|| = c ||q||, (c q)^-1 = q^-1 / c, (a p)(b q) = ab pq for
# c, a, b > 0), so their careful paths run the kernels on q scaled by the power of two of
# numerics.exponent_of_largest and scale the result back.


def _overflowed(result: np.ndarray, item_ndim: int) -> int:
    """How many items of ``result`` (trailing ``item_ndim`` dimensions per item) are not finite."""
    bad = ~np.isfinite(result)
    if item_ndim:
        bad = bad.any(axis=tuple(range(bad.ndim - item_ndim, bad.ndim)))
    return int(np.count_nonzero(bad))


@own_errstate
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
        If an argument does not have shape (..., 4), holds NaN or infinite values, the
        batch shapes do not broadcast, or a component of the true product exceeds the float64
        range (the message starts with ``quat_mul:``; ``out`` is then left unspecified). Any
        other finite input gives the product to a few ulps of ``|p| |q|``: quaternions whose
        ``p.p`` or ``q.q`` exceeds 1e300 are multiplied scaled by powers of two, so that no
        partial sum overflows.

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
    out = _runner.check_out(out, shape + (4,), "quat_mul")
    # The guard refuses an item whose p.p or q.q exceeds PRODUCT_SQUARES_MAX (so that no
    # partial sum of the products can overflow), or is NaN or infinite.
    return _runner.one_pass("quat_mul", _gen.quat_mul_checked, {"p": p, "q": q}, out,
                            _multiply_scaled)


def _multiply_scaled(p, q, out):
    """The careful path of :func:`quat_mul` on one chunk: the product of ``p`` and ``q``
    scaled by powers of two (see the comment above :func:`_overflowed`), scaled
    back."""
    e_p, e_q = exponent_of_largest(p), exponent_of_largest(q)
    with np.errstate(all="ignore"):   # scaled inputs may underflow; the result is checked
        _runner.call(_gen.quat_mul, np.ldexp(p, -e_p[..., None]), np.ldexp(q, -e_q[..., None]),
                     out)
        np.ldexp(out, (e_p + e_q)[..., None], out=out)
    return {"the product of arguments 'p' and 'q' overflows in {count} item(s): a component of "
            "p q exceeds the float64 range (about 1.8e308)": _overflowed(out, 1)}


@own_errstate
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
        If ``q`` does not have shape (..., 4) or holds NaN or infinite values. The conjugate
        of any finite quaternion is exact.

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
    return _runner.call(_gen.quat_conj, q, out)


@own_errstate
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
        If ``q`` does not have shape (..., 4), holds NaN or infinite values, or a norm exceeds
        the float64 range (about 1.8e308, for example ``[1e308] * 4``, whose norm is 2e308).
        Any other finite input gives the norm to an ulp or two, subnormal quaternions
        included (``quat_norm([1e-320, 0, 0, 0])`` is exactly 1e-320).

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
    exponent = exponent_of_largest(q)
    out = np.empty(q.shape[:-1])
    with np.errstate(all="ignore"):   # scaled inputs may underflow; the result is checked
        _runner.call(_gen.quat_norm, np.ldexp(q, -exponent[..., None]), out)
        np.ldexp(out, exponent, out=out)
    bad = _overflowed(out, 0)
    if bad:
        raise ValueError(f"quat_norm: argument 'q' has {bad} item(s) whose norm overflows: it "
                         "exceeds the float64 range (about 1.8e308)")
    return out[()]


@own_errstate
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
        If ``q`` does not have shape (..., 4), holds NaN or infinite values, any item is
        the zero quaternion, which has no inverse, or a component of the inverse exceeds the
        float64 range (a norm below about 5.6e-309). Any other finite input gives the inverse
        to a few ulps of its norm; components of the inverse of a quaternion near 1e308 round
        to subnormal numbers.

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
    require_nonzero(np.max(np.abs(q), axis=-1), "q", "quat_inv",
                    "zero norm (the zero quaternion has no inverse)")
    exponent = exponent_of_largest(q)[..., None]
    out = np.empty(q.shape)
    with np.errstate(all="ignore"):   # scaled inputs may underflow; the result is checked
        _runner.call(_gen.quat_inv, np.ldexp(q, -exponent), out)
        np.ldexp(out, -exponent, out=out)
    bad = _overflowed(out, 1)
    if bad:
        raise ValueError(f"quat_inv: argument 'q' has {bad} item(s) whose inverse overflows: "
                         "its norm is below about 5.6e-309, and a component of q* / ||q||^2 "
                         "exceeds the float64 range")
    return out


@own_errstate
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
        If ``q`` does not have shape (..., 4) or holds NaN or infinite values. The matrix of
        any finite quaternion is exact (its entries are the components, some negated).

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
    return _runner.call(_gen.quat_left, q, out)


@own_errstate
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
        If ``q`` does not have shape (..., 4) or holds NaN or infinite values. The matrix of
        any finite quaternion is exact (its entries are the components, some negated).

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
    return _runner.call(_gen.quat_right, q, out)
