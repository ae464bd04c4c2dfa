"""Direction cosine matrices (book chapter "Direction cosine matrices").

Derived in ``book/dcm.ipynb`` from notes §2.2, eq. (2.12)–(2.20).
"""

from __future__ import annotations

import numbers

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import dcm as _gen
from rigidmotion._validate import as_array, own_errstate
from rigidmotion.numerics import DET_WINDOW, exponent_of_largest

__all__ = ["ROTATION_ATOL", "dcm_constraints", "is_rotation_matrix"]

#: The one tolerance of the package's rotation checks (:func:`is_rotation_matrix`,
#: :func:`rigidmotion.euler.euler_from_dcm`, :func:`rigidmotion.transforms.transform`,
#: :func:`rigidmotion.transforms.transform_inv`): the largest accepted absolute value of the six
#: constraint residuals of notes eq. (2.14)-(2.15). A rotation matrix that went through
#: thousands of float64 products drifts from orthonormality by about 1e-13, and one stored with
#: six or seven significant digits by about 1e-7; both pass. A matrix that visibly scales,
#: shears or reflects (entries off by 1e-5 or more, or a negative determinant) does not.
ROTATION_ATOL = 1e-6

#: Entries above this magnitude always take the rescaling path of the matrix conversions.
_LARGE_ENTRY = 2.0**64



@own_errstate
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
        If ``C`` does not have shape (..., 3, 3), holds NaN or infinite values, or a residual
        is too large for float64 (an entry above about 1.3e154 in magnitude); such a matrix is
        far from orthonormal, which :func:`is_rotation_matrix` reports without overflow.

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
    with np.errstate(over="ignore", invalid="ignore"):   # checked just below
        _runner.call(_gen.dcm_constraints, C, out)
    if not np.isfinite(out).all():
        count = int(np.count_nonzero(~np.isfinite(out).all(axis=-1)))
        raise ValueError(f"dcm_constraints: argument 'C' has {count} item(s) whose residuals "
                         "overflow float64 (entries above about 1.3e154 in magnitude)")
    return out


def _check_atol(atol, func: str) -> float:
    """``atol`` as a float, or TypeError/ValueError naming ``func`` and ``'atol'``.

    A tolerance must be a real scalar with ``0 <= atol < 1``: a tolerance of 1 or more would
    accept the zero matrix as orthonormal (its residuals are -1) and a last row
    ``[0, 0, 0, 0]`` as ``[0, 0, 0, 1]``.
    """
    if isinstance(atol, (bool, np.bool_)) or not isinstance(atol, numbers.Real):
        raise TypeError(f"{func}: argument 'atol' must be a real number, got "
                        f"{type(atol).__name__}")
    value = float(atol)
    if not (0.0 <= value < 1.0):   # also false for NaN
        raise ValueError(f"{func}: argument 'atol' must be finite and >= 0 (and < 1), "
                         f"got {value!r}")
    return value


def _rotation_test(C: np.ndarray, atol: float):
    """The rotation test of finite matrices ``C`` (..., 3, 3): ``(passed, residual)``.

    ``passed`` holds where every constraint residual (:func:`dcm_constraints`) is at most
    ``atol`` in absolute value and the determinant (notes eq. 2.18) is positive; ``residual``
    is the largest absolute residual of each item. Scale-safe: an item with an entry above 2
    in magnitude has a row whose residual (a sum of squares less 1) exceeds 3 > ``atol``, or
    is infinite, so it fails whatever overflows in it, and its ``residual`` is reported as
    ``inf``; tiny entries only underflow towards residuals of -1, which fail too. The entries
    are searched for such items only when some item has failed, so that a batch of rotations
    costs the two kernels alone.
    """
    batch = C.shape[:-2]
    if C.size == 0:
        return np.ones(batch, dtype=bool), np.zeros(batch)
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        r = _runner.call(_gen.dcm_constraints, C, np.empty(batch + (6,)))
        d = _runner.call(_gen.dcm_det, C, np.empty(batch))
    residual = np.max(np.abs(r, out=r), axis=-1)
    passed = (residual <= atol) & (d > 0.0)
    if not passed.all():
        big = np.max(np.abs(C), axis=(-2, -1)) > 2.0
        residual = np.where(big, np.inf, residual)
    return passed, residual


def _require_rotation(C: np.ndarray, func: str, name: str, atol: float = ROTATION_ATOL,
                      what: str = "be") -> None:
    """Raise ValueError naming ``func`` and ``name`` unless every item of ``C`` is a rotation.

    The test of :func:`is_rotation_matrix` with tolerance ``atol``; ``what`` completes the
    message ("be", "have as upper-left 3x3 block").
    """
    passed, residual = _rotation_test(C, atol)
    if not passed.all():
        failed = ~passed
        count = int(np.count_nonzero(failed))
        worst = float(np.max(residual[failed])) if np.ndim(residual) else float(residual)
        raise ValueError(
            f"{func}: argument '{name}' must {what} a rotation matrix (orthonormal within "
            f"atol={atol:g}, determinant > 0); {count} item(s) are not: largest constraint "
            f"residual {worst:.3g}" + (" (with det <= 0 where smaller)" if worst <= atol
                                       else ""))


def _normalised_for_conversion(M: np.ndarray, check: bool):
    """Matrices ``M`` (n, 3, 3), finite, prepared for a matrix-to-rotation conversion.

    Returns ``(P, bad)``. Items with ``|det M - 1| <= DET_WINDOW`` and entries at most
    ``2**64`` are left as they are (``P`` is ``M`` itself if all are). Every other item is
    scaled by the power of two ``2**-e`` of its largest entry (exactly, so that neither its
    determinant nor anything after can overflow or underflow), its determinant ``d`` taken,
    and divided by ``d**(1/3)``: the result has determinant 1 to rounding and, for a positive
    multiple ``s R`` of a rotation, is ``R`` to rounding.

    ``bad`` counts the items with ``d <= 0`` (a reflection, a singular matrix, or one whose
    determinant is below about ``1e-308`` times the cube of its largest entry). With ``check``
    the caller raises for them; without it they are divided by ``|d|**(1/3)`` (or only
    scaled, where ``d == 0``) and converted like any other matrix.
    """
    n = M.shape[0]
    if not n:
        return M, 0
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        d = _runner.call(_gen.dcm_det, M, np.empty(n))
        far = ~(np.abs(d - 1.0) <= DET_WINDOW)
    items = np.flatnonzero(far | (np.max(np.abs(M), axis=(-2, -1)) > _LARGE_ENTRY))
    if not items.size:
        return M, 0
    sub = M[items]
    e = exponent_of_largest(sub, axes=(-2, -1))   # largest = f 2**e, 0.5 <= f < 1
    with np.errstate(under="ignore"):
        S = np.ldexp(sub, -e[:, None, None])
        dS = _runner.call(_gen.dcm_det, S, np.empty(items.size))   # |dS| <= 6
    bad = int(np.count_nonzero(~(dS > 0.0)))
    if bad and check:
        return None, bad
    scale = np.cbrt(np.abs(dS))
    scale[scale == 0.0] = 1.0
    P = M.copy()
    P[items] = S / scale[:, None, None]
    return P, 0


def _not_a_rotation(name: str) -> str:
    """The problem (see :mod:`rigidmotion._runner`) of a matrix with ``det <= 0``."""
    return (f"argument '{name}' has {{count}} item(s) with determinant <= 0 (a reflection or a "
            "singular matrix is not a rotation; a determinant below ~1e-308 times the cube of "
            "the largest entry counts as 0)")


@own_errstate
def is_rotation_matrix(C, atol=ROTATION_ATOL):
    r"""Whether matrices are direction cosine matrices between two right-handed frames.

    A matrix passes when its six constraint residuals (:func:`dcm_constraints`, notes
    eq. (2.14)–(2.15)) are all at most ``atol`` in absolute value and its determinant (notes
    eq. 2.18–2.19) is positive:

    .. math::

        \max_k |r_k(C)| \le \mathrm{atol}, \qquad \det C > 0.

    The six constraints alone admit reflections (:math:`\det C = -1`, for example
    ``diag(1, 1, -1)``); once they hold, :math:`\det C` is close to :math:`+1` or to
    :math:`-1`, and its sign rejects the reflections, so that only proper rotations pass, the
    matrices between frames of the same handedness. This is the one rotation test of the
    package: :func:`rigidmotion.euler.euler_from_dcm`, :func:`rigidmotion.transforms.transform`
    and :func:`rigidmotion.transforms.transform_inv` apply it with the same default tolerance,
    :data:`ROTATION_ATOL`.

    The test is scale-safe: a matrix with an entry larger than 2 in magnitude (for which a
    row residual exceeds 3, more than any allowed ``atol``) fails without being evaluated, so
    that ``1e308 * np.eye(3)`` is simply not a rotation, and nothing overflows.

    Parameters
    ----------
    C : array-like, shape (..., 3, 3)
        Matrices to test.
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of each residual, dimensionless, ``0 <= atol < 1``. To first order
        a row of length :math:`1 + \delta` gives a residual :math:`2\delta`, and two rows at
        an angle :math:`\pi/2 - \gamma` a residual :math:`\gamma` (radians). The default
        accepts the rounding error of float64 products of many rotation matrices and of
        matrices stored with seven significant digits, and rejects any visible departure from
        a rotation. ``atol=0`` demands exact constraints, which few float matrices other than
        permutations meet.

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
        negative, NaN, infinite or at least 1.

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
    >>> bool(is_rotation_matrix(1e308 * np.eye(3)))
    False
    """
    C = as_array(C, "C", "is_rotation_matrix", (3, 3))
    atol = _check_atol(atol, "is_rotation_matrix")
    passed, _ = _rotation_test(C, atol)
    return passed
