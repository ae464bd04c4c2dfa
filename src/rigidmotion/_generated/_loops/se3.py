# Generated from book/lie_se3.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Poses as a Lie group: SE(3) (the book's own results). Loop variant.

The kernels of ``rigidmotion._generated.se3``, derived in book/lie_se3.ipynb, printed from the same
common-subexpression-eliminated scalar expressions as loops over a flattened batch: every argument
has its batch flattened into the first axis, all of the same length, followed by the trailing
dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.se3.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = ["se3_hat", "se3_vee", "se3_exp", "se3_log_of", "se3_adjoint", "se3_left_jacobian"]


def se3_hat(xi, out_X):
    """The 4x4 twist matrix xi^ of the twist xi = [rho, phi]. Book eq. (se3-hat).

    xi : array, shape (..., 6)
    out_X : array, shape (..., 4, 4)
    """
    for _i in prange(out_X.shape[0]):
        # inputs
        xi_0 = xi[_i, 0]
        xi_1 = xi[_i, 1]
        xi_2 = xi[_i, 2]
        xi_3 = xi[_i, 3]
        xi_4 = xi[_i, 4]
        xi_5 = xi[_i, 5]
        # outputs
        out_X[_i, 0, 0] = 0
        out_X[_i, 0, 1] = -xi_5
        out_X[_i, 0, 2] = xi_4
        out_X[_i, 0, 3] = xi_0
        out_X[_i, 1, 0] = xi_5
        out_X[_i, 1, 1] = 0
        out_X[_i, 1, 2] = -xi_3
        out_X[_i, 1, 3] = xi_1
        out_X[_i, 2, 0] = -xi_4
        out_X[_i, 2, 1] = xi_3
        out_X[_i, 2, 2] = 0
        out_X[_i, 2, 3] = xi_2
        out_X[_i, 3, 0] = 0
        out_X[_i, 3, 1] = 0
        out_X[_i, 3, 2] = 0
        out_X[_i, 3, 3] = 0
    return out_X


def se3_vee(X, out_xi):
    """The twist [rho, phi] of a 4x4 twist matrix (skew part of the rotation block).
    Book eq. (se3-hat).

    X : array, shape (..., 4, 4)
    out_xi : array, shape (..., 6)
    """
    for _i in prange(out_xi.shape[0]):
        # inputs
        X_01 = X[_i, 0, 1]
        X_02 = X[_i, 0, 2]
        X_03 = X[_i, 0, 3]
        X_10 = X[_i, 1, 0]
        X_12 = X[_i, 1, 2]
        X_13 = X[_i, 1, 3]
        X_20 = X[_i, 2, 0]
        X_21 = X[_i, 2, 1]
        X_23 = X[_i, 2, 3]
        # outputs
        out_xi[_i, 0] = X_03
        out_xi[_i, 1] = X_13
        out_xi[_i, 2] = X_23
        out_xi[_i, 3] = (1 / 2) * X_21 - (1 / 2) * X_12
        out_xi[_i, 4] = (1 / 2) * X_02 - (1 / 2) * X_20
        out_xi[_i, 5] = (1 / 2) * X_10 - (1 / 2) * X_01
    return out_xi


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
    _failed = 0
    for _i in prange(out_T.shape[0]):
        # inputs
        xi_0 = xi[_i, 0]
        xi_1 = xi[_i, 1]
        xi_2 = xi[_i, 2]
        xi_3 = xi[_i, 3]
        xi_4 = xi[_i, 4]
        xi_5 = xi[_i, 5]
        # guard
        x0 = xi_3**2
        x1 = xi_4**2
        x2 = xi_5**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        rho_sq = xi_0**2 + xi_1**2 + xi_2**2
        if not ((rho_sq <= 1.0e290) & (theta_sq <= 1.0e290) & (rho_sq * theta_sq**2 <= 1.0e290)):
            _failed += 1
            continue
        # steps and common subexpressions
        x8 = -x3
        x16 = 0 - (x0 + x2)
        x20 = 0 - (x0 + x1)
        theta = math.sqrt(theta_sq)
        x4 = theta > 4.5e-8
        x5 = theta > 8.2e-8
        x6 = theta > 0.88
        x7 = theta**2
        sin_a_x = 1
        sin_a_x = theta if x4 else sin_a_x
        sin_a = (math.sin(sin_a_x) / sin_a_x) if x4 else (1)
        x9 = sin_a * xi_5
        x12 = sin_a * xi_4
        x17 = sin_a * xi_3
        cos_b_x = 1
        cos_b_x = theta if x5 else cos_b_x
        cos_b = (2 * math.sin((1 / 2) * cos_b_x) ** 2 / cos_b_x**2) if x5 else (1 / 2)
        x10 = cos_b * xi_4
        x11 = x10 * xi_3
        x13 = cos_b * xi_5
        x14 = x13 * xi_3
        x18 = x13 * xi_4
        x19 = cos_b * xi_3
        v_c_x = 1
        v_c_x = theta if x6 else v_c_x
        v_c = (
            ((v_c_x - math.sin(v_c_x)) / v_c_x**3)
            if x6
            else (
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
                )
            )
        )
        x15 = v_c * xi_3
        # outputs
        out_T[_i, 0, 0] = 1 + cos_b * x8
        out_T[_i, 0, 1] = x11 - x9
        out_T[_i, 0, 2] = x12 + x14
        out_T[_i, 0, 3] = (
            xi_0 * (1 + v_c * x8) + xi_1 * (v_c * xi_3 * xi_4 - x13) + xi_2 * (x10 + x15 * xi_5)
        )
        out_T[_i, 1, 0] = x11 + x9
        out_T[_i, 1, 1] = 1 + cos_b * x16
        out_T[_i, 1, 2] = x18 - x17
        out_T[_i, 1, 3] = (
            xi_0 * (x13 + x15 * xi_4) + xi_1 * (1 + v_c * x16) + xi_2 * (v_c * xi_4 * xi_5 - x19)
        )
        out_T[_i, 2, 0] = x14 - x12
        out_T[_i, 2, 1] = x17 + x18
        out_T[_i, 2, 2] = 1 + cos_b * x20
        out_T[_i, 2, 3] = (
            xi_0 * (v_c * xi_3 * xi_5 - x10)
            + xi_1 * (x19 + v_c * xi_4 * xi_5)
            + xi_2 * (1 + v_c * x20)
        )
        out_T[_i, 3, 0] = 0
        out_T[_i, 3, 1] = 0
        out_T[_i, 3, 2] = 0
        out_T[_i, 3, 3] = 1
    return _failed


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
    # flat views of the arrays of items
    _phi = phi.ravel()
    _t = t.ravel()
    _out_xi = out_xi.reshape(-1)
    _failed = 0
    for _i in prange(out_xi.shape[0]):
        # inputs
        phi_0 = _phi[3 * _i]
        phi_1 = _phi[3 * _i + 1]
        phi_2 = _phi[3 * _i + 2]
        t_0 = _t[3 * _i]
        t_1 = _t[3 * _i + 1]
        t_2 = _t[3 * _i + 2]
        # guard
        x0 = phi_0**2
        x1 = phi_1**2
        x2 = phi_2**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        rho_sq = t_0**2 + t_1**2 + t_2**2
        if not ((rho_sq <= 1.0e290) & (theta_sq <= 1.0e290)):
            _failed += 1
            continue
        # steps and common subexpressions
        x7 = (1 / 2) * t_2
        x8 = (1 / 2) * phi_2
        x10 = phi_0 * phi_1
        theta = math.sqrt(theta_sq)
        x4 = theta > 1.6
        x6 = theta**2
        vinv_d_x = 1
        vinv_d_x = theta if x4 else vinv_d_x
        x5 = (1 / 2) * vinv_d_x
        vinv_d = (
            ((1 - x5 * math.cos(x5) / math.sin(x5)) / vinv_d_x**2)
            if x4
            else (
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
                                                        + (236364091 / 1693824136731743669452800000)
                                                        * x6
                                                    )
                                                )
                                            )
                                        )
                                    )
                                )
                            )
                        )
                    )
                )
            )
        )
        x9 = t_1 * vinv_d
        x11 = t_2 * vinv_d
        x12 = phi_2 * x11
        x13 = t_0 * vinv_d
        # outputs
        _out_xi[6 * _i] = t_0 + x10 * x9 + phi_0 * x12 + t_1 * x8 - x13 * x3 - phi_1 * x7
        _out_xi[6 * _i + 1] = (
            t_1 + x10 * x13 + phi_1 * x12 + phi_0 * x7 + x9 * (0 - (x0 + x2)) - t_0 * x8
        )
        _out_xi[6 * _i + 2] = (
            t_2
            + x11 * (0 - (x0 + x1))
            + (1 / 2) * phi_1 * t_0
            + phi_0 * phi_2 * x13
            + phi_1 * phi_2 * x9
            - (1 / 2) * phi_0 * t_1
        )
        _out_xi[6 * _i + 3] = phi_0
        _out_xi[6 * _i + 4] = phi_1
        _out_xi[6 * _i + 5] = phi_2
    return _failed


def se3_adjoint(R, t, out_Ad):
    """The 6x6 adjoint [[R, t^ R], [0, R]] of a pose. Book eq. (se3-adjoint).

    R : array, shape (..., 3, 3)
    t : array, shape (..., 3)
    out_Ad : array, shape (..., 6, 6)
    """
    for _i in prange(out_Ad.shape[0]):
        # inputs
        R_00 = R[_i, 0, 0]
        R_01 = R[_i, 0, 1]
        R_02 = R[_i, 0, 2]
        R_10 = R[_i, 1, 0]
        R_11 = R[_i, 1, 1]
        R_12 = R[_i, 1, 2]
        R_20 = R[_i, 2, 0]
        R_21 = R[_i, 2, 1]
        R_22 = R[_i, 2, 2]
        t_0 = t[_i, 0]
        t_1 = t[_i, 1]
        t_2 = t[_i, 2]
        # outputs
        out_Ad[_i, 0, 0] = R_00
        out_Ad[_i, 0, 1] = R_01
        out_Ad[_i, 0, 2] = R_02
        out_Ad[_i, 0, 3] = R_20 * t_1 - R_10 * t_2
        out_Ad[_i, 0, 4] = R_21 * t_1 - R_11 * t_2
        out_Ad[_i, 0, 5] = R_22 * t_1 - R_12 * t_2
        out_Ad[_i, 1, 0] = R_10
        out_Ad[_i, 1, 1] = R_11
        out_Ad[_i, 1, 2] = R_12
        out_Ad[_i, 1, 3] = R_00 * t_2 - R_20 * t_0
        out_Ad[_i, 1, 4] = R_01 * t_2 - R_21 * t_0
        out_Ad[_i, 1, 5] = R_02 * t_2 - R_22 * t_0
        out_Ad[_i, 2, 0] = R_20
        out_Ad[_i, 2, 1] = R_21
        out_Ad[_i, 2, 2] = R_22
        out_Ad[_i, 2, 3] = R_10 * t_0 - R_00 * t_1
        out_Ad[_i, 2, 4] = R_11 * t_0 - R_01 * t_1
        out_Ad[_i, 2, 5] = R_12 * t_0 - R_02 * t_1
        out_Ad[_i, 3, 0] = 0
        out_Ad[_i, 3, 1] = 0
        out_Ad[_i, 3, 2] = 0
        out_Ad[_i, 3, 3] = R_00
        out_Ad[_i, 3, 4] = R_01
        out_Ad[_i, 3, 5] = R_02
        out_Ad[_i, 4, 0] = 0
        out_Ad[_i, 4, 1] = 0
        out_Ad[_i, 4, 2] = 0
        out_Ad[_i, 4, 3] = R_10
        out_Ad[_i, 4, 4] = R_11
        out_Ad[_i, 4, 5] = R_12
        out_Ad[_i, 5, 0] = 0
        out_Ad[_i, 5, 1] = 0
        out_Ad[_i, 5, 2] = 0
        out_Ad[_i, 5, 3] = R_20
        out_Ad[_i, 5, 4] = R_21
        out_Ad[_i, 5, 5] = R_22
    return out_Ad


def se3_left_jacobian(xi, out_J):
    """The 6x6 left Jacobian [[J, Q], [0, J]] of a twist xi = [rho, phi]. Book eq. (se3-q).

    xi : array, shape (..., 6)
    out_J : array, shape (..., 6, 6)

    Guard: (rho_sq <= 1.0e+290) & (theta_sq <= 1.0e+290) & (rho_sq*theta_sq**3 <= 1.0e+290) (false
    for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    _failed = 0
    for _i in prange(out_J.shape[0]):
        # inputs
        xi_0 = xi[_i, 0]
        xi_1 = xi[_i, 1]
        xi_2 = xi[_i, 2]
        xi_3 = xi[_i, 3]
        xi_4 = xi[_i, 4]
        xi_5 = xi[_i, 5]
        # guard
        x0 = xi_3**2
        x1 = xi_4**2
        x2 = xi_5**2
        x3 = x1 + x2
        theta_sq = x0 + x3
        rho_sq = xi_0**2 + xi_1**2 + xi_2**2
        if not ((rho_sq <= 1.0e290) & (theta_sq <= 1.0e290) & (rho_sq * theta_sq**3 <= 1.0e290)):
            _failed += 1
            continue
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
        theta = math.sqrt(theta_sq)
        x4 = theta > 8.2e-8
        x5 = theta > 0.88
        x6 = theta**2
        x7 = theta > 1.9
        x8 = theta > 2.8
        cos_b_x = 1
        cos_b_x = theta if x4 else cos_b_x
        cos_b = (2 * math.sin((1 / 2) * cos_b_x) ** 2 / cos_b_x**2) if x4 else (1 / 2)
        x11 = cos_b * xi_5
        x13 = cos_b * xi_4
        x47 = cos_b * xi_3
        v_c_x = 1
        v_c_x = theta if x5 else v_c_x
        v_c = (
            ((v_c_x - math.sin(v_c_x)) / v_c_x**3)
            if x5
            else (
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
                )
            )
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
        q_c2_x = 1
        q_c2_x = theta if x7 else q_c2_x
        q_c2 = (
            ((1 / 2) * (q_c2_x**2 + 2 * math.cos(q_c2_x) - 2) / q_c2_x**4)
            if x7
            else (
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
                                        + x6
                                        * ((1 / 2432902008176640000) * x6 - 1 / 6402373705728000)
                                    )
                                    - 1 / 87178291200
                                )
                            )
                            - 1 / 3628800
                        )
                    )
                    - 1 / 720
                )
            )
        )
        q_c3_x = 1
        q_c3_x = theta if x8 else q_c3_x
        q_c3 = (
            ((1 / 2) * (2 * q_c3_x + q_c3_x * math.cos(q_c3_x) - 3 * math.sin(q_c3_x)) / q_c3_x**5)
            if x8
            else (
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
                )
            )
        )
        # outputs
        out_J[_i, 0, 0] = x10
        out_J[_i, 0, 1] = x12
        out_J[_i, 0, 2] = x15
        out_J[_i, 0, 3] = q_c3 * (x27 * xi_5 + x30 * xi_5 - x23 * xi_4 - x28 * xi_4) + v_c * (
            0 - (x17 + x19)
        )
        out_J[_i, 0, 4] = (
            q_c2 * (x0 * xi_2 + x36 * xi_5 - x26 - x29 - 2 * x25)
            + q_c3 * (x23 * xi_3 + x28 * xi_3 - x40 * xi_5)
            + v_c * (x27 + x33)
            - x31
        )
        out_J[_i, 0, 5] = (
            x41
            + q_c2 * (x42 + 2 * x21 + x9 * xi_1 - x0 * xi_1 - x36 * xi_4)
            + q_c3 * (x40 * xi_4 - x27 * xi_3 - x30 * xi_3)
            + v_c * (x42 + x43 - x21)
        )
        out_J[_i, 1, 0] = x44
        out_J[_i, 1, 1] = x46
        out_J[_i, 1, 2] = x48
        out_J[_i, 1, 3] = (
            x31
            + q_c2 * (x51 + x17 * xi_5 + x45 * xi_2 - x1 * xi_2 - x54 * xi_5)
            + q_c3 * (x56 * xi_5 - x58 * xi_4 - x60 * xi_4)
            + v_c * (x33 + x51 - x52)
        )
        out_J[_i, 1, 4] = q_c3 * (x58 * xi_3 + x60 * xi_3 - x62 * xi_5 - x63 * xi_5) + v_c * (
            0 - (x19 + x61)
        )
        out_J[_i, 1, 5] = (
            q_c2 * (x1 * xi_0 + x54 * xi_3 - x57 - x59 - x17 * xi_3)
            + q_c3 * (x62 * xi_4 + x63 * xi_4 - x56 * xi_3)
            + v_c * (x58 + x65)
            - x64
        )
        out_J[_i, 2, 0] = x66
        out_J[_i, 2, 1] = x67
        out_J[_i, 2, 2] = x69
        out_J[_i, 2, 3] = (
            q_c2 * (x2 * xi_1 + x73 * xi_4 - x71 - x74 - x19 * xi_4)
            + q_c3 * (x77 * xi_5 + x80 * xi_5 - x75 * xi_4)
            + v_c * (x43 + x72)
            - x41
        )
        out_J[_i, 2, 4] = (
            x64
            + q_c2 * (x79 + x81 + x19 * xi_3 - x2 * xi_0 - x73 * xi_3)
            + q_c3 * (x75 * xi_3 - x72 * xi_5 - x82 * xi_5)
            + v_c * (x65 + x78 + x81)
        )
        out_J[_i, 2, 5] = q_c3 * (x72 * xi_4 + x82 * xi_4 - x77 * xi_3 - x80 * xi_3) + v_c * (
            0 - (x17 + x61)
        )
        out_J[_i, 3, 0] = 0
        out_J[_i, 3, 1] = 0
        out_J[_i, 3, 2] = 0
        out_J[_i, 3, 3] = x10
        out_J[_i, 3, 4] = x12
        out_J[_i, 3, 5] = x15
        out_J[_i, 4, 0] = 0
        out_J[_i, 4, 1] = 0
        out_J[_i, 4, 2] = 0
        out_J[_i, 4, 3] = x44
        out_J[_i, 4, 4] = x46
        out_J[_i, 4, 5] = x48
        out_J[_i, 5, 0] = 0
        out_J[_i, 5, 1] = 0
        out_J[_i, 5, 2] = 0
        out_J[_i, 5, 3] = x66
        out_J[_i, 5, 4] = x67
        out_J[_i, 5, 5] = x69
    return _failed
