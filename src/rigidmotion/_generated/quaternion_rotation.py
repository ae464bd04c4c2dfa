# Generated from book/quaternion_rotation.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Rotation by quaternions (notes §2.5.3).

Kernels derived in book/quaternion_rotation.ipynb. Each takes float arrays whose trailing dimensions
are given in its ``signature`` and whose leading dimensions broadcast, and writes every output
component into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded
returns its ``out`` arrays; a guarded one returns the number of items its guard refused (0: every
output is written). Each kernel's ``loop`` is its twin in
``rigidmotion._generated._loops.quaternion_rotation``. The public, validated functions that call
these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import quaternion_rotation as _loops

__all__ = ["quat_from_axis_angle", "axis_angle_from_quat", "quat_rotate", "quat_rotate_unit"]


def quat_from_axis_angle(axis, angle, out_q):
    """Unit quaternion [cos(angle/2), sin(angle/2) axis] of a rotation about a unit axis.
    Notes eq. (2.78).

    axis : array, shape (..., 3)
    angle : array, shape (...)
    out_q : array, shape (..., 4)
    """
    # inputs
    axis_0 = axis[..., 0]
    axis_1 = axis[..., 1]
    axis_2 = axis[..., 2]
    angle = angle[...]
    # common subexpressions
    x0 = (1 / 2) * angle
    x1 = numpy.sin(x0)
    # outputs
    out_q[..., 0] = numpy.cos(x0)
    numpy.multiply(x1, axis_0, out=out_q[..., 1])
    numpy.multiply(x1, axis_1, out=out_q[..., 2])
    numpy.multiply(x1, axis_2, out=out_q[..., 3])
    return out_q


quat_from_axis_angle.signature = {
    "inputs": {"axis": (3,), "angle": ()},
    "outputs": {"q": (4,)},
    "guarded": False,
}
quat_from_axis_angle.loop = _loops.quat_from_axis_angle


def axis_angle_from_quat(q, out_axis, out_angle):
    """Axis q_v/|q_v| and angle 2 atan2(|q_v|, q_0) of a quaternion with q_0 >= 0.
    Notes eq. (2.81)-(2.82).

    q : array, shape (..., 4)
    out_axis : array, shape (..., 3)
    out_angle : array, shape (...)
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # common subexpressions
    x0 = numpy.sqrt(q_1**2 + q_2**2 + q_3**2)
    x1 = 1 / (x0)
    # outputs
    numpy.multiply(x1, q_1, out=out_axis[..., 0])
    numpy.multiply(x1, q_2, out=out_axis[..., 1])
    numpy.multiply(x1, q_3, out=out_axis[..., 2])
    numpy.multiply(2, numpy.arctan2(x0, q_0), out=out_angle[...])
    return out_axis, out_angle


axis_angle_from_quat.signature = {
    "inputs": {"q": (4,)},
    "outputs": {"axis": (3,), "angle": ()},
    "guarded": False,
}
axis_angle_from_quat.loop = _loops.axis_angle_from_quat


def quat_rotate(q, v, out_v):
    """Vector part of q v q^-1 for any quaternion q, as v + w u + q_v x u, u = 2 (q_v x v)/(q.q).
    Notes eq. (2.78), (2.80).

    q : array, shape (..., 4)
    v : array, shape (..., 3)
    out_v : array, shape (..., 3)

    Guard: the condition tested below (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    v_0 = v[..., 0]
    v_1 = v[..., 1]
    v_2 = v[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = v_0**2 + v_1**2 + v_2**2
        n2 = q_0**2 + q_1**2 + q_2**2 + q_3**2
        _failed = 0
        if not (
            numpy.size(n2) == 0
            or numpy.size(x0) == 0
            or (
                1e-280 <= numpy.minimum.reduce(n2, axis=None)
                and numpy.maximum.reduce(n2, axis=None) <= 1e290
                and numpy.maximum.reduce(x0, axis=None) <= 1e290
                and (
                    1e-280 <= numpy.minimum.reduce(x0, axis=None)
                    or (
                        0.25 <= numpy.minimum.reduce(n2, axis=None)
                        and numpy.maximum.reduce(n2, axis=None) <= 4.0
                    )
                )
            )
        ):
            _valid = numpy.logical_and(
                numpy.logical_and(
                    numpy.logical_and(
                        numpy.greater_equal(n2, 1.0e-280), numpy.less_equal(n2, 1.0e290)
                    ),
                    numpy.less_equal(x0, 1.0e290),
                ),
                numpy.logical_or(
                    numpy.greater_equal(x0, 1.0e-280),
                    numpy.logical_and(numpy.greater_equal(n2, 0.25), numpy.less_equal(n2, 4)),
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    s = 2 / n2
    c_0 = q_2 * v_2 - q_3 * v_1
    c_1 = q_3 * v_0 - q_1 * v_2
    c_2 = q_1 * v_1 - q_2 * v_0
    u_0 = c_0 * s
    u_1 = c_1 * s
    u_2 = c_2 * s
    # outputs
    numpy.subtract(v_0 + q_0 * u_0 + q_2 * u_2, q_3 * u_1, out=out_v[..., 0])
    numpy.subtract(v_1 + q_0 * u_1 + q_3 * u_0, q_1 * u_2, out=out_v[..., 1])
    numpy.subtract(v_2 + q_0 * u_2 + q_1 * u_1, q_2 * u_0, out=out_v[..., 2])
    return 0


quat_rotate.signature = {"inputs": {"q": (4,), "v": (3,)}, "outputs": {"v": (3,)}, "guarded": True}
quat_rotate.loop = _loops.quat_rotate


def quat_rotate_unit(q, v, out_v):
    """Vector part of q v q* for a unit quaternion q, as v + w t + q_v x t, t = 2 q_v x v.
    Notes eq. (2.78), (2.80).

    q : array, shape (..., 4)
    v : array, shape (..., 3)
    out_v : array, shape (..., 3)
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    v_0 = v[..., 0]
    v_1 = v[..., 1]
    v_2 = v[..., 2]
    # common subexpressions
    x0 = 2 * q_2
    x1 = 2 * v_1
    x2 = v_2 * x0 - q_3 * x1
    x3 = q_1 * x1 - v_0 * x0
    x4 = 2 * q_3 * v_0 - 2 * q_1 * v_2
    # outputs
    numpy.subtract(v_0 + q_0 * x2 + q_2 * x3, q_3 * x4, out=out_v[..., 0])
    numpy.subtract(v_1 + q_3 * x2 + q_0 * x4, q_1 * x3, out=out_v[..., 1])
    numpy.subtract(v_2 + q_0 * x3 + q_1 * x4, q_2 * x2, out=out_v[..., 2])
    return out_v


quat_rotate_unit.signature = {
    "inputs": {"q": (4,), "v": (3,)},
    "outputs": {"v": (3,)},
    "guarded": False,
}
quat_rotate_unit.loop = _loops.quat_rotate_unit
