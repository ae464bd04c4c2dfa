# Generated from book/quaternion_lie.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Unit quaternions: exponential, logarithm, interpolation and integration (the book's own results).

Kernels derived in book/quaternion_lie.ipynb. Each takes float arrays whose trailing dimensions are
given in its ``signature`` and whose leading dimensions broadcast, and writes every output component
into the preallocated ``out`` arrays. A kernel whose signature says it is not guarded returns its
``out`` arrays; a guarded one returns the number of items its guard refused (0: every output is
written). Each kernel's ``loop`` is its twin in ``rigidmotion._generated._loops.quaternion_lie``.
The public, validated functions that call these kernels live in the modules of :mod:`rigidmotion`.
"""

import numpy

from rigidmotion._generated._loops import quaternion_lie as _loops

__all__ = ["quat_exp", "quat_log", "quat_slerp", "quat_integrate"]


def quat_exp(v, out_q):
    """Unit quaternion exp([0, v/2]) of the rotation vector v. Book eq. (ql-exp-rotvec).

    v : array, shape (..., 3)
    out_q : array, shape (..., 4)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    v_0 = v[..., 0]
    v_1 = v[..., 1]
    v_2 = v[..., 2]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        theta_sq = v_0**2 + v_1**2 + v_2**2
        _failed = 0
        if not (numpy.size(theta_sq) == 0 or (numpy.maximum.reduce(theta_sq, axis=None) <= 1e290)):
            _valid = numpy.less_equal(theta_sq, 1.0e290)
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    theta = numpy.sqrt(theta_sq)
    x0 = numpy.greater(theta, 0.022)
    x1 = theta**2
    k_x = numpy.where(x0, theta, 1)
    k = numpy.where(x0, numpy.sin((1 / 2) * k_x) / k_x, 1 / 2 + x1 * ((1 / 3840) * x1 - 1 / 48))
    # outputs
    out_q[..., 0] = numpy.cos((1 / 2) * theta)
    numpy.multiply(k, v_0, out=out_q[..., 1])
    numpy.multiply(k, v_1, out=out_q[..., 2])
    numpy.multiply(k, v_2, out=out_q[..., 3])
    return 0


quat_exp.signature = {"inputs": {"v": (3,)}, "outputs": {"q": (4,)}, "guarded": True}
quat_exp.loop = _loops.quat_exp


def quat_log(q, out_v):
    """Rotation vector of the quaternion q / |q|, angle in [0, pi]. Book eq. (ql-log).

    q : array, shape (..., 4)
    out_v : array, shape (..., 3)

    Guard: (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x0 = q_1**2 + q_2**2 + q_3**2
        n_sq = x0 + q_0**2
        _failed = 0
        if not (
            numpy.size(n_sq) == 0
            or (
                1e-280 <= numpy.minimum.reduce(n_sq, axis=None)
                and numpy.maximum.reduce(n_sq, axis=None) <= 1e290
            )
        ):
            _valid = numpy.logical_and(
                numpy.greater_equal(n_sq, 1.0e-280), numpy.less_equal(n_sq, 1.0e290)
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    n = numpy.sqrt(n_sq)
    x1 = 1 / (n)
    sigma = numpy.where(numpy.less(q_0, 0), -1, 1)
    x2 = sigma * x1
    c = q_0 * x2
    s = numpy.sqrt(x0) * x1
    x3 = numpy.greater(s, 0.0044)
    x4 = s**2
    f_x = numpy.where(x3, s, 1)
    f = numpy.where(x3, 2 * numpy.arctan2(f_x, c) / f_x, 2 + x4 * (1 / 3 + (3 / 20) * x4))
    x5 = f * x2
    # outputs
    numpy.multiply(x5, q_1, out=out_v[..., 0])
    numpy.multiply(x5, q_2, out=out_v[..., 1])
    numpy.multiply(x5, q_3, out=out_v[..., 2])
    return 0


quat_log.signature = {"inputs": {"q": (4,)}, "outputs": {"v": (3,)}, "guarded": True}
quat_log.loop = _loops.quat_log


def quat_slerp(q0, q1, t, out_q):
    """Shortest-path spherical linear interpolation of q0 / |q0| and q1 / |q1| at t.
    Book eq. (ql-slerp-closed), (ql-slerp-angle), (ql-slerp-sinc).

    q0 : array, shape (..., 4)
    q1 : array, shape (..., 4)
    t : array, shape (...)
    out_q : array, shape (..., 4)

    Guard: (n0_sq >= 1.0e-280) & (n1_sq >= 1.0e-280) & (n0_sq <= 1.0e+290) & (n1_sq <= 1.0e+290) &
    (t**2 <= 1.0e+290) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    q0_0 = q0[..., 0]
    q0_1 = q0[..., 1]
    q0_2 = q0[..., 2]
    q0_3 = q0[..., 3]
    q1_0 = q1[..., 0]
    q1_1 = q1[..., 1]
    q1_2 = q1[..., 2]
    q1_3 = q1[..., 3]
    t = t[...]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        x7 = t**2
        n0_sq = q0_0**2 + q0_1**2 + q0_2**2 + q0_3**2
        n1_sq = q1_0**2 + q1_1**2 + q1_2**2 + q1_3**2
        _failed = 0
        if not (
            numpy.size(n0_sq) == 0
            or numpy.size(n1_sq) == 0
            or numpy.size(x7) == 0
            or (
                1e-280 <= numpy.minimum.reduce(n0_sq, axis=None)
                and 1e-280 <= numpy.minimum.reduce(n1_sq, axis=None)
                and numpy.maximum.reduce(n0_sq, axis=None) <= 1e290
                and numpy.maximum.reduce(n1_sq, axis=None) <= 1e290
                and numpy.maximum.reduce(x7, axis=None) <= 1e290
            )
        ):
            _valid = numpy.logical_and(
                numpy.logical_and(
                    numpy.logical_and(
                        numpy.logical_and(
                            numpy.greater_equal(n0_sq, 1.0e-280),
                            numpy.greater_equal(n1_sq, 1.0e-280),
                        ),
                        numpy.less_equal(n0_sq, 1.0e290),
                    ),
                    numpy.less_equal(n1_sq, 1.0e290),
                ),
                numpy.less_equal(x7, 1.0e290),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    x8 = t - 1
    x11 = x8**2
    x0 = 1 / numpy.sqrt(n0_sq)
    a_0 = q0_0 * x0
    a_1 = q0_1 * x0
    a_2 = q0_2 * x0
    a_3 = q0_3 * x0
    dot = a_0 * q1_0 + a_1 * q1_1 + a_2 * q1_2 + a_3 * q1_3
    sign1 = numpy.where(numpy.less(dot, 0), -1, 1)
    x1 = sign1 / numpy.sqrt(n1_sq)
    b_0 = q1_0 * x1
    b_1 = q1_1 * x1
    b_2 = q1_2 * x1
    b_3 = q1_3 * x1
    d_minus = numpy.sqrt((a_0 - b_0) ** 2 + (a_1 - b_1) ** 2 + (a_2 - b_2) ** 2 + (a_3 - b_3) ** 2)
    d_plus = numpy.sqrt((a_0 + b_0) ** 2 + (a_1 + b_1) ** 2 + (a_2 + b_2) ** 2 + (a_3 + b_3) ** 2)
    Omega = 2 * numpy.arctan2(d_minus, d_plus)
    x2 = numpy.greater(Omega, 0.011)
    x3 = Omega**2
    x4 = (1 / 120) * x3
    x5 = Omega * abs(t)
    x6 = numpy.greater(x5, 0.011)
    x9 = Omega * abs(x8)
    x10 = numpy.greater(x9, 0.011)
    sinc_om_x = numpy.where(x2, Omega, 1)
    sinc_om = numpy.where(x2, numpy.sin(sinc_om_x) / sinc_om_x, 1 + x3 * (x4 - 1 / 6))
    x12 = 1 / (sinc_om)
    sinc_t_x = numpy.where(x6, x5, 1)
    sinc_t = numpy.where(x6, numpy.sin(sinc_t_x) / sinc_t_x, 1 + x3 * x7 * (x4 * x7 - 1 / 6))
    sinc_s_x = numpy.where(x10, x9, 1)
    sinc_s = numpy.where(x10, numpy.sin(sinc_s_x) / sinc_s_x, 1 + x11 * x3 * (x11 * x4 - 1 / 6))
    k0 = -sinc_s * x12 * x8
    k1 = sinc_t * t * x12
    # outputs
    numpy.add(a_0 * k0, b_0 * k1, out=out_q[..., 0])
    numpy.add(a_1 * k0, b_1 * k1, out=out_q[..., 1])
    numpy.add(a_2 * k0, b_2 * k1, out=out_q[..., 2])
    numpy.add(a_3 * k0, b_3 * k1, out=out_q[..., 3])
    return 0


quat_slerp.signature = {
    "inputs": {"q0": (4,), "q1": (4,), "t": ()},
    "outputs": {"q": (4,)},
    "guarded": True,
}
quat_slerp.loop = _loops.quat_slerp


def quat_integrate(q, omega, dt, out_q_next):
    """q quat_exp(omega dt): one exact step of a constant body-frame angular velocity omega.
    Book eq. (ql-integrate-exact).

    q : array, shape (..., 4)
    omega : array, shape (..., 3)
    dt : array, shape (...)
    out_q_next : array, shape (..., 4)

    Guard: omega_0 + omega_1 + omega_2 + dt is finite, and (qq <= 1.0e+300) & (theta_sq <= 1.0e+290)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # inputs
    q_0 = q[..., 0]
    q_1 = q[..., 1]
    q_2 = q[..., 2]
    q_3 = q[..., 3]
    omega_0 = omega[..., 0]
    omega_1 = omega[..., 1]
    omega_2 = omega[..., 2]
    dt = dt[...]
    # guard
    with numpy.errstate(over="ignore", invalid="ignore"):
        qq = q_0**2 + q_1**2 + q_2**2 + q_3**2
        phi_0 = dt * omega_0
        phi_1 = dt * omega_1
        phi_2 = dt * omega_2
        theta_sq = phi_0**2 + phi_1**2 + phi_2**2
        _failed = 0
        if not (
            numpy.size(qq) == 0
            or numpy.size(theta_sq) == 0
            or (
                (
                    numpy.maximum.reduce(qq, axis=None) <= 1e300
                    and numpy.maximum.reduce(theta_sq, axis=None) <= 1e290
                )
                and numpy.isfinite(numpy.sum(omega_0 + omega_1 + omega_2 + dt))
            )
        ):
            _valid = numpy.logical_and(
                numpy.isfinite(omega_0 + omega_1 + omega_2 + dt),
                numpy.logical_and(
                    numpy.less_equal(qq, 1.0e300), numpy.less_equal(theta_sq, 1.0e290)
                ),
            )
            _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)
    if _failed:
        return _failed
    # steps and common subexpressions
    theta = numpy.sqrt(theta_sq)
    x0 = numpy.greater(theta, 0.022)
    x1 = theta**2
    x5 = numpy.cos((1 / 2) * theta)
    k_x = numpy.where(x0, theta, 1)
    k = numpy.where(x0, numpy.sin((1 / 2) * k_x) / k_x, 1 / 2 + x1 * ((1 / 3840) * x1 - 1 / 48))
    x2 = k * phi_0
    x3 = k * q_2
    x4 = k * q_3
    x6 = k * phi_1
    x7 = k * phi_2
    # outputs
    numpy.subtract(q_0 * x5, q_1 * x2 + phi_1 * x3 + phi_2 * x4, out=out_q_next[..., 0])
    numpy.subtract(q_0 * x2 + phi_2 * x3 + q_1 * x5, phi_1 * x4, out=out_q_next[..., 1])
    numpy.subtract(q_3 * x2 + q_2 * x5 + q_0 * x6, q_1 * x7, out=out_q_next[..., 2])
    numpy.subtract(q_3 * x5 + q_1 * x6 + q_0 * x7, q_2 * x2, out=out_q_next[..., 3])
    return 0


quat_integrate.signature = {
    "inputs": {"q": (4,), "omega": (3,), "dt": ()},
    "outputs": {"q_next": (4,)},
    "guarded": True,
}
quat_integrate.loop = _loops.quat_integrate
