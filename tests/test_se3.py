"""SE(3) as a Lie group: hat, vee, exp, log, adjoint and the 6x6 Jacobians.

The references are independent of the package: ``scipy.linalg.expm`` and ``logm`` of twist
matrices assembled here, the series of the left Jacobian summed in numpy or mpmath (50
digits), scipy's ``Rotation`` for rotation vectors, and pytransform3d (whose exponential
coordinates are ordered rotation first, ``[omega theta, v theta]``: the halves are swapped).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import scipy.linalg
from hypothesis import given
from hypothesis import strategies as st
from pytransform3d import trajectories as ptr
from pytransform3d import transformations as pt
from scipy.spatial.transform import Rotation

import rigidmotion.se3 as se3_module
from rigidmotion import _backend
from rigidmotion.se3 import (
    se3_adjoint,
    se3_exp,
    se3_hat,
    se3_left_jacobian,
    se3_log,
    se3_right_jacobian,
    se3_vee,
)

SWAP = [3, 4, 5, 0, 1, 2]            # [rho, phi] <-> pytransform3d's [phi, rho]
HARD_ANGLES = [0.0, 1e-12, 1e-8, np.pi - 1e-8, np.pi]
HARD_AXES = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, -2, 0.5], [-3, 1, 2]],
                     float)
HARD_AXES /= np.linalg.norm(HARD_AXES, axis=-1, keepdims=True)


# -- independent references ---------------------------------------------------------------------

def _skew(v):
    v = np.asarray(v, dtype=float)
    z = np.zeros(v.shape[:-1])
    return np.stack([np.stack([z, -v[..., 2], v[..., 1]], -1),
                     np.stack([v[..., 2], z, -v[..., 0]], -1),
                     np.stack([-v[..., 1], v[..., 0], z], -1)], -2)


def _twist_matrix(xi):
    xi = np.asarray(xi, dtype=float)
    X = np.zeros(xi.shape[:-1] + (4, 4))
    X[..., :3, :3] = _skew(xi[..., 3:])
    X[..., :3, 3] = xi[..., :3]
    return X


def _expm(xi):
    xi = np.asarray(xi, dtype=float).reshape(-1, 6)
    return np.array([scipy.linalg.expm(X) for X in _twist_matrix(xi)])


def _ad(xi):
    xi = np.asarray(xi, dtype=float)
    A = np.zeros(xi.shape[:-1] + (6, 6))
    A[..., :3, :3] = A[..., 3:, 3:] = _skew(xi[..., 3:])
    A[..., :3, 3:] = _skew(xi[..., :3])
    return A


def _jacobian_series(xi, terms=60):
    """sum_n ad^n / (n + 1)! in float64 (an entire series; fine for |xi| of a few units)."""
    A = _ad(xi)
    term = np.broadcast_to(np.eye(6), A.shape).copy()
    total = np.zeros_like(A)
    for n in range(terms):
        total += term / math.factorial(n + 1)
        term = A @ term
    return total


def _log_reference(T):
    """[V^-1 t, phi] with phi from scipy and V = sum (phi^)^n / (n + 1)! solved in numpy."""
    phi = Rotation.from_matrix(T[..., :3, :3]).as_rotvec()
    P = _skew(phi)
    V, term = np.zeros_like(P), np.broadcast_to(np.eye(3), P.shape).copy()
    for n in range(40):
        V += term / math.factorial(n + 1)
        term = P @ term
    rho = np.linalg.solve(V, T[..., :3, 3][..., None])[..., 0]
    return np.concatenate([rho, phi], axis=-1)


def _adjoint_reference(T):
    R, t = T[..., :3, :3], T[..., :3, 3]
    A = np.zeros(T.shape[:-2] + (6, 6))
    A[..., :3, :3] = A[..., 3:, 3:] = R
    A[..., :3, 3:] = _skew(t) @ R
    return A


def _random_twists(rng, n, max_angle=np.pi):
    xi = rng.normal(size=(n, 6))
    phi = xi[:, 3:]
    phi *= rng.uniform(0.0, max_angle, size=(n, 1)) / np.linalg.norm(phi, axis=-1,
                                                                      keepdims=True)
    return xi


def _hard_twists():
    return np.array([np.r_[[0.6, -0.8, 0.3], e * a] for e in HARD_AXES for a in HARD_ANGLES])


def _mp_hat3(v):
    return mpmath.matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def _mp_expm(xi):
    X = mpmath.zeros(4, 4)
    P = _mp_hat3(xi[3:])
    for i in range(3):
        for j in range(3):
            X[i, j] = P[i, j]
        X[i, 3] = xi[i]
    return mpmath.expm(X)


def _mp_jacobian(xi):
    A = mpmath.zeros(6, 6)
    P, W = _mp_hat3(xi[3:]), _mp_hat3(xi[:3])
    for i in range(3):
        for j in range(3):
            A[i, j] = A[i + 3, j + 3] = P[i, j]
            A[i, j + 3] = W[i, j]
    term, total = mpmath.eye(6), mpmath.zeros(6, 6)
    for n in range(80):
        total += term / mpmath.factorial(n + 1)
        term = A * term
    return total


def _gap(A, B):
    return float(max(abs(mpmath.mpf(float(A[i, j])) - B[i, j])
                     for i in range(B.rows) for j in range(B.cols)))


# -- the mutation battery -----------------------------------------------------------------------

def mutation_battery():
    """Fast checks of every kernel of ``_generated/se3.py`` against independent references.

    Raises AssertionError on any mismatch. The twists have angles up to pi and translational
    parts with no zero component, so both branches (closed form and series) of every
    coefficient are taken by some items: the series below the switch points of the chapter
    (up to 2.8 rad), the closed forms above them.
    """
    rng = np.random.default_rng(20261217)
    xi = _random_twists(rng, 40)
    xi[:, :3] = rng.uniform(0.5, 2.0, size=(40, 3)) * rng.choice([-1.0, 1.0], size=(40, 3))
    xi[:4, 3:] *= 1e-9 / np.linalg.norm(xi[:4, 3:], axis=-1, keepdims=True)
    xi[4:8, 3:] *= (np.pi - 1e-3) / np.linalg.norm(xi[4:8, 3:], axis=-1, keepdims=True)
    X = _twist_matrix(xi)
    np.testing.assert_array_equal(se3_hat(xi), X)
    np.testing.assert_array_equal(se3_vee(X), xi)
    T = se3_exp(xi)
    np.testing.assert_allclose(T, _expm(xi), rtol=0, atol=1e-13)
    np.testing.assert_allclose(se3_log(T), _log_reference(T), rtol=0, atol=1e-12)
    np.testing.assert_allclose(se3_adjoint(T), _adjoint_reference(T), rtol=0, atol=1e-13)
    np.testing.assert_allclose(se3_left_jacobian(xi), _jacobian_series(xi), rtol=0, atol=1e-13)
    np.testing.assert_allclose(se3_right_jacobian(xi), _jacobian_series(-xi), rtol=0,
                               atol=1e-13)


def test_mutation_battery_passes():
    mutation_battery()


# -- hat and vee ----------------------------------------------------------------------------------

def test_hat_and_vee_invert_each_other():
    rng = np.random.default_rng(1)
    xi = rng.normal(size=(5, 3, 6))
    X = se3_hat(xi)
    np.testing.assert_array_equal(X, _twist_matrix(xi))
    np.testing.assert_array_equal(se3_vee(X), xi)


def test_vee_takes_the_skew_part_within_the_tolerance():
    X = _twist_matrix([1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
    X[0, 1] += 4e-7                                  # A + A^T has an entry 4e-7 <= 1e-6 * 3
    np.testing.assert_allclose(se3_vee(X), [1.0, 2.0, 3.0, 0.1, 0.2, 0.3 - 2e-7], atol=1e-16)


@pytest.mark.parametrize("where", [(3, 0), (3, 3), (0, 0), (1, 2)])
def test_vee_refuses_a_matrix_that_is_not_a_twist_matrix(where):
    X = np.zeros((2, 4, 4))
    X[1][where] = 1e-3
    with pytest.raises(ValueError, match=r"se3_vee: argument 'X' must be a twist matrix .* "
                                         r"1 item\(s\) are not"):
        se3_vee(X)
    se3_vee(X, atol=0.5)                            # a looser tolerance accepts it


def test_vee_tolerance_is_relative_to_large_entries():
    X = _twist_matrix([1e9, 0.0, 0.0, 0.0, 0.0, 0.0])
    X[3, 0] = 10.0                                   # 10 <= 1e-6 * 1e9
    assert se3_vee(X)[0] == 1e9
    X[3, 0] = 1e4
    with pytest.raises(ValueError, match="se3_vee"):
        se3_vee(X)


# -- exp and log ----------------------------------------------------------------------------------

def test_exp_is_the_matrix_exponential():
    xi = _random_twists(np.random.default_rng(2), 100)
    np.testing.assert_allclose(se3_exp(xi), _expm(xi), rtol=0, atol=2e-14)


def test_exp_agrees_with_pytransform3d():
    xi = _random_twists(np.random.default_rng(3), 200)
    np.testing.assert_allclose(se3_exp(xi),
                               ptr.transforms_from_exponential_coordinates(xi[:, SWAP]),
                               rtol=0, atol=1e-13)
    np.testing.assert_allclose(se3_exp(xi[7]),
                               pt.transform_from_exponential_coordinates(xi[7, SWAP]),
                               rtol=0, atol=1e-13)


def test_log_agrees_with_pytransform3d_and_the_reference():
    xi = _random_twists(np.random.default_rng(4), 200, max_angle=np.pi - 0.1)
    T = se3_exp(xi)
    np.testing.assert_allclose(se3_log(T), _log_reference(T), rtol=0, atol=1e-13)
    np.testing.assert_allclose(se3_log(T),
                               ptr.exponential_coordinates_from_transforms(T)[:, SWAP],
                               rtol=0, atol=1e-12)
    np.testing.assert_allclose(se3_log(T), xi, rtol=0, atol=1e-13)


@pytest.fixture(params=["numpy", "numba"])
def backend(request):
    pytest.importorskip(request.param)
    _backend.set_backend(request.param)
    yield request.param
    _backend.set_backend(None)


def test_hard_angles_as_one_batch_on_both_paths(backend):
    xi = np.concatenate([_hard_twists()] * 40)      # past the loop route of the numpy path
    with mpmath.workdps(50):
        refs = [(_mp_expm([mpmath.mpf(float(v)) for v in item]),
                 _mp_jacobian([mpmath.mpf(float(v)) for v in item])) for item in xi[:30]]
    T, J = se3_exp(xi), se3_left_jacobian(xi)
    assert max(_gap(T[i], refs[i][0]) for i in range(30)) < 4e-15
    assert max(_gap(J[i], refs[i][1]) for i in range(30)) < 4e-15
    np.testing.assert_array_equal(T[30:60], T[:30])   # an item's result does not depend on
    np.testing.assert_array_equal(J[30:60], J[:30])   # its place in the batch


def test_the_v_block_is_the_so3_left_jacobian():
    import rigidmotion as rm

    if not hasattr(rm, "so3_left_jacobian"):
        pytest.skip("the SO(3) chapter's functions are not in this checkout")
    xi = np.concatenate([_random_twists(np.random.default_rng(13), 50), _hard_twists()])
    J = se3_left_jacobian(xi)
    np.testing.assert_allclose(J[:, :3, :3], rm.so3_left_jacobian(xi[:, 3:]), rtol=0,
                               atol=4e-15)
    np.testing.assert_allclose(se3_exp(xi)[:, :3, 3],
                               np.einsum("nij,nj->ni", J[:, :3, :3], xi[:, :3]), rtol=0,
                               atol=1e-14)


def test_hard_angles_within_4e_15_of_50_digit_references():
    exp_err = jac_err = log_err = 0.0
    with mpmath.workdps(50):
        for item in _hard_twists():
            xi_m = [mpmath.mpf(float(v)) for v in item]
            T_ref = _mp_expm(xi_m)
            exp_err = max(exp_err, _gap(se3_exp(item), T_ref))
            jac_err = max(jac_err, _gap(se3_left_jacobian(item), _mp_jacobian(xi_m)))
            jac_err = max(jac_err, _gap(se3_right_jacobian(item),
                                        _mp_jacobian([-v for v in xi_m])))
            T_float = np.array(T_ref.tolist(), dtype=float)
            back = se3_log(T_float)
            gap = float(np.abs(back - item).max())
            if np.linalg.norm(item[3:]) > np.pi - 1e-6:   # phi or -phi: the same pose
                gap = min(gap, float(np.abs(se3_exp(back) - T_float).max()))
            log_err = max(log_err, gap)
    assert exp_err < 4e-15
    assert jac_err < 4e-15
    assert log_err < 4e-15


def test_log_near_pi_keeps_its_digits_where_pytransform3d_loses_them():
    ours = theirs = 0.0
    with mpmath.workdps(50):
        for e in HARD_AXES:
            item = np.r_[[0.3, -0.2, 0.5], e * (np.pi - 1e-6)]
            T = np.array(_mp_expm([mpmath.mpf(float(v)) for v in item]).tolist(), dtype=float)
            ours = max(ours, float(np.abs(se3_log(T) - item).max()))
            theirs = max(theirs, float(np.abs(
                pt.exponential_coordinates_from_transform(T)[SWAP] - item).max()))
    assert ours < 4e-15
    assert theirs > 1e-12          # the comparison the chapter makes


def test_log_at_pi_returns_one_of_the_two_logarithms():
    for e in HARD_AXES:
        T = _expm(np.r_[[0.3, -0.2, 0.5], e * np.pi])[0]
        back = se3_log(T)
        assert abs(np.linalg.norm(back[3:]) - np.pi) < 4e-15
        np.testing.assert_allclose(_expm(back)[0], T, rtol=0, atol=4e-15)


# -- adjoint --------------------------------------------------------------------------------------

def test_adjoint_agrees_with_pytransform3d_and_conjugates_twists():
    rng = np.random.default_rng(5)
    T = se3_exp(_random_twists(rng, 50))
    Ad = se3_adjoint(T)
    ref = np.array([pt.adjoint_from_transform(M) for M in T])
    np.testing.assert_allclose(Ad[:, SWAP][:, :, SWAP], ref, rtol=0, atol=1e-13)
    xi = rng.normal(size=(50, 6)) * 0.5
    moved = np.einsum("nij,nj->ni", Ad, xi)
    np.testing.assert_allclose(T @ _expm(xi) @ np.linalg.inv(T), _expm(moved), rtol=0,
                               atol=1e-12)


# -- Jacobians ------------------------------------------------------------------------------------

def _logm_twist(M):
    return np.concatenate([M[:3, 3], [M[2, 1], M[0, 2], M[1, 0]]])


def _fd_jacobian(xi, side, h=1e-6):
    E_inv = np.linalg.inv(_expm(xi)[0])
    cols = []
    for i in range(6):
        d = np.zeros(6)
        d[i] = h
        twists = []
        for sign in (1.0, -1.0):
            E = _expm(xi + sign * d)[0]
            D = E @ E_inv if side == "left" else E_inv @ E
            twists.append(_logm_twist(np.real(scipy.linalg.logm(D))))
        cols.append((twists[0] - twists[1]) / (2 * h))
    return np.stack(cols, axis=-1)


def _probe_twists():
    rng = np.random.default_rng(6)
    near = [np.r_[[0.5, 0.2, -0.4], HARD_AXES[3] * 1e-9],
            np.r_[[0.5, 0.2, -0.4], HARD_AXES[4] * (np.pi - 1e-7)],
            np.r_[[-1.0, 2.0, 0.3], HARD_AXES[5] * 1e-4]]
    return np.concatenate([_random_twists(rng, 6), near])


@pytest.mark.parametrize("side", ["left", "right"])
def test_jacobians_are_the_derivatives_of_the_group_operations(side):
    func = se3_left_jacobian if side == "left" else se3_right_jacobian
    for xi in _probe_twists():
        np.testing.assert_allclose(func(xi), _fd_jacobian(xi, side), rtol=0, atol=1e-7)


def test_right_jacobian_is_the_left_jacobian_of_minus_xi_and_the_adjoint_relates_them():
    xi = _random_twists(np.random.default_rng(7), 30)
    Jl, Jr = se3_left_jacobian(xi), se3_right_jacobian(xi)
    np.testing.assert_array_equal(Jr, se3_left_jacobian(-xi))
    np.testing.assert_allclose(Jl, _adjoint_reference(_expm(xi)) @ Jr, rtol=0, atol=1e-13)


def test_point_derivatives_of_the_chapter():
    """(se3-point): d exp(d^) T p = [I, -(T p)^]; d T exp(d^) p = [R, -R p^]."""
    rng = np.random.default_rng(8)
    h = 1e-6
    for xi in _probe_twists():
        T, p = _expm(xi)[0], rng.normal(size=3)
        ph = np.r_[p, 1.0]
        moved = (T @ ph)[:3]
        left, right = [], []
        for i in range(6):
            d = np.zeros(6)
            d[i] = h
            Ep, Em = _expm(d)[0], _expm(-d)[0]
            left.append(((Ep @ T @ ph) - (Em @ T @ ph))[:3] / (2 * h))
            right.append(((T @ Ep @ ph) - (T @ Em @ ph))[:3] / (2 * h))
        np.testing.assert_allclose(np.stack(left, -1), np.hstack([np.eye(3), -_skew(moved)]),
                                   atol=1e-8)
        np.testing.assert_allclose(np.stack(right, -1),
                                   np.hstack([T[:3, :3], -T[:3, :3] @ _skew(p)]), atol=1e-8)


# -- the careful paths ----------------------------------------------------------------------------

def test_huge_translations_scale_exactly():
    rng = np.random.default_rng(9)
    xi = _random_twists(rng, 20)
    big = xi.copy()
    big[:, :3] *= 2.0**1000
    T, T_big = se3_exp(xi), se3_exp(big)
    np.testing.assert_array_equal(T_big[:, :3, :3], T[:, :3, :3])
    np.testing.assert_allclose(T_big[:, :3, 3], T[:, :3, 3] * 2.0**1000, rtol=2e-16)
    J, J_big = se3_left_jacobian(xi), se3_left_jacobian(big)
    np.testing.assert_allclose(J_big[:, :3, 3:], J[:, :3, 3:] * 2.0**1000, rtol=1e-15)
    np.testing.assert_array_equal(J_big[:, :3, :3], J[:, :3, :3])
    np.testing.assert_allclose(se3_log(T_big)[:, :3], se3_log(T)[:, :3] * 2.0**1000,
                               rtol=1e-15)


def test_the_unit_axis_forms_of_the_careful_paths(monkeypatch):
    """With the kernels' angle limit lowered to 0, every item takes the numpy unit-axis forms
    that serve angles beyond 1e40; at angles of 0.5 to 3 rad they must agree with the
    kernels."""
    rng = np.random.default_rng(10)
    xi = rng.normal(size=(30, 6))
    xi[:, 3:] *= rng.uniform(0.5, 3.0, (30, 1)) / np.linalg.norm(xi[:, 3:], axis=-1,
                                                                 keepdims=True)
    T, J = se3_exp(xi), se3_left_jacobian(xi)
    monkeypatch.setattr(se3_module, "_KERNEL_ANGLE_MAX", 0.0)
    T_numpy, J_numpy = np.empty_like(T), np.empty_like(J)
    assert se3_module._exp_carefully(xi, T_numpy) is None
    assert se3_module._left_jacobian_carefully(xi, J_numpy) is None
    np.testing.assert_allclose(T_numpy, T, rtol=0, atol=1e-14)
    np.testing.assert_allclose(J_numpy, J, rtol=0, atol=1e-14)


def test_huge_angles_give_poses():
    xi = np.array([[1.0, 2.0, 3.0, 1e100, 2e100, 0.0], [0.0, 0.0, 1.0, 1e300, -1e300, 1e300]])
    T = se3_exp(xi)
    R = T[:, :3, :3]
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape),
                               atol=1e-15)
    assert np.isfinite(T).all() and np.isfinite(se3_left_jacobian(xi)).all()


_EXTREME = st.builds(lambda k, signs, ks: np.array(signs) * np.ldexp(1.0, np.array(ks) + k),
                     st.integers(-1074, 1023), st.lists(st.sampled_from([-1.0, 1.0]),
                                                        min_size=6, max_size=6),
                     st.lists(st.integers(-8, 0), min_size=6, max_size=6))


@given(_EXTREME)
def test_any_finite_twist_gives_finite_values_or_a_named_error(xi):
    for func in (se3_exp, se3_left_jacobian, se3_right_jacobian, se3_hat):
        try:
            out = func(xi)
        except ValueError as err:
            assert str(err).startswith(f"{func.__name__}: "), err
        else:
            assert np.isfinite(out).all(), (func.__name__, xi)


# -- batching, out=, errors -----------------------------------------------------------------------

FUNCS = {
    "se3_hat": (se3_hat, lambda rng, n: rng.normal(size=(n, 6)), (4, 4)),
    "se3_vee": (se3_vee, lambda rng, n: _twist_matrix(rng.normal(size=(n, 6))), (6,)),
    "se3_exp": (se3_exp, lambda rng, n: _random_twists(rng, n), (4, 4)),
    "se3_log": (se3_log, lambda rng, n: _expm(_random_twists(rng, n)), (6,)),
    "se3_adjoint": (se3_adjoint, lambda rng, n: _expm(_random_twists(rng, n)), (6, 6)),
    "se3_left_jacobian": (se3_left_jacobian, lambda rng, n: _random_twists(rng, n), (6, 6)),
    "se3_right_jacobian": (se3_right_jacobian, lambda rng, n: _random_twists(rng, n), (6, 6)),
}


@pytest.mark.parametrize("name", sorted(FUNCS))
def test_batches_of_any_shape_give_the_items_results(name):
    func, make, item = FUNCS[name]
    arg = make(np.random.default_rng(11), 12)
    whole = func(arg)
    assert whole.shape == (12,) + item
    shaped = func(arg.reshape((3, 4) + arg.shape[1:]))
    np.testing.assert_array_equal(shaped, whole.reshape((3, 4) + item))
    for i in (0, 5, 11):
        np.testing.assert_array_equal(func(arg[i]), whole[i])
    assert func(arg[:0]).shape == (0,) + item


@pytest.mark.parametrize("backend", ["numpy", "numba"])
@pytest.mark.parametrize("name", sorted(FUNCS))
def test_out_is_written_returned_and_may_overlap_the_input(name, backend):
    pytest.importorskip(backend)
    _backend.set_backend(backend)
    try:
        func, make, item = FUNCS[name]
        for n in (1, 9, _backend.CHUNK + 3):
            arg = make(np.random.default_rng(n), n)
            expected = func(arg)
            out = np.full((n,) + item, np.nan)
            assert func(arg, out=out) is out
            np.testing.assert_array_equal(out, expected)
            # one buffer holds the input and, over its first entries, the output
            size_in, size_out = math.prod(arg.shape[1:]), math.prod(item)
            buf = np.zeros((n, max(size_in, size_out)))
            buf[:, :size_in] = arg.reshape(n, -1)
            view_in = buf[:, :size_in].reshape(arg.shape)
            view_out = buf[:, :size_out].reshape((n,) + item)
            func(view_in, out=view_out)
            np.testing.assert_array_equal(view_out, expected)
    finally:
        _backend.set_backend(None)


@pytest.mark.parametrize("name", sorted(FUNCS))
def test_bad_out_raises_naming_out(name):
    func, make, item = FUNCS[name]
    arg = make(np.random.default_rng(0), 4)
    with pytest.raises(ValueError, match=rf"{name}: argument 'out' must have shape"):
        func(arg, out=np.empty((5,) + item))
    with pytest.raises(ValueError, match=rf"{name}: argument 'out' must have dtype float64"):
        func(arg, out=np.empty((4,) + item, dtype=np.float32))


@pytest.mark.parametrize("name", sorted(FUNCS))
def test_wrong_shapes_and_nan_are_refused_with_the_functions_name(name):
    func, make, _ = FUNCS[name]
    arg = make(np.random.default_rng(0), 3)
    with pytest.raises(ValueError, match=rf"^{name}: argument '\w+'"):
        func(arg[..., :-1])
    bad = arg.copy()
    bad.reshape(-1)[1] = np.nan
    with pytest.raises(ValueError, match=rf"^{name}: argument '\w+' contains NaN"):
        func(bad)


@pytest.mark.parametrize("func", [se3_log, se3_adjoint])
def test_poses_are_checked_like_transform_inv(func):
    T = _expm(_random_twists(np.random.default_rng(12), 3))
    wrong_row = T.copy()
    wrong_row[1, 3, 0] = 0.1
    with pytest.raises(ValueError, match=rf"{func.__name__}: argument 'T' must have the last "
                                         r"row \[0, 0, 0, 1\]"):
        func(wrong_row)
    scaled = T.copy()
    scaled[2, :3, :3] *= 1.1
    with pytest.raises(ValueError, match=rf"{func.__name__}: argument 'T' must have as "
                                         "upper-left 3x3 block a rotation"):
        func(scaled)
    func(scaled, check=False)                       # the check can be skipped
    with pytest.raises(ValueError, match=rf"{func.__name__}: argument 'atol'"):
        func(T, atol=2.0)
    with pytest.raises(TypeError, match=rf"{func.__name__}: argument 'check' must be a bool"):
        func(T, check="yes")
