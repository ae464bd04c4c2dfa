# Generated from book/slam_problem.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Planar SLAM: body-frame odometry and range-bearing observation (notes §1.4).

Kernels derived in book/slam_problem.ipynb. Each takes float arrays whose trailing dimensions are
given in its ``signature`` and whose leading dimensions broadcast, and writes every output component
into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its
``out`` arrays; a guarded one returns the number of items its guard refused (0: every output is
written). Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.planar_slam``. The
public, validated functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import planar_slam as _loops

__all__ = ["planar_motion", "planar_motion_jacobians", "range_bearing", "range_bearing_jacobians"]


def planar_motion(x, u, out_x_next):
    """Pose after a body-frame odometry step u, heading wrapped by atan2. Notes eq. (1.1),
    (1.3)-(1.5).

    x : array, shape (..., 3)
    u : array, shape (..., 3)
    out_x_next : array, shape (..., 3)
    """
    # inputs
    x_0 = x[..., 0]
    x_1 = x[..., 1]
    x_2 = x[..., 2]
    u_0 = u[..., 0]
    u_1 = u[..., 1]
    u_2 = u[..., 2]
    # common subexpressions
    x0 = numpy.cos(x_2)
    x1 = numpy.sin(x_2)
    x2 = u_2 + x_2
    # outputs
    numpy.subtract(x_0 + u_0 * x0, u_1 * x1, out=out_x_next[..., 0])
    numpy.add(x_1 + u_1 * x0, u_0 * x1, out=out_x_next[..., 1])
    out_x_next[..., 2] = numpy.arctan2(numpy.sin(x2), numpy.cos(x2))
    return out_x_next


planar_motion.signature = {
    "inputs": {"x": (3,), "u": (3,)},
    "outputs": {"x_next": (3,)},
    "guarded": False,
}
planar_motion.loop = _loops.planar_motion


def planar_motion_jacobians(x, u, out_F, out_G):
    """Jacobians F = df/dx and G = df/du of the body-frame motion model. Notes eq. (1.1),
    (1.3)-(1.5).

    x : array, shape (..., 3)
    u : array, shape (..., 3)
    out_F : array, shape (..., 3, 3)
    out_G : array, shape (..., 3, 3)
    """
    # inputs
    x_2 = x[..., 2]
    u_0 = u[..., 0]
    u_1 = u[..., 1]
    # common subexpressions
    x0 = numpy.sin(x_2)
    x1 = numpy.cos(x_2)
    # outputs
    out_F[..., 0, 0] = 1
    out_F[..., 0, 1] = 0
    numpy.subtract(0, u_0 * x0 + u_1 * x1, out=out_F[..., 0, 2])
    out_F[..., 1, 0] = 0
    out_F[..., 1, 1] = 1
    numpy.subtract(u_0 * x1, u_1 * x0, out=out_F[..., 1, 2])
    out_F[..., 2, 0] = 0
    out_F[..., 2, 1] = 0
    out_F[..., 2, 2] = 1
    out_G[..., 0, 0] = x1
    numpy.negative(x0, out=out_G[..., 0, 1])
    out_G[..., 0, 2] = 0
    out_G[..., 1, 0] = x0
    out_G[..., 1, 1] = x1
    out_G[..., 1, 2] = 0
    out_G[..., 2, 0] = 0
    out_G[..., 2, 1] = 0
    out_G[..., 2, 2] = 1
    return out_F, out_G


planar_motion_jacobians.signature = {
    "inputs": {"x": (3,), "u": (3,)},
    "outputs": {"F": (3, 3), "G": (3, 3)},
    "guarded": False,
}
planar_motion_jacobians.loop = _loops.planar_motion_jacobians


def range_bearing(x, y, out_z):
    """Range and heading-relative bearing (atan2) of landmark y seen from pose x (notes (1.7)
    corrected: atan2 for the quadrant, relative to the heading). Notes eq. (1.2), (1.6)-(1.7),
    corrected.

    x : array, shape (..., 3)
    y : array, shape (..., 2)
    out_z : array, shape (..., 2)
    """
    # inputs
    x_0 = x[..., 0]
    x_1 = x[..., 1]
    x_2 = x[..., 2]
    y_0 = y[..., 0]
    y_1 = y[..., 1]
    # common subexpressions
    x0 = y_0 - x_0
    x1 = y_1 - x_1
    x2 = numpy.sin(x_2)
    x3 = numpy.cos(x_2)
    # outputs
    out_z[..., 0] = numpy.sqrt(x0**2 + x1**2)
    out_z[..., 1] = numpy.arctan2(x1 * x3 - x0 * x2, x0 * x3 + x1 * x2)
    return out_z


range_bearing.signature = {
    "inputs": {"x": (3,), "y": (2,)},
    "outputs": {"z": (2,)},
    "guarded": False,
}
range_bearing.loop = _loops.range_bearing


def range_bearing_jacobians(x, y, out_H_x, out_H_y):
    """Jacobians H_x = dh/dx and H_y = dh/dy of the range-bearing model. Notes eq. (1.2),
    (1.6)-(1.7), corrected.

    x : array, shape (..., 3)
    y : array, shape (..., 2)
    out_H_x : array, shape (..., 2, 3)
    out_H_y : array, shape (..., 2, 2)
    """
    # inputs
    x_0 = x[..., 0]
    x_1 = x[..., 1]
    y_0 = y[..., 0]
    y_1 = y[..., 1]
    # common subexpressions
    x0 = y_0 - x_0
    x1 = y_1 - x_1
    x2 = x0**2 + x1**2
    x3 = 1 / numpy.sqrt(x2)
    x4 = x0 * x3
    x5 = x1 * x3
    x6 = 1 / (x2)
    x7 = x1 * x6
    x8 = x0 * x6
    # outputs
    numpy.negative(x4, out=out_H_x[..., 0, 0])
    numpy.negative(x5, out=out_H_x[..., 0, 1])
    out_H_x[..., 0, 2] = 0
    out_H_x[..., 1, 0] = x7
    numpy.negative(x8, out=out_H_x[..., 1, 1])
    out_H_x[..., 1, 2] = -1
    out_H_y[..., 0, 0] = x4
    out_H_y[..., 0, 1] = x5
    numpy.negative(x7, out=out_H_y[..., 1, 0])
    out_H_y[..., 1, 1] = x8
    return out_H_x, out_H_y


range_bearing_jacobians.signature = {
    "inputs": {"x": (3,), "y": (2,)},
    "outputs": {"H_x": (2, 3), "H_y": (2, 2)},
    "guarded": False,
}
range_bearing_jacobians.loop = _loops.range_bearing_jacobians
