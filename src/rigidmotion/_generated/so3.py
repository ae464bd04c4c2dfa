# Generated from book/lie_so3.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Rotations as a Lie group: the Jacobians of SO(3).

Kernels derived in book/lie_so3.ipynb. Each takes float arrays whose trailing dimensions are given
in its ``signature`` and whose leading dimensions broadcast, and writes every output component into
the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its ``out``
arrays; a guarded one returns the number of items its guard refused (0: every output is written).
Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.so3``. The public, validated
functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import so3 as _loops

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
    # inputs
    phi_0 = phi[..., 0]
    phi_1 = phi[..., 1]
    phi_2 = phi[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        _failed = 0
        if not (numpy.size(theta_sq) == 0 or (numpy.maximum.reduce(theta_sq, axis=None) <= 1e290)):
            _valid = numpy.less_equal(theta_sq, 1.0e290)
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    theta = numpy.sqrt(theta_sq)
    x4 = numpy.greater(theta, 0.075)
    x5 = theta**2
    x6 = numpy.greater(theta, 0.58)
    a_x = numpy.where(x4, theta, 1)
    a = numpy.where(
        x4,
        2 * numpy.sin((1 / 2) * a_x) ** 2 / a_x**2,
        1 / 2 + x5 * (x5 * (1 / 720 - (1 / 40320) * x5) - 1 / 24),
    )
    x7 = a * phi_2
    x8 = a * phi_1
    x10 = a * phi_0
    b_x = numpy.where(x6, theta, 1)
    b = numpy.where(
        x6,
        (b_x - numpy.sin(b_x)) / b_x**3,
        1 / 6
        + x5
        * (
            x5 * (1 / 5040 + x5 * (x5 * (1 / 39916800 - (1 / 6227020800) * x5) - 1 / 362880))
            - 1 / 120
        ),
    )
    x9 = b * phi_0
    # outputs
    numpy.subtract(1, b * x3, out=out_J[..., 0, 0])
    numpy.subtract(b * phi_0 * phi_1, x7, out=out_J[..., 0, 1])
    numpy.add(x8, phi_2 * x9, out=out_J[..., 0, 2])
    numpy.add(x7, phi_1 * x9, out=out_J[..., 1, 0])
    numpy.add(1, b * (0 - (x0 + x2)), out=out_J[..., 1, 1])
    numpy.subtract(b * phi_1 * phi_2, x10, out=out_J[..., 1, 2])
    numpy.subtract(b * phi_0 * phi_2, x8, out=out_J[..., 2, 0])
    numpy.add(x10, b * phi_1 * phi_2, out=out_J[..., 2, 1])
    numpy.add(1, b * (0 - (x0 + x1)), out=out_J[..., 2, 2])
    return 0


so3_left_jacobian.signature = {"inputs": {"phi": (3,)}, "outputs": {"J": (3, 3)}, "guarded": True}
so3_left_jacobian.loop = _loops.so3_left_jacobian


def so3_right_jacobian(phi, out_J):
    """Right Jacobian J_r(phi) = J_l(phi)^T. Book eq. (so3-jr).

    phi : array, shape (..., 3)
    out_J : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    phi_0 = phi[..., 0]
    phi_1 = phi[..., 1]
    phi_2 = phi[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        _failed = 0
        if not (numpy.size(theta_sq) == 0 or (numpy.maximum.reduce(theta_sq, axis=None) <= 1e290)):
            _valid = numpy.less_equal(theta_sq, 1.0e290)
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    theta = numpy.sqrt(theta_sq)
    x4 = numpy.greater(theta, 0.075)
    x5 = theta**2
    x6 = numpy.greater(theta, 0.58)
    a_x = numpy.where(x4, theta, 1)
    a = numpy.where(
        x4,
        2 * numpy.sin((1 / 2) * a_x) ** 2 / a_x**2,
        1 / 2 + x5 * (x5 * (1 / 720 - (1 / 40320) * x5) - 1 / 24),
    )
    x7 = a * phi_2
    x9 = a * phi_1
    x10 = a * phi_0
    b_x = numpy.where(x6, theta, 1)
    b = numpy.where(
        x6,
        (b_x - numpy.sin(b_x)) / b_x**3,
        1 / 6
        + x5
        * (
            x5 * (1 / 5040 + x5 * (x5 * (1 / 39916800 - (1 / 6227020800) * x5) - 1 / 362880))
            - 1 / 120
        ),
    )
    x8 = b * phi_0
    # outputs
    numpy.subtract(1, b * x3, out=out_J[..., 0, 0])
    numpy.add(x7, phi_1 * x8, out=out_J[..., 0, 1])
    numpy.subtract(b * phi_0 * phi_2, x9, out=out_J[..., 0, 2])
    numpy.subtract(b * phi_0 * phi_1, x7, out=out_J[..., 1, 0])
    numpy.add(1, b * (0 - (x0 + x2)), out=out_J[..., 1, 1])
    numpy.add(x10, b * phi_1 * phi_2, out=out_J[..., 1, 2])
    numpy.add(x9, phi_2 * x8, out=out_J[..., 2, 0])
    numpy.subtract(b * phi_1 * phi_2, x10, out=out_J[..., 2, 1])
    numpy.add(1, b * (0 - (x0 + x1)), out=out_J[..., 2, 2])
    return 0


so3_right_jacobian.signature = {"inputs": {"phi": (3,)}, "outputs": {"J": (3, 3)}, "guarded": True}
so3_right_jacobian.loop = _loops.so3_right_jacobian


def so3_left_jacobian_inv(phi, out_J):
    """Inverse of the left Jacobian of SO(3). Book eq. (so3-jl-inv).

    phi : array, shape (..., 3)
    out_J : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    phi_0 = phi[..., 0]
    phi_1 = phi[..., 1]
    phi_2 = phi[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        _failed = 0
        if not (numpy.size(theta_sq) == 0 or (numpy.maximum.reduce(theta_sq, axis=None) <= 1e290)):
            _valid = numpy.less_equal(theta_sq, 1.0e290)
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x7 = (1 / 2) * phi_2
    x10 = (1 / 2) * phi_1
    x12 = (1 / 2) * phi_0
    theta = numpy.sqrt(theta_sq)
    x4 = numpy.greater(theta, 0.5)
    x6 = theta**2
    c_x = numpy.where(x4, theta, 1)
    x5 = (1 / 2) * c_x
    c = numpy.where(
        x4,
        (1 - x5 * numpy.cos(x5) / numpy.sin(x5)) / c_x**2,
        1 / 12
        + x6
        * (
            1 / 720
            + x6
            * (1 / 30240 + x6 * (1 / 1209600 + x6 * (1 / 47900160 + (691 / 1307674368000) * x6)))
        ),
    )
    x8 = c * phi_0
    x9 = phi_1 * x8
    x11 = phi_2 * x8
    x13 = c * phi_1 * phi_2
    # outputs
    numpy.subtract(1, c * x3, out=out_J[..., 0, 0])
    numpy.add(x7, x9, out=out_J[..., 0, 1])
    numpy.subtract(x11, x10, out=out_J[..., 0, 2])
    numpy.subtract(x9, x7, out=out_J[..., 1, 0])
    numpy.add(1, c * (0 - (x0 + x2)), out=out_J[..., 1, 1])
    numpy.add(x12, x13, out=out_J[..., 1, 2])
    numpy.add(x10, x11, out=out_J[..., 2, 0])
    numpy.subtract(x13, x12, out=out_J[..., 2, 1])
    numpy.add(1, c * (0 - (x0 + x1)), out=out_J[..., 2, 2])
    return 0


so3_left_jacobian_inv.signature = {
    "inputs": {"phi": (3,)},
    "outputs": {"J": (3, 3)},
    "guarded": True,
}
so3_left_jacobian_inv.loop = _loops.so3_left_jacobian_inv


def so3_right_jacobian_inv(phi, out_J):
    """Inverse of the right Jacobian of SO(3). Book eq. (so3-jr-inv).

    phi : array, shape (..., 3)
    out_J : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    phi_0 = phi[..., 0]
    phi_1 = phi[..., 1]
    phi_2 = phi[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        _failed = 0
        if not (numpy.size(theta_sq) == 0 or (numpy.maximum.reduce(theta_sq, axis=None) <= 1e290)):
            _valid = numpy.less_equal(theta_sq, 1.0e290)
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x7 = (1 / 2) * phi_2
    x10 = (1 / 2) * phi_1
    x12 = (1 / 2) * phi_0
    theta = numpy.sqrt(theta_sq)
    x4 = numpy.greater(theta, 0.5)
    x6 = theta**2
    c_x = numpy.where(x4, theta, 1)
    x5 = (1 / 2) * c_x
    c = numpy.where(
        x4,
        (1 - x5 * numpy.cos(x5) / numpy.sin(x5)) / c_x**2,
        1 / 12
        + x6
        * (
            1 / 720
            + x6
            * (1 / 30240 + x6 * (1 / 1209600 + x6 * (1 / 47900160 + (691 / 1307674368000) * x6)))
        ),
    )
    x8 = c * phi_0
    x9 = phi_1 * x8
    x11 = phi_2 * x8
    x13 = c * phi_1 * phi_2
    # outputs
    numpy.subtract(1, c * x3, out=out_J[..., 0, 0])
    numpy.subtract(x9, x7, out=out_J[..., 0, 1])
    numpy.add(x10, x11, out=out_J[..., 0, 2])
    numpy.add(x7, x9, out=out_J[..., 1, 0])
    numpy.add(1, c * (0 - (x0 + x2)), out=out_J[..., 1, 1])
    numpy.subtract(x13, x12, out=out_J[..., 1, 2])
    numpy.subtract(x11, x10, out=out_J[..., 2, 0])
    numpy.add(x12, x13, out=out_J[..., 2, 1])
    numpy.add(1, c * (0 - (x0 + x1)), out=out_J[..., 2, 2])
    return 0


so3_right_jacobian_inv.signature = {
    "inputs": {"phi": (3,)},
    "outputs": {"J": (3, 3)},
    "guarded": True,
}
so3_right_jacobian_inv.loop = _loops.so3_right_jacobian_inv
