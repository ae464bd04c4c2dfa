"""Rotations as a Lie group: the Jacobians of SO(3) (book chapter "Rotations as a Lie group:
SO(3)").

Derived in ``book/lie_so3.ipynb``: the exponential map is ``rotation_matrix_from_rotvec``, its
logarithm ``rotvec_from_rotation_matrix``; here the left and right Jacobians of the
exponential map and their inverses, for rotation vectors ``phi`` (..., 3).

Convention (active rotations, ``R = exp(phi^)`` turns points): the left Jacobian satisfies
``exp((phi + d)^) ~ exp((J_l(phi) d)^) exp(phi^)`` and the right Jacobian
``exp((phi + d)^) ~ exp(phi^) exp((J_r(phi) d)^)``, to first order in ``d``.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import so3 as _gen
from rigidmotion._validate import as_array, own_errstate
from rigidmotion.numerics import SQUARES_MAX, norm_rows

__all__ = ["so3_left_jacobian", "so3_left_jacobian_inv", "so3_right_jacobian",
           "so3_right_jacobian_inv"]

#: Angles that the careful path gives to the kernel: 1e2 below the square root of its
#: guard's bound, so that the kernel's own theta^2 cannot exceed it.
_KERNEL_ANGLE_MAX = 1e-2 * float(np.sqrt(SQUARES_MAX))

_OVERFLOW = ("argument 'phi' has {count} item(s) whose inverse Jacobian overflows "
             "(an angle beyond the float64 range)")


def _axis_form(phi, out, side, inverse):
    """The careful path for angles beyond the kernels' guard: the axis form (book: so3-jl-axis).

    ``phi`` (n, 3) are rotation vectors with ``|phi| > 1e143`` (or an overflowing norm): with
    the unit axis ``u = phi / theta`` nothing is squared. ``side`` is +1 for the left
    Jacobian, -1 for the right one. Returns the count of results that overflow (only an
    inverse can: its ``phi^`` term has the size of theta).
    """
    theta = norm_rows(phi)
    finite = np.isfinite(theta)
    # |phi| overflows for a few items (components near 1.7e308): the axis of phi / 2, and
    # the angle infinite
    half = norm_rows(phi * 0.5)
    u = phi * 0.5 / half[:, None]
    U = np.zeros(phi.shape[:1] + (3, 3))
    U[:, 0, 1], U[:, 0, 2], U[:, 1, 2] = -u[:, 2], u[:, 1], -u[:, 0]
    U -= np.swapaxes(U, -1, -2)
    t = np.where(finite, theta, 1.0)
    if inverse:
        # J^-1 = E_3 -+ (theta / 2) U + (1 - (theta / 2) cot(theta / 2)) U^2
        p = -0.5 * theta
        with np.errstate(all="ignore"):
            q = 1.0 - 0.5 * t * np.cos(0.5 * t) / np.sin(0.5 * t)
    else:
        # J = E_3 +- (1 - cos theta) / theta U + (1 - sin theta / theta) U^2, whose
        # coefficients tend to 0 and 1 as theta grows (below 1e-143 from them here)
        p = np.where(finite, (1.0 - np.cos(t)) / t, 0.0)
        q = np.where(finite, 1.0 - np.sin(t) / t, 1.0)
    with np.errstate(all="ignore"):
        out[...] = np.eye(3) + (side * p)[:, None, None] * U + q[:, None, None] * (U @ U)
    ok = np.isfinite(out).all(axis=(-2, -1))
    if inverse:   # an infinite angle: the phi^ term is infinite
        ok &= finite
    bad = int(np.count_nonzero(~ok))
    return {_OVERFLOW: bad} if bad else None


def _jacobian(func, kernel, phi, out, side, inverse):
    phi = as_array(phi, "phi", func, (3,), finite=False)   # the guard checks NaN and inf
    out = _runner.check_out(out, phi.shape[:-1] + (3, 3), func)

    def careful(phi, out):
        # the items within the guard by the kernel (a margin of 1e2 below its bound), the
        # others by the axis form
        small = norm_rows(phi) <= _KERNEL_ANGLE_MAX
        problems = None
        if (~small).any():
            part = np.empty((int(np.count_nonzero(~small)), 3, 3))
            problems = _axis_form(phi[~small], part, side, inverse)
            out[~small] = part
        if small.any():
            part = np.empty((int(np.count_nonzero(small)), 3, 3))
            if _runner.attempt(kernel, phi[small], part):
                raise AssertionError(f"{func}: the kernel refused items within its guard")
            out[small] = part
        return problems

    # One pass: the norm, the guard |phi|^2 <= SQUARES_MAX and the closed form (or its
    # series below the switch) in one kernel. A refused batch is validated strictly (NaN
    # and infinity raise) and computed in the axis form, which squares nothing.
    return _runner.one_pass(func, kernel, {"phi": phi}, out, careful)


@own_errstate
def so3_left_jacobian(phi, *, out=None):
    r"""Left Jacobian :math:`J_l(\phi)` of the exponential map of SO(3)
    (book: so3-jl-def, so3-jl, so3-coef-a, so3-coef-c).

    .. math::

        J_l(\phi) = \sum_{n \ge 0} \frac{(\phi^\wedge)^n}{(n + 1)!}
        = E_3 + \frac{1 - \cos\theta}{\theta^2}\, \phi^\wedge
        + \frac{\theta - \sin\theta}{\theta^3}\, (\phi^\wedge)^2 ,
        \qquad \theta = \lVert \phi \rVert

    Convention: active rotations :math:`R = \exp(\phi^\wedge)`
    (``rotation_matrix_from_rotvec``, the Rodrigues formula of notes eq. (2.31)–(2.33)),
    :math:`\phi^\wedge` the cross-product matrix, and the
    left perturbation :math:`\exp((\phi + \delta)^\wedge) \approx
    \exp((J_l(\phi)\,\delta)^\wedge) \exp(\phi^\wedge)` to first order in :math:`\delta`.
    Below a switch point derived in the chapter each coefficient is its Taylor series, so
    the result is accurate to a few roundings at every angle, :math:`\theta = 0` included
    (where it is :math:`E_3`).

    Parameters
    ----------
    phi : array-like, shape (..., 3)
        Rotation vectors (axis times angle in radians), finite.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError. It may be an input.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :math:`J_l(\phi)`.

    Raises
    ------
    ValueError
        If ``phi`` is not of shape (..., 3) or holds NaN or infinite values.

    See Also
    --------
    so3_right_jacobian : :math:`J_r(\phi) = J_l(-\phi) = J_l(\phi)^\mathsf{T}`.
    so3_left_jacobian_inv : its inverse.

    Examples
    --------
    >>> so3_left_jacobian([0.0, 0.0, 0.0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])

    A quarter turn about z: :math:`a = 8/\pi^2`, :math:`b = (4\pi - 8)/\pi^3`, so the top
    left block is :math:`\tfrac{2}{\pi}` times a rotation by 45 degrees scaled by
    :math:`\sqrt2`:

    >>> J = so3_left_jacobian([0.0, 0.0, np.pi / 2])
    >>> (J * np.pi / 2).round(12) + 0.0
    array([[ 1.        , -1.        ,  0.        ],
           [ 1.        ,  1.        ,  0.        ],
           [ 0.        ,  0.        ,  1.57079633]])
    """
    return _jacobian("so3_left_jacobian", _gen.so3_left_jacobian, phi, out, 1.0, False)


@own_errstate
def so3_right_jacobian(phi, *, out=None):
    r"""Right Jacobian :math:`J_r(\phi)` of the exponential map of SO(3)
    (book: so3-jr, so3-coef-a, so3-coef-c).

    .. math::

        J_r(\phi) = J_l(-\phi) = J_l(\phi)^\mathsf{T}
        = E_3 - \frac{1 - \cos\theta}{\theta^2}\, \phi^\wedge
        + \frac{\theta - \sin\theta}{\theta^3}\, (\phi^\wedge)^2

    Convention: active rotations :math:`R = \exp(\phi^\wedge)` (the Rodrigues formula of
    notes eq. (2.31)–(2.33)) and the right perturbation
    :math:`\exp((\phi + \delta)^\wedge) \approx \exp(\phi^\wedge)
    \exp((J_r(\phi)\,\delta)^\wedge)` to first order in :math:`\delta`. Series below the
    derived switch points, as for :func:`so3_left_jacobian`.

    Parameters
    ----------
    phi : array-like, shape (..., 3)
        Rotation vectors (axis times angle in radians), finite.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError. It may be an input.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :math:`J_r(\phi)`.

    Raises
    ------
    ValueError
        If ``phi`` is not of shape (..., 3) or holds NaN or infinite values.

    See Also
    --------
    so3_left_jacobian : the left Jacobian, :math:`J_l(\phi) = \exp(\phi^\wedge) J_r(\phi)`.
    so3_right_jacobian_inv : its inverse.

    Examples
    --------
    >>> phi = np.array([0.3, -0.2, 0.9])
    >>> np.allclose(so3_right_jacobian(phi), so3_left_jacobian(phi).T)
    True
    >>> so3_right_jacobian(np.zeros((4, 2, 3))).shape
    (4, 2, 3, 3)
    """
    return _jacobian("so3_right_jacobian", _gen.so3_right_jacobian, phi, out, -1.0, False)


@own_errstate
def so3_left_jacobian_inv(phi, *, out=None):
    r"""Inverse :math:`J_l^{-1}(\phi)` of the left Jacobian of SO(3)
    (book: so3-jl-inv, so3-coef-c).

    .. math::

        J_l^{-1}(\phi) = E_3 - \tfrac12\, \phi^\wedge
        + \frac{1}{\theta^2}\Bigl(1 - \frac{\theta}{2}\cot\frac{\theta}{2}\Bigr)
          (\phi^\wedge)^2 , \qquad \theta = \lVert \phi \rVert

    Convention as for :func:`so3_left_jacobian` (the exponential map is the Rodrigues
    formula of notes eq. (2.31)–(2.33)); it is the matrix of the first-order
    Baker-Campbell-Hausdorff formula :math:`\log(\exp(\delta^\wedge)\exp(\phi^\wedge))
    \approx \phi + J_l^{-1}(\phi)\,\delta`. The coefficient of :math:`(\phi^\wedge)^2` has a
    pole at every non-zero multiple of :math:`2\pi`, where :math:`J_l` is singular: the
    result is finite for every finite float input of moderate size (no float is an exact
    multiple of :math:`2\pi`) but grows without bound near those angles, like
    :math:`1/|\theta - 2\pi k|`. Use angles in :math:`[0, \pi]` (those of
    ``rotvec_from_rotation_matrix``) for meaningful results.

    Parameters
    ----------
    phi : array-like, shape (..., 3)
        Rotation vectors (axis times angle in radians), finite.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError. It may be an input.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :math:`J_l^{-1}(\phi)`.

    Raises
    ------
    ValueError
        If ``phi`` is not of shape (..., 3), holds NaN or infinite values, or an item's
        result overflows (a norm of ``phi`` beyond the largest float, about 1.8e308).

    See Also
    --------
    so3_left_jacobian : its inverse.
    so3_right_jacobian_inv : :math:`J_r^{-1}(\phi) = J_l^{-1}(\phi)^\mathsf{T}`.

    Examples
    --------
    >>> phi = np.array([0.3, -0.2, 0.9])
    >>> np.allclose(so3_left_jacobian_inv(phi) @ so3_left_jacobian(phi), np.eye(3))
    True
    >>> so3_left_jacobian_inv([0.0, 0.0, 0.0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    return _jacobian("so3_left_jacobian_inv", _gen.so3_left_jacobian_inv, phi, out, 1.0, True)


@own_errstate
def so3_right_jacobian_inv(phi, *, out=None):
    r"""Inverse :math:`J_r^{-1}(\phi)` of the right Jacobian of SO(3)
    (book: so3-jr-inv, so3-coef-c).

    .. math::

        J_r^{-1}(\phi) = J_l^{-1}(\phi)^\mathsf{T} = E_3 + \tfrac12\, \phi^\wedge
        + \frac{1}{\theta^2}\Bigl(1 - \frac{\theta}{2}\cot\frac{\theta}{2}\Bigr)
          (\phi^\wedge)^2

    Convention as for :func:`so3_right_jacobian` (the exponential map is the Rodrigues
    formula of notes eq. (2.31)–(2.33)); the first-order Baker-Campbell-Hausdorff
    formula on the right, :math:`\log(\exp(\phi^\wedge)\exp(\delta^\wedge)) \approx \phi +
    J_r^{-1}(\phi)\,\delta`. Poles at non-zero multiples of :math:`2\pi` as for
    :func:`so3_left_jacobian_inv`.

    Parameters
    ----------
    phi : array-like, shape (..., 3)
        Rotation vectors (axis times angle in radians), finite.
    out : ndarray, shape (..., 3, 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError. It may be an input.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        :math:`J_r^{-1}(\phi)`.

    Raises
    ------
    ValueError
        If ``phi`` is not of shape (..., 3), holds NaN or infinite values, or an item's
        result overflows (a norm of ``phi`` beyond the largest float, about 1.8e308).

    See Also
    --------
    so3_right_jacobian : its inverse.
    so3_left_jacobian_inv : the left one, its transpose.

    Examples
    --------
    >>> phi = np.array([0.3, -0.2, 0.9])
    >>> np.allclose(so3_right_jacobian_inv(phi), so3_left_jacobian_inv(phi).T)
    True
    >>> so3_right_jacobian_inv([[np.nan, 0.0, 0.0]])
    Traceback (most recent call last):
    ...
    ValueError: so3_right_jacobian_inv: argument 'phi' contains NaN or infinite values
    """
    return _jacobian("so3_right_jacobian_inv", _gen.so3_right_jacobian_inv, phi, out, -1.0,
                     True)
