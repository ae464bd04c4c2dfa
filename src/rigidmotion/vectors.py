"""Vectors and the cross-product matrix (book chapter "Vectors and the cross-product matrix").

Derived in ``book/vectors.ipynb`` from notes §2.1, eq. (2.5)–(2.6): the cross product
``u x v`` of two vectors resolved in one frame is the matrix product ``skew(u) @ v``, and
``vee`` undoes ``skew``.

Finite inputs of any magnitude: both functions give a finite result for every finite input,
from the smallest subnormal number to the largest float. ``skew`` only moves and negates
components (exact); ``vee`` halves before it subtracts, so ``(S_32 - S_23) / 2`` cannot
overflow, and is correctly rounded except where an entry is subnormal (halving it may round:
an error of at most one unit in the last place, 5e-324).
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import vectors as _gen
from rigidmotion._validate import as_array, own_errstate

__all__ = ["skew", "vee"]


@own_errstate
def skew(u):
    r"""Cross-product (skew-symmetric) matrix :math:`u^\times` of a vector.

    .. math::

        u^\times = \begin{bmatrix} 0 & -u_3 & u_2 \\ u_3 & 0 & -u_1 \\ -u_2 & u_1 & 0
        \end{bmatrix}, \qquad u^\times v = u \times v

    Notes eq. (2.5); derived in the chapter on vectors from the products of the basis vectors
    (table 2.1). The matrix is skew-symmetric, ``skew(u).T == -skew(u)`` (eq. (2.6)), and for
    a rotation matrix ``C``, ``skew(C @ u) == C @ skew(u) @ C.T`` (eq. (2.10)).

    Parameters
    ----------
    u : array-like, shape (..., 3)
        Vector components in one frame. Leading dimensions are a batch.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``skew(u) @ v == np.cross(u, v)`` for every item of the batch.

    Raises
    ------
    TypeError
        If ``u`` does not hold real numbers (for example complex values).
    ValueError
        If ``u`` does not have shape (..., 3) or holds NaN or infinite values. Any other
        finite input gives the exact matrix.

    See Also
    --------
    vee : the inverse map.

    Examples
    --------
    >>> skew([1.0, 2.0, 3.0])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    u = as_array(u, "u", "skew", (3,))
    out = np.empty(u.shape + (3,))
    return _runner.call(_gen.skew, u, out)


@own_errstate
def vee(S):
    r"""Vector :math:`u` of a cross-product matrix, the inverse of :func:`skew`.

    .. math::

        S^\vee = \frac{1}{2} \begin{bmatrix} S_{32} - S_{23} \\ S_{13} - S_{31} \\
        S_{21} - S_{12} \end{bmatrix}, \qquad (u^\times)^\vee = u

    The inverse of the map of notes eq. (2.5). For a matrix that is not exactly skew-symmetric
    (for example one with rounding errors), the result is the vector of its skew-symmetric part
    :math:`(S - S^T)/2`; its cross-product matrix is the one closest to ``S`` in the Frobenius
    norm, and the symmetric part of ``S`` is ignored.

    Parameters
    ----------
    S : array-like, shape (..., 3, 3)
        Matrices in one frame. Leading dimensions are a batch.

    Returns
    -------
    ndarray, shape (..., 3)
        ``vee(skew(u)) == u`` and ``vee(S) == vee((S - S.T) / 2)``.

    Raises
    ------
    TypeError
        If ``S`` does not hold real numbers (for example complex values).
    ValueError
        If ``S`` does not have shape (..., 3, 3) or holds NaN or infinite values. Any other
        finite input gives a finite result, correctly rounded (within one unit of 5e-324 for
        subnormal entries).

    See Also
    --------
    skew

    Examples
    --------
    >>> vee([[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]])
    array([1., 2., 3.])

    A symmetric part does not change the result:

    >>> vee([[5.0, -1.0, 4.0], [5.0, 7.0, 1.0], [0.0, 1.0, 9.0]])
    array([0., 2., 3.])
    """
    S = as_array(S, "S", "vee", (3, 3))
    out = np.empty(S.shape[:-1])
    return _runner.call(_gen.vee, S, out)
