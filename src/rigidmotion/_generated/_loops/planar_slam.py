# Generated from book/slam_problem.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Planar SLAM: body-frame odometry and range-bearing observation (notes §1.4). Loop variant.

The kernels of ``rigidmotion._generated.planar_slam``, derived in book/slam_problem.ipynb, printed
from the same common-subexpression-eliminated scalar expressions as loops over a flattened batch:
every argument has its batch flattened into the first axis, all of the same length, followed by the
trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.planar_slam.<kernel>.signature``). :mod:`rigidmotion._backend` flattens
and broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = ["planar_motion", "planar_motion_jacobians", "range_bearing", "range_bearing_jacobians"]


def planar_motion(x, u, out_x_next):
    """Pose after a body-frame odometry step u, heading wrapped by atan2. Notes eq. (1.1),
    (1.3)-(1.5).

    x : array, shape (..., 3)
    u : array, shape (..., 3)
    out_x_next : array, shape (..., 3)
    """
    # flat views of the arrays of items
    _x = x.ravel()
    _u = u.ravel()
    _out_x_next = out_x_next.reshape(-1)
    for _i in prange(out_x_next.shape[0]):
        # inputs
        x_0 = _x[3 * _i]
        x_1 = _x[3 * _i + 1]
        x_2 = _x[3 * _i + 2]
        u_0 = _u[3 * _i]
        u_1 = _u[3 * _i + 1]
        u_2 = _u[3 * _i + 2]
        # common subexpressions
        x0 = math.cos(x_2)
        x1 = math.sin(x_2)
        x2 = u_2 + x_2
        # outputs
        _out_x_next[3 * _i] = x_0 + u_0 * x0 - u_1 * x1
        _out_x_next[3 * _i + 1] = x_1 + u_1 * x0 + u_0 * x1
        _out_x_next[3 * _i + 2] = math.atan2(math.sin(x2), math.cos(x2))
    return out_x_next


def planar_motion_jacobians(x, u, out_F, out_G):
    """Jacobians F = df/dx and G = df/du of the body-frame motion model. Notes eq. (1.1),
    (1.3)-(1.5).

    x : array, shape (..., 3)
    u : array, shape (..., 3)
    out_F : array, shape (..., 3, 3)
    out_G : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _x = x.ravel()
    _u = u.ravel()
    _out_F = out_F.reshape(-1)
    _out_G = out_G.reshape(-1)
    for _i in prange(out_F.shape[0]):
        # inputs
        x_2 = _x[3 * _i + 2]
        u_0 = _u[3 * _i]
        u_1 = _u[3 * _i + 1]
        # common subexpressions
        x0 = math.sin(x_2)
        x1 = math.cos(x_2)
        # outputs
        _out_F[9 * _i] = 1
        _out_F[9 * _i + 1] = 0
        _out_F[9 * _i + 2] = 0 - (u_0 * x0 + u_1 * x1)
        _out_F[9 * _i + 3] = 0
        _out_F[9 * _i + 4] = 1
        _out_F[9 * _i + 5] = u_0 * x1 - u_1 * x0
        _out_F[9 * _i + 6] = 0
        _out_F[9 * _i + 7] = 0
        _out_F[9 * _i + 8] = 1
        _out_G[9 * _i] = x1
        _out_G[9 * _i + 1] = -x0
        _out_G[9 * _i + 2] = 0
        _out_G[9 * _i + 3] = x0
        _out_G[9 * _i + 4] = x1
        _out_G[9 * _i + 5] = 0
        _out_G[9 * _i + 6] = 0
        _out_G[9 * _i + 7] = 0
        _out_G[9 * _i + 8] = 1
    return out_F, out_G


def range_bearing(x, y, out_z):
    """Range and heading-relative bearing (atan2) of landmark y seen from pose x (notes (1.7)
    corrected: atan2 for the quadrant, relative to the heading). Notes eq. (1.2), (1.6)-(1.7),
    corrected.

    x : array, shape (..., 3)
    y : array, shape (..., 2)
    out_z : array, shape (..., 2)
    """
    # flat views of the arrays of items
    _x = x.ravel()
    _y = y.ravel()
    _out_z = out_z.reshape(-1)
    for _i in prange(out_z.shape[0]):
        # inputs
        x_0 = _x[3 * _i]
        x_1 = _x[3 * _i + 1]
        x_2 = _x[3 * _i + 2]
        y_0 = _y[2 * _i]
        y_1 = _y[2 * _i + 1]
        # common subexpressions
        x0 = y_0 - x_0
        x1 = y_1 - x_1
        x2 = math.sin(x_2)
        x3 = math.cos(x_2)
        # outputs
        _out_z[2 * _i] = math.sqrt(x0**2 + x1**2)
        _out_z[2 * _i + 1] = math.atan2(x1 * x3 - x0 * x2, x0 * x3 + x1 * x2)
    return out_z


def range_bearing_jacobians(x, y, out_H_x, out_H_y):
    """Jacobians H_x = dh/dx and H_y = dh/dy of the range-bearing model. Notes eq. (1.2),
    (1.6)-(1.7), corrected.

    x : array, shape (..., 3)
    y : array, shape (..., 2)
    out_H_x : array, shape (..., 2, 3)
    out_H_y : array, shape (..., 2, 2)
    """
    # flat views of the arrays of items
    _x = x.ravel()
    _y = y.ravel()
    _out_H_x = out_H_x.reshape(-1)
    _out_H_y = out_H_y.reshape(-1)
    for _i in prange(out_H_x.shape[0]):
        # inputs
        x_0 = _x[3 * _i]
        x_1 = _x[3 * _i + 1]
        y_0 = _y[2 * _i]
        y_1 = _y[2 * _i + 1]
        # common subexpressions
        x0 = y_0 - x_0
        x1 = y_1 - x_1
        x2 = x0**2 + x1**2
        x3 = 1 / math.sqrt(x2)
        x4 = x0 * x3
        x5 = x1 * x3
        x6 = 1 / x2
        x7 = x1 * x6
        x8 = x0 * x6
        # outputs
        _out_H_x[6 * _i] = -x4
        _out_H_x[6 * _i + 1] = -x5
        _out_H_x[6 * _i + 2] = 0
        _out_H_x[6 * _i + 3] = x7
        _out_H_x[6 * _i + 4] = -x8
        _out_H_x[6 * _i + 5] = -1
        _out_H_y[4 * _i] = x4
        _out_H_y[4 * _i + 1] = x5
        _out_H_y[4 * _i + 2] = -x7
        _out_H_y[4 * _i + 3] = x8
    return out_H_x, out_H_y
