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
"""

from __future__ import annotations

import numpy as np

from rigidmotion import _backend
from rigidmotion._generated import planar_slam as _gen
from rigidmotion._validate import as_array, batch_shape, require_nonzero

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
        If ``x`` or ``u`` does not have shape (..., 3), the batch shapes do not broadcast, or a
        value is NaN or infinite.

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
    x = as_array(x, "x", "planar_motion", (3,))
    u = as_array(u, "u", "planar_motion", (3,))
    shape = batch_shape("planar_motion", x=(x, 1), u=(u, 1))
    out = np.empty(shape + (3,))
    out = _backend.run(_gen.planar_motion, x, u, out)
    _close_interval(out[..., 2])
    return out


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
        If ``x`` or ``u`` does not have shape (..., 3), the batch shapes do not broadcast, or a
        value is NaN or infinite.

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
    x = as_array(x, "x", "planar_motion_jacobians", (3,))
    u = as_array(u, "u", "planar_motion_jacobians", (3,))
    shape = batch_shape("planar_motion_jacobians", x=(x, 1), u=(u, 1))
    out_F = np.empty(shape + (3, 3))
    out_G = np.empty(shape + (3, 3))
    return _backend.run(_gen.planar_motion_jacobians, x, u, out_F, out_G)


def _landmark_offset(x, y, func):
    """Validate, broadcast and reject landmarks at the robot's position (range 0)."""
    x = as_array(x, "x", func, (3,))
    y = as_array(y, "y", func, (2,))
    shape = batch_shape(func, x=(x, 1), y=(y, 1))
    d = y - x[..., :2]
    # The range is sqrt(d1^2 + d2^2) and the Jacobians divide by it and by its square. Where
    # the squared range is zero (the landmark at the robot, or an offset so small that its
    # square underflows) the bearing is undefined and the Jacobians would be inf or NaN.
    require_nonzero(np.broadcast_to(d[..., 0] ** 2 + d[..., 1] ** 2, shape), "y", func,
                    "the landmark at the robot's position (range 0)")
    return x, y, shape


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
        broadcast, a value is NaN or infinite, or a landmark lies at the robot's position
        (range 0, bearing undefined; the message names ``'y'``).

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
    x, y, shape = _landmark_offset(x, y, "range_bearing")
    out = np.empty(shape + (2,))
    out = _backend.run(_gen.range_bearing, x, y, out)
    _close_interval(out[..., 1])
    return out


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
        If the shapes are wrong or do not broadcast, a value is NaN or infinite, or a landmark
        lies at the robot's position (range 0; the message names ``'y'``).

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
    x, y, shape = _landmark_offset(x, y, "range_bearing_jacobians")
    out_H_x = np.empty(shape + (2, 3))
    out_H_y = np.empty(shape + (2, 2))
    return _backend.run(_gen.range_bearing_jacobians, x, y, out_H_x, out_H_y)
