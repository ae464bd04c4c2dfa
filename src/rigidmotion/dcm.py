"""Direction cosine matrices (book chapter "Direction cosine matrices").

Derived in ``book/dcm.ipynb`` from notes §2.2, eq. (2.12)–(2.20).
"""

from __future__ import annotations

import numbers

import numpy as np

from rigidmotion import _backend
from rigidmotion._generated import dcm as _gen
from rigidmotion._validate import as_array

__all__ = ["dcm_constraints", "is_rotation_matrix"]


def dcm_constraints(C):
    r"""The six constraint residuals of a direction cosine matrix.

    With :math:`\mathbf i_b, \mathbf j_b, \mathbf k_b` the rows of :math:`C` (the basis vectors
    of frame b written in frame a), the residuals are, in this order,

    .. math::

        r(C) = \begin{bmatrix} |\mathbf i_b|^2 - 1 & |\mathbf j_b|^2 - 1 & |\mathbf k_b|^2 - 1 &
        \mathbf i_b\cdot\mathbf j_b & \mathbf i_b\cdot\mathbf k_b & \mathbf j_b\cdot\mathbf k_b
        \end{bmatrix}^T

    the unit-length constraints, notes eq. (2.14), and the orthogonality constraints, notes
    eq. (2.15). They all vanish exactly when :math:`C C^T = E_3` (notes eq. 2.16): the first
    three are the diagonal entries of :math:`C C^T - E_3`, the last three its entries (1, 2),
    (1, 3) and (2, 3). They vanish for reflections too; see :func:`is_rotation_matrix`.

    Parameters
    ----------
    C : array-like, shape (..., 3, 3)
        Matrices to test, for example passive direction cosine matrices :math:`C_{ba}`
        (:math:`u_b = C_{ba} u_a`).

    Returns
    -------
    ndarray, shape (..., 6)
        The residuals, dimensionless.

    Raises
    ------
    TypeError
        If ``C`` does not hold real numbers.
    ValueError
        If ``C`` does not have shape (..., 3, 3) or holds NaN or infinite values.

    See Also
    --------
    is_rotation_matrix : the test built on these residuals and the determinant.

    Examples
    --------
    >>> dcm_constraints(np.eye(3))
    array([0., 0., 0., 0., 0., 0.])
    >>> dcm_constraints(2.0 * np.eye(3))
    array([3., 3., 3., 0., 0., 0.])
    >>> dcm_constraints([[1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    array([1., 0., 0., 1., 0., 0.])
    """
    C = as_array(C, "C", "dcm_constraints", (3, 3))
    out = np.empty(C.shape[:-2] + (6,))
    return _backend.run(_gen.dcm_constraints, C, out)


def is_rotation_matrix(C, atol=1e-9):
    r"""Whether matrices are direction cosine matrices between two right-handed frames.

    A matrix passes when its six constraint residuals (:func:`dcm_constraints`, notes
    eq. (2.14)–(2.15)) and the deviation of its determinant from one (notes eq. 2.19) are all at
    most ``atol`` in absolute value:

    .. math::

        \max_k |r_k(C)| \le \mathrm{atol}, \qquad |\det C - 1| \le \mathrm{atol}.

    The six constraints alone admit reflections (:math:`\det C = -1`, for example
    ``diag(1, 1, -1)``); the determinant test rejects them, so that only proper rotations pass,
    the matrices between frames of the same handedness.

    Parameters
    ----------
    C : array-like, shape (..., 3, 3)
        Matrices to test.
    atol : float, optional
        Absolute tolerance, dimensionless, applied to each residual and to
        :math:`\det C - 1`. To first order a row of length :math:`1 + \delta` gives a residual
        :math:`2\delta`, and two rows at an angle :math:`\pi/2 - \gamma` a residual
        :math:`\gamma` (radians). The default ``1e-9`` accepts the rounding error of float64
        products of many rotation matrices and rejects any visible departure from a rotation.
        ``atol=0`` demands exact constraints, which few float matrices other than permutations
        meet.

    Returns
    -------
    ndarray of bool, shape (...)
        True where ``C`` is a rotation matrix to within ``atol``; a numpy bool for a single
        matrix.

    Raises
    ------
    TypeError
        If ``C`` does not hold real numbers, or ``atol`` is not a real number.
    ValueError
        If ``C`` does not have shape (..., 3, 3) or holds NaN or infinite values, or ``atol`` is
        negative, NaN or infinite.

    See Also
    --------
    dcm_constraints : the six residuals.

    Examples
    --------
    >>> c, s = np.cos(0.3), np.sin(0.3)
    >>> bool(is_rotation_matrix([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]))
    True
    >>> bool(is_rotation_matrix(np.diag([1.0, 1.0, -1.0])))  # a reflection
    False
    >>> is_rotation_matrix([np.eye(3), 1.001 * np.eye(3)], atol=1e-2).tolist()
    [True, True]
    >>> is_rotation_matrix([np.eye(3), 1.001 * np.eye(3)]).tolist()
    [True, False]
    """
    C = as_array(C, "C", "is_rotation_matrix", (3, 3))
    if isinstance(atol, bool) or not isinstance(atol, numbers.Real):
        raise TypeError(
            f"is_rotation_matrix: argument 'atol' must be a real number, got {type(atol).__name__}")
    atol = float(atol)
    if not np.isfinite(atol) or atol < 0.0:
        raise ValueError(
            f"is_rotation_matrix: argument 'atol' must be finite and >= 0, got {atol!r}")
    batch = C.shape[:-2]
    r = _backend.run(_gen.dcm_constraints, C, np.empty(batch + (6,)))
    d = _backend.run(_gen.dcm_det, C, np.empty(batch))
    return np.all(np.abs(r) <= atol, axis=-1) & (np.abs(d - 1.0) <= atol)
