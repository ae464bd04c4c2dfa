"""Rotation by quaternions (book chapter "Rotation by quaternions").

Derived in ``book/quaternion_rotation.ipynb`` from notes §2.5.3, eq. (2.72)–(2.82) and
theorem 2.7, with the proofs of chapter 3, §3.1–3.2.

Quaternions are Hamilton quaternions stored scalar first, ``[w, x, y, z]``. The rotations are
*active*: ``quat_rotate(q, v)`` turns the vector ``v`` within one frame, right-handed about the
axis of ``q``, exactly as the rotation matrix ``rotation_matrix_from_axis_angle`` does.

Finite inputs of any magnitude: every finite input, from the smallest subnormal number to the
largest float, gives a finite result correct to a few units in the last place relative to the
norm of the result (a result that underflows rounds to the nearest subnormal number or zero),
or a ValueError whose message starts with the function's name: for a zero quaternion or a
zero axis with a non-zero angle, and where a component of a rotated vector exceeds the float64
range. Quaternions, axes and vectors of extreme magnitude are scaled by powers of two (exact)
before anything is squared.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import quaternion_rotation as _gen
from rigidmotion._validate import as_array, batch_shape, own_errstate, require_nonzero
from rigidmotion.numerics import X_AXIS, exponent_of_largest, unit_axes, unit_rows

__all__ = ["axis_angle_from_quat", "quat_from_axis_angle", "quat_rotate"]

_ZERO_Q = "argument 'q' has {count} item(s) with zero norm (it defines no rotation)"
_OVERFLOW = ("the rotated vector overflows in {count} item(s): a component of the rotation of "
             "argument 'v' exceeds the float64 range (about 1.8e308)")


@own_errstate
def quat_from_axis_angle(axis, angle):
    r"""Unit quaternion of the rotation by ``angle`` about ``axis`` (theorem 2.7).

    .. math::

        q = \left[\cos\frac{\Phi}{2},\ \sin\frac{\Phi}{2}\,e\right]
          = \cos\frac{\Phi}{2} + \sin\frac{\Phi}{2}\,(e_x i + e_y j + e_z k)

    Notes eq. (2.78). The half angle is what makes the two-sided product
    :math:`b = q a q^*` turn the vector :math:`a` by the whole angle :math:`\Phi`
    (notes eq. 2.79). The rotation is active and right-handed about ``axis``. ``q`` and
    ``-q`` describe the same rotation; this function returns the form of (2.78) as it is, so
    ``w < 0`` for angles in :math:`(\pi, 3\pi)` (mod :math:`4\pi`).

    Parameters
    ----------
    axis : array-like, shape (..., 3)
        Rotation axis :math:`e`. It need not be a unit vector: it is normalised first. A zero
        axis is allowed only with a zero angle, and then gives the identity ``[1, 0, 0, 0]``.
    angle : array-like, shape (...)
        Rotation angle :math:`\Phi` in radians, any real value.

    Returns
    -------
    ndarray, shape (..., 4)
        ``[w, x, y, z]`` (scalar first), of unit norm; ``...`` is the broadcast of the batch
        shapes of ``axis`` and ``angle``.

    Raises
    ------
    ValueError
        If ``axis`` is not of shape (..., 3), the batch shapes do not broadcast, a value is
        NaN or infinite, or an axis is zero while its angle is not. Any other finite input
        (an axis of any length, an angle of any size) gives a unit quaternion, to a few ulps.

    See Also
    --------
    axis_angle_from_quat : the inverse map.
    quat_rotate : rotate vectors by the quaternion.

    Examples
    --------
    >>> quat_from_axis_angle([0.0, 0.0, 2.0], np.pi)
    array([6.123234e-17, 0.000000e+00, 0.000000e+00, 1.000000e+00])
    >>> quat_from_axis_angle([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]], 0.0)
    array([[1., 0., 0., 0.],
           [1., 0., 0., 0.]])
    """
    func = "quat_from_axis_angle"
    axis = as_array(axis, "axis", func, (3,))
    angle = as_array(angle, "angle", func, ())
    shape = batch_shape(func, axis=(axis, 1), angle=(angle, 0))
    out = np.empty(shape + (4,))
    # A zero axis comes only with a zero angle, where sin(angle/2) = 0 makes any axis give the
    # identity; unit_axes puts [1, 0, 0] in its place.
    return _runner.chunked(func, {"axis": (axis, 1), "angle": (angle, 0)}, (out, 1),
                           _quat_of_axis_angle)


def _quat_of_axis_angle(axis, angle, out):
    """The careful path of :func:`quat_from_axis_angle` on one chunk: unit axes, then q."""
    unit, bad = unit_axes(axis, angle)
    if bad:
        return {"argument 'axis' has {count} item(s) with zero norm and a non-zero angle": bad}
    _runner.call(_gen.quat_from_axis_angle, unit, angle, out)
    return None


@own_errstate
def axis_angle_from_quat(q):
    r"""Euler axis and angle of the rotation described by a quaternion, angle in :math:`[0, \pi]`.

    .. math::

        \Phi = 2\,\operatorname{atan2}\!\left(\lVert \mathbf{q}_v \rVert,\ w\right), \qquad
        e = \frac{\mathbf{q}_v}{\lVert \mathbf{q}_v \rVert}
        \qquad (q = [w, \mathbf{q}_v],\ w \ge 0)

    The notes give :math:`\Phi/2 = \cos^{-1} q_0` and
    :math:`e = \mathbf{q}/\sin(\cos^{-1} q_0)` (eq. (2.81)–(2.82)). They are the same map for a unit
    quaternion, but near :math:`\Phi = 0` the :math:`\cos^{-1}` form has a relative error of
    about :math:`4\delta/\Phi^2` for a rounding error :math:`\delta` in :math:`q_0` (at
    :math:`\Phi = 10^{-8}` it returns exactly 0 and its axis formula divides by zero); the
    ``atan2`` form used here is accurate to a few ulp for every angle. ``q`` and ``-q`` are the
    same rotation, so ``q`` is first flipped to ``w >= 0``, which puts the angle in
    :math:`[0, \pi]`.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternion ``[w, x, y, z]`` (scalar first). It need not be a unit quaternion: it is
        normalised first (the result depends only on the direction of ``q``). It must not be
        zero.

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit rotation axis. Where the rotation is the identity (vector part exactly zero) the
        axis is undefined and ``[1, 0, 0]`` is returned. At an angle of exactly :math:`\pi`
        (``w == 0``) the axes :math:`e` and :math:`-e` give the same rotation; the one returned
        is the vector part of ``q`` as given.
    angle : ndarray, shape (...)
        Rotation angle in :math:`[0, \pi]`, radians.

    Raises
    ------
    ValueError
        If ``q`` is not of shape (..., 4), holds NaN or infinite values, or is zero. Any other
        finite quaternion, of any length, gives a unit axis and the angle to a few ulps.

    See Also
    --------
    quat_from_axis_angle : the inverse map.

    Examples
    --------
    >>> axis, angle = axis_angle_from_quat([np.cos(0.25), 0.0, 0.0, np.sin(0.25)])
    >>> axis, round(float(angle), 15)
    (array([0., 0., 1.]), 0.5)

    ``-q`` gives the same rotation, with the angle still in :math:`[0, \pi]`:

    >>> axis, angle = axis_angle_from_quat([-np.cos(0.25), 0.0, 0.0, -np.sin(0.25)])
    >>> axis + 0.0, round(float(angle), 15)
    (array([0., 0., 1.]), 0.5)
    >>> axis_angle_from_quat([2.0, 0.0, 0.0, 0.0])
    (array([1., 0., 0.]), array(0.))
    """
    func = "axis_angle_from_quat"
    q = as_array(q, "q", func, (4,))
    require_nonzero(np.max(np.abs(q), axis=-1), "q", func, "zero norm (it defines no rotation)")
    q = np.where(q[..., :1] < 0.0, -q, q)  # q and -q are one rotation: choose w >= 0
    identity = np.all(q[..., 1:] == 0.0, axis=-1)
    # Both outputs are invariant under q -> lambda q (lambda > 0). q is not normalised first
    # (that would round a vector part below 1e-308 |q| to zero and lose the axis): it is
    # scaled by the power of two that brings the largest component of its vector part into
    # [0.5, 1) (of w at the identity), exactly, so that the norm in the kernel neither
    # underflows nor overflows. Where w / |q_v| exceeds the float range, the scaled w is
    # +inf: the angle is then below 2^-1022, where atan2(|q_v|, w) = |q_v| / w, computed
    # below with both scaled.
    largest = np.max(np.abs(q[..., 1:]), axis=-1)
    _, exponent = np.frexp(np.where(identity, q[..., 0], largest))
    w = q[..., 0]
    with np.errstate(all="ignore"):  # a scaled w may overflow (see above) or underflow
        q = np.ldexp(q, -exponent[..., None])
        axis = np.empty(q.shape[:-1] + (3,))
        angle = np.empty(q.shape[:-1])
        _runner.call(_gen.axis_angle_from_quat, q, axis, angle)  # 0/0 at the identity
        tiny = np.isinf(q[..., 0])
        if tiny.any():
            _, e_w = np.frexp(w[tiny])
            size = np.sqrt(np.sum(q[tiny][..., 1:] ** 2, axis=-1))  # in [0.5, 2)
            angle[tiny] = np.ldexp(2.0 * size / np.ldexp(w[tiny], -e_w), exponent[tiny] - e_w)
    return np.where(identity[..., None], X_AXIS, axis), angle


@own_errstate
def quat_rotate(q, v, *, out=None):
    r"""Rotate vectors by a quaternion: :math:`b = q\,v\,q^*` (theorem 2.7).

    .. math::

        \mathbf{b} = \mathbf{v} + w\,\mathbf{t} + \mathbf{q}_v \times \mathbf{t},
        \qquad \mathbf{t} = 2\,\mathbf{q}_v \times \mathbf{v}, \qquad q = [w, \mathbf{q}_v]

    Notes eq. (2.78) and (2.80). The vector part of the two-sided product
    :math:`q\,[0, \mathbf{v}]\,q^*` is, for a unit quaternion,
    :math:`\mathbf{v} + 2w\,\mathbf{q}_v\times\mathbf{v}
    + 2\,\mathbf{q}_v\times(\mathbf{q}_v\times\mathbf{v})` (derived in the chapter), evaluated
    with two cross products; for any other ``q`` the normalisation is folded into the same
    formula, :math:`\mathbf{b} = \mathbf{v} + (w\,\mathbf{t} + \mathbf{q}_v \times
    \mathbf{t}) / (q \cdot q)`, so that a batch takes one pass. The rotation is active: it
    turns ``v`` within one frame, by the angle of ``q`` right-handed about its axis, and equals
    the Rodrigues formula. ``q`` and ``-q`` give the same result.

    Parameters
    ----------
    q : array-like, shape (..., 4)
        Quaternion ``[w, x, y, z]`` (scalar first). It need not be a unit quaternion: the
        result is that of ``q / |q|``. It must not be zero.
    v : array-like, shape (..., 3)
        Vectors to rotate.
    out : ndarray, shape (..., 3), optional
        Preallocated float64 array of exactly the result's shape to write into (it is
        returned); a wrong shape or dtype raises ValueError.

    Returns
    -------
    ndarray, shape (..., 3)
        The rotated vectors; ``...`` is the broadcast of the batch shapes of ``q`` and ``v``.

    Raises
    ------
    ValueError
        If ``q`` is not of shape (..., 4) or ``v`` not of shape (..., 3), the batch shapes do
        not broadcast, a value is NaN or infinite, ``q`` is zero, or a component of the rotated
        vector exceeds the float64 range (``|v|`` can exceed it by up to ``sqrt(3)`` while its
        components do not; the message starts with ``quat_rotate:``; ``out`` is then left
        unspecified). Any other finite input gives the rotated vector to a few ulps of ``|v|``.

    See Also
    --------
    quat_from_axis_angle : the quaternion of an axis and angle.

    Examples
    --------
    A quarter turn about z takes x to y:

    >>> q = quat_from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    >>> quat_rotate(q, [1.0, 0.0, 0.0]).round(12) + 0.0
    array([0., 1., 0.])
    >>> quat_rotate([2.0, 0.0, 0.0, 0.0], [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    array([[1., 2., 3.],
           [4., 5., 6.]])
    >>> quat_rotate([0.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0])
    Traceback (most recent call last):
    ...
    ValueError: quat_rotate: argument 'q' has 1 item(s) with zero norm (it defines no rotation)
    """
    func = "quat_rotate"
    # NaN and infinity are checked by the guarded kernel in its one pass (see below)
    q = as_array(q, "q", func, (4,), finite=False)
    v = as_array(v, "v", func, (3,), finite=False)
    shape = v.shape[:-1]
    if q.shape[:-1] != shape:  # (equal batch shapes need no broadcasting)
        shape = batch_shape(func, q=(q, 1), v=(v, 1))
    out = _runner.check_out(out, shape + (3,), func)
    # One pass: q.q, v.v, the guard and the normalised closed form in one kernel. It refuses
    # the batch only if some q.q lies outside [SQUARES_MIN, SQUARES_MAX] (zero, or extreme
    # magnitudes), some v.v exceeds SQUARES_MAX (a partial result could overflow), or some v.v
    # is below SQUARES_MIN while q.q is not within [1/4, 4] (the products could underflow by
    # more than the rounding of the result), or an input is NaN or infinite.
    return _runner.one_pass(func, _gen.quat_rotate, {"q": q, "v": v}, out, _rotate_carefully)


def _rotate_carefully(q, v, out):
    """The careful path of :func:`quat_rotate` on one chunk.

    Normalise the quaternions (rescaling extreme ones), scale each vector by the power of two
    that brings its largest component into [0.5, 1) (exact), rotate, and scale back (one
    rounding; an infinity exactly where the true component overflows).
    """
    unit, zero = unit_rows(q)
    if zero is not None:
        return {_ZERO_Q: int(np.count_nonzero(zero))}
    exponent = exponent_of_largest(v)[:, None]
    with np.errstate(all="ignore"):   # scaling may under- or overflow: checked below
        _runner.call(_gen.quat_rotate_unit, unit, np.ldexp(v, -exponent), out)
        np.ldexp(out, exponent, out=out)
    return {_OVERFLOW: int(np.count_nonzero(~np.isfinite(out).all(axis=-1)))}
