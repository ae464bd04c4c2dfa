# Generated from book/quaternion_lie.ipynb by rigidmotion.codegen -- do not edit.
# Regenerate with `make export` after changing the notebook.
"""Unit quaternions: exponential, logarithm, interpolation and integration (the book's own results).
Loop variant.

The kernels of ``rigidmotion._generated.quaternion_lie``, derived in book/quaternion_lie.ipynb,
printed from the same common-subexpression-eliminated scalar expressions as loops over a flattened
batch: every argument has its batch flattened into the first axis, all of the same length, followed
by the trailing dimensions given in the ``signature`` of its numpy twin
(``rigidmotion._generated.quaternion_lie.<kernel>.signature``). :mod:`rigidmotion._backend` flattens
and broadcasts the arguments, and compiles these functions with ``numba.njit(cache=True,
error_model="numpy")`` when numba is installed, and for large batches also with ``parallel=True``
and ``prange`` bound to ``numba.prange``: every item is independent of the others, so the items may
be spread over threads.
"""

import math

prange = range

__all__ = ["quat_exp", "quat_log", "quat_slerp", "quat_integrate"]


def quat_exp(v, out_q):
    """Unit quaternion exp([0, v/2]) of the rotation vector v. Book eq. (ql-exp-rotvec).

    v : array, shape (..., 3)
    out_q : array, shape (..., 4)

    Guard: theta_sq <= 1.0e+290 (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _v = v.ravel()
    _out_q = out_q.reshape(-1)
    _failed = 0
    for _i in prange(out_q.shape[0]):
        # inputs
        v_0 = _v[3 * _i]
        v_1 = _v[3 * _i + 1]
        v_2 = _v[3 * _i + 2]
        # guard
        theta_sq = v_0**2 + v_1**2 + v_2**2
        if not (theta_sq <= 1.0e290):
            _failed += 1
            continue
        # steps and common subexpressions
        theta = math.sqrt(theta_sq)
        x0 = theta > 0.022
        x1 = theta**2
        k_x = 1
        k_x = theta if x0 else k_x
        k = (math.sin((1 / 2) * k_x) / k_x) if x0 else (1 / 2 + x1 * ((1 / 3840) * x1 - 1 / 48))
        # outputs
        _out_q[4 * _i] = math.cos((1 / 2) * theta)
        _out_q[4 * _i + 1] = k * v_0
        _out_q[4 * _i + 2] = k * v_1
        _out_q[4 * _i + 3] = k * v_2
    return _failed


def quat_log(q, out_v):
    """Rotation vector of the quaternion q / |q|, angle in [0, pi]. Book eq. (ql-log).

    q : array, shape (..., 4)
    out_v : array, shape (..., 3)

    Guard: (n_sq >= 1.0e-280) & (n_sq <= 1.0e+290) (false for a NaN or an infinity in any input)
    Returns the number of items where the guard fails (0: every output is written; otherwise the
    outputs are not valid).
    """
    # flat views of the arrays of items
    _q = q.ravel()
    _out_v = out_v.reshape(-1)
    _failed = 0
    for _i in prange(out_v.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        # guard
        x0 = q_1**2 + q_2**2 + q_3**2
        n_sq = x0 + q_0**2
        if not ((n_sq >= 1.0e-280) & (n_sq <= 1.0e290)):
            _failed += 1
            continue
        # steps and common subexpressions
        n = math.sqrt(n_sq)
        x1 = 1 / n
        sigma = 1
        sigma = -1 if (q_0 < 0) else sigma
        x2 = sigma * x1
        c = q_0 * x2
        s = math.sqrt(x0) * x1
        x3 = s > 0.0044
        x4 = s**2
        f_x = 1
        f_x = s if x3 else f_x
        f = (2 * math.atan2(f_x, c) / f_x) if x3 else (2 + x4 * (1 / 3 + (3 / 20) * x4))
        x5 = f * x2
        # outputs
        _out_v[3 * _i] = q_1 * x5
        _out_v[3 * _i + 1] = q_2 * x5
        _out_v[3 * _i + 2] = q_3 * x5
    return _failed


def quat_slerp(q0, q1, t_all, out_q):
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
    # flat views of the arrays of items
    _q0 = q0.ravel()
    _q1 = q1.ravel()
    _out_q = out_q.reshape(-1)
    _failed = 0
    for _i in prange(out_q.shape[0]):
        # inputs
        q0_0 = _q0[4 * _i]
        q0_1 = _q0[4 * _i + 1]
        q0_2 = _q0[4 * _i + 2]
        q0_3 = _q0[4 * _i + 3]
        q1_0 = _q1[4 * _i]
        q1_1 = _q1[4 * _i + 1]
        q1_2 = _q1[4 * _i + 2]
        q1_3 = _q1[4 * _i + 3]
        t = t_all[_i]
        # guard
        x7 = t**2
        n0_sq = q0_0**2 + q0_1**2 + q0_2**2 + q0_3**2
        n1_sq = q1_0**2 + q1_1**2 + q1_2**2 + q1_3**2
        if not (
            (n0_sq >= 1.0e-280)
            & (n1_sq >= 1.0e-280)
            & (n0_sq <= 1.0e290)
            & (n1_sq <= 1.0e290)
            & (x7 <= 1.0e290)
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        x8 = t - 1
        x11 = x8**2
        x0 = 1 / math.sqrt(n0_sq)
        a_0 = q0_0 * x0
        a_1 = q0_1 * x0
        a_2 = q0_2 * x0
        a_3 = q0_3 * x0
        dot = a_0 * q1_0 + a_1 * q1_1 + a_2 * q1_2 + a_3 * q1_3
        sign1 = 1
        sign1 = -1 if (dot < 0) else sign1
        x1 = sign1 / math.sqrt(n1_sq)
        b_0 = q1_0 * x1
        b_1 = q1_1 * x1
        b_2 = q1_2 * x1
        b_3 = q1_3 * x1
        d_minus = math.sqrt(
            (a_0 - b_0) ** 2 + (a_1 - b_1) ** 2 + (a_2 - b_2) ** 2 + (a_3 - b_3) ** 2
        )
        d_plus = math.sqrt(
            (a_0 + b_0) ** 2 + (a_1 + b_1) ** 2 + (a_2 + b_2) ** 2 + (a_3 + b_3) ** 2
        )
        Omega = 2 * math.atan2(d_minus, d_plus)
        x2 = Omega > 0.011
        x3 = Omega**2
        x4 = (1 / 120) * x3
        x5 = Omega * abs(t)
        x6 = x5 > 0.011
        x9 = Omega * abs(x8)
        x10 = x9 > 0.011
        sinc_om_x = 1
        sinc_om_x = Omega if x2 else sinc_om_x
        sinc_om = (math.sin(sinc_om_x) / sinc_om_x) if x2 else (1 + x3 * (x4 - 1 / 6))
        x12 = 1 / sinc_om
        sinc_t_x = 1
        sinc_t_x = x5 if x6 else sinc_t_x
        sinc_t = (math.sin(sinc_t_x) / sinc_t_x) if x6 else (1 + x3 * x7 * (x4 * x7 - 1 / 6))
        sinc_s_x = 1
        sinc_s_x = x9 if x10 else sinc_s_x
        sinc_s = (math.sin(sinc_s_x) / sinc_s_x) if x10 else (1 + x11 * x3 * (x11 * x4 - 1 / 6))
        k0 = -sinc_s * x12 * x8
        k1 = sinc_t * t * x12
        # outputs
        _out_q[4 * _i] = a_0 * k0 + b_0 * k1
        _out_q[4 * _i + 1] = a_1 * k0 + b_1 * k1
        _out_q[4 * _i + 2] = a_2 * k0 + b_2 * k1
        _out_q[4 * _i + 3] = a_3 * k0 + b_3 * k1
    return _failed


def quat_integrate(q, omega, dt_all, out_q_next):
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
    # flat views of the arrays of items
    _q = q.ravel()
    _omega = omega.ravel()
    _out_q_next = out_q_next.reshape(-1)
    _failed = 0
    for _i in prange(out_q_next.shape[0]):
        # inputs
        q_0 = _q[4 * _i]
        q_1 = _q[4 * _i + 1]
        q_2 = _q[4 * _i + 2]
        q_3 = _q[4 * _i + 3]
        omega_0 = _omega[3 * _i]
        omega_1 = _omega[3 * _i + 1]
        omega_2 = _omega[3 * _i + 2]
        dt = dt_all[_i]
        # guard
        qq = q_0**2 + q_1**2 + q_2**2 + q_3**2
        phi_0 = dt * omega_0
        phi_1 = dt * omega_1
        phi_2 = dt * omega_2
        theta_sq = phi_0**2 + phi_1**2 + phi_2**2
        if not (
            math.isfinite(omega_0 + omega_1 + omega_2 + dt)
            and ((qq <= 1.0e300) & (theta_sq <= 1.0e290))
        ):
            _failed += 1
            continue
        # steps and common subexpressions
        theta = math.sqrt(theta_sq)
        x0 = theta > 0.022
        x1 = theta**2
        x5 = math.cos((1 / 2) * theta)
        k_x = 1
        k_x = theta if x0 else k_x
        k = (math.sin((1 / 2) * k_x) / k_x) if x0 else (1 / 2 + x1 * ((1 / 3840) * x1 - 1 / 48))
        x2 = k * phi_0
        x3 = k * q_2
        x4 = k * q_3
        x6 = k * phi_1
        x7 = k * phi_2
        # outputs
        _out_q_next[4 * _i] = q_0 * x5 - q_1 * x2 - phi_1 * x3 - phi_2 * x4
        _out_q_next[4 * _i + 1] = q_0 * x2 + phi_2 * x3 + q_1 * x5 - phi_1 * x4
        _out_q_next[4 * _i + 2] = q_3 * x2 + q_2 * x5 + q_0 * x6 - q_1 * x7
        _out_q_next[4 * _i + 3] = q_3 * x5 + q_1 * x6 + q_0 * x7 - q_2 * x2
    return _failed
