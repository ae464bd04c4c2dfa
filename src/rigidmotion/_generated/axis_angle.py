# Generated from book/axis_angle.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Euler axis/angle and the Rodrigues formula (notes §2.4).

Kernels derived in book/axis_angle.ipynb. Each takes float arrays whose trailing dimensions are
given in its ``signature`` and whose leading dimensions broadcast, and writes every output component
into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its
``out`` arrays; a guarded one returns the number of items its guard refused (0: every output is
written). Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.axis_angle``. The
public, validated functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import axis_angle as _loops

__all__ = [
    "rotation_matrix_from_axis_angle",
    "dcm_from_axis_angle",
    "axis_angle_terms",
    "rotation_matrix_from_rotvec",
]


def rotation_matrix_from_axis_angle(e, phi, out_R):
    """Active vector rotation matrix R_ba about the unit axis e by the angle phi.
    Notes eq. (2.31)-(2.33).

    e : array, shape (..., 3)
    phi : array, shape (...)
    out_R : array, shape (..., 3, 3)
    """
    # inputs
    e_0 = e[..., 0]
    e_1 = e[..., 1]
    e_2 = e[..., 2]
    phi = phi[...]
    # common subexpressions
    x0 = numpy.cos(phi)
    x1 = 1 - x0
    x2 = numpy.sin(phi)
    x3 = e_2 * x2
    x4 = e_0 * x1
    x5 = e_1 * x4
    x6 = e_1 * x2
    x7 = e_2 * x4
    x8 = e_0 * x2
    # outputs
    numpy.add(x0, e_0**2 * x1, out=out_R[..., 0, 0])
    numpy.subtract(x5, x3, out=out_R[..., 0, 1])
    numpy.add(x6, x7, out=out_R[..., 0, 2])
    numpy.add(x3, x5, out=out_R[..., 1, 0])
    numpy.add(x0, e_1**2 * x1, out=out_R[..., 1, 1])
    numpy.subtract(e_1 * e_2 * x1, x8, out=out_R[..., 1, 2])
    numpy.subtract(x7, x6, out=out_R[..., 2, 0])
    numpy.add(x8, e_1 * e_2 * x1, out=out_R[..., 2, 1])
    numpy.add(x0, e_2**2 * x1, out=out_R[..., 2, 2])
    return out_R


rotation_matrix_from_axis_angle.signature = {
    "inputs": {"e": (3,), "phi": ()},
    "outputs": {"R": (3, 3)},
    "guarded": False,
}
rotation_matrix_from_axis_angle.loop = _loops.rotation_matrix_from_axis_angle


def dcm_from_axis_angle(e, phi, out_C):
    """Passive direction cosine matrix C_ba = R_ba^T for the unit axis e and angle phi.
    Notes eq. (2.34)-(2.35).

    e : array, shape (..., 3)
    phi : array, shape (...)
    out_C : array, shape (..., 3, 3)
    """
    # inputs
    e_0 = e[..., 0]
    e_1 = e[..., 1]
    e_2 = e[..., 2]
    phi = phi[...]
    # common subexpressions
    x0 = numpy.cos(phi)
    x1 = 1 - x0
    x2 = numpy.sin(phi)
    x3 = e_2 * x2
    x4 = e_0 * x1
    x5 = e_1 * x4
    x6 = e_1 * x2
    x7 = e_2 * x4
    x8 = e_0 * x2
    # outputs
    numpy.add(x0, e_0**2 * x1, out=out_C[..., 0, 0])
    numpy.add(x3, x5, out=out_C[..., 0, 1])
    numpy.subtract(x7, x6, out=out_C[..., 0, 2])
    numpy.subtract(x5, x3, out=out_C[..., 1, 0])
    numpy.add(x0, e_1**2 * x1, out=out_C[..., 1, 1])
    numpy.add(x8, e_1 * e_2 * x1, out=out_C[..., 1, 2])
    numpy.add(x6, x7, out=out_C[..., 2, 0])
    numpy.subtract(e_1 * e_2 * x1, x8, out=out_C[..., 2, 1])
    numpy.add(x0, e_2**2 * x1, out=out_C[..., 2, 2])
    return out_C


dcm_from_axis_angle.signature = {
    "inputs": {"e": (3,), "phi": ()},
    "outputs": {"C": (3, 3)},
    "guarded": False,
}
dcm_from_axis_angle.loop = _loops.dcm_from_axis_angle


def axis_angle_terms(C, out_sin_axis, out_cos_angle, out_sym):
    """sin(Phi) e, cos(Phi) and (1 - cos(Phi)) e e^T of a direction cosine matrix C.
    Notes eq. (2.36)-(2.38).

    C : array, shape (..., 3, 3)
    out_sin_axis : array, shape (..., 3)
    out_cos_angle : array, shape (...)
    out_sym : array, shape (..., 3, 3)
    """
    # inputs
    C_00 = C[..., 0, 0]
    C_01 = C[..., 0, 1]
    C_02 = C[..., 0, 2]
    C_10 = C[..., 1, 0]
    C_11 = C[..., 1, 1]
    C_12 = C[..., 1, 2]
    C_20 = C[..., 2, 0]
    C_21 = C[..., 2, 1]
    C_22 = C[..., 2, 2]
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
    numpy.subtract(x0, x1, out=out_sin_axis[..., 0])
    numpy.subtract((1 / 2) * C_20, x2, out=out_sin_axis[..., 1])
    numpy.subtract(x3, x4, out=out_sin_axis[..., 2])
    numpy.add(x5, x8, out=out_cos_angle[...])
    numpy.add(1 / 2 + x10, x9, out=out_sym[..., 0, 0])
    out_sym[..., 0, 1] = x11
    out_sym[..., 0, 2] = x12
    out_sym[..., 1, 0] = x11
    numpy.subtract(0, x8 + x9, out=out_sym[..., 1, 1])
    out_sym[..., 1, 2] = x13
    out_sym[..., 2, 0] = x12
    out_sym[..., 2, 1] = x13
    numpy.subtract(1 / 2, x10 + x5, out=out_sym[..., 2, 2])
    return out_sin_axis, out_cos_angle, out_sym


axis_angle_terms.signature = {
    "inputs": {"C": (3, 3)},
    "outputs": {"sin_axis": (3,), "cos_angle": (), "sym": (3, 3)},
    "guarded": False,
}
axis_angle_terms.loop = _loops.axis_angle_terms


def rotation_matrix_from_rotvec(r, out_R):
    """Active rotation matrix R_ba of the rotation vector r = Phi e (e = r/|r|, Phi = |r|).
    Notes eq. (2.31)-(2.33).

    r : array, shape (..., 3)
    out_R : array, shape (..., 3, 3)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    r_0 = r[..., 0]
    r_1 = r[..., 1]
    r_2 = r[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        theta_sq = r_0**2 + r_1**2 + r_2**2
        _failed = 0
        if not (numpy.size(theta_sq) == 0 or (numpy.maximum.reduce(theta_sq, axis=None) <= 1e290)):
            _valid = numpy.less_equal(theta_sq, 1.0e290)
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    theta = numpy.sqrt(theta_sq)
    x0 = numpy.greater(theta, 0)
    t = numpy.tan((1 / 4) * theta)
    x2 = t**2
    u_num = numpy.where(x0, t, 1)
    u_den = numpy.where(x0, theta, 4)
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
    numpy.add(1, x6 * (0 - (x3 + x4)), out=out_R[..., 0, 0])
    numpy.subtract(x8, x10, out=out_R[..., 0, 1])
    numpy.add(x11, x12, out=out_R[..., 0, 2])
    numpy.add(x10, x8, out=out_R[..., 1, 0])
    numpy.add(1, x6 * (0 - (x13 + x4)), out=out_R[..., 1, 1])
    numpy.subtract(8 * sigma_1 * sigma_2 * x5, x14, out=out_R[..., 1, 2])
    numpy.subtract(x11, x12, out=out_R[..., 2, 0])
    numpy.add(x14, sigma_1 * sigma_2 * x6, out=out_R[..., 2, 1])
    numpy.add(1, x6 * (0 - (x13 + x3)), out=out_R[..., 2, 2])
    return 0


rotation_matrix_from_rotvec.signature = {
    "inputs": {"r": (3,)},
    "outputs": {"R": (3, 3)},
    "guarded": True,
}
rotation_matrix_from_rotvec.loop = _loops.rotation_matrix_from_rotvec
