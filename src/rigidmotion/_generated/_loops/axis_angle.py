# Generated from book/axis_angle.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler axis/angle and the Rodrigues formula (notes §2.4). Loop variant.

The kernels of ``rigidmotion._generated.axis_angle``, derived in book/axis_angle.ipynb, printed from
the same common-subexpression-eliminated scalar expressions as loops over a flattened batch: every
argument has its batch flattened into the first axis, all of the same length, followed by the
trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.axis_angle.<kernel>.signature``). :mod:`rigidmotion._backend` flattens and
broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = [
    "rotation_matrix_from_axis_angle",
    "dcm_from_axis_angle",
    "axis_angle_terms",
    "rotation_matrix_from_rotvec",
]


def rotation_matrix_from_axis_angle(e, phi_all, out_R):
    """Active vector rotation matrix R_ba about the unit axis e by the angle phi.
    Notes eq. (2.31)-(2.33).

    e : array, shape (..., 3)
    phi : array, shape (...)
    out_R : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _e = e.ravel()
    _out_R = out_R.reshape(-1)
    for _i in prange(out_R.shape[0]):
        # inputs
        e_0 = _e[3 * _i]
        e_1 = _e[3 * _i + 1]
        e_2 = _e[3 * _i + 2]
        phi = phi_all[_i]
        # common subexpressions
        x0 = math.cos(phi)
        x1 = 1 - x0
        x2 = math.sin(phi)
        x3 = e_2 * x2
        x4 = e_0 * x1
        x5 = e_1 * x4
        x6 = e_1 * x2
        x7 = e_2 * x4
        x8 = e_0 * x2
        # outputs
        _out_R[9 * _i] = x0 + e_0**2 * x1
        _out_R[9 * _i + 1] = x5 - x3
        _out_R[9 * _i + 2] = x6 + x7
        _out_R[9 * _i + 3] = x3 + x5
        _out_R[9 * _i + 4] = x0 + e_1**2 * x1
        _out_R[9 * _i + 5] = e_1 * e_2 * x1 - x8
        _out_R[9 * _i + 6] = x7 - x6
        _out_R[9 * _i + 7] = x8 + e_1 * e_2 * x1
        _out_R[9 * _i + 8] = x0 + e_2**2 * x1
    return out_R


def dcm_from_axis_angle(e, phi_all, out_C):
    """Passive direction cosine matrix C_ba = R_ba^T for the unit axis e and angle phi.
    Notes eq. (2.34)-(2.35).

    e : array, shape (..., 3)
    phi : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # flat views of the arrays of items
    _e = e.ravel()
    _out_C = out_C.reshape(-1)
    for _i in prange(out_C.shape[0]):
        # inputs
        e_0 = _e[3 * _i]
        e_1 = _e[3 * _i + 1]
        e_2 = _e[3 * _i + 2]
        phi = phi_all[_i]
        # common subexpressions
        x0 = math.cos(phi)
        x1 = 1 - x0
        x2 = math.sin(phi)
        x3 = e_2 * x2
        x4 = e_0 * x1
        x5 = e_1 * x4
        x6 = e_1 * x2
        x7 = e_2 * x4
        x8 = e_0 * x2
        # outputs
        _out_C[9 * _i] = x0 + e_0**2 * x1
        _out_C[9 * _i + 1] = x3 + x5
        _out_C[9 * _i + 2] = x7 - x6
        _out_C[9 * _i + 3] = x5 - x3
        _out_C[9 * _i + 4] = x0 + e_1**2 * x1
        _out_C[9 * _i + 5] = x8 + e_1 * e_2 * x1
        _out_C[9 * _i + 6] = x6 + x7
        _out_C[9 * _i + 7] = e_1 * e_2 * x1 - x8
        _out_C[9 * _i + 8] = x0 + e_2**2 * x1
    return out_C


def axis_angle_terms(C, out_sin_axis, out_cos_angle, out_sym):
    """sin(Phi) e, cos(Phi) and (1 - cos(Phi)) e e^T of a direction cosine matrix C.
    Notes eq. (2.36)-(2.38).

    C : array, shape (..., 3, 3)
    out_sin_axis : array, shape (..., 3)
    out_cos_angle : array, shape (...)
    out_sym : array, shape (..., 3, 3)
    """
    for _i in prange(out_sin_axis.shape[0]):
        # inputs
        C_00 = C[_i, 0, 0]
        C_01 = C[_i, 0, 1]
        C_02 = C[_i, 0, 2]
        C_10 = C[_i, 1, 0]
        C_11 = C[_i, 1, 1]
        C_12 = C[_i, 1, 2]
        C_20 = C[_i, 2, 0]
        C_21 = C[_i, 2, 1]
        C_22 = C[_i, 2, 2]
        # common subexpressions
        x0 = (1 / 2) * C_12
        x1 = (1 / 2) * C_21
        x2 = (1 / 2) * C_02
        x3 = (1 / 2) * C_01
        x4 = (1 / 2) * C_10
        x5 = (1 / 2) * C_11
        x6 = (1 / 2) * C_00
        x7 = (1 / 2) * C_22
        x8 = x6 + x7 - 1 / 2
        x9 = -x5
        x10 = x6 - x7
        x11 = x3 + x4
        x12 = x2 + (1 / 2) * C_20
        x13 = x0 + x1
        # outputs
        out_sin_axis[_i, 0] = x0 - x1
        out_sin_axis[_i, 1] = (1 / 2) * C_20 - x2
        out_sin_axis[_i, 2] = x3 - x4
        out_cos_angle[_i] = x5 + x8
        out_sym[_i, 0, 0] = 1 / 2 + x10 + x9
        out_sym[_i, 0, 1] = x11
        out_sym[_i, 0, 2] = x12
        out_sym[_i, 1, 0] = x11
        out_sym[_i, 1, 1] = 0 - (x8 + x9)
        out_sym[_i, 1, 2] = x13
        out_sym[_i, 2, 0] = x12
        out_sym[_i, 2, 1] = x13
        out_sym[_i, 2, 2] = 1 / 2 - x10 - x5
    return out_sin_axis, out_cos_angle, out_sym


def rotation_matrix_from_rotvec(r, out_R):
    """Active rotation matrix R_ba of the rotation vector r = Phi e (e = r/|r|, Phi = |r|).
    Notes eq. (2.31)-(2.33).

    r : array, shape (..., 3)
    out_R : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _r = r.ravel()
    _out_R = out_R.reshape(-1)
    _failed = 0
    for _i in prange(out_R.shape[0]):
        # inputs
        r_0 = _r[3 * _i]
        r_1 = _r[3 * _i + 1]
        r_2 = _r[3 * _i + 2]
        # guard
        theta_sq = r_0**2 + r_1**2 + r_2**2
        if not (theta_sq <= 1.0e290):
            _failed += 1
            continue
        # steps and common subexpressions
        theta = math.sqrt(theta_sq)
        x0 = theta > 0
        t = math.tan((1 / 4) * theta)
        x2 = t**2
        u_num = 1
        u_num = t if x0 else u_num
        u_den = 4
        u_den = theta if x0 else u_den
        x1 = u_num / u_den
        sigma_0 = r_0 * x1
        x13 = sigma_0**2
        sigma_1 = r_1 * x1
        x3 = sigma_1**2
        sigma_2 = r_2 * x1
        x4 = sigma_2**2
        w = 1 / (1 + x2)
        x5 = w**2
        x6 = 8 * x5
        x7 = sigma_0 * x6
        x8 = sigma_1 * x7
        x9 = 4 * x5 * (1 - x2)
        x10 = sigma_2 * x9
        x11 = sigma_2 * x7
        x12 = sigma_1 * x9
        x14 = sigma_0 * x9
        # outputs
        _out_R[9 * _i] = 1 + x6 * (0 - (x3 + x4))
        _out_R[9 * _i + 1] = x8 - x10
        _out_R[9 * _i + 2] = x11 + x12
        _out_R[9 * _i + 3] = x10 + x8
        _out_R[9 * _i + 4] = 1 + x6 * (0 - (x13 + x4))
        _out_R[9 * _i + 5] = 8 * sigma_1 * sigma_2 * x5 - x14
        _out_R[9 * _i + 6] = x11 - x12
        _out_R[9 * _i + 7] = x14 + sigma_1 * sigma_2 * x6
        _out_R[9 * _i + 8] = 1 + x6 * (0 - (x13 + x3))
    return _failed
