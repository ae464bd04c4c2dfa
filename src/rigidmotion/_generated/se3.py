# Generated from book/lie_se3.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Poses as a Lie group: SE(3) (the book's own results).

Kernels derived in book/lie_se3.ipynb. Each takes float arrays whose trailing dimensions are given
in its ``signature`` and whose leading dimensions broadcast, and writes every output component into
the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its ``out``
arrays; a guarded one returns the number of items its guard refused (0: every output is written).
Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.se3``. The public, validated
functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import se3 as _loops

__all__ = ["se3_hat", "se3_vee", "se3_exp", "se3_log_of", "se3_adjoint", "se3_left_jacobian"]


def se3_hat(xi, out_X):
    """The 4x4 twist matrix xi^ of the twist xi = [rho, phi]. Book eq. (se3-hat).

    xi : array, shape (..., 6)
    out_X : array, shape (..., 4, 4)
    """
    # inputs
    xi_0 = xi[..., 0]
    xi_1 = xi[..., 1]
    xi_2 = xi[..., 2]
    xi_3 = xi[..., 3]
    xi_4 = xi[..., 4]
    xi_5 = xi[..., 5]
    # outputs
    out_X[..., 0, 0] = 0
    numpy.negative(xi_5, out=out_X[..., 0, 1])
    out_X[..., 0, 2] = xi_4
    out_X[..., 0, 3] = xi_0
    out_X[..., 1, 0] = xi_5
    out_X[..., 1, 1] = 0
    numpy.negative(xi_3, out=out_X[..., 1, 2])
    out_X[..., 1, 3] = xi_1
    numpy.negative(xi_4, out=out_X[..., 2, 0])
    out_X[..., 2, 1] = xi_3
    out_X[..., 2, 2] = 0
    out_X[..., 2, 3] = xi_2
    out_X[..., 3, 0] = 0
    out_X[..., 3, 1] = 0
    out_X[..., 3, 2] = 0
    out_X[..., 3, 3] = 0
    return out_X


se3_hat.signature = {"inputs": {"xi": (6,)}, "outputs": {"X": (4, 4)}, "guarded": False}
se3_hat.loop = _loops.se3_hat


def se3_vee(X, out_xi):
    """The twist [rho, phi] of a 4x4 twist matrix (skew part of the rotation block).
    Book eq. (se3-hat).

    X : array, shape (..., 4, 4)
    out_xi : array, shape (..., 6)
    """
    # inputs
    X_01 = X[..., 0, 1]
    X_02 = X[..., 0, 2]
    X_03 = X[..., 0, 3]
    X_10 = X[..., 1, 0]
    X_12 = X[..., 1, 2]
    X_13 = X[..., 1, 3]
    X_20 = X[..., 2, 0]
    X_21 = X[..., 2, 1]
    X_23 = X[..., 2, 3]
    # outputs
    out_xi[..., 0] = X_03
    out_xi[..., 1] = X_13
    out_xi[..., 2] = X_23
    numpy.subtract((1 / 2) * X_21, (1 / 2) * X_12, out=out_xi[..., 3])
    numpy.subtract((1 / 2) * X_02, (1 / 2) * X_20, out=out_xi[..., 4])
    numpy.subtract((1 / 2) * X_10, (1 / 2) * X_01, out=out_xi[..., 5])
    return out_xi


se3_vee.signature = {"inputs": {"X": (4, 4)}, "outputs": {"xi": (6,)}, "guarded": False}
se3_vee.loop = _loops.se3_vee


def se3_exp(xi, out_T):
    """The pose exp(xi^) = [[R, V rho], [0, 1]] of a twist xi = [rho, phi]. Book eq. (se3-exp),
    (se3-v).

    xi : array, shape (..., 6)
    out_T : array, shape (..., 4, 4)

    Guard: (rho_sq <= 1.0e+290) & (theta_sq <= 1.0e+290) & (rho_sq*theta_sq**2 <= 1.0e+290) (false
    for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    xi_0 = xi[..., 0]
    xi_1 = xi[..., 1]
    xi_2 = xi[..., 2]
    xi_3 = xi[..., 3]
    xi_4 = xi[..., 4]
    xi_5 = xi[..., 5]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = xi_3**2
        x1 = xi_4**2
        x2 = xi_5**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        rho_sq = xi_0**2 + xi_1**2 + xi_2**2
        _valid = numpy.logical_and(
            numpy.logical_and(
                numpy.less_equal(rho_sq, 1.0e290), numpy.less_equal(theta_sq, 1.0e290)
            ),
            numpy.less_equal(rho_sq * theta_sq**2, 1.0e290),
        )
        _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x8 = -x3
    x16 = 0 - (x0 + x2)
    x20 = 0 - (x0 + x1)
    theta = numpy.sqrt(theta_sq)
    x4 = numpy.greater(theta, 4.5e-8)
    x5 = numpy.greater(theta, 8.2e-8)
    x6 = numpy.greater(theta, 0.88)
    x7 = theta**2
    sin_a_x = numpy.where(x4, theta, 1)
    sin_a = numpy.where(x4, numpy.sin(sin_a_x) / sin_a_x, 1)
    x9 = sin_a * xi_5
    x12 = sin_a * xi_4
    x17 = sin_a * xi_3
    cos_b_x = numpy.where(x5, theta, 1)
    cos_b = numpy.where(x5, 2 * numpy.sin((1 / 2) * cos_b_x) ** 2 / cos_b_x**2, 1 / 2)
    x10 = cos_b * xi_4
    x11 = x10 * xi_3
    x13 = cos_b * xi_5
    x14 = x13 * xi_3
    x18 = x13 * xi_4
    x19 = cos_b * xi_3
    v_c_x = numpy.where(x6, theta, 1)
    v_c = numpy.where(
        x6,
        (v_c_x - numpy.sin(v_c_x)) / v_c_x**3,
        1 / 6
        + x7
        * (
            x7
            * (
                1 / 5040
                + x7
                * (
                    x7 * (1 / 39916800 + x7 * ((1 / 1307674368000) * x7 - 1 / 6227020800))
                    - 1 / 362880
                )
            )
            - 1 / 120
        ),
    )
    x15 = v_c * xi_3
    # outputs
    numpy.add(1, cos_b * x8, out=out_T[..., 0, 0])
    numpy.subtract(x11, x9, out=out_T[..., 0, 1])
    numpy.add(x12, x14, out=out_T[..., 0, 2])
    numpy.add(
        xi_0 * (1 + v_c * x8) + xi_1 * (v_c * xi_3 * xi_4 - x13),
        xi_2 * (x10 + x15 * xi_5),
        out=out_T[..., 0, 3],
    )
    numpy.add(x11, x9, out=out_T[..., 1, 0])
    numpy.add(1, cos_b * x16, out=out_T[..., 1, 1])
    numpy.subtract(x18, x17, out=out_T[..., 1, 2])
    numpy.add(
        xi_0 * (x13 + x15 * xi_4) + xi_1 * (1 + v_c * x16),
        xi_2 * (v_c * xi_4 * xi_5 - x19),
        out=out_T[..., 1, 3],
    )
    numpy.subtract(x14, x12, out=out_T[..., 2, 0])
    numpy.add(x17, x18, out=out_T[..., 2, 1])
    numpy.add(1, cos_b * x20, out=out_T[..., 2, 2])
    numpy.add(
        xi_0 * (v_c * xi_3 * xi_5 - x10) + xi_1 * (x19 + v_c * xi_4 * xi_5),
        xi_2 * (1 + v_c * x20),
        out=out_T[..., 2, 3],
    )
    out_T[..., 3, 0] = 0
    out_T[..., 3, 1] = 0
    out_T[..., 3, 2] = 0
    out_T[..., 3, 3] = 1
    return 0


se3_exp.signature = {"inputs": {"xi": (6,)}, "outputs": {"T": (4, 4)}, "guarded": True}
se3_exp.loop = _loops.se3_exp


def se3_log_of(phi, t, out_xi):
    """The twist [V^-1 t, phi] of the pose with rotation vector phi and translation t.
    Book eq. (se3-vinv).

    phi : array, shape (..., 3)
    t : array, shape (..., 3)
    out_xi : array, shape (..., 6)

    Guard: (rho_sq <= 1.0e+290) & (theta_sq <= 1.0e+290) (false for a NaN or an infinity in any
    input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    phi_0 = phi[..., 0]
    phi_1 = phi[..., 1]
    phi_2 = phi[..., 2]
    t_0 = t[..., 0]
    t_1 = t[..., 1]
    t_2 = t[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        rho_sq = t_0**2 + t_1**2 + t_2**2
        _failed = 0
        if not (
            numpy.size(rho_sq) == 0
            or numpy.size(theta_sq) == 0
            or (
                numpy.maximum.reduce(rho_sq, axis=None) <= 1e290
                and numpy.maximum.reduce(theta_sq, axis=None) <= 1e290
            )
        ):
            _valid = numpy.logical_and(
                numpy.less_equal(rho_sq, 1.0e290), numpy.less_equal(theta_sq, 1.0e290)
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x7 = (1 / 2) * t_2
    x8 = (1 / 2) * phi_2
    x10 = phi_0 * phi_1
    theta = numpy.sqrt(theta_sq)
    x4 = numpy.greater(theta, 1.6)
    x6 = theta**2
    vinv_d_x = numpy.where(x4, theta, 1)
    x5 = (1 / 2) * vinv_d_x
    vinv_d = numpy.where(
        x4,
        (1 - x5 * numpy.cos(x5) / numpy.sin(x5)) / vinv_d_x**2,
        1 / 12
        + x6
        * (
            1 / 720
            + x6
            * (
                1 / 30240
                + x6
                * (
                    1 / 1209600
                    + x6
                    * (
                        1 / 47900160
                        + x6
                        * (
                            691 / 1307674368000
                            + x6
                            * (
                                1 / 74724249600
                                + x6
                                * (
                                    3617 / 10670622842880000
                                    + x6
                                    * (
                                        43867 / 5109094217170944000
                                        + x6
                                        * (
                                            174611 / 802857662698291200000
                                            + x6
                                            * (
                                                77683 / 14101100039391805440000
                                                + (236364091 / 1693824136731743669452800000) * x6
                                            )
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
        ),
    )
    x9 = t_1 * vinv_d
    x11 = t_2 * vinv_d
    x12 = phi_2 * x11
    x13 = t_0 * vinv_d
    # outputs
    numpy.subtract(
        t_0 + x10 * x9 + phi_0 * x12 + t_1 * x8, x13 * x3 + phi_1 * x7, out=out_xi[..., 0]
    )
    numpy.subtract(
        t_1 + x10 * x13 + phi_1 * x12 + phi_0 * x7 + x9 * (0 - (x0 + x2)),
        t_0 * x8,
        out=out_xi[..., 1],
    )
    numpy.subtract(
        t_2
        + x11 * (0 - (x0 + x1))
        + (1 / 2) * phi_1 * t_0
        + phi_0 * phi_2 * x13
        + phi_1 * phi_2 * x9,
        (1 / 2) * phi_0 * t_1,
        out=out_xi[..., 2],
    )
    out_xi[..., 3] = phi_0
    out_xi[..., 4] = phi_1
    out_xi[..., 5] = phi_2
    return 0


se3_log_of.signature = {
    "inputs": {"phi": (3,), "t": (3,)},
    "outputs": {"xi": (6,)},
    "guarded": True,
}
se3_log_of.loop = _loops.se3_log_of


def se3_adjoint(R, t, out_Ad):
    """The 6x6 adjoint [[R, t^ R], [0, R]] of a pose. Book eq. (se3-adjoint).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    out_Ad : array, shape (..., 6, 6)
    """
    # inputs
    R_00 = R[..., 0, 0]
    R_01 = R[..., 0, 1]
    R_02 = R[..., 0, 2]
    R_10 = R[..., 1, 0]
    R_11 = R[..., 1, 1]
    R_12 = R[..., 1, 2]
    R_20 = R[..., 2, 0]
    R_21 = R[..., 2, 1]
    R_22 = R[..., 2, 2]
    t_0 = t[..., 0]
    t_1 = t[..., 1]
    t_2 = t[..., 2]
    # outputs
    out_Ad[..., 0, 0] = R_00
    out_Ad[..., 0, 1] = R_01
    out_Ad[..., 0, 2] = R_02
    numpy.subtract(R_20 * t_1, R_10 * t_2, out=out_Ad[..., 0, 3])
    numpy.subtract(R_21 * t_1, R_11 * t_2, out=out_Ad[..., 0, 4])
    numpy.subtract(R_22 * t_1, R_12 * t_2, out=out_Ad[..., 0, 5])
    out_Ad[..., 1, 0] = R_10
    out_Ad[..., 1, 1] = R_11
    out_Ad[..., 1, 2] = R_12
    numpy.subtract(R_00 * t_2, R_20 * t_0, out=out_Ad[..., 1, 3])
    numpy.subtract(R_01 * t_2, R_21 * t_0, out=out_Ad[..., 1, 4])
    numpy.subtract(R_02 * t_2, R_22 * t_0, out=out_Ad[..., 1, 5])
    out_Ad[..., 2, 0] = R_20
    out_Ad[..., 2, 1] = R_21
    out_Ad[..., 2, 2] = R_22
    numpy.subtract(R_10 * t_0, R_00 * t_1, out=out_Ad[..., 2, 3])
    numpy.subtract(R_11 * t_0, R_01 * t_1, out=out_Ad[..., 2, 4])
    numpy.subtract(R_12 * t_0, R_02 * t_1, out=out_Ad[..., 2, 5])
    out_Ad[..., 3, 0] = 0
    out_Ad[..., 3, 1] = 0
    out_Ad[..., 3, 2] = 0
    out_Ad[..., 3, 3] = R_00
    out_Ad[..., 3, 4] = R_01
    out_Ad[..., 3, 5] = R_02
    out_Ad[..., 4, 0] = 0
    out_Ad[..., 4, 1] = 0
    out_Ad[..., 4, 2] = 0
    out_Ad[..., 4, 3] = R_10
    out_Ad[..., 4, 4] = R_11
    out_Ad[..., 4, 5] = R_12
    out_Ad[..., 5, 0] = 0
    out_Ad[..., 5, 1] = 0
    out_Ad[..., 5, 2] = 0
    out_Ad[..., 5, 3] = R_20
    out_Ad[..., 5, 4] = R_21
    out_Ad[..., 5, 5] = R_22
    return out_Ad


se3_adjoint.signature = {
    "inputs": {"R": (3, 3), "t": (3,)},
    "outputs": {"Ad": (6, 6)},
    "guarded": False,
}
se3_adjoint.loop = _loops.se3_adjoint


def se3_left_jacobian(xi, out_J):
    """The 6x6 left Jacobian [[J, Q], [0, J]] of a twist xi = [rho, phi]. Book eq. (se3-q).

    xi : array, shape (..., 6)
    out_J : array, shape (..., 6, 6)

    Guard: (rho_sq <= 1.0e+290) & (theta_sq <= 1.0e+290) & (rho_sq*theta_sq**3 <= 1.0e+290) (false
    for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    xi_0 = xi[..., 0]
    xi_1 = xi[..., 1]
    xi_2 = xi[..., 2]
    xi_3 = xi[..., 3]
    xi_4 = xi[..., 4]
    xi_5 = xi[..., 5]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = xi_3**2
        x1 = xi_4**2
        x2 = xi_5**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        rho_sq = xi_0**2 + xi_1**2 + xi_2**2
        _valid = numpy.logical_and(
            numpy.logical_and(
                numpy.less_equal(rho_sq, 1.0e290), numpy.less_equal(theta_sq, 1.0e290)
            ),
            numpy.less_equal(rho_sq * theta_sq**3, 1.0e290),
        )
        _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x9 = -x3
    x16 = xi_1 * xi_4
    x17 = 2 * x16
    x18 = xi_2 * xi_5
    x19 = 2 * x18
    x20 = xi_0 * xi_4
    x21 = x20 * xi_3
    x22 = 0 - (x16 + x18)
    x23 = x22 * xi_4 - x21
    x24 = xi_0 * xi_5
    x25 = x24 * xi_3
    x26 = x22 * xi_5
    x27 = x25 - x26
    x28 = x9 * xi_1 - x21
    x29 = x9 * xi_2
    x30 = x25 - x29
    x31 = (1 / 2) * xi_2
    x32 = xi_1 * xi_3
    x33 = x20 + x32
    x34 = 3 * x16
    x35 = 3 * x18
    x36 = 0 - (x34 + x35)
    x37 = x32 * xi_5
    x38 = xi_2 * xi_3
    x39 = -x38 * xi_4
    x40 = 0 - (x37 + x39)
    x41 = (1 / 2) * xi_1
    x42 = x22 * xi_4
    x43 = x24 + x38
    x45 = 0 - (x0 + x2)
    x49 = xi_0 * xi_3
    x50 = 0 - (x18 + x49)
    x51 = x50 * xi_5
    x52 = x16 * xi_5
    x53 = 3 * x49
    x54 = 0 - (x35 + x53)
    x55 = x20 * xi_5
    x56 = x39 + x55
    x57 = x50 * xi_3
    x58 = x16 * xi_3 - x57
    x59 = x45 * xi_0
    x60 = xi_1 * xi_3 * xi_4 - x59
    x61 = 2 * x49
    x62 = x50 * xi_5 - x52
    x63 = x45 * xi_2 - x52
    x64 = (1 / 2) * xi_0
    x65 = xi_1 * xi_5 + xi_2 * xi_4
    x68 = 0 - (x0 + x1)
    x70 = 0 - (x16 + x49)
    x71 = x70 * xi_4
    x72 = x18 * xi_4 - x71
    x73 = 0 - (x34 + x53)
    x74 = x68 * xi_1
    x75 = x37 - x55
    x76 = x18 * xi_3
    x77 = x70 * xi_3 - x76
    x78 = -x76
    x79 = x68 * xi_0
    x80 = x78 + x79
    x81 = x70 * xi_3
    x82 = xi_2 * xi_4 * xi_5 - x74
    theta = numpy.sqrt(theta_sq)
    x4 = numpy.greater(theta, 8.2e-8)
    x5 = numpy.greater(theta, 0.88)
    x6 = theta**2
    x7 = numpy.greater(theta, 1.9)
    x8 = numpy.greater(theta, 2.8)
    cos_b_x = numpy.where(x4, theta, 1)
    cos_b = numpy.where(x4, 2 * numpy.sin((1 / 2) * cos_b_x) ** 2 / cos_b_x**2, 1 / 2)
    x11 = cos_b * xi_5
    x13 = cos_b * xi_4
    x47 = cos_b * xi_3
    v_c_x = numpy.where(x5, theta, 1)
    v_c = numpy.where(
        x5,
        (v_c_x - numpy.sin(v_c_x)) / v_c_x**3,
        1 / 6
        + x6
        * (
            x6
            * (
                1 / 5040
                + x6
                * (
                    x6 * (1 / 39916800 + x6 * ((1 / 1307674368000) * x6 - 1 / 6227020800))
                    - 1 / 362880
                )
            )
            - 1 / 120
        ),
    )
    x10 = 1 + v_c * x9
    x12 = v_c * xi_3 * xi_4 - x11
    x14 = v_c * xi_3
    x15 = x13 + x14 * xi_5
    x44 = x11 + x14 * xi_4
    x46 = 1 + v_c * x45
    x48 = v_c * xi_4 * xi_5 - x47
    x66 = v_c * xi_3 * xi_5 - x13
    x67 = x47 + v_c * xi_4 * xi_5
    x69 = 1 + v_c * x68
    q_c2_x = numpy.where(x7, theta, 1)
    q_c2 = numpy.where(
        x7,
        (1 / 2) * (q_c2_x**2 + 2 * numpy.cos(q_c2_x) - 2) / q_c2_x**4,
        1 / 24
        + x6
        * (
            x6
            * (
                1 / 40320
                + x6
                * (
                    x6
                    * (
                        1 / 479001600
                        + x6
                        * (
                            x6
                            * (
                                1 / 20922789888000
                                + x6 * ((1 / 2432902008176640000) * x6 - 1 / 6402373705728000)
                            )
                            - 1 / 87178291200
                        )
                    )
                    - 1 / 3628800
                )
            )
            - 1 / 720
        ),
    )
    q_c3_x = numpy.where(x8, theta, 1)
    q_c3 = numpy.where(
        x8,
        (1 / 2) * (2 * q_c3_x + q_c3_x * numpy.cos(q_c3_x) - 3 * numpy.sin(q_c3_x)) / q_c3_x**5,
        1 / 120
        + x6
        * (
            x6
            * (
                1 / 120960
                + x6
                * (
                    x6
                    * (
                        1 / 1245404160
                        + x6
                        * (
                            x6
                            * (
                                1 / 50812489728000
                                + x6
                                * (
                                    x6
                                    * (
                                        1 / 5676771352412160000
                                        + x6
                                        * (
                                            (1 / 1410110003939180544000000) * x6
                                            - 1 / 2585201673888497664000
                                        )
                                    )
                                    - 1 / 15205637551104000
                                )
                            )
                            - 1 / 217945728000
                        )
                    )
                    - 1 / 9979200
                )
            )
            - 1 / 2520
        ),
    )
    # outputs
    out_J[..., 0, 0] = x10
    out_J[..., 0, 1] = x12
    out_J[..., 0, 2] = x15
    numpy.add(
        q_c3 * (x27 * xi_5 + x30 * xi_5 - x23 * xi_4 - x28 * xi_4),
        v_c * (0 - (x17 + x19)),
        out=out_J[..., 0, 3],
    )
    numpy.subtract(
        q_c2 * (x0 * xi_2 + x36 * xi_5 - x26 - x29 - 2 * x25)
        + q_c3 * (x23 * xi_3 + x28 * xi_3 - x40 * xi_5)
        + v_c * (x27 + x33),
        x31,
        out=out_J[..., 0, 4],
    )
    numpy.add(
        x41
        + q_c2 * (x42 + 2 * x21 + x9 * xi_1 - x0 * xi_1 - x36 * xi_4)
        + q_c3 * (x40 * xi_4 - x27 * xi_3 - x30 * xi_3),
        v_c * (x42 + x43 - x21),
        out=out_J[..., 0, 5],
    )
    out_J[..., 1, 0] = x44
    out_J[..., 1, 1] = x46
    out_J[..., 1, 2] = x48
    numpy.add(
        x31
        + q_c2 * (x51 + x17 * xi_5 + x45 * xi_2 - x1 * xi_2 - x54 * xi_5)
        + q_c3 * (x56 * xi_5 - x58 * xi_4 - x60 * xi_4),
        v_c * (x33 + x51 - x52),
        out=out_J[..., 1, 3],
    )
    numpy.add(
        q_c3 * (x58 * xi_3 + x60 * xi_3 - x62 * xi_5 - x63 * xi_5),
        v_c * (0 - (x19 + x61)),
        out=out_J[..., 1, 4],
    )
    numpy.subtract(
        q_c2 * (x1 * xi_0 + x54 * xi_3 - x57 - x59 - x17 * xi_3)
        + q_c3 * (x62 * xi_4 + x63 * xi_4 - x56 * xi_3)
        + v_c * (x58 + x65),
        x64,
        out=out_J[..., 1, 5],
    )
    out_J[..., 2, 0] = x66
    out_J[..., 2, 1] = x67
    out_J[..., 2, 2] = x69
    numpy.subtract(
        q_c2 * (x2 * xi_1 + x73 * xi_4 - x71 - x74 - x19 * xi_4)
        + q_c3 * (x77 * xi_5 + x80 * xi_5 - x75 * xi_4)
        + v_c * (x43 + x72),
        x41,
        out=out_J[..., 2, 3],
    )
    numpy.add(
        x64
        + q_c2 * (x79 + x81 + x19 * xi_3 - x2 * xi_0 - x73 * xi_3)
        + q_c3 * (x75 * xi_3 - x72 * xi_5 - x82 * xi_5),
        v_c * (x65 + x78 + x81),
        out=out_J[..., 2, 4],
    )
    numpy.add(
        q_c3 * (x72 * xi_4 + x82 * xi_4 - x77 * xi_3 - x80 * xi_3),
        v_c * (0 - (x17 + x61)),
        out=out_J[..., 2, 5],
    )
    out_J[..., 3, 0] = 0
    out_J[..., 3, 1] = 0
    out_J[..., 3, 2] = 0
    out_J[..., 3, 3] = x10
    out_J[..., 3, 4] = x12
    out_J[..., 3, 5] = x15
    out_J[..., 4, 0] = 0
    out_J[..., 4, 1] = 0
    out_J[..., 4, 2] = 0
    out_J[..., 4, 3] = x44
    out_J[..., 4, 4] = x46
    out_J[..., 4, 5] = x48
    out_J[..., 5, 0] = 0
    out_J[..., 5, 1] = 0
    out_J[..., 5, 2] = 0
    out_J[..., 5, 3] = x66
    out_J[..., 5, 4] = x67
    out_J[..., 5, 5] = x69
    return 0


se3_left_jacobian.signature = {"inputs": {"xi": (6,)}, "outputs": {"J": (6, 6)}, "guarded": True}
se3_left_jacobian.loop = _loops.se3_left_jacobian
