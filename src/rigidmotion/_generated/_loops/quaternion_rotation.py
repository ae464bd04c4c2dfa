# Generated from book/quaternion_rotation.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Rotation by quaternions (notes §2.5.3). Loop variant.

The kernels of ``rigidmotion._generated.quaternion_rotation``, derived in
book/quaternion_rotation.ipynb, printed from the same common-subexpression-eliminated scalar
expressions as loops over a flattened batch: every argument has its batch flattened into the first
axis, all of the same length, followed by the trailing dimensions given in the ``signature`` of its
numpy twin (``rigidmotion._generated.quaternion_rotation.<kernel>.signature``).
:mod:`rigidmotion._backend` flattens and broadcasts the arguments, and compiles these functions with
``numba.njit(cache=True, error_model="numpy")`` when numba is installed, and for large batches also
with ``parallel=True`` and ``prange`` bound to ``numba.prange``: every item is independent of the
others, so the items may be spread over threads.
"""

import math

prange = range

__all__ = ["quat_from_axis_angle", "axis_angle_from_quat", "quat_rotate", "quat_rotate_unit"]


def quat_from_axis_angle(axis, angle_all, out_q):
    """Unit quaternion [cos(angle/2), sin(angle/2) axis] of a rotation about a unit axis.
    Notes eq. (2.78).

    axis : array, shape (..., 3)
    angle : array, shape (...)
    out_q : array, shape (..., 4)
    """
    # flat views of the arrays of items
    _axis = axis.ravel()
    _out_q = out_q.reshape(-1)
    for _i in prange(out_q.shape[0]):
        # inputs
        axis_0 = _axis[3 * _i]
        axis_1 = _axis[3 * _i + 1]
        axis_2 = _axis[3 * _i + 2]
        angle = angle_all[_i]
        # common subexpressions
        x0 = (1 / 2) * angle
        x1 = math.sin(x0)
        # outputs
        _out_q[4 * _i] = math.cos(x0)
        _out_q[4 * _i + 1] = axis_0 * x1
        _out_q[4 * _i + 2] = axis_1 * x1
        _out_q[4 * _i + 3] = axis_2 * x1
    return out_q


def axis_angle_from_quat(q, out_axis, out_angle):
    """Axis q_v/|q_v| and angle 2 atan2(|q_v|, q_0) of a quaternion with q_0 >= 0.
    Notes eq. (2.81)-(2.82).

    q : array, shape (..., 4)
    out_axis : array, shape (..., 3)
    out_angle : array, shape (...)
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_axis = out_axis.reshape(-1)
    for _i in prange(out_axis.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # common subexpressions
        x0 = math.sqrt(q_1**2 + q_2**2 + q_3**2)
        x1 = 1 / x0
        # outputs
        _out_axis[3 * _i] = q_1 * x1
        _out_axis[3 * _i + 1] = q_2 * x1
        _out_axis[3 * _i + 2] = q_3 * x1
        out_angle[_i] = 2 * math.atan2(x0, q_0)
    return out_axis, out_angle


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
    # flat views of the arrays of items
    _q = q.ravel()
    _v = v.ravel()
    _out_v = out_v.reshape(-1)
    _failed = 0
    for _i in prange(out_v.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        v_0 = _v[3 * _i]
        v_1 = _v[3 * _i + 1]
        v_2 = _v[3 * _i + 2]
        # guard
        x0 = v_0**2 + v_1**2 + v_2**2
        n2 = q_0**2 + q_1**2 + q_2**2 + q_3**2
        if not (
            (n2 >= 1.0e-280)
            & (n2 <= 1.0e290)
            & (x0 <= 1.0e290)
            & ((x0 >= 1.0e-280) | ((n2 >= 0.25) & (n2 <= 4)))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        s = 2 / n2
        c_0 = q_2 * v_2 - q_3 * v_1
        c_1 = q_3 * v_0 - q_1 * v_2
        c_2 = q_1 * v_1 - q_2 * v_0
        u_0 = c_0 * s
        u_1 = c_1 * s
        u_2 = c_2 * s
        # outputs
        _out_v[3 * _i] = v_0 + q_0 * u_0 + q_2 * u_2 - q_3 * u_1
        _out_v[3 * _i + 1] = v_1 + q_0 * u_1 + q_3 * u_0 - q_1 * u_2
        _out_v[3 * _i + 2] = v_2 + q_0 * u_2 + q_1 * u_1 - q_2 * u_0
    return _failed


def quat_rotate_unit(q, v, out_v):
    """Vector part of q v q* for a unit quaternion q, as v + w t + q_v x t, t = 2 q_v x v.
    Notes eq. (2.78), (2.80).

    q : array, shape (..., 4)
    v : array, shape (..., 3)
    out_v : array, shape (..., 3)
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _v = v.ravel()
    _out_v = out_v.reshape(-1)
    for _i in prange(out_v.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        v_0 = _v[3 * _i]
        v_1 = _v[3 * _i + 1]
        v_2 = _v[3 * _i + 2]
        # common subexpressions
        x0 = 2 * q_2
        x1 = 2 * v_1
        x2 = v_2 * x0 - q_3 * x1
        x3 = q_1 * x1 - v_0 * x0
        x4 = 2 * q_3 * v_0 - 2 * q_1 * v_2
        # outputs
        _out_v[3 * _i] = v_0 + q_0 * x2 + q_2 * x3 - q_3 * x4
        _out_v[3 * _i + 1] = v_1 + q_3 * x2 + q_0 * x4 - q_1 * x3
        _out_v[3 * _i + 2] = v_2 + q_0 * x3 + q_1 * x4 - q_2 * x2
    return out_v
