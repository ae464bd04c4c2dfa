"""Unit quaternions as a Lie group (book chapter "Unit quaternions: exponential, logarithm,
interpolation and integration").

Derived in ``book/quaternion_lie.ipynb``; these are the book's own results, beyond the notes
(Solà 2017, Solà, Deray and Atchuthan 2018, Shoemake 1985).

Quaternions are Hamilton quaternions stored scalar first, ``[w, x, y, z]``, and describe
*active* rotations, as in :mod:`rigidmotion.quaternion_rotation`. The tangent vector of a
rotation is its **rotation vector** ``v = angle * axis``: ``quat_exp(v)`` is the quaternion of
the rotation that ``rotation_matrix_from_rotvec(v)`` describes, ``exp([0, v/2])``, and
``quat_log`` is its inverse with the angle in ``[0, pi]``.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import quaternion_lie as _gen
from rigidmotion._validate import as_array, batch_shape, own_errstate
from rigidmotion.numerics import exponent_of_largest, norm_rows, unit_rows

__all__ = ["quat_exp", "quat_integrate", "quat_log", "quat_slerp"]

_ZERO = "argument '{name}' has {{count}} item(s) with zero norm (it defines no rotation)"


def _scaled(q):
    """``q`` (n, 4) scaled by the power of two of its largest component (exact), so that
    ``q.q`` lies in [0.25, 4]; and how many items are zero."""
    e = exponent_of_largest(q)
    with np.errstate(all="ignore"):
        scaled = np.ldexp(q, -e[:, None])
    return scaled, int(np.count_nonzero(np.all(q == 0.0, axis=-1)))


@own_errstate
def quat_exp(v, *, out=None):
    r"""Unit quaternion of a rotation vector: :math:`\exp([0, \mathbf v/2])`.

    .. math::

        \operatorname{quat\_exp}(\mathbf v) = \exp\left(\left[0, \tfrac12 \mathbf v\right]\right)
        = \left[\cos\frac{\theta}{2},\ \frac{\sin(\theta/2)}{\theta}\,\mathbf v\right],
        \qquad \theta = \lVert \mathbf v \rVert

    (book: ql-exp-pure, ql-exp-rotvec); the half-angle quaternion of notes eq. (2.78).
    Convention: ``v`` is the rotation vector (unit axis
    times angle in radians) of an active, right-handed rotation, so that
    ``rotation_matrix_from_quat(quat_exp(v))`` equals ``rotation_matrix_from_rotvec(v)``
    (Solà's :math:`\operatorname{Exp}`; the half angle is inside the function). Below
    :math:`\theta = 0.022` the factor :math:`\sin(\theta/2)/\theta` is its Taylor series,
    with the switch derived in the chapter; a zero vector gives ``[1, 0, 0, 0]``. The
    result has ``w < 0`` for angles in :math:`(\pi, 3\pi)`: it is the exponential, not a
    chosen sign.

    Parameters
    ----------
    v : array-like, shape (..., 3)
        Rotation vectors, any finite length (beyond :math:`|\mathbf v|^2 = 10^{290}` the
        angle comes from an overflow-free norm).
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions ``[w, x, y, z]``, scalar first.

    Raises
    ------
    ValueError
        If ``v`` is not of shape (..., 3) or holds NaN or infinite values.

    See Also
    --------
    quat_log : the inverse map.
    rotation_matrix_from_rotvec : the same rotation as a matrix.

    Examples
    --------
    >>> quat_exp([0.0, 0.0, np.pi / 2])           # 90 degrees about z
    array([0.70710678, 0.        , 0.        , 0.70710678])
    >>> quat_exp([0.0, 0.0, 0.0])
    array([1., 0., 0., 0.])
    """
    func = "quat_exp"
    v = as_array(v, "v", func, (3,), finite=False)   # the guarded kernel checks NaN and inf
    out = _runner.check_out(out, v.shape[:-1] + (4,), func)
    return _runner.one_pass(func, _gen.quat_exp, {"v": v}, out, _exp_carefully)


def _exp_carefully(v, out):
    """The careful path of :func:`quat_exp` on one chunk: |v| without overflow."""
    half = 0.5 * norm_rows(v)
    huge = np.isinf(half)
    if huge.any():
        half[huge] = norm_rows(v[huge] * 0.5)
    axis, _ = unit_rows(v)          # a zero row stays zero: sin(0) times it is 0
    out[:, 0] = np.cos(half)
    out[:, 1:] = np.sin(half)[:, None] * axis
    return None


@own_errstate
def quat_log(q, *, out=None):
    r"""Rotation vector of a quaternion, angle in :math:`[0, \pi]`: the inverse of
    :func:`quat_exp`.

    .. math::

        \operatorname{quat\_log}(q) = \sigma\,
        \frac{2\operatorname{atan2}(\lVert \mathbf q_v \rVert, |w|)}{\lVert \mathbf q_v \rVert}
        \,\mathbf q_v , \qquad \sigma = \operatorname{sign} w \ (+1 \text{ at } w = 0)

    (book: ql-log); notes eq. (2.81)–(2.82) in the accurate form of
    :func:`axis_angle_from_quat`. ``q`` and ``-q`` are the same rotation and have the same
    logarithm:
    the sign :math:`\sigma` takes the one with ``w >= 0``, so the angle
    ``|quat_log(q)|`` lies in :math:`[0, \pi]`; at exactly :math:`\pi` (``w == 0``) the
    vectors :math:`\pm\pi e` are the same rotation and the one along the given vector part
    is returned. Near :math:`\theta = 0` the factor
    :math:`2\operatorname{atan2}(s, c)/s` is the series of :math:`2\arcsin(s)/s` below
    :math:`s = 0.0044`; atan2 (not arccos or arcsin) keeps the result accurate near
    :math:`\pi` too: to a few ulps at every angle.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]`` (scalar first). They need not be unit quaternions: the
        result depends only on the direction of ``q`` (a quaternion whose ``q.q`` lies
        outside :math:`[10^{-280}, 10^{290}]` is scaled by a power of two first). A zero
        quaternion is an error.
    out : ndarray, shape (..., 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3)
        Rotation vectors, of norm in :math:`[0, \pi]`.

    Raises
    ------
    ValueError
        If ``q`` is not of shape (..., 4), holds NaN or infinite values, or an item is the
        zero quaternion (the message gives their count).

    See Also
    --------
    quat_exp : the inverse map; ``quat_exp(quat_log(q))`` is ``q / |q|`` or its negative.
    axis_angle_from_quat : the same rotation as an axis and an angle.

    Examples
    --------
    >>> quat_log([np.cos(0.25), 0.0, 0.0, np.sin(0.25)]).round(15) + 0.0
    array([0. , 0. , 0.5])
    >>> quat_log([-np.cos(0.25), 0.0, 0.0, -np.sin(0.25)]).round(15) + 0.0
    array([0. , 0. , 0.5])
    >>> quat_log([0.0, 0.0, 0.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: quat_log: argument 'q' has 1 item(s) with zero norm (it defines no rotation)
    """
    func = "quat_log"
    q = as_array(q, "q", func, (4,), finite=False)
    out = _runner.check_out(out, q.shape[:-1] + (3,), func)
    return _runner.one_pass(func, _gen.quat_log, {"q": q}, out, _log_carefully)


def _log_carefully(q, out):
    """The careful path of :func:`quat_log`: ``q`` scaled by a power of two (exact)."""
    scaled, zero = _scaled(q)
    if zero:
        return {_ZERO.format(name="q"): zero}
    _runner.attempt(_gen.quat_log, scaled, out)
    return None


@own_errstate
def quat_slerp(q0, q1, t, *, out=None):
    r"""Spherical linear interpolation :math:`q_0 \exp(t \log(q_0^* q_1))`, shortest path.

    .. math::

        \operatorname{slerp}(q_0, q_1, t) = \frac{\sin((1-t)\Omega)}{\sin\Omega}\, q_0 +
        \frac{\sin(t\Omega)}{\sin\Omega}\, q_1 , \qquad
        \Omega = 2\operatorname{atan2}(\lVert q_0 - q_1 \rVert, \lVert q_0 + q_1 \rVert)

    (book: ql-slerp-def, ql-slerp-closed, ql-slerp-angle, ql-slerp-sinc), Shoemake (1985),
    with the product of notes eq. (2.58).
    Both inputs are normalised first. Shortest path: if :math:`q_0 \cdot q_1 < 0`, ``-q1``
    (the same rotation) is used, so that the rotation from ``q0`` turns by at most
    :math:`\pi` (as scipy's ``Slerp``); the result at ``t = 1`` is then ``-q1``. The
    coefficients are written with :math:`\operatorname{sinc}`, whose series is used for
    small arguments, so that nearly equal inputs interpolate without 0/0. ``t`` outside
    :math:`[0, 1]` extrapolates along the same great circle at the same rate (its rounding
    errors grow like :math:`|t|`, as those of :math:`t \log(q_0^* q_1)` do).

    Parameters
    ----------
    q0, q1 : array-like, shape (..., 4)
        Quaternions ``[w, x, y, z]`` (scalar first), not zero; normalised first.
    t : array-like, shape (...)
        Interpolation parameters: 0 gives ``q0 / |q0|``, 1 the rotation of ``q1``. The
        batch shapes of ``q0``, ``q1`` and ``t`` broadcast.
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4)
        Unit quaternions.

    Raises
    ------
    ValueError
        If ``q0`` or ``q1`` is not of shape (..., 4), a value is NaN or infinite, the batch
        shapes do not broadcast, or an item of ``q0`` or ``q1`` is zero. A ``t`` beyond
        1e145 in magnitude is reduced modulo the period :math:`2\pi/\Omega` first.

    See Also
    --------
    quat_exp, quat_log

    Examples
    --------
    >>> q1 = [np.cos(0.5), 0.0, 0.0, np.sin(0.5)]          # 1 rad about z
    >>> quat_slerp([1.0, 0.0, 0.0, 0.0], q1, 0.5)        # half way: 0.5 rad about z
    array([0.96891242, 0.        , 0.        , 0.24740396])
    >>> quat_slerp([1.0, 0.0, 0.0, 0.0], q1, [0.0, 1.0])
    array([[1.        , 0.        , 0.        , 0.        ],
           [0.87758256, 0.        , 0.        , 0.47942554]])
    """
    func = "quat_slerp"
    q0 = as_array(q0, "q0", func, (4,), finite=False)
    q1 = as_array(q1, "q1", func, (4,), finite=False)
    t = as_array(t, "t", func, (), finite=False)
    shape = batch_shape(func, q0=(q0, 1), q1=(q1, 1), t=(t, 0))
    out = _runner.check_out(out, shape + (4,), func)
    return _runner.one_pass(func, _gen.quat_slerp, {"q0": q0, "q1": q1, "t": t}, out,
                            _slerp_carefully)


def _slerp_carefully(q0, q1, t, out):
    """The careful path of :func:`quat_slerp`: both quaternions scaled by powers of two, and
    a ``t`` beyond the guard (``t * t > SQUARES_MAX``) reduced modulo the period
    ``2 pi / Omega`` of the closed form (exactly, by ``fmod``), so that ``t Omega`` cannot
    overflow."""
    s0, zero0 = _scaled(q0)
    s1, zero1 = _scaled(q1)
    if zero0 or zero1:
        return {_ZERO.format(name="q0"): zero0, _ZERO.format(name="q1"): zero1}
    t = np.array(t)
    large = np.abs(t) > 1e145
    if large.any():
        a = s0[large] / np.linalg.norm(s0[large], axis=-1, keepdims=True)
        b = s1[large] / np.linalg.norm(s1[large], axis=-1, keepdims=True)
        b *= np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -1.0, 1.0)
        omega = 2 * np.arctan2(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
        with np.errstate(divide="ignore"):
            period = 2 * np.pi / omega   # Omega = 0: any t gives q0; take t = 0
        t[large] = np.where(np.isfinite(period), np.fmod(t[large], period), 0.0)
    _runner.attempt(_gen.quat_slerp, s0, s1, t, out)
    return None


@own_errstate
def quat_integrate(q, omega, dt, *, out=None):
    r"""One step of a constant body-frame angular velocity: :math:`q \operatorname{quat\_exp}(
    \boldsymbol\omega\,\delta t)`.

    .. math::

        q(t + \delta t) = q(t)\, \left[\cos\frac{\theta}{2},\
        \frac{\sin(\theta/2)}{\theta}\,\boldsymbol\omega\,\delta t\right], \qquad
        \theta = \lVert \boldsymbol\omega \rVert\, \delta t

    (book: ql-kinematics, ql-integrate-exact), with the right-multiplication matrix of
    notes eq. (2.60). Convention: ``q`` maps body coordinates to
    world coordinates (:math:`a_w = q\, a_b\, q^*`) and ``omega`` is the angular velocity
    in the **body** frame (as a gyroscope measures it), so the step multiplies from the
    right and solves :math:`\dot q = \frac12 q [0, \boldsymbol\omega]` exactly for a constant
    ``omega``. For a world-frame angular velocity use ``quat_mul(quat_exp(omega * dt), q)``.
    The first-order formula :math:`q [1, \boldsymbol\omega\delta t/2]` (normalised) errs by
    the angle :math:`\theta^3/12 + O(\theta^5)` per step (book: ql-first-order-error).

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Orientations ``[w, x, y, z]``, scalar first; not normalised (the result has the norm
        of ``q``).
    omega : array-like, shape (..., 3)
        Body-frame angular velocities, rad per unit time.
    dt : array-like, shape (...)
        Time steps (any sign). The batch shapes of ``q``, ``omega`` and ``dt`` broadcast.
    out : ndarray, shape (..., 4), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 4)
        The orientations after the step.

    Raises
    ------
    ValueError
        If an argument has the wrong shape, a value is NaN or infinite, the batch shapes do
        not broadcast, ``omega * dt`` overflows, or a component of the product exceeds the
        float64 range.

    See Also
    --------
    quat_exp, quat_mul

    Examples
    --------
    >>> q = quat_integrate([1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 2.0], 0.25)   # 0.5 rad about z
    >>> q
    array([0.96891242, 0.        , 0.        , 0.24740396])
    >>> quat_integrate(q, [0.0, 0.0, 2.0], [0.25, 0.5]).shape
    (2, 4)
    """
    func = "quat_integrate"
    q = as_array(q, "q", func, (4,), finite=False)
    omega = as_array(omega, "omega", func, (3,), finite=False)
    dt = as_array(dt, "dt", func, (), finite=False)
    shape = batch_shape(func, q=(q, 1), omega=(omega, 1), dt=(dt, 0))
    out = _runner.check_out(out, shape + (4,), func)
    return _runner.one_pass(func, _gen.quat_integrate, {"q": q, "omega": omega, "dt": dt},
                            out, _integrate_carefully)


def _integrate_carefully(q, omega, dt, out):
    """The careful path of :func:`quat_integrate`: the step's rotation vector in numpy, its
    quaternion by :func:`quat_exp` and the product by :func:`quat_mul` (both careful)."""
    from rigidmotion.quaternion import quat_mul

    with np.errstate(all="ignore"):
        phi = omega * dt[:, None]
    bad = int(np.count_nonzero(~np.isfinite(phi).all(axis=-1)))
    if bad:
        return {"omega * dt overflows in {count} item(s): the rotation vector of the step "
                "exceeds the float64 range": bad}
    # q scaled by a power of two (exact): the product with a unit quaternion cannot overflow
    e = exponent_of_largest(q)[:, None]
    with np.errstate(all="ignore"):
        quat_mul(np.ldexp(q, -e), quat_exp(phi), out=out)
        np.ldexp(out, e, out=out)
    return {"the step overflows in {count} item(s): a component of q quat_exp(omega dt) "
            "exceeds the float64 range (about 1.8e308)":
            int(np.count_nonzero(~np.isfinite(out).all(axis=-1)))}
