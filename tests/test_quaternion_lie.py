"""Tests of rigidmotion.quaternion_lie against independent references.

References: scipy's ``Rotation`` and ``Slerp`` (scalar-LAST quaternions ``[x, y, z, w]``,
active rotations), mpmath at 50 digits for the logarithm at the hard angles, the direct
formulas ``[cos(theta/2), sin(theta/2) e]`` and the Grassmann product written here in numpy,
and scipy's matrix exponential for the integration step.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import scipy.linalg
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from rigidmotion import quaternion_lie as ql

RNG_SEED = 20261217
HARD_ANGLES = [0.0, 1e-12, 1e-8, np.pi - 1e-8, np.pi]
AXES = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, -1],
                 [1, 1, 1], [-1, 1, 1], [1, -1, 1]], dtype=float)
AXES /= np.linalg.norm(AXES, axis=-1, keepdims=True)


# -- independent references ------------------------------------------------------------------

def _grassmann(p, q):
    s, v, t, u = p[..., :1], p[..., 1:], q[..., :1], q[..., 1:]
    scalar = s * t - np.sum(v * u, axis=-1, keepdims=True)
    return np.concatenate([scalar, s * u + t * v + np.cross(v, u)], axis=-1)


def _to_scipy(q):
    q = np.asarray(q, float).reshape(-1, 4)
    return Rotation.from_quat(q[:, [1, 2, 3, 0]])


def _from_scipy(r):
    return r.as_quat()[..., [3, 0, 1, 2]]


def _direct_exp(v):
    """[cos(theta/2), sin(theta/2) v / theta], with an angle from numpy's norm (v != 0)."""
    theta = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.concatenate([np.cos(theta / 2), np.sin(theta / 2) * v / theta], axis=-1)


def _up_to_sign(a, b):
    """b with the sign of each item chosen to agree with a."""
    return b * np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -1.0, 1.0)


def _mp_log(q):
    """2 atan2(|q_v|, |w|) sign(w) q_v / |q_v| at 50 digits, of the float quaternion q."""
    with mpmath.workdps(50):
        w = mpmath.mpf(float(q[0]))
        vec = [mpmath.mpf(float(c)) for c in q[1:]]
        n_v = mpmath.sqrt(sum(c * c for c in vec))
        if n_v == 0:
            return np.zeros(3)
        f = 2 * mpmath.atan2(n_v, abs(w)) / n_v * (-1 if w < 0 else 1)
        return np.array([float(f * c) for c in vec])


def _scipy_slerp(q0, q1, t):
    """scipy's Slerp between two keys, one pair at a time."""
    out = []
    for a, b, s in zip(q0, q1, t, strict=True):
        out.append(Slerp([0.0, 1.0], _to_scipy(np.stack([a, b])))([s]).as_matrix()[0])
    return np.array(out)


def _matrix(q):
    return _to_scipy(q).as_matrix()


# -- the battery for the mutation test (tests/test_mutation.py) ------------------------------

def mutation_battery():
    """Fast checks of every kernel of quaternion_lie against independent references.

    Covers every output component, both branches of every switch (small and large angles),
    both signs of w for the logarithm and of q0.q1 for slerp, t outside [0, 1], and the
    careful paths of extreme magnitudes.
    """
    rng = np.random.default_rng(RNG_SEED)
    # quat_exp: the direct formula, large and tiny angles
    v = rng.normal(size=(24, 3)) * rng.uniform(0.1, 3.0, size=(24, 1))
    np.testing.assert_allclose(ql.quat_exp(v), _direct_exp(v), rtol=0, atol=1e-14)
    tiny = rng.normal(size=(6, 3)) * 1e-4
    np.testing.assert_allclose(ql.quat_exp(tiny), _direct_exp(tiny), rtol=0, atol=1e-15)
    np.testing.assert_allclose(ql.quat_exp(tiny)[:, 1:], tiny / 2, rtol=1e-8, atol=0)
    # quat_log: scipy's rotation vector for both signs of w and any norm, and small angles
    q = rng.normal(size=(24, 4)) * rng.uniform(0.1, 10.0, size=(24, 1))
    assert (q[:, 0] < 0).any() and (q[:, 0] > 0).any()
    np.testing.assert_allclose(ql.quat_log(q), _to_scipy(q).as_rotvec(), rtol=0, atol=1e-13)
    small = _direct_exp(tiny) * np.array([[-3.0], [2.0], [-1.0], [1.0], [0.5], [-0.5]])
    np.testing.assert_allclose(ql.quat_log(small), _to_scipy(small).as_rotvec(), rtol=1e-10,
                               atol=1e-18)
    extreme = np.concatenate([q[:12] * 1e-150, q[12:] * 1e150])
    np.testing.assert_allclose(ql.quat_log(extreme), _to_scipy(q).as_rotvec(), rtol=0,
                               atol=1e-13)
    # quat_slerp: scipy's Slerp (matrices), normalised non-unit inputs of both dot signs
    q0, q1 = rng.normal(size=(2, 24, 4)) * rng.uniform(0.5, 2.0, size=(2, 24, 1))
    t = rng.uniform(0.0, 1.0, 24)
    got = ql.quat_slerp(q0, q1, t)
    np.testing.assert_allclose(_matrix(got), _scipy_slerp(q0, q1, t), rtol=0, atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(got, axis=-1), 1.0, rtol=0, atol=1e-14)
    u0 = q0 / np.linalg.norm(q0, axis=-1, keepdims=True)
    np.testing.assert_allclose(ql.quat_slerp(q0, q1, np.zeros(24)), u0, rtol=0, atol=1e-14)
    # nearly equal inputs (the series) and t beyond [0, 1]: the rotation vector scaled
    d = rng.normal(size=(24, 3)) * 1e-5
    near = _grassmann(u0, _direct_exp(d))
    t_out = rng.uniform(-1.5, 2.5, 24)
    expected = _grassmann(u0, _direct_exp(t_out[:, None] * d))
    np.testing.assert_allclose(ql.quat_slerp(u0, near, t_out), expected, rtol=0, atol=1e-14)
    np.testing.assert_allclose(ql.quat_slerp(u0, -near, t_out), expected, rtol=0, atol=1e-14)
    far = rng.normal(size=(24, 3))
    expected = _grassmann(u0, _direct_exp(t_out[:, None] * far))
    got = ql.quat_slerp(u0, _grassmann(u0, _direct_exp(far)), t_out)
    np.testing.assert_allclose(_up_to_sign(expected, got), expected, rtol=0, atol=1e-13)
    np.testing.assert_allclose(ql.quat_slerp(q0 * 1e-160, q1 * 1e160, t),
                               ql.quat_slerp(q0, q1, t), rtol=0, atol=1e-14)
    # quat_integrate: scipy's composition from the right, large and small steps
    omega = rng.normal(size=(24, 3))
    dt = np.concatenate([rng.uniform(0.1, 2.0, 12), rng.uniform(1e-6, 1e-4, 12)])
    got = ql.quat_integrate(q, omega, dt)
    ref = _grassmann(q, _direct_exp(omega * dt[:, None]))
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-13)
    np.testing.assert_allclose(ql.quat_integrate(q * 1e155, omega, dt) / 1e155, ref,
                               rtol=0, atol=1e-13)


def test_mutation_battery_passes():
    mutation_battery()


# -- quat_exp --------------------------------------------------------------------------------

def test_exp_agrees_with_scipy_and_the_rotation_matrix_of_the_rotation_vector():
    from rigidmotion import rotation_matrix_from_quat, rotation_matrix_from_rotvec

    rng = np.random.default_rng(1)
    v = rng.normal(size=(500, 3)) * rng.uniform(0, 3 * np.pi, (500, 1))
    q = ql.quat_exp(v)
    np.testing.assert_allclose(q, _up_to_sign(q, _from_scipy(Rotation.from_rotvec(v))),
                               rtol=0, atol=4e-15)
    np.testing.assert_allclose(rotation_matrix_from_quat(q), rotation_matrix_from_rotvec(v),
                               rtol=0, atol=4e-15)


@pytest.mark.parametrize("angle", HARD_ANGLES)
def test_exp_hard_angles_against_mpmath(angle):
    v = AXES * angle
    got = ql.quat_exp(v)
    with mpmath.workdps(50):
        for g, vec in zip(got, v, strict=True):
            th = mpmath.sqrt(sum(mpmath.mpf(float(c)) ** 2 for c in vec))
            f = mpmath.sin(th / 2) / th if th else mpmath.mpf(0.5)
            want = [float(mpmath.cos(th / 2))] + [float(f * mpmath.mpf(float(c))) for c in vec]
            np.testing.assert_allclose(g, want, rtol=0, atol=4e-16)


def test_exp_zero_is_the_identity_and_beyond_the_guard_is_a_unit_quaternion():
    np.testing.assert_array_equal(ql.quat_exp([0.0, 0.0, 0.0]), [1.0, 0.0, 0.0, 0.0])
    huge = ql.quat_exp([[3e200, -4e200, 0.0], [1.7e308, 1.7e308, 0.0]])
    np.testing.assert_allclose(np.linalg.norm(huge, axis=-1), 1.0, atol=1e-15)
    np.testing.assert_allclose(huge[:, 3], 0.0, atol=0)
    np.testing.assert_allclose(huge[0, 1:3] / np.hypot(*huge[0, 1:3]), [0.6, -0.8], atol=1e-15)


# -- quat_log --------------------------------------------------------------------------------

@pytest.mark.parametrize("angle", HARD_ANGLES)
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_log_hard_angles_against_mpmath(angle, sign):
    q = sign * np.concatenate([np.full((9, 1), np.cos(angle / 2)), np.sin(angle / 2) * AXES],
                              axis=-1)
    got = ql.quat_log(q)
    for g, item in zip(got, q, strict=True):
        np.testing.assert_allclose(g, _mp_log(item), rtol=0, atol=4e-15)
    np.testing.assert_allclose(np.linalg.norm(got, axis=-1), angle, rtol=0, atol=4e-15)


def test_log_inverts_exp_inside_pi_and_exp_inverts_log_up_to_sign():
    rng = np.random.default_rng(2)
    v = rng.normal(size=(1000, 3))
    v *= rng.uniform(0, np.pi - 1e-6, (1000, 1)) / np.linalg.norm(v, axis=-1, keepdims=True)
    np.testing.assert_allclose(ql.quat_log(ql.quat_exp(v)), v, rtol=0, atol=1e-14)
    q = rng.normal(size=(1000, 4)) * rng.uniform(1e-3, 1e3, (1000, 1))
    unit = q / np.linalg.norm(q, axis=-1, keepdims=True)
    np.testing.assert_allclose(ql.quat_exp(ql.quat_log(q)), _up_to_sign(unit, unit) *
                               np.where(unit[:, :1] < 0, -1.0, 1.0), rtol=0, atol=1e-14)


def test_log_of_minus_q_is_log_of_q_and_agrees_with_scipy():
    rng = np.random.default_rng(3)
    q = rng.normal(size=(300, 4))
    np.testing.assert_array_equal(ql.quat_log(-q), ql.quat_log(q))
    np.testing.assert_allclose(ql.quat_log(q), _to_scipy(q).as_rotvec(), rtol=0, atol=1e-14)


@given(st.lists(st.floats(-1e3, 1e3), min_size=4, max_size=4).filter(
    lambda c: max(map(abs, c)) > 1e-3))
def test_log_angle_is_in_zero_pi(c):
    theta = np.linalg.norm(ql.quat_log(c))
    assert 0.0 <= theta <= np.pi + 4e-15


def test_log_extreme_magnitudes_and_zero():
    q = np.array([0.3, -0.5, 0.1, 0.8])
    ref = ql.quat_log(q)
    for scale in (1e-200, 1e-160, 1e150, 1e300):
        np.testing.assert_allclose(ql.quat_log(q * scale), ref, rtol=0, atol=1e-15)
    with pytest.raises(ValueError, match=r"quat_log: argument 'q' has 2 item\(s\) with zero"):
        ql.quat_log([[0.0, 0.0, 0.0, 0.0], q, [0.0, 0.0, 0.0, 0.0]])


# -- quat_slerp ------------------------------------------------------------------------------

def test_slerp_agrees_with_scipy_on_a_sequence_of_keys():
    keys = Rotation.random(8, random_state=7)
    q = _from_scipy(keys) * np.where(np.arange(8) % 3 == 0, -1.0, 1.0)[:, None]
    times = np.linspace(0.0, 7.0, 301)
    k = np.minimum(times.astype(int), 6)
    got = ql.quat_slerp(q[k], q[k + 1], times - k)
    np.testing.assert_allclose(_matrix(got), Slerp(np.arange(8), keys)(times).as_matrix(),
                               rtol=0, atol=1e-14)


def test_slerp_end_points_and_shortest_path():
    rng = np.random.default_rng(4)
    q0, q1 = rng.normal(size=(2, 50, 4))
    u0 = q0 / np.linalg.norm(q0, axis=-1, keepdims=True)
    u1 = q1 / np.linalg.norm(q1, axis=-1, keepdims=True)
    np.testing.assert_allclose(ql.quat_slerp(q0, q1, 0.0), u0, rtol=0, atol=1e-15)
    flip = np.where(np.sum(u0 * u1, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(ql.quat_slerp(q0, q1, 1.0), flip * u1, rtol=0, atol=1e-15)
    # the midpoint turns by half the (shortest) angle
    mid = ql.quat_slerp(u0, u1, 0.5)
    half = np.linalg.norm(ql.quat_log(_grassmann(u0 * [1, -1, -1, -1], mid)), axis=-1)
    whole = np.linalg.norm(ql.quat_log(_grassmann(u0 * [1, -1, -1, -1], u1)), axis=-1)
    np.testing.assert_allclose(half, whole / 2, rtol=0, atol=1e-14)
    assert (whole <= np.pi + 1e-15).all()


def test_slerp_nearly_equal_and_equal_inputs():
    q = np.array([0.5, 0.1, -0.7, 0.3])
    q = q / np.linalg.norm(q)
    np.testing.assert_allclose(ql.quat_slerp(q, q, [0.0, 0.3, 1.0, 2.0]), np.tile(q, (4, 1)),
                               rtol=0, atol=4e-16)
    for size in (1e-12, 1e-8, 1e-4):
        d = np.array([size, -2 * size, 0.5 * size])
        q1 = _grassmann(q, _direct_exp(d))
        for t in (-0.5, 0.25, 1.5):
            np.testing.assert_allclose(ql.quat_slerp(q, q1, t),
                                       _grassmann(q, _direct_exp(t * d)), rtol=0, atol=8e-16)


def test_slerp_broadcasts():
    rng = np.random.default_rng(5)
    q0 = rng.normal(size=(4,))
    q1 = rng.normal(size=(3, 1, 4))
    t = rng.uniform(size=(5,))
    got = ql.quat_slerp(q0, q1, t)
    assert got.shape == (3, 5, 4)
    for i in range(3):
        for j in range(5):
            np.testing.assert_allclose(got[i, j], ql.quat_slerp(q0, q1[i, 0], t[j]), atol=1e-16)


# -- quat_integrate --------------------------------------------------------------------------

def test_integrate_is_the_right_product_with_scipy_and_exact_for_constant_omega():
    rng = np.random.default_rng(6)
    r = Rotation.random(200, random_state=8)
    omega = rng.normal(size=(200, 3)) * 2.0
    dt = rng.uniform(-0.5, 0.5, 200)
    got = ql.quat_integrate(_from_scipy(r), omega, dt)
    want = (r * Rotation.from_rotvec(omega * dt[:, None])).as_matrix()
    np.testing.assert_allclose(_matrix(got), want, rtol=0, atol=1e-14)
    q = _from_scipy(r)
    for _ in range(50):
        q = ql.quat_integrate(q, omega, dt / 50)
    np.testing.assert_allclose(q, got, rtol=0, atol=1e-13)


def test_integrate_solves_the_kinematics_by_the_matrix_exponential():
    q = np.array([0.3, 0.5, -0.1, 0.8])
    omega, dt = np.array([0.4, -2.0, 1.0]), 0.7
    w = np.concatenate([[0.0], omega])
    right = np.array([_grassmann(e, w) for e in np.eye(4)]).T   # p -> p [0, omega]
    np.testing.assert_allclose(ql.quat_integrate(q, omega, dt),
                               scipy.linalg.expm(0.5 * dt * right) @ q, rtol=0, atol=1e-14)


def test_integrate_first_order_error_is_theta_cubed_over_twelve():
    for theta in (1e-3, 1e-2, 3e-2):
        omega, dt = np.array([0.0, 0.6, 0.8]) * theta / 0.1, 0.1
        approx = np.concatenate([[1.0], 0.5 * omega * dt])
        approx /= np.linalg.norm(approx)
        exact = ql.quat_integrate([1.0, 0.0, 0.0, 0.0], omega, dt)
        err = 2 * np.arctan2(np.linalg.norm(_grassmann(exact * [1, -1, -1, -1], approx)[1:]),
                             abs(np.dot(exact, approx)))
        assert abs(err / (theta**3 / 12) - 1) < 0.01


def test_integrate_broadcasts_and_careful_paths():
    rng = np.random.default_rng(9)
    q = rng.normal(size=(3, 1, 4))
    omega = rng.normal(size=(5, 3))
    dt = 0.1
    got = ql.quat_integrate(q, omega, dt)
    assert got.shape == (3, 5, 4)
    np.testing.assert_allclose(got, _grassmann(q, _direct_exp(omega * dt)), atol=1e-15)
    np.testing.assert_allclose(ql.quat_integrate(q[0, 0] * 1e160, omega, dt) / 1e160,
                               got[0], rtol=0, atol=1e-14)
    with pytest.raises(ValueError, match="quat_integrate: omega \\* dt overflows in 1 item"):
        ql.quat_integrate(q[0, 0], [1e300, 0.0, 0.0], 1e10)


# -- out=, aliasing, bad input ---------------------------------------------------------------

CALLS = {
    "quat_exp": (lambda rng, n: (rng.normal(size=(n, 3)),), 4),
    "quat_log": (lambda rng, n: (rng.normal(size=(n, 4)),), 3),
    "quat_slerp": (lambda rng, n: (rng.normal(size=(n, 4)), rng.normal(size=(n, 4)),
                                   rng.uniform(size=n)), 4),
    "quat_integrate": (lambda rng, n: (rng.normal(size=(n, 4)), rng.normal(size=(n, 3)),
                                       rng.uniform(size=n)), 4),
}


@pytest.mark.parametrize("name", sorted(CALLS))
def test_out_is_written_returned_and_may_alias_an_input(name):
    make, item = CALLS[name]
    func = getattr(ql, name)
    rng = np.random.default_rng(10)
    for n in (1, 17, 5000):
        args = make(rng, n)
        expected = func(*args)
        out = np.full((n, item), np.nan)
        assert func(*args, out=out) is out
        np.testing.assert_array_equal(out, expected)
        big = np.full((n, item, 2), np.nan)
        func(*args, out=big[..., 0])
        np.testing.assert_array_equal(big[..., 0], expected)
        assert np.isnan(big[..., 1]).all()
        if args[0].shape[-1] == item:      # out= the first input
            first = np.array(args[0])
            func(first, *args[1:], out=first)
            np.testing.assert_array_equal(first, expected)


@pytest.mark.parametrize(("call", "match"), [
    (lambda: ql.quat_exp([1.0, 2.0]), r"quat_exp: argument 'v' must have shape \(\.\.\., 3\)"),
    (lambda: ql.quat_exp([np.nan, 0.0, 0.0]), "quat_exp: argument 'v'.*NaN"),
    (lambda: ql.quat_log([1.0, 2.0, 3.0]), r"quat_log: argument 'q' must have shape \(\.\.\., 4\)"),
    (lambda: ql.quat_log([np.inf, 0.0, 0.0, 0.0]), "quat_log: argument 'q'.*infinite"),
    (lambda: ql.quat_slerp([1.0, 0, 0, 0], [0.0, 0, 0, 0], 0.5),
     r"quat_slerp: argument 'q1' has 1 item\(s\) with zero norm"),
    (lambda: ql.quat_slerp([1.0, 0, 0, 0], [1.0, 0, 0, 0], np.nan), "quat_slerp: argument 't'"),
    (lambda: ql.quat_slerp(np.ones((2, 4)), np.ones((3, 4)), 0.5),
     "quat_slerp: incompatible batch shapes"),
    (lambda: ql.quat_integrate([1.0, 0, 0, 0], [1.0, 0.0], 0.1),
     r"quat_integrate: argument 'omega' must have shape \(\.\.\., 3\)"),
    (lambda: ql.quat_integrate([1.0, 0, 0, 0], [1.0, 0.0, 0.0], np.inf),
     "quat_integrate: argument 'dt'"),
    (lambda: ql.quat_exp([1.0, 2.0, 3.0], out=np.empty(3)), "quat_exp: argument 'out'"),
])
def test_bad_input_names_the_function_and_argument(call, match):
    with pytest.raises(ValueError, match=match):
        call()
