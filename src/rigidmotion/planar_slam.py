r"""A robot in the plane: odometry motion and range-bearing observation (book chapter "The SLAM
problem").

Derived in ``book/slam_problem.ipynb`` from notes §1.4, eq. (1.1)–(1.8). A planar pose is
``x = [x1, x2, theta]`` (notes eq. 1.3): the position in the world frame and the heading, the
angle from the world's first axis to the robot's first axis, counter-clockwise.

Which motion model
------------------
The notes print the *additive* model of eq. (1.5), ``x_k = x_{k-1} + u_k + w_k``, in which the
increments ``u_k = [dx1, dx2, dtheta]`` (eq. 1.4) are resolved in the world frame. Odometry
(wheel encoders, visual odometry) measures the step in the robot's *own* frame, so this module
implements the body-frame model, the composition of planar rigid motions:

.. math::

    f(x, u) = \begin{bmatrix} x_1 + \Delta x_1 \cos\theta - \Delta x_2 \sin\theta \\
    x_2 + \Delta x_1 \sin\theta + \Delta x_2 \cos\theta \\
    \operatorname{wrap}(\theta + \Delta\theta) \end{bmatrix}

The two agree when ``theta == 0``; a world-frame increment ``u_w`` is the body-frame one
rotated by the heading, ``u_w[:2] = R(theta) u[:2]``.

Which observation model
-----------------------
The notes' eq. (1.7) gives the range and the *absolute* bearing, with ``arctan`` of a ratio,
which loses the quadrant. This module returns the range and the bearing *relative to the
heading*, computed with ``atan2``, as a sensor carried by the robot measures it.

All angles are wrapped to the half-open interval ``(-pi, pi]``.

Finite inputs of any magnitude
------------------------------
Every finite input gives a finite result, correct to a few units in the last place, or a
ValueError whose message starts with the function's name: where the true result is not
representable in float64 (a coordinate, a range or a Jacobian entry beyond about 1.8e308), and
for a landmark at the robot's position. Sums and squares that could overflow or underflow on
the way to a representable result are evaluated on inputs scaled by a power of two (exact),
headings of any size are wrapped before they are added, and a result that underflows rounds
to the nearest subnormal number or zero. "Correct" is relative to the size of what is added:
``x1 + dx1 cos(theta) - ...`` can cancel, and then its error is a few ulps of the largest term.
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _runner
from rigidmotion._generated import planar_slam as _gen
from rigidmotion._validate import as_array, batch_shape, own_errstate, require_nonzero
from rigidmotion.numerics import exponent_of_largest

__all__ = [
    "planar_motion",
    "planar_motion_jacobians",
    "range_bearing",
    "range_bearing_jacobians",
]


def _close_interval(angle: np.ndarray) -> np.ndarray:
    """Map -pi to pi in place, so that wrapped angles lie in (-pi, pi].

    The kernels wrap with ``atan2(sin a, cos a)`` (or ``atan2`` of the offset in the robot's
    frame), which returns values in the closed interval [-pi, pi]: it gives -pi when the sine
    is a negative zero or rounds to -pi, for example ``atan2(-0.0, -1.0)``. Both ends are the
    same direction; the book's convention keeps +pi.
    """
    angle[angle == -np.pi] = np.pi
    return angle


def _exponent(*components: np.ndarray) -> np.ndarray:
    """The binary exponent ``e`` with the largest magnitude among ``components`` in
    [2^(e-1), 2^e), per item (0 where all are zero).

    The positions and offsets are scaled by ``2^-e`` (exact) before a kernel squares or adds
    them, and its results scaled back with ``ldexp`` (one rounding, and an infinity exactly
    where the true result exceeds the float64 range): the squares and sums can then neither
    overflow nor underflow on the way to a result that is representable.
    """
    return exponent_of_largest(np.stack(components, axis=-1))


def _reduced_angle(angle: np.ndarray) -> np.ndarray:
    """``angle`` where it lies in [-pi, pi], else ``atan2(sin, cos)`` of it (a copy).

    The sum of two headings in floating point loses the digits of the smaller one when the
    other is large (``1e20 + 1.0 == 1e20``) and overflows for two near 1e308; wrapping each
    into [-pi, pi] first keeps the sum exact to an ulp of pi. ``sin`` and ``cos`` of a large
    argument are accurate (full argument reduction), so the wrapped angle is too.
    """
    angle = np.array(angle)
    far = np.abs(angle) > np.pi
    if far.any():
        angle[far] = np.arctan2(np.sin(angle[far]), np.cos(angle[far]))
    return angle


def _overflow_count(values: np.ndarray, item_ndim: int) -> int:
    """How many items of ``values`` (trailing ``item_ndim`` dimensions each) are not finite."""
    bad = ~np.isfinite(values)
    if item_ndim:
        bad = bad.any(axis=tuple(range(bad.ndim - item_ndim, bad.ndim)))
    return int(np.count_nonzero(bad))


@own_errstate
def planar_motion(x, u):
    r"""Pose after one odometry step given in the robot's frame.

    .. math::

        x_k = f(x_{k-1}, u_k) = \begin{bmatrix} x_1 + \Delta x_1 \cos\theta
        - \Delta x_2 \sin\theta \\ x_2 + \Delta x_1 \sin\theta + \Delta x_2 \cos\theta \\
        \operatorname{wrap}(\theta + \Delta\theta) \end{bmatrix}_{k-1}

    The noise-free motion equation (notes eq. (1.1)) for the planar pose of eq. (1.3) and the
    input of eq. (1.4), read as a step ``[dx1, dx2]`` along the robot's own axes followed by a
    turn ``dtheta``. This is *not* the additive model that the notes print as eq. (1.5),
    ``x_k = x_{k-1} + u_k``, whose increments are resolved in the world frame; the two agree
    when ``theta == 0``. In homogeneous form it is the product ``T(x) T(u)`` of the planar
    rigid motions of the pose and of the step.

    Parameters
    ----------
    x : array-like, shape (..., 3)
        Pose ``[x1, x2, theta]`` at step k-1: position in the world frame and heading in
        radians. Leading dimensions are a batch.
    u : array-like, shape (..., 3)
        Odometry ``[dx1, dx2, dtheta]`` in the robot's frame at step k-1.

    Returns
    -------
    ndarray, shape (..., 3)
        Pose at step k, heading wrapped to (-pi, pi]; ``...`` is the broadcast of the batch
        shapes of ``x`` and ``u``.

    Raises
    ------
    TypeError
        If an argument does not hold real numbers.
    ValueError
        If ``x`` or ``u`` does not have shape (..., 3), the batch shapes do not broadcast, a
        value is NaN or infinite, or a coordinate of the new position exceeds the float64
        range (the message starts with ``planar_motion:``). Any other finite input gives a
        finite result: the new position to a few ulps of the largest of ``|x[:2]|`` and
        ``|u[:2]|``, and the heading ``wrap(theta + dtheta)`` to a few ulps of pi for headings
        of any magnitude (each is wrapped before they are added).

    See Also
    --------
    planar_motion_jacobians : its Jacobians with respect to ``x`` and ``u``.

    Examples
    --------
    Facing along the second axis, a step of 1 forward and a quarter turn to the left:

    >>> planar_motion([0.0, 0.0, np.pi / 2], [1.0, 0.0, np.pi / 2]).round(12) + 0.0
    array([0.        , 1.        , 3.14159265])

    A heading past pi wraps around:

    >>> planar_motion([0.0, 0.0, 3.0], [0.0, 0.0, 1.0]).round(6)
    array([ 0.      ,  0.      , -2.283185])
    """
    func = "planar_motion"
    x = as_array(x, "x", func, (3,))
    u = as_array(u, "u", func, (3,))
    shape = batch_shape(func, x=(x, 1), u=(u, 1))
    # Headings outside [-pi, pi] are wrapped first, so that theta + dtheta neither overflows
    # nor loses the turn to rounding; the position uses sin and cos of the wrapped heading.
    x = np.array(np.broadcast_to(x, shape + (3,)))
    u = np.array(np.broadcast_to(u, shape + (3,)))
    x[..., 2] = _reduced_angle(x[..., 2])
    u[..., 2] = _reduced_angle(u[..., 2])
    out = np.empty(shape + (3,))
    with np.errstate(all="ignore"):  # items that overflow are redone below
        _runner.call(_gen.planar_motion, x, u, out)
    if _overflow_count(out[..., :2], 1):
        # A sum overflowed on the way: evaluate the positions and steps scaled by a power of
        # two (the heading is unchanged), and scale the positions back.
        exponent = _exponent(x[..., 0], x[..., 1], u[..., 0], u[..., 1])[..., None]
        with np.errstate(all="ignore"):   # scaling may under- or overflow: checked below
            x[..., :2] = np.ldexp(x[..., :2], -exponent)
            u[..., :2] = np.ldexp(u[..., :2], -exponent)
            _runner.call(_gen.planar_motion, x, u, out)
            out[..., :2] = np.ldexp(out[..., :2], exponent)
        bad = _overflow_count(out[..., :2], 1)
        if bad:
            raise ValueError(f"{func}: the new position overflows in {bad} item(s): a "
                             "coordinate of x[:2] + R(theta) u[:2] (arguments 'x' and 'u') "
                             "exceeds the float64 range (about 1.8e308)")
    _close_interval(out[..., 2])
    return out


@own_errstate
def planar_motion_jacobians(x, u):
    r"""Jacobians of :func:`planar_motion` with respect to the pose and the odometry.

    .. math::

        F = \frac{\partial f}{\partial x} = \begin{bmatrix} 1 & 0 & -\Delta x_1 \sin\theta
        - \Delta x_2 \cos\theta \\ 0 & 1 & \Delta x_1 \cos\theta - \Delta x_2 \sin\theta \\
        0 & 0 & 1 \end{bmatrix}, \qquad
        G = \frac{\partial f}{\partial u} = \begin{bmatrix} \cos\theta & -\sin\theta & 0 \\
        \sin\theta & \cos\theta & 0 \\ 0 & 0 & 1 \end{bmatrix}

    Derivatives of the body-frame motion model (notes eq. (1.1) with the pose and input of
    eq. (1.3)–(1.4)); the wrapping of the heading does not change them. For the additive model
    that the notes print as eq. (1.5), both Jacobians are the identity. They linearise the
    motion, for example to propagate a covariance, ``P_k = F P_{k-1} F^T + G Q G^T``.

    Parameters
    ----------
    x : array-like, shape (..., 3)
        Pose ``[x1, x2, theta]`` at step k-1.
    u : array-like, shape (..., 3)
        Odometry ``[dx1, dx2, dtheta]`` in the robot's frame.

    Returns
    -------
    F : ndarray, shape (..., 3, 3)
        Jacobian with respect to ``x``.
    G : ndarray, shape (..., 3, 3)
        Jacobian with respect to ``u``.

    Raises
    ------
    TypeError
        If an argument does not hold real numbers.
    ValueError
        If ``x`` or ``u`` does not have shape (..., 3), the batch shapes do not broadcast, a
        value is NaN or infinite, or an entry of the last column of ``F`` (the step rotated by
        the heading, up to ``sqrt(2)`` times the largest of ``|dx1|, |dx2|``) exceeds the
        float64 range. Any other finite input gives finite Jacobians, to a few ulps.

    See Also
    --------
    planar_motion

    Examples
    --------
    >>> F, G = planar_motion_jacobians([0.0, 0.0, 0.0], [1.0, 0.5, 0.1])
    >>> F
    array([[ 1. ,  0. , -0.5],
           [ 0. ,  1. ,  1. ],
           [ 0. ,  0. ,  1. ]])
    >>> G
    array([[ 1., -0.,  0.],
           [ 0.,  1.,  0.],
           [ 0.,  0.,  1.]])
    """
    func = "planar_motion_jacobians"
    x = as_array(x, "x", func, (3,))
    u = as_array(u, "u", func, (3,))
    shape = batch_shape(func, x=(x, 1), u=(u, 1))
    out_F = np.empty(shape + (3, 3))
    out_G = np.empty(shape + (3, 3))
    with np.errstate(all="ignore"):  # items that overflow are redone below
        _runner.call(_gen.planar_motion_jacobians, x, u, out_F, out_G)
    if _overflow_count(out_F[..., :2, 2], 1):
        # dF/dtheta is the step rotated by the heading; a sum overflowed on the way: evaluate it
        # on the step scaled by a power of two and scale back.
        exponent = _exponent(u[..., 0], u[..., 1])[..., None]
        us = np.array(u)
        with np.errstate(all="ignore"):   # scaling may under- or overflow: checked below
            us[..., :2] = np.ldexp(u[..., :2], -exponent)
            _runner.call(_gen.planar_motion_jacobians, x, us, out_F, out_G)
            out_F[..., :2, 2] = np.ldexp(out_F[..., :2, 2], exponent)
        bad = _overflow_count(out_F[..., :2, 2], 1)
        if bad:
            raise ValueError(f"{func}: the Jacobian F overflows in {bad} item(s): an entry of "
                             "its last column, the step u[:2] (argument 'u') rotated by the "
                             "heading, exceeds the float64 range (about 1.8e308)")
    return out_F, out_G


def _landmark_offset(x, y, func):
    """Validate and broadcast; the offset ``d = y - x[:2]`` scaled by a power of two.

    Returns ``(pose, landmark, exponent)`` to call a kernel with: the offset ``s`` with
    ``ldexp(s, exponent) == d`` and its larger component in [0.5, 1), split as the pose
    ``[-s/2, theta]`` and the landmark ``s/2`` (exact halves; the kernel subtracts them back
    to ``s``), so that the kernels, which square the offset and divide by its squared length,
    see an offset of order one whatever its size. An offset whose components exceed the
    float64 range is formed as ``y / 2 - x / 2`` (exact at that size). Raises for a landmark
    at the robot's position (range 0).
    """
    x = as_array(x, "x", func, (3,))
    y = as_array(y, "y", func, (2,))
    shape = batch_shape(func, x=(x, 1), y=(y, 1))
    with np.errstate(all="ignore"):   # an offset that overflows is formed again below
        d = np.broadcast_to(y - x[..., :2], shape + (2,))
    extra = np.zeros(shape, dtype=int)
    huge = ~np.isfinite(d).all(axis=-1)
    if huge.any():
        with np.errstate(all="ignore"):
            d = np.where(huge[..., None], 0.5 * y - 0.5 * x[..., :2], d)
        extra[huge] = 1
    # Where the offset is exactly zero (and only there: y - x is zero only for y == x, with
    # gradual underflow) the bearing is undefined and the Jacobians divide by zero.
    require_nonzero(np.max(np.abs(d), axis=-1), "y", func,
                    "the landmark at the robot's position (range 0)")
    exponent = _exponent(d[..., 0], d[..., 1])
    with np.errstate(all="ignore"):   # a component far below the other may underflow
        half = np.ldexp(d, -1 - exponent[..., None])
    pose = np.empty(shape + (3,))
    pose[..., :2] = -half
    pose[..., 2] = x[..., 2]
    return pose, half, exponent + extra

@own_errstate
def range_bearing(x, y):
    r"""Range and bearing, relative to the heading, of a landmark seen from a planar pose.

    .. math::

        z = h(y, x) = \begin{bmatrix} r \\ \phi \end{bmatrix} =
        \begin{bmatrix} \sqrt{d_1^2 + d_2^2} \\
        \operatorname{atan2}(-d_1 \sin\theta + d_2 \cos\theta,\;
        d_1 \cos\theta + d_2 \sin\theta) \end{bmatrix}, \qquad d = y - \begin{bmatrix} x_1 \\
        x_2 \end{bmatrix}

    The noise-free observation equation (notes eq. (1.2)) of a range-bearing sensor, eq.
    (1.6)–(1.7), corrected: the bearing is the direction of the landmark in the robot's frame,
    ``atan2`` of the offset ``d`` resolved along the robot's axes, which is the absolute
    direction of ``d`` minus the heading, wrapped to (-pi, pi]. The notes' eq. (1.7) prints
    the absolute bearing as ``arctan(d2 / d1)``, which is wrong by pi for landmarks with
    ``d1 < 0`` and undefined for ``d1 == 0``.

    Parameters
    ----------
    x : array-like, shape (..., 3)
        Pose ``[x1, x2, theta]`` of the robot.
    y : array-like, shape (..., 2)
        Landmark position ``[y1, y2]`` in the world frame.

    Returns
    -------
    ndarray, shape (..., 2)
        ``[r, phi]``: range ``r > 0`` and bearing ``phi`` in (-pi, pi], positive to the
        robot's left; ``...`` is the broadcast of the batch shapes.

    Raises
    ------
    TypeError
        If an argument does not hold real numbers.
    ValueError
        If ``x`` is not of shape (..., 3), ``y`` not of shape (..., 2), the batch shapes do not
        broadcast, a value is NaN or infinite, a landmark lies at the robot's position
        (range 0, bearing undefined; the message names ``'y'``), or the range exceeds the
        float64 range (about 1.8e308). Any other finite input, however far or near (an offset
        of 5e-324 included), gives a finite range to a few ulps and the bearing to a few ulps
        of pi: the offset is scaled by a power of two before it is squared.

    See Also
    --------
    range_bearing_jacobians : its Jacobians with respect to ``x`` and ``y``.

    Examples
    --------
    A landmark behind the robot and to its left, which ``arctan(d2 / d1)`` would put ahead:

    >>> range_bearing([0.0, 0.0, 0.0], [-3.0, 4.0]).round(6)
    array([5.      , 2.214297])

    The same landmark seen by a robot that faces along the second axis:

    >>> range_bearing([0.0, 0.0, np.pi / 2], [-3.0, 4.0]).round(6)
    array([5.      , 0.643501])
    """
    pose, landmark, exponent = _landmark_offset(x, y, "range_bearing")
    out = np.empty(pose.shape[:-1] + (2,))
    with np.errstate(all="ignore"):   # a tiny component's products may underflow
        _runner.call(_gen.range_bearing, pose, landmark, out)
    with np.errstate(all="ignore"):   # an overflow is checked below
        out[..., 0] = np.ldexp(out[..., 0], exponent)
    bad = _overflow_count(out[..., 0], 0)
    if bad:
        raise ValueError(f"range_bearing: argument 'y' has {bad} item(s) farther from the "
                         "robot's position than the float64 range: the range exceeds about "
                         "1.8e308")
    _close_interval(out[..., 1])
    return out


@own_errstate
def range_bearing_jacobians(x, y):
    r"""Jacobians of :func:`range_bearing` with respect to the pose and the landmark.

    .. math::

        H_x = \begin{bmatrix} -d_1/r & -d_2/r & 0 \\ d_2/r^2 & -d_1/r^2 & -1 \end{bmatrix},
        \qquad
        H_y = \begin{bmatrix} d_1/r & d_2/r \\ -d_2/r^2 & d_1/r^2 \end{bmatrix},
        \qquad d = y - \begin{bmatrix} x_1 \\ x_2 \end{bmatrix}, \; r = \lVert d \rVert

    Derivatives of the observation model of notes eq. (1.2) with the range-bearing sensor of
    eq. (1.6)–(1.7), bearing relative to the heading. Moving the robot and the landmark
    together does not change the observation, so ``H_y == -H_x[..., :2]``; turning the robot
    by ``dtheta`` turns the bearing by ``-dtheta``.

    Parameters
    ----------
    x : array-like, shape (..., 3)
        Pose ``[x1, x2, theta]`` of the robot.
    y : array-like, shape (..., 2)
        Landmark position ``[y1, y2]`` in the world frame.

    Returns
    -------
    H_x : ndarray, shape (..., 2, 3)
        Jacobian with respect to the pose ``x``.
    H_y : ndarray, shape (..., 2, 2)
        Jacobian with respect to the landmark ``y``.

    Raises
    ------
    TypeError
        If an argument does not hold real numbers.
    ValueError
        If the shapes are wrong or do not broadcast, a value is NaN or infinite, a landmark
        lies at the robot's position (range 0; the message names ``'y'``), or so close to it
        that an entry ``d / r^2`` exceeds the float64 range (range below about 5.6e-309,
        where ``1 / r`` overflows). Any other finite input gives finite Jacobians, each entry
        to a few ulps (entries ``d / r^2`` of a far landmark round to subnormals or zero).

    See Also
    --------
    range_bearing

    Examples
    --------
    >>> H_x, H_y = range_bearing_jacobians([0.0, 0.0, 0.3], [3.0, 4.0])
    >>> H_x
    array([[-0.6 , -0.8 ,  0.  ],
           [ 0.16, -0.12, -1.  ]])
    >>> H_y
    array([[ 0.6 ,  0.8 ],
           [-0.16,  0.12]])
    >>> range_bearing_jacobians([1.0, 2.0, 0.0], [1.0, 2.0])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: range_bearing_jacobians: argument 'y' has 1 item(s) with the landmark at the ...
    """
    func = "range_bearing_jacobians"
    pose, landmark, exponent = _landmark_offset(x, y, func)
    shape = pose.shape[:-1]
    out_H_x = np.empty(shape + (2, 3))
    out_H_y = np.empty(shape + (2, 2))
    with np.errstate(all="ignore"):   # a tiny component's products may underflow
        _runner.call(_gen.range_bearing_jacobians, pose, landmark, out_H_x, out_H_y)
    # Row 0 (d / r) does not depend on the scale; row 1 (d / r^2, and the -1) scales by 2^-e.
    exponent = -exponent[..., None]
    with np.errstate(all="ignore"):   # an overflow is checked below; underflow rounds
        out_H_x[..., 1, :2] = np.ldexp(out_H_x[..., 1, :2], exponent)
        out_H_y[..., 1, :] = np.ldexp(out_H_y[..., 1, :], exponent)
    bad = _overflow_count(out_H_y[..., 1, :], 1)
    if bad:
        raise ValueError(f"{func}: argument 'y' has {bad} item(s) so close to the robot's "
                         "position that the bearing's derivative overflows: an entry d / r^2 "
                         "of the Jacobian exceeds the float64 range (the range r is below "
                         "about 5.6e-309)")
    return out_H_x, out_H_y
