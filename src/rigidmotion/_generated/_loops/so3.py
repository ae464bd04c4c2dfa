# Generated from book/lie_so3.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Rotations as a Lie group: the Jacobians of SO(3). Loop variant.

The kernels of ``rigidmotion._generated.so3``, derived in book/lie_so3.ipynb, printed from the same
common-subexpression-eliminated scalar expressions as loops over a flattened batch: every argument
has its batch flattened into the first axis, all of the same length, followed by the trailing
dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.so3.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = [
    "so3_left_jacobian",
    "so3_right_jacobian",
    "so3_left_jacobian_inv",
    "so3_right_jacobian_inv",
]


def so3_left_jacobian(phi, out_J):
    """Left Jacobian J_l(phi) of the exponential map of SO(3). Book eq. (so3-jl).

    phi : array, shape (..., 3)
    out_J : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _phi = phi.ravel()
    _out_J = out_J.reshape(-1)
    _failed = 0
    for _i in prange(out_J.shape[0]):
        # inputs
        phi_0 = _phi[3 * _i]
        phi_1 = _phi[3 * _i + 1]
        phi_2 = _phi[3 * _i + 2]
        # guard
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        if not (theta_sq <= 1.0e290):
            _failed += 1
            continue
        # steps and common subexpressions
        theta = math.sqrt(theta_sq)
        x4 = theta > 0.075
        x5 = theta**2
        x6 = theta > 0.58
        a_x = 1
        a_x = theta if x4 else a_x
        a = (
            (2 * math.sin((1 / 2) * a_x) ** 2 / a_x**2)
            if x4
            else (1 / 2 + x5 * (x5 * (1 / 720 - (1 / 40320) * x5) - 1 / 24))
        )
        x7 = a * phi_2
        x8 = a * phi_1
        x10 = a * phi_0
        b_x = 1
        b_x = theta if x6 else b_x
        b = (
            ((b_x - math.sin(b_x)) / b_x**3)
            if x6
            else (
                1 / 6
                + x5
                * (
                    x5
                    * (1 / 5040 + x5 * (x5 * (1 / 39916800 - (1 / 6227020800) * x5) - 1 / 362880))
                    - 1 / 120
                )
            )
        )
        x9 = b * phi_0
        # outputs
        _out_J[9 * _i] = 1 - b * x3
        _out_J[9 * _i + 1] = b * phi_0 * phi_1 - x7
        _out_J[9 * _i + 2] = x8 + phi_2 * x9
        _out_J[9 * _i + 3] = x7 + phi_1 * x9
        _out_J[9 * _i + 4] = 1 + b * (0 - (x0 + x2))
        _out_J[9 * _i + 5] = b * phi_1 * phi_2 - x10
        _out_J[9 * _i + 6] = b * phi_0 * phi_2 - x8
        _out_J[9 * _i + 7] = x10 + b * phi_1 * phi_2
        _out_J[9 * _i + 8] = 1 + b * (0 - (x0 + x1))
    return _failed


def so3_right_jacobian(phi, out_J):
    """Right Jacobian J_r(phi) = J_l(phi)^T. Book eq. (so3-jr).

    phi : array, shape (..., 3)
    out_J : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _phi = phi.ravel()
    _out_J = out_J.reshape(-1)
    _failed = 0
    for _i in prange(out_J.shape[0]):
        # inputs
        phi_0 = _phi[3 * _i]
        phi_1 = _phi[3 * _i + 1]
        phi_2 = _phi[3 * _i + 2]
        # guard
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        if not (theta_sq <= 1.0e290):
            _failed += 1
            continue
        # steps and common subexpressions
        theta = math.sqrt(theta_sq)
        x4 = theta > 0.075
        x5 = theta**2
        x6 = theta > 0.58
        a_x = 1
        a_x = theta if x4 else a_x
        a = (
            (2 * math.sin((1 / 2) * a_x) ** 2 / a_x**2)
            if x4
            else (1 / 2 + x5 * (x5 * (1 / 720 - (1 / 40320) * x5) - 1 / 24))
        )
        x7 = a * phi_2
        x9 = a * phi_1
        x10 = a * phi_0
        b_x = 1
        b_x = theta if x6 else b_x
        b = (
            ((b_x - math.sin(b_x)) / b_x**3)
            if x6
            else (
                1 / 6
                + x5
                * (
                    x5
                    * (1 / 5040 + x5 * (x5 * (1 / 39916800 - (1 / 6227020800) * x5) - 1 / 362880))
                    - 1 / 120
                )
            )
        )
        x8 = b * phi_0
        # outputs
        _out_J[9 * _i] = 1 - b * x3
        _out_J[9 * _i + 1] = x7 + phi_1 * x8
        _out_J[9 * _i + 2] = b * phi_0 * phi_2 - x9
        _out_J[9 * _i + 3] = b * phi_0 * phi_1 - x7
        _out_J[9 * _i + 4] = 1 + b * (0 - (x0 + x2))
        _out_J[9 * _i + 5] = x10 + b * phi_1 * phi_2
        _out_J[9 * _i + 6] = x9 + phi_2 * x8
        _out_J[9 * _i + 7] = b * phi_1 * phi_2 - x10
        _out_J[9 * _i + 8] = 1 + b * (0 - (x0 + x1))
    return _failed


def so3_left_jacobian_inv(phi, out_J):
    """Inverse of the left Jacobian of SO(3). Book eq. (so3-jl-inv).

    phi : array, shape (..., 3)
    out_J : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _phi = phi.ravel()
    _out_J = out_J.reshape(-1)
    _failed = 0
    for _i in prange(out_J.shape[0]):
        # inputs
        phi_0 = _phi[3 * _i]
        phi_1 = _phi[3 * _i + 1]
        phi_2 = _phi[3 * _i + 2]
        # guard
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        if not (theta_sq <= 1.0e290):
            _failed += 1
            continue
        # steps and common subexpressions
        x7 = (1 / 2) * phi_2
        x10 = (1 / 2) * phi_1
        x12 = (1 / 2) * phi_0
        theta = math.sqrt(theta_sq)
        x4 = theta > 0.5
        x6 = theta**2
        c_x = 1
        c_x = theta if x4 else c_x
        x5 = (1 / 2) * c_x
        c = (
            ((1 - x5 * math.cos(x5) / math.sin(x5)) / c_x**2)
            if x4
            else (
                1 / 12
                + x6
                * (
                    1 / 720
                    + x6
                    * (
                        1 / 30240
                        + x6 * (1 / 1209600 + x6 * (1 / 47900160 + (691 / 1307674368000) * x6))
                    )
                )
            )
        )
        x8 = c * phi_0
        x9 = phi_1 * x8
        x11 = phi_2 * x8
        x13 = c * phi_1 * phi_2
        # outputs
        _out_J[9 * _i] = 1 - c * x3
        _out_J[9 * _i + 1] = x7 + x9
        _out_J[9 * _i + 2] = x11 - x10
        _out_J[9 * _i + 3] = x9 - x7
        _out_J[9 * _i + 4] = 1 + c * (0 - (x0 + x2))
        _out_J[9 * _i + 5] = x12 + x13
        _out_J[9 * _i + 6] = x10 + x11
        _out_J[9 * _i + 7] = x13 - x12
        _out_J[9 * _i + 8] = 1 + c * (0 - (x0 + x1))
    return _failed


def so3_right_jacobian_inv(phi, out_J):
    """Inverse of the right Jacobian of SO(3). Book eq. (so3-jr-inv).

    phi : array, shape (..., 3)
    out_J : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _phi = phi.ravel()
    _out_J = out_J.reshape(-1)
    _failed = 0
    for _i in prange(out_J.shape[0]):
        # inputs
        phi_0 = _phi[3 * _i]
        phi_1 = _phi[3 * _i + 1]
        phi_2 = _phi[3 * _i + 2]
        # guard
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        if not (theta_sq <= 1.0e290):
            _failed += 1
            continue
        # steps and common subexpressions
        x7 = (1 / 2) * phi_2
        x10 = (1 / 2) * phi_1
        x12 = (1 / 2) * phi_0
        theta = math.sqrt(theta_sq)
        x4 = theta > 0.5
        x6 = theta**2
        c_x = 1
        c_x = theta if x4 else c_x
        x5 = (1 / 2) * c_x
        c = (
            ((1 - x5 * math.cos(x5) / math.sin(x5)) / c_x**2)
            if x4
            else (
                1 / 12
                + x6
                * (
                    1 / 720
                    + x6
                    * (
                        1 / 30240
                        + x6 * (1 / 1209600 + x6 * (1 / 47900160 + (691 / 1307674368000) * x6))
                    )
                )
            )
        )
        x8 = c * phi_0
        x9 = phi_1 * x8
        x11 = phi_2 * x8
        x13 = c * phi_1 * phi_2
        # outputs
        _out_J[9 * _i] = 1 - c * x3
        _out_J[9 * _i + 1] = x9 - x7
        _out_J[9 * _i + 2] = x10 + x11
        _out_J[9 * _i + 3] = x7 + x9
        _out_J[9 * _i + 4] = 1 + c * (0 - (x0 + x2))
        _out_J[9 * _i + 5] = x13 - x12
        _out_J[9 * _i + 6] = x11 - x10
        _out_J[9 * _i + 7] = x12 + x13
        _out_J[9 * _i + 8] = 1 + c * (0 - (x0 + x1))
    return _failed
