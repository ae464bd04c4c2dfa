r"""Poses as a Lie group: hat, vee, exp, log, adjoint and Jacobians of SE(3) (book chapter
"Poses as a Lie group: SE(3)").

Derived in ``book/lie_se3.ipynb`` (the book's own results, beyond the notes), from the
cross-product matrix (notes eq. 2.5), the Rodrigues formula (eq. 2.31–2.33) and the
homogeneous transforms (eq. 2.100–2.104).

Conventions
-----------
* A twist is ``xi = [rho, phi]``, **translation first** (Barfoot, Sophus, Solà): ``rho`` the
  translational part, ``phi`` the rotation vector. pytransform3d orders its exponential
  coordinates rotation first; swap the halves to compare.
* Matrices are active: ``T = [[R, t], [0, 1]]`` maps a point ``p`` to ``R p + t``.
* Left Jacobian: ``exp((xi + d)^) ~ exp((J_l(xi) d)^) exp(xi^)``; right Jacobian:
  ``exp((xi + d)^) ~ exp(xi^) exp((J_r(xi) d)^)``; adjoint:
  ``T exp(xi^) T^-1 = exp((Ad_T xi)^)``.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import se3 as _gen
from rigidmotion._validate import as_array, own_errstate
from rigidmotion.axis_angle import rotation_matrix_from_rotvec
from rigidmotion.dcm import ROTATION_ATOL, _check_atol, _require_rotation
from rigidmotion.euler_parameters import rotvec_from_rotation_matrix
from rigidmotion.numerics import exponent_of_largest, norm_rows, unit_rows
from rigidmotion.transforms import _check_options, _require_finite_result, _require_last_row

__all__ = ["TWIST_ATOL", "se3_adjoint", "se3_exp", "se3_hat", "se3_left_jacobian", "se3_log",
           "se3_right_jacobian", "se3_vee"]

#: Tolerance of :func:`se3_vee`'s check that a matrix is a twist matrix, relative to
#: ``max(1, largest |entry|)`` of each item.
TWIST_ATOL = 1e-6

#: The careful paths evaluate the generated kernels, with the translational part scaled by a
#: power of two, for angles up to this bound: there ``theta^6 |rho|^2`` (|rho| < 2 after the
#: scaling) stays far inside the kernels' guards (``SQUARES_MAX = 1e290``). Beyond it (an
#: angle not known to within 2 pi in float64) they use the unit-axis forms below, which have
#: no small-angle cancellation to fear.
_KERNEL_ANGLE_MAX = 1e40

_OVERFLOW = "the {what} overflows float64 (magnitude above ~1.8e308) in {{count}} item(s)"


def _hat3(v):
    """Cross-product matrices (n, 3, 3) of vectors (n, 3)."""
    z = np.zeros(v.shape[0])
    return np.stack([np.stack([z, -v[:, 2], v[:, 1]], -1), np.stack([v[:, 2], z, -v[:, 0]], -1),
                     np.stack([-v[:, 1], v[:, 0], z], -1)], -2)


def _half_angles(phi):
    """``h = |phi| / 2`` (overflow-free), ``sin h``, ``cos h`` and the unit axes of ``phi``."""
    h = norm_rows(phi * 0.5)
    axis, _ = unit_rows(phi)
    return h, np.sin(h), np.cos(h), axis


def _scaled_rho(xi):
    """``xi`` with its translational half scaled by a power of two (largest entry in [0.5, 1)),
    and the exponents that scale it back."""
    e = exponent_of_largest(xi[:, :3])
    scaled = xi.copy()
    scaled[:, :3] = np.ldexp(xi[:, :3], -e[:, None])
    return scaled, e


def _split(xi):
    """Items whose angle the kernels take (after scaling) and the others."""
    theta = norm_rows(xi[:, 3:])
    moderate = theta <= _KERNEL_ANGLE_MAX
    return np.flatnonzero(moderate), np.flatnonzero(~moderate)


def _kernel_on(kernel, xi, items, out):
    """The guarded ``kernel`` on ``xi[items]``, into ``out[items]``."""
    part = np.empty((items.size,) + out.shape[1:])
    failed = _runner.attempt(kernel, xi[items], part)
    assert not failed, "a scaled twist of moderate angle is inside the guard"
    out[items] = part


def _exp_carefully(xi, T):
    """The careful path of :func:`se3_exp` on one chunk: ``xi`` (n, 6) into ``T`` (n, 4, 4)."""
    scaled, e = _scaled_rho(xi)
    moderate, huge = _split(xi)
    if moderate.size:
        _kernel_on(_gen.se3_exp, scaled, moderate, T)
    if huge.size:
        rho, phi = scaled[huge, :3], xi[huge, 3:]
        h, sin_h, cos_h, axis = _half_angles(phi)
        b = sin_h * sin_h / h                       # (1 - cos theta) / theta
        c = 1.0 - sin_h * cos_h / h                 # 1 - sin theta / theta
        cross = np.cross(axis, rho)
        T[huge, :3, :3] = rotation_matrix_from_rotvec(phi)
        T[huge, :3, 3] = rho + b[:, None] * cross + c[:, None] * np.cross(axis, cross)
        T[huge, 3, :] = [0.0, 0.0, 0.0, 1.0]
    with np.errstate(over="ignore"):
        T[:, :3, 3] = np.ldexp(T[:, :3, 3], e[:, None])
    bad = int(np.count_nonzero(~np.isfinite(T[:, :3, 3]).all(axis=-1)))
    return {_OVERFLOW.format(what="translation V rho"): bad} if bad else None


def _left_jacobian_carefully(xi, J):
    """The careful path of the Jacobians on one chunk: ``xi`` (n, 6) into ``J`` (n, 6, 6)."""
    scaled, e = _scaled_rho(xi)
    moderate, huge = _split(xi)
    if moderate.size:
        _kernel_on(_gen.se3_left_jacobian, scaled, moderate, J)
    if huge.size:
        rho, phi = scaled[huge, :3], xi[huge, 3:]
        h, sin_h, cos_h, axis = _half_angles(phi)
        inv_theta = 0.5 / h
        b = sin_h * sin_h / h                       # (1 - cos theta) / theta
        c = 1.0 - sin_h * cos_h / h                 # 1 - sin theta / theta
        sinc_h = sin_h / h
        E, W = _hat3(axis), _hat3(rho)
        EE = E @ E
        block = np.eye(3) + b[:, None, None] * E + c[:, None, None] * EE
        EW, WE, EWE = E @ W, W @ E, E @ W @ E
        # Q of (se3-q) with phi = theta e: c1 theta, c1 theta^2, c2 theta^2 and c3 theta^3
        c1t, c1t2 = c * inv_theta, c
        c2t2 = 0.5 - 0.5 * sinc_h * sinc_h
        c3t3 = (2.0 + (1.0 - 2.0 * sin_h * sin_h) - 3.0 * sin_h * cos_h / h) * (0.5 * inv_theta)
        Q = (0.5 * W + c1t[:, None, None] * (EW + WE) + c1t2[:, None, None] * EWE
             + c2t2[:, None, None] * (EE @ W + W @ EE - 3.0 * EWE)
             + c3t3[:, None, None] * (EWE @ E + E @ EWE))
        J[huge] = 0.0
        J[huge, :3, :3] = J[huge, 3:, 3:] = block
        J[huge, :3, 3:] = Q
    with np.errstate(over="ignore"):
        J[:, :3, 3:] = np.ldexp(J[:, :3, 3:], e[:, None, None])
    bad = int(np.count_nonzero(~np.isfinite(J[:, :3, 3:]).all(axis=(-2, -1))))
    return {_OVERFLOW.format(what="block Q"): bad} if bad else None


def _log_carefully(phi, t, xi):
    """The careful path of :func:`se3_log` on one chunk: the translation scaled, as for exp."""
    e = exponent_of_largest(t)
    failed = _runner.attempt(_gen.se3_log_of, phi, np.ldexp(t, -e[:, None]), xi)
    assert not failed, "a rotation vector and a scaled translation are inside the guard"
    with np.errstate(over="ignore"):
        xi[:, :3] = np.ldexp(xi[:, :3], e[:, None])
    bad = int(np.count_nonzero(~np.isfinite(xi[:, :3]).all(axis=-1)))
    return {_OVERFLOW.format(what="translational part V^-1 t"): bad} if bad else None


@own_errstate
def se3_hat(xi, *, out=None):
    r"""The 4x4 twist matrix :math:`\xi^\wedge` of twists :math:`\xi = [\rho, \phi]`.

    .. math::

        \xi^\wedge = \begin{bmatrix} \phi^\wedge & \rho \\ 0^\mathsf{T} & 0 \end{bmatrix}

    (book: se3-hat). :math:`\phi^\wedge` is the cross-product matrix of notes (2.5). The
    twist is ordered **translation first**, ``xi = [rho, phi]``.

    Parameters
    ----------
    xi : array-like, shape (..., 6)
        Twists ``[rho, phi]``: translational part, then rotation vector.
    out : ndarray, shape (..., 4, 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        :math:`\xi^\wedge`, last row zero.

    Raises
    ------
    ValueError
        If ``xi`` is not of shape (..., 6) or holds NaN or infinite values.

    See Also
    --------
    se3_vee : the inverse.
    se3_exp : the pose of a twist.

    Examples
    --------
    >>> se3_hat([1.0, 2.0, 3.0, 0.0, 0.0, 0.5])
    array([[ 0. , -0.5,  0. ,  1. ],
           [ 0.5,  0. , -0. ,  2. ],
           [-0. ,  0. ,  0. ,  3. ],
           [ 0. ,  0. ,  0. ,  0. ]])
    """
    func = "se3_hat"
    xi = as_array(xi, "xi", func, (6,))
    out = _runner.check_out(out, xi.shape[:-1] + (4, 4), func)
    (xi,) = _runner.apart(out, xi)
    return _runner.call(_gen.se3_hat, xi, out)


@own_errstate
def se3_vee(X, *, out=None, atol=TWIST_ATOL):
    r"""The twist :math:`[\rho, \phi]` of 4x4 twist matrices, the inverse of :func:`se3_hat`.

    .. math::

        \begin{bmatrix} \phi^\wedge & \rho \\ 0^\mathsf{T} & 0 \end{bmatrix}^\vee
        = \begin{bmatrix} \rho \\ \phi \end{bmatrix}

    (book: se3-hat). :math:`\phi` is read from the skew-symmetric part of the upper-left
    block, :math:`\tfrac12(A - A^\mathsf{T})`, the vee of notes (2.5); the order is
    **translation first**.

    Parameters
    ----------
    X : array-like, shape (..., 4, 4)
        Twist matrices: last row zero, upper-left 3x3 block :math:`A` skew-symmetric. Both
        are checked: an item is refused if an entry of its last row or of
        :math:`A + A^\mathsf{T}` exceeds ``atol * max(1, m)`` in magnitude, where ``m`` is
        the largest magnitude of its entries (so the test is relative for large twists).
    out : ndarray, shape (..., 6), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.
    atol : float, default TWIST_ATOL (1e-6)
        The tolerance of the check, a real number with ``0 <= atol < 1``.

    Returns
    -------
    ndarray, shape (..., 6)
        The twists ``[rho, phi]``.

    Raises
    ------
    ValueError
        If ``X`` is not of shape (..., 4, 4), holds NaN or infinite values, or an item is not
        a twist matrix within ``atol`` (the message says how many).
    TypeError
        If ``atol`` is not a real number.

    See Also
    --------
    se3_hat : the inverse.
    se3_log : the twist of a pose.

    Examples
    --------
    >>> X = se3_hat([1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
    >>> se3_vee(X)
    array([1. , 2. , 3. , 0.1, 0.2, 0.3])
    >>> se3_vee(np.eye(4))
    Traceback (most recent call last):
    ...
    ValueError: se3_vee: argument 'X' must be a twist matrix (last row zero, upper-left 3x3
        block skew-symmetric, within atol=1e-06 times max(1, largest |entry|)); 1 item(s) are not
    """
    func = "se3_vee"
    atol = _check_atol(atol, func)
    X = as_array(X, "X", func, (4, 4))
    scale = np.maximum(1.0, np.max(np.abs(X), axis=(-2, -1)))
    A = X[..., :3, :3]
    off = np.maximum(np.max(np.abs(X[..., 3, :]), axis=-1),
                     np.max(np.abs(A + np.swapaxes(A, -1, -2)), axis=(-2, -1)))
    bad = int(np.count_nonzero(off > atol * scale))
    if bad:
        raise ValueError(f"{func}: argument 'X' must be a twist matrix (last row zero, "
                         f"upper-left 3x3 block skew-symmetric, within atol={atol:g} times "
                         f"max(1, largest |entry|)); {bad} item(s) are not")
    out = _runner.check_out(out, X.shape[:-2] + (6,), func)
    (X,) = _runner.apart(out, X)
    return _runner.call(_gen.se3_vee, X, out)


@own_errstate
def se3_exp(xi, *, out=None):
    r"""The pose :math:`T = \exp(\xi^\wedge)` of twists :math:`\xi = [\rho, \phi]`.

    .. math::

        \exp(\xi^\wedge) = \begin{bmatrix} R & V\rho \\ 0^\mathsf{T} & 1 \end{bmatrix},
        \quad R = I + \frac{\sin\theta}{\theta}\phi^\wedge
        + \frac{1 - \cos\theta}{\theta^2}(\phi^\wedge)^2, \quad
        V = I + \frac{1 - \cos\theta}{\theta^2}\phi^\wedge
        + \frac{\theta - \sin\theta}{\theta^3}(\phi^\wedge)^2

    with :math:`\theta = |\phi|` (book: se3-exp, se3-v), derived from the series of the matrix
    exponential; :math:`R` is the Rodrigues matrix of notes (2.31)–(2.33), the same as
    :func:`rigidmotion.rotation_matrix_from_rotvec`, and :math:`V` is the left Jacobian of
    SO(3). Each coefficient switches to its Taylor series below a switch point derived in
    the chapter, so the result is accurate at and near :math:`\theta = 0`. The twist is
    ordered **translation first**; the matrix is active (it maps :math:`p` to
    :math:`R p + V\rho`).

    Parameters
    ----------
    xi : array-like, shape (..., 6)
        Twists ``[rho, phi]``, any finite values.
    out : ndarray, shape (..., 4, 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        The poses :math:`T`, last row exactly ``[0, 0, 0, 1]``.

    Raises
    ------
    ValueError
        If ``xi`` is not of shape (..., 6), holds NaN or infinite values, or a translation
        :math:`V\rho` exceeds the float64 range.

    See Also
    --------
    se3_log : the inverse for rotation angles up to pi.
    se3_left_jacobian : its derivative.

    Examples
    --------
    A quarter turn about z with a translational part along x:

    >>> T = se3_exp([1.0, 0.0, 0.0, 0.0, 0.0, np.pi / 2])
    >>> T.round(8) + 0.0
    array([[ 0.        , -1.        ,  0.        ,  0.63661977],
           [ 1.        ,  0.        ,  0.        ,  0.63661977],
           [ 0.        ,  0.        ,  1.        ,  0.        ],
           [ 0.        ,  0.        ,  0.        ,  1.        ]])
    >>> se3_exp(np.zeros((2, 6))).shape
    (2, 4, 4)
    """
    func = "se3_exp"
    xi = as_array(xi, "xi", func, (6,), finite=False)   # the guarded kernel checks NaN and inf
    out = _runner.check_out(out, xi.shape[:-1] + (4, 4), func)
    return _runner.one_pass(func, _gen.se3_exp, {"xi": xi}, out, _exp_carefully)


def _validated_pose(T, func, check, atol):
    atol = _check_options(func, atol, check)
    T = as_array(T, "T", func, (4, 4))
    _require_last_row(T, "T", func, atol)
    if check:
        _require_rotation(T[..., :3, :3], func, "T", atol, "have as upper-left 3x3 block")
    return T


@own_errstate
def se3_log(T, *, out=None, check=True, atol=ROTATION_ATOL):
    r"""The twist :math:`\xi = \log T = [\rho, \phi]` of poses, rotation angle in :math:`[0, \pi]`.

    .. math::

        \phi = \log R, \qquad \rho = V^{-1} t, \qquad
        V^{-1} = I - \tfrac12\phi^\wedge + \frac{1}{\theta^2}
        \Big(1 - \frac{\theta}{2}\cot\frac{\theta}{2}\Big)(\phi^\wedge)^2

    (book: se3-vinv), the inverse of :func:`se3_exp` for :math:`T = [[R, t], [0, 1]]`
    (notes (2.102)). The rotation vector comes from
    :func:`rigidmotion.rotvec_from_rotation_matrix` (Shepperd's largest pivot), so it stays
    accurate near :math:`\theta = \pi` (where the trace loses half the digits); the
    coefficient of :math:`(\phi^\wedge)^2` switches to its series near 0. At
    :math:`\theta = \pi` both :math:`\phi` and :math:`-\phi` (with their :math:`\rho`) are
    logarithms; one of them is returned. The order is **translation first**.

    Parameters
    ----------
    T : array-like, shape (..., 4, 4)
        Poses: last row [0, 0, 0, 1] and a rotation as upper-left block, both checked as by
        :func:`rigidmotion.transform_inv`.
    out : ndarray, shape (..., 6), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.
    check : bool, default True
        Check that every upper-left block is a rotation (``max |R R^T - I| <= atol`` and
        ``det R > 0``). The last row is always checked.
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of both checks, a real number with ``0 <= atol < 1``.

    Returns
    -------
    ndarray, shape (..., 6)
        The twists ``[rho, phi]`` with :math:`|\phi| \le \pi`.

    Raises
    ------
    ValueError
        If ``T`` is not of shape (..., 4, 4), holds NaN or infinite values, its last row is
        not [0, 0, 0, 1] or (with ``check``) its block not a rotation within ``atol``, or
        :math:`\rho` exceeds the float64 range.
    TypeError
        If ``atol`` is not a real number or ``check`` not a bool.

    See Also
    --------
    se3_exp : the inverse.
    rigidmotion.rotvec_from_rotation_matrix : the rotational half.

    Examples
    --------
    >>> xi = np.array([1.0, -2.0, 0.5, 0.3, -0.2, 0.9])
    >>> np.allclose(se3_log(se3_exp(xi)), xi, rtol=0, atol=1e-15)
    True
    >>> se3_log(np.eye(4))
    array([0., 0., 0., 0., 0., 0.])
    """
    func = "se3_log"
    T = _validated_pose(T, func, check, atol)
    out = _runner.check_out(out, T.shape[:-2] + (6,), func)
    phi = rotvec_from_rotation_matrix(T[..., :3, :3], assume_valid=True)
    return _runner.one_pass(func, _gen.se3_log_of, {"phi": phi, "t": T[..., :3, 3]}, out,
                            _log_carefully)


@own_errstate
def se3_adjoint(T, *, out=None, check=True, atol=ROTATION_ATOL):
    r"""The 6x6 adjoint :math:`\mathrm{Ad}_T` of poses, for twists ordered :math:`[\rho, \phi]`.

    .. math::

        \mathrm{Ad}_T = \begin{bmatrix} R & t^\wedge R \\ 0 & R \end{bmatrix}, \qquad
        T\,\xi^\wedge\,T^{-1} = (\mathrm{Ad}_T\,\xi)^\wedge, \qquad
        T \exp(\xi^\wedge) T^{-1} = \exp((\mathrm{Ad}_T\,\xi)^\wedge)

    (book: se3-adjoint), derived with :math:`T^{-1}` of notes (2.104). It moves a twist from
    the frame of the right factor to that of the left one. The order is **translation
    first**; for pytransform3d's rotation-first order swap both the row and column halves.

    Parameters
    ----------
    T : array-like, shape (..., 4, 4)
        Poses: last row [0, 0, 0, 1] and a rotation as upper-left block.
    out : ndarray, shape (..., 6, 6), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.
    check : bool, default True
        Check that every upper-left block is a rotation (the last row is always checked).
    atol : float, default ROTATION_ATOL (1e-6)
        Absolute tolerance of both checks, a real number with ``0 <= atol < 1``.

    Returns
    -------
    ndarray, shape (..., 6, 6)
        :math:`\mathrm{Ad}_T`.

    Raises
    ------
    ValueError
        If ``T`` is not of shape (..., 4, 4), holds NaN or infinite values, fails a check, or
        an entry of :math:`t^\wedge R` overflows.
    TypeError
        If ``atol`` is not a real number or ``check`` not a bool.

    See Also
    --------
    se3_exp, se3_left_jacobian

    Examples
    --------
    >>> Ad = se3_adjoint(se3_exp([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]))
    >>> Ad[:3, 3:]
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  0.]])
    """
    func = "se3_adjoint"
    T = _validated_pose(T, func, check, atol)
    out = _runner.check_out(out, T.shape[:-2] + (6, 6), func)
    R, t = _runner.apart(out, T[..., :3, :3], T[..., :3, 3])
    with np.errstate(over="ignore", invalid="ignore"):   # checked just below
        _runner.call(_gen.se3_adjoint, R, t, out)
    _require_finite_result(out.reshape(out.shape[:-2] + (36,)), func, "the block t^ R")
    return out


@own_errstate
def se3_left_jacobian(xi, *, out=None):
    r"""The 6x6 left Jacobian :math:`J_l(\xi)` of the exponential of twists :math:`[\rho, \phi]`.

    .. math::

        J_l(\xi) = \sum_{n\ge0}\frac{(\mathrm{ad}_\xi)^n}{(n+1)!}
        = \begin{bmatrix} J & Q \\ 0 & J \end{bmatrix}, \qquad
        \exp((\xi + \delta)^\wedge) \approx \exp((J_l(\xi)\,\delta)^\wedge)\exp(\xi^\wedge)

    (book: se3-jl, se3-q): :math:`J` is the left Jacobian of SO(3) (the :math:`V` of
    :func:`se3_exp`, built on the Rodrigues coefficients of notes (2.31)–(2.33)), :math:`Q`
    Barfoot's block (*State Estimation for Robotics*, eq. 7.86), which the chapter derives by
    integration and finds equal to the published form. Every coefficient switches to its
    Taylor series below a derived switch point. The order is **translation first**.

    Parameters
    ----------
    xi : array-like, shape (..., 6)
        Twists ``[rho, phi]``, any finite values.
    out : ndarray, shape (..., 6, 6), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 6, 6)
        :math:`J_l(\xi)`.

    Raises
    ------
    ValueError
        If ``xi`` is not of shape (..., 6), holds NaN or infinite values, or an entry of
        :math:`Q` exceeds the float64 range.

    See Also
    --------
    se3_right_jacobian : :math:`J_r(\xi) = J_l(-\xi)`.

    Examples
    --------
    At zero the Jacobian is the identity; a pure translation gives :math:`Q = \rho^\wedge/2`:

    >>> J = se3_left_jacobian([2.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    >>> J[:3, 3:]
    array([[ 0.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """
    func = "se3_left_jacobian"
    xi = as_array(xi, "xi", func, (6,), finite=False)
    out = _runner.check_out(out, xi.shape[:-1] + (6, 6), func)
    return _runner.one_pass(func, _gen.se3_left_jacobian, {"xi": xi}, out,
                            _left_jacobian_carefully)


@own_errstate
def se3_right_jacobian(xi, *, out=None):
    r"""The 6x6 right Jacobian :math:`J_r(\xi) = J_l(-\xi)` of twists :math:`[\rho, \phi]`.

    .. math::

        J_r(\xi) = \mathrm{Ad}_{\exp(-\xi^\wedge)}\,J_l(\xi) = J_l(-\xi), \qquad
        \exp((\xi + \delta)^\wedge) \approx \exp(\xi^\wedge)\exp((J_r(\xi)\,\delta)^\wedge)

    (book: se3-jr, se3-q), with the blocks of :func:`se3_left_jacobian` (the SO(3) part on the
    Rodrigues coefficients of notes (2.31)–(2.33)). The order is **translation first**.

    Parameters
    ----------
    xi : array-like, shape (..., 6)
        Twists ``[rho, phi]``, any finite values.
    out : ndarray, shape (..., 6, 6), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 6, 6)
        :math:`J_r(\xi)`.

    Raises
    ------
    ValueError
        If ``xi`` is not of shape (..., 6), holds NaN or infinite values, or an entry of
        :math:`Q` exceeds the float64 range.

    See Also
    --------
    se3_left_jacobian

    Examples
    --------
    >>> xi = np.array([0.3, -0.1, 0.2, 0.5, 0.4, -0.6])
    >>> np.allclose(se3_right_jacobian(xi), se3_left_jacobian(-xi), rtol=0, atol=0)
    True
    """
    func = "se3_right_jacobian"
    xi = as_array(xi, "xi", func, (6,), finite=False)
    out = _runner.check_out(out, xi.shape[:-1] + (6, 6), func)
    return _runner.one_pass(func, _gen.se3_left_jacobian, {"xi": np.negative(xi)}, out,
                            _left_jacobian_carefully)
