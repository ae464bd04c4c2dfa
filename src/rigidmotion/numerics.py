"""Floating-point safety of the package, in one place: the bounds, the scaling, the norms.

Every closed form of the book squares or multiplies components. For a component near 1e-160
or 1e+160 a square under- or overflows although the result is representable, so the kernels
are *guarded* (see :mod:`rigidmotion.codegen`): a kernel refuses a batch in which a sum of
squares leaves the range :data:`SQUARES_MIN` .. :data:`SQUARES_MAX`, and the public function
then takes its careful path, which scales by powers of two (:func:`exponent_of_largest`,
exact) before it squares anything. The notebooks write their guards with these names, so the
range a guard tests and the range the runtime relies on are one number each.

Why these numbers. A sum of squares ``s >= 1e-280`` lies far above the smallest normal float
(2.2e-308): a component whose square underflows (below ~1.5e-154) is then below the rounding
of the sum (1e-280 * 2^-53 ~ 1e-296), so nothing is lost. ``s <= 1e290`` leaves a factor
1e18 below the largest float (1.8e308) for the sums and products that a kernel forms from it.
``PRODUCT_SQUARES_MAX`` bounds ``p.p`` and ``q.q`` of a quaternion product, whose components
are sums of four products of components, each at most ``sqrt(p.p q.q) <= 1e300``.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["DET_WINDOW", "PRODUCT_SQUARES_MAX", "SQUARES_MAX", "SQUARES_MIN", "X_AXIS",
           "exponent_of_largest", "norm_rows", "sum_of_squares", "unit_axes", "unit_rows"]

#: Smallest sum of squares that a guarded kernel accepts (see the module docstring).
SQUARES_MIN = 1e-280
#: Largest sum of squares that a guarded kernel accepts.
SQUARES_MAX = 1e290
#: Largest ``p.p`` (and ``q.q``) that the guarded quaternion product accepts.
PRODUCT_SQUARES_MAX = 1e300
#: The matrix conversions (``quat_from_dcm`` and the others) take a matrix with
#: ``|det C - 1| <= DET_WINDOW`` as it is, and divide any other matrix of positive determinant by
#: ``det(C)**(1/3)`` first. The same number bounds the determinant of the one-pass kernels of
#: ``book/euler_parameters.ipynb``.
DET_WINDOW = 2.0**-20
#: The axis returned where a rotation's axis is undefined (the identity), and put in place
#: of a zero axis that comes with a zero angle.
X_AXIS = np.array([1.0, 0.0, 0.0])
X_AXIS.flags.writeable = False

#: Error state of the scaled arithmetic below: the scaling is exact, and what overflows is
#: refused or reported by the caller.
_QUIET = {"all": "ignore"}


def exponent_of_largest(x: np.ndarray, axes=-1) -> np.ndarray:
    """The binary exponent ``e`` per item with its largest magnitude in [2^(e-1), 2^e).

    ``ldexp(x, -e)`` (exact: a power of two) then has its largest component in [0.5, 1), so
    that its squares and products can neither overflow nor underflow on the way to a
    representable result; ``ldexp(result, e)`` scales back with one rounding, and gives an
    infinity exactly where the true result exceeds the float64 range. 0 for an all-zero item.
    ``axes`` are the item's dimensions (``-1`` for vectors, ``(-2, -1)`` for matrices).
    """
    return np.frexp(np.max(np.abs(x), axis=axes))[1]


def sum_of_squares(x: np.ndarray) -> np.ndarray:
    """``((x_0^2 + x_1^2) + x_2^2) + ...`` of each row of ``x`` (n, k), summed in this order.

    The same order for one row as for a batch, so that an item gives the same bits alone and
    within a batch.
    """
    total = x[:, 0] * x[:, 0]
    for k in range(1, x.shape[1]):
        total += x[:, k] * x[:, k]
    return total


def _extreme(n2: np.ndarray) -> np.ndarray:
    return ~((n2 >= SQUARES_MIN) & (n2 <= SQUARES_MAX))


def norm_rows(x: np.ndarray) -> np.ndarray:
    """Euclidean norms of the rows of ``x`` (n, k), without overflow or underflow.

    ``sqrt`` of the sum of squares where it lies within [:data:`SQUARES_MIN`,
    :data:`SQUARES_MAX`]; for the other rows ``hypot``, which squares nothing (an infinity
    exactly where the norm exceeds the float64 range).
    """
    with np.errstate(**_QUIET):
        n2 = sum_of_squares(x)
        norm = np.sqrt(n2)
        extreme = _extreme(n2)
        if extreme.any():
            rows = x[extreme]
            total = np.abs(rows[:, 0])
            for k in range(1, x.shape[1]):
                total = np.hypot(total, rows[:, k])
            norm[extreme] = total
    return norm


def unit_rows(x: np.ndarray):
    """Rows of ``x`` (n, k) divided by their Euclidean norms, and the mask of zero rows.

    Returns ``(unit, zero)``; ``zero`` is None when no row is zero, otherwise the rows it marks
    are left as zeros in ``unit``. A row whose squared norm lies within [:data:`SQUARES_MIN`,
    :data:`SQUARES_MAX`] (all but extreme inputs) is divided by the square root of its sum of
    squares. Any other row is first scaled by the power of two of
    :func:`exponent_of_largest` (exact), so that the sum of squares can neither underflow nor
    overflow. A single row takes a plain-Python path with the same operations in the same
    order (numpy's per-call overhead dominates there).
    """
    with np.errstate(**_QUIET):
        if x.shape[0] == 1:
            return _unit_row(x)
        n2 = sum_of_squares(x)            # rows whose sum over- or underflows are redone below
        extreme = _extreme(n2)
        if not extreme.any():
            return x / np.sqrt(n2)[:, None], None
        items = np.flatnonzero(extreme)
        e = exponent_of_largest(x[items])
        scaled = np.ldexp(x[items], -e[:, None])
        n2[items] = sum_of_squares(scaled)
        zero_items = n2[items] == 0.0
        n2[items[zero_items]] = 1.0
        x = x.copy()
        x[items] = scaled
        zero = None
        if zero_items.any():
            zero = np.zeros(x.shape[0], dtype=bool)
            zero[items[zero_items]] = True
        return x / np.sqrt(n2)[:, None], zero


def _unit_row(x: np.ndarray):
    """:func:`unit_rows` of a single row, in plain Python with the same operations."""
    row = x[0].tolist()
    n2 = 0.0
    for k, c in enumerate(row):
        n2 = c * c if k == 0 else n2 + c * c
    if not SQUARES_MIN <= n2 <= SQUARES_MAX:
        e = math.frexp(max(map(abs, row)))[1]
        row = [math.ldexp(c, -e) for c in row]
        for k, c in enumerate(row):
            n2 = c * c if k == 0 else n2 + c * c
        if n2 == 0.0:
            return np.zeros_like(x), np.ones(1, dtype=bool)
    norm = math.sqrt(n2)
    return np.array([[c / norm for c in row]]), None


def unit_axes(axis: np.ndarray, angle: np.ndarray):
    """Unit axes of ``axis`` (n, 3), and how many are zero with a non-zero angle.

    A zero axis is accepted only with a zero angle (the rotation is then the identity whatever
    the axis) and is replaced by :data:`X_AXIS`. Returns ``(unit, 0)``, or ``(None, count)``
    if ``count`` axes are zero while their angles are not.
    """
    unit, zero = unit_rows(axis)
    if zero is not None:
        bad = int(np.count_nonzero(zero & (angle != 0.0)))
        if bad:
            return None, bad
        unit[zero] = X_AXIS
    return unit, 0
