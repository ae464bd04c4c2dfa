"""Tests of rigidmotion.quaternion against references that share no code with the package.

The references are Hamilton's defining relations, a numpy implementation of the Grassmann
product written here, and scipy's rotation composition. None of them uses sympy or the
generated kernels.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.spatial.transform import Rotation

from rigidmotion import quaternion as rq
from rigidmotion.quaternion import (
    quat_conj,
    quat_inv,
    quat_left,
    quat_mul,
    quat_norm,
    quat_right,
)

ONE, UNIT_I, UNIT_J, UNIT_K = np.eye(4)
PUBLIC = [quat_conj, quat_inv, quat_left, quat_norm, quat_right]


# -- independent references -----------------------------------------------------------------

def grassmann(p, q):
    """[s, v][t, u] = [st - v.u, s u + t v + v x u] (notes eq. 2.62), with numpy only."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    s, v, t, u = p[..., 0], p[..., 1:], q[..., 0], q[..., 1:]
    scalar = s * t - np.sum(v * u, axis=-1)
    vector = s[..., None] * u + t[..., None] * v + np.cross(v, u)
    return np.concatenate([scalar[..., None], vector], axis=-1)


def to_scipy(q):
    """scipy's Rotation of a unit quaternion stored [w, x, y, z].

    scipy stores quaternions scalar last, [x, y, z, w], so the components are reordered.
    """
    return Rotation.from_quat(np.asarray(q)[..., [1, 2, 3, 0]])


def from_scipy(r):
    return r.as_quat()[..., [3, 0, 1, 2]]


# -- strategies ------------------------------------------------------------------------------

# Components in [-10, 10]; magnitudes below 1e-100 become 0 so that the naive references
# (np.linalg.norm squares the components) do not underflow where the package does not.
finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False).map(
    lambda x: x if abs(x) >= 1e-100 else 0.0)


def quaternions(shape):
    return hnp.arrays(np.float64, shape, elements=finite)


def broadcast_shapes(n):
    return hnp.mutually_broadcastable_shapes(
        signature=",".join(["(4)"] * n) + "->(4)", max_dims=3, max_side=3)


def bound(*qs):
    """Rounding bound for products of the given quaternions: a few ulps of the norm product."""
    scale = np.ones(())
    for q in qs:
        scale = scale * np.linalg.norm(q, axis=-1)
    return 1e-14 * (scale + 1.0)


# -- the product -----------------------------------------------------------------------------

def test_defining_relations():
    # Hamilton's i^2 = j^2 = k^2 = ijk = -1 (notes eq. 2.43).
    for unit in (UNIT_I, UNIT_J, UNIT_K):
        assert np.array_equal(quat_mul(unit, unit), -ONE)
    assert np.array_equal(quat_mul(quat_mul(UNIT_I, UNIT_J), UNIT_K), -ONE)
    assert np.array_equal(quat_mul(UNIT_I, quat_mul(UNIT_J, UNIT_K)), -ONE)


def test_table_of_units():
    # Table 2.2 of the notes: row (left factor) times column (right factor).
    basis = [ONE, UNIT_I, UNIT_J, UNIT_K]
    table = [[ONE, UNIT_I, UNIT_J, UNIT_K],
             [UNIT_I, -ONE, UNIT_K, -UNIT_J],
             [UNIT_J, -UNIT_K, -ONE, UNIT_I],
             [UNIT_K, UNIT_J, -UNIT_I, -ONE]]
    for r, left in enumerate(basis):
        for c, right in enumerate(basis):
            assert np.array_equal(quat_mul(left, right), table[r][c]), (r, c)


def test_worked_example_against_grassmann():
    p, q = np.array([1.0, 2.0, 3.0, 4.0]), np.array([5.0, 6.0, 7.0, 8.0])
    # st - v.u = 5 - 40; su + tv + v x u = [6,7,8] + 5[2,3,4] + [-4, 8, -4]
    assert np.array_equal(quat_mul(p, q), [-60.0, 12.0, 30.0, 24.0])
    assert np.array_equal(quat_mul(p, q), grassmann(p, q))


@given(data=st.data(), shapes=broadcast_shapes(2))
def test_mul_matches_grassmann_with_broadcasting(data, shapes):
    p = data.draw(quaternions(shapes.input_shapes[0]))
    q = data.draw(quaternions(shapes.input_shapes[1]))
    pq = quat_mul(p, q)
    assert pq.shape == shapes.result_shape
    assert np.all(np.abs(pq - grassmann(p, q)) <= bound(p, q)[..., None])


def test_broadcast_shapes_5_1_with_3():
    rng = np.random.default_rng(7)
    p, q = rng.normal(size=(5, 1, 4)), rng.normal(size=(3, 4))
    pq = quat_mul(p, q)
    assert pq.shape == (5, 3, 4)
    for a in range(5):
        for b in range(3):
            assert np.allclose(pq[a, b], grassmann(p[a, 0], q[b]), rtol=0, atol=1e-14)


def test_not_commutative():
    p, q = np.array([1.0, 2.0, 3.0, 4.0]), np.array([5.0, 6.0, 7.0, 8.0])
    # pq - qp = [0, 2 v x u]
    expected = np.concatenate([[0.0], 2 * np.cross(p[1:], q[1:])])
    assert np.array_equal(quat_mul(p, q) - quat_mul(q, p), expected)
    assert not np.array_equal(quat_mul(p, q), quat_mul(q, p))


def test_unit_product_is_scipy_composition():
    """Hamilton's product of unit quaternions composes rotations like scipy's ``r1 * r2``.

    scipy's Rotation is active: a unit quaternion q rotates v into q v q*. Its ``r1 * r2`` is
    the rotation that applies r2 first and then r1: q1 (q2 v q2*) q1* = (q1 q2) v (q1 q2)*, so
    its quaternion is the Hamilton product q1 q2 (scipy computes it in its scalar-last order
    and does not flip the sign of the result).
    """
    rng = np.random.default_rng(20250)
    p = rng.normal(size=(50, 4))
    q = rng.normal(size=(50, 4))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    composed = to_scipy(p) * to_scipy(q)
    assert np.allclose(quat_mul(p, q), from_scipy(composed), rtol=0, atol=1e-14)
    # The same through rotation matrices, which do not see the sign of a quaternion.
    matrices = to_scipy(quat_mul(p, q)).as_matrix()
    assert np.allclose(matrices, to_scipy(p).as_matrix() @ to_scipy(q).as_matrix(), atol=1e-14)


@settings(max_examples=50)
@given(data=st.data(), shapes=broadcast_shapes(3))
def test_associative(data, shapes):
    p, q, r = (data.draw(quaternions(s)) for s in shapes.input_shapes)
    left = quat_mul(quat_mul(p, q), r)
    right = quat_mul(p, quat_mul(q, r))
    assert left.shape == shapes.result_shape
    assert np.all(np.abs(left - right) <= 4 * bound(p, q, r)[..., None])


@given(data=st.data(), shapes=broadcast_shapes(2))
def test_norm_is_multiplicative(data, shapes):
    p = data.draw(quaternions(shapes.input_shapes[0]))
    q = data.draw(quaternions(shapes.input_shapes[1]))
    lhs = quat_norm(quat_mul(p, q))
    rhs = quat_norm(p) * quat_norm(q)
    assert np.shape(lhs) == shapes.result_shape[:-1]
    assert np.all(np.abs(lhs - rhs) <= 4 * bound(p, q))


# -- conjugate, norm, inverse -------------------------------------------------------------------

@given(quaternions((3, 4)))
def test_conjugate(q):
    qc = quat_conj(q)
    assert np.array_equal(qc, q * [1.0, -1.0, -1.0, -1.0])
    # q q* = q* q = ||q||^2 (notes eq. 2.66-2.67)
    expected = np.sum(q * q, axis=-1)[..., None] * ONE
    assert np.allclose(grassmann(q, qc), expected, rtol=0, atol=1e-12)
    assert np.allclose(quat_mul(q, qc), expected, rtol=0, atol=1e-12)
    assert np.allclose(quat_mul(qc, q), expected, rtol=0, atol=1e-12)


@given(quaternions((2, 4)), quaternions((2, 4)))
def test_conjugate_of_product_reverses_order(p, q):
    lhs = quat_conj(quat_mul(p, q))
    rhs = quat_mul(quat_conj(q), quat_conj(p))
    assert np.all(np.abs(lhs - rhs) <= bound(p, q)[..., None])


@given(quaternions((4, 4)))
def test_norm_against_numpy(q):
    assert np.allclose(quat_norm(q), np.linalg.norm(q, axis=-1), rtol=1e-15, atol=0)


def test_norm_shapes():
    assert isinstance(quat_norm([1.0, 2.0, 2.0, 4.0]), np.floating)
    assert quat_norm([1.0, 2.0, 2.0, 4.0]) == 5.0
    assert quat_norm(np.ones((2, 3, 4))).shape == (2, 3)
    assert np.array_equal(quat_norm(np.ones((2, 3, 4))), np.full((2, 3), 2.0))


def test_norm_and_inverse_far_from_one():
    # The squared norm of these under- or overflows; the norm and the inverse do not.
    for size in (1e-170, 1e-100, 1e100, 1e170):
        q = size * np.array([3.0, 0.0, 4.0, 0.0])
        assert np.isclose(quat_norm(q), 5.0 * size, rtol=1e-15, atol=0)
        inv = quat_inv(q)
        assert np.allclose(inv, np.array([3.0, -0.0, -4.0, -0.0]) / (25.0 * size), rtol=1e-15)
        assert np.allclose(quat_mul(q, inv), ONE, rtol=0, atol=1e-15)


@given(quaternions((5, 4)).filter(lambda q: np.all(np.linalg.norm(q, axis=-1) > 1e-3)))
def test_inverse_from_both_sides(q):
    inv = quat_inv(q)
    assert np.allclose(quat_mul(inv, q), ONE, rtol=0, atol=1e-12)
    assert np.allclose(quat_mul(q, inv), ONE, rtol=0, atol=1e-12)


def test_inverse_of_unit_quaternion_is_conjugate():
    rng = np.random.default_rng(3)
    q = rng.normal(size=(10, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    assert np.allclose(quat_inv(q), quat_conj(q), rtol=0, atol=1e-15)


def test_pure_quaternion_product():
    # [0, v][0, u] = [-v.u, v x u] (notes eq. 2.71)
    v, u = np.array([1.0, -2.0, 0.5]), np.array([3.0, 1.0, -1.0])
    pq = quat_mul(np.r_[0.0, v], np.r_[0.0, u])
    assert np.allclose(pq, np.r_[-v @ u, np.cross(v, u)], rtol=0, atol=1e-15)


# -- matrix forms ------------------------------------------------------------------------------

@given(quaternions((3, 4)), quaternions((3, 4)))
def test_left_and_right_matrices(p, q):
    pq = quat_mul(p, q)
    tol = bound(p, q)[..., None]
    assert np.all(np.abs((quat_left(p) @ q[..., None])[..., 0] - pq) <= tol)
    assert np.all(np.abs((quat_right(q) @ p[..., None])[..., 0] - pq) <= tol)


def test_matrices_against_grassmann_columns():
    # Column n of L(p) is p e_n and column n of R(q) is e_n q, for the basis e_n = 1, i, j, k.
    p = np.array([1.0, 2.0, 3.0, 4.0])
    left = np.stack([grassmann(p, e) for e in np.eye(4)], axis=-1)
    right = np.stack([grassmann(e, p) for e in np.eye(4)], axis=-1)
    assert np.array_equal(quat_left(p), left)
    assert np.array_equal(quat_right(p), right)
    # The notes' (2.60) prints +c in row 2, column 4 of R; the right entry is -c.
    assert quat_right(p)[1, 3] == -p[2]


@given(quaternions((2, 4)), quaternions((2, 4)))
def test_left_and_right_multiplications_commute(p, q):
    lr = quat_left(p) @ quat_right(q)
    rl = quat_right(q) @ quat_left(p)
    assert np.all(np.abs(lr - rl) <= bound(p, q)[..., None, None])


@given(quaternions((3, 4)))
def test_left_matrix_is_scaled_orthogonal(q):
    L = quat_left(q)
    n2 = np.sum(q * q, axis=-1)[..., None, None]
    assert np.allclose(np.swapaxes(L, -1, -2) @ L, n2 * np.eye(4), rtol=0, atol=1e-12)
    assert np.array_equal(np.swapaxes(L, -1, -2), quat_left(quat_conj(q)))


def test_matrix_shapes():
    q = np.ones((2, 5, 4))
    assert quat_left(q).shape == (2, 5, 4, 4)
    assert quat_right(q).shape == (2, 5, 4, 4)
    assert quat_left([1.0, 0.0, 0.0, 0.0]).shape == (4, 4)


def test_wrappers_call_the_generated_kernels(monkeypatch):
    calls = []
    real = rq._gen.quat_mul_checked

    def spy(p, q, out):
        calls.append((p.shape, q.shape, out.shape))
        return real(p, q, out)

    spy.signature = real.signature  # what the backend reads
    monkeypatch.setattr(rq._gen, "quat_mul_checked", spy)
    quat_mul(np.ones((2, 1, 4)), np.ones((3, 4)))
    assert calls == [((2, 1, 4), (3, 4), (2, 3, 4))]


# -- bad input -----------------------------------------------------------------------------------

def test_zero_quaternion_has_no_inverse():
    with pytest.raises(ValueError, match=r"quat_inv: argument 'q' has 1 item\(s\) with zero norm"):
        quat_inv([0.0, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"argument 'q' has 2 item\(s\) with zero norm"):
        quat_inv([[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]])


@pytest.mark.parametrize("bad", [np.ones(3), np.ones((2, 5)), np.ones((4, 3)), 1.0])
def test_wrong_shape(bad):
    shape = re.escape(str(np.shape(bad)))
    for func in PUBLIC:
        with pytest.raises(ValueError, match=rf"{func.__name__}: argument 'q' must have shape "
                                             rf"\(\.\.\., 4\), got shape {shape}"):
            func(bad)
    with pytest.raises(ValueError, match=r"quat_mul: argument 'p' must have shape \(\.\.\., 4\)"):
        quat_mul(bad, ONE)
    with pytest.raises(ValueError, match=r"quat_mul: argument 'q' must have shape \(\.\.\., 4\)"):
        quat_mul(ONE, bad)


def test_incompatible_batch_shapes():
    with pytest.raises(ValueError, match=r"quat_mul: incompatible batch shapes: 'p' has batch "
                                         r"shape \(2,\), 'q' has batch shape \(3,\)"):
        quat_mul(np.ones((2, 4)), np.ones((3, 4)))


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite(value):
    q = np.array([[1.0, 0.0, 0.0, 0.0], [value, 0.0, 0.0, 1.0]])
    for func in PUBLIC:
        with pytest.raises(ValueError, match=rf"{func.__name__}: argument 'q' contains NaN"):
            func(q)
    with pytest.raises(ValueError, match=r"quat_mul: argument 'p' contains NaN or infinite"):
        quat_mul(q, ONE)
    with pytest.raises(ValueError, match=r"quat_mul: argument 'q' contains NaN or infinite"):
        quat_mul(ONE, q)


def test_not_real_numbers():
    with pytest.raises(TypeError, match=r"quat_mul: argument 'p' must hold real numbers"):
        quat_mul(np.ones(4, dtype=complex), ONE)
    with pytest.raises(TypeError, match=r"quat_conj: argument 'q' must hold real numbers"):
        quat_conj(["a", "b", "c", "d"])


def test_integer_input_is_converted():
    assert quat_mul([0, 1, 0, 0], [0, 0, 1, 0]).dtype == np.float64
    assert np.array_equal(quat_inv([2, 0, 0, 0]), [0.5, -0.0, -0.0, -0.0])


# -- finite inputs of any magnitude, and out= overlapping an input ---------------------------


def _exact_product(p, q):
    """The Hamilton product in exact rational arithmetic (a reference independent of floats)."""
    from fractions import Fraction

    a, b, c, d = map(Fraction, map(float, p))
    e, f, g, h = map(Fraction, map(float, q))
    return [a * e - b * f - c * g - d * h, a * f + b * e + c * h - d * g,
            a * g - b * h + c * e + d * f, a * h + b * g - c * f + d * e]


def test_out_is_p_when_an_item_is_refused(backend):
    # The second item is refused by the one-pass kernel (p.p overflows); the first must still
    # be computed from the original p, not from what the first pass wrote into out.
    p = np.array([[1.0, 2.0, 3.0, 4.0], [1e308, 1e308, 0.0, 0.0]])
    q = np.array([[5.0, 6.0, 7.0, 8.0], [1.0, 0.0, 0.0, 0.0]])
    got = quat_mul(p, q, out=p)
    assert got is p
    np.testing.assert_array_equal(p, [[-60.0, 12.0, 30.0, 24.0], [1e308, 1e308, 0.0, 0.0]])


@pytest.mark.parametrize("n", [5, 300, 20000])
@pytest.mark.parametrize("refused", [False, True])
def test_out_overlapping_an_input_at_an_offset(backend, n, refused):
    rng = np.random.default_rng(n)
    buf = rng.normal(size=(n + 1, 4))
    q = rng.normal(size=(n, 4))
    if refused:
        buf[n // 2] = [1e200, -1e200, 3e199, 0.0]   # refused by the guard: the careful path
        q[n // 2 - 1] = [1e-200, 0.0, 0.0, 0.0]
    expected = quat_mul(buf[:-1].copy(), q)
    got = quat_mul(buf[:-1], q, out=buf[1:])
    np.testing.assert_array_equal(got, expected)
    expected = quat_mul(q, buf[1:].copy())
    got = quat_mul(q, buf[1:], out=buf[:-1])
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("p, q", [
    ([1e308] * 4, [1e308] * 4),
    ([1e200, 1e200, 0.0, 0.0], [1e200, 0.0, 0.0, 0.0]),
    ([1e160, 1e160, 0.0, 0.0], [1e160, -1e160, 0.0, 0.0]),
])
def test_product_that_overflows_raises(backend, p, q):
    assert max(abs(c) for c in _exact_product(p, q)) > np.finfo(float).max
    with pytest.raises(ValueError, match=r"^quat_mul: the product of arguments 'p' and 'q' "
                                         r"overflows in 1 item\(s\)"):
        quat_mul(p, q)
    # also within a batch, and when the batch is large enough to be chunked
    P = np.tile([1.0, 2.0, 3.0, 4.0], (9000, 1))
    P[8500] = p
    Q = np.tile([1.0, 0.0, 0.0, 0.0], (9000, 1))
    Q[8500] = q
    with pytest.raises(ValueError, match=r"^quat_mul: .* overflows in 1 item\(s\)"):
        quat_mul(P, Q)


@pytest.mark.parametrize("p, q", [
    ([1e200, 1e200, 0.0, 0.0], [1e-200, 0.0, 0.0, 0.0]),       # p.p overflows, pq does not
    ([-6e307] * 4, [-1.0] * 4),                 # a partial sum overflows, the result is 1.2e308
    ([1.2e154] * 4, [1.2e154, 0.0, 0.0, 0.0]),                  # components 1.44e308
    ([1e-160, 3e-170, 0.0, 5e-324], [1e-160, 0.0, 7e-200, 0.0]),  # subnormal products
])
def test_product_of_extreme_magnitudes_is_correct(backend, p, q):
    import mpmath

    exact = _exact_product(p, q)
    got = quat_mul(p, q)
    assert np.isfinite(got).all()
    with mpmath.workprec(200):
        def norm(v):
            return mpmath.sqrt(sum(mpmath.mpf(float(c)) ** 2 for c in v))

        tol = 8 * mpmath.mpf(2) ** -52 * norm(p) * norm(q) + 8 * mpmath.mpf(2) ** -1074
        for g, e in zip(got, exact, strict=True):
            err = abs(mpmath.mpf(e.numerator) / e.denominator - mpmath.mpf(float(g)))
            assert err <= tol, (g, e)


def test_norm_overflow_raises_and_subnormal_norm_is_exact(backend):
    with pytest.raises(ValueError, match=r"^quat_norm: argument 'q' has 1 item\(s\) whose norm "
                                         "overflows"):
        quat_norm([1e308] * 4)                        # the norm is 2e308
    assert quat_norm([1e-320, 0.0, 0.0, 0.0]) == 1e-320
    assert quat_norm([0.0, 0.0, -5e-324, 0.0]) == 5e-324
    assert quat_norm([3 * 2.0**-1074, 4 * 2.0**-1074, 0.0, 0.0]) == 5 * 2.0**-1074
    assert quat_norm([3 * 2.0**1020, 4 * 2.0**1020, 0.0, 0.0]) == 5 * 2.0**1020
    assert quat_norm([8e307, 8e307, 0.0, 0.0]) == pytest.approx(8e307 * 2**0.5, rel=1e-15)


def test_inverse_overflow_raises(backend):
    with pytest.raises(ValueError, match=r"^quat_inv: argument 'q' has 1 item\(s\) whose "
                                         "inverse overflows"):
        quat_inv([5e-324, 0.0, 0.0, 0.0])
    # representable: 1 / (2 * 1e308) and 1 / 1e-300 components
    inv = quat_inv([1e308, 1e308, 0.0, 0.0])
    np.testing.assert_allclose(inv, [0.5e-308, -0.5e-308, 0.0, 0.0], rtol=1e-15)
    inv = quat_inv([2.0**-1000, 0.0, 0.0, 0.0])
    assert inv[0] == 2.0**1000


def test_conjugate_and_matrices_are_exact_at_the_extremes(backend):
    q = np.array([5e-324, -1.7e308, 1e-320, 2.0**1023])
    assert np.array_equal(quat_conj(q), [q[0], -q[1], -q[2], -q[3]])
    w, x, y, z = q
    assert np.array_equal(quat_left(q), [[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x],
                                         [z, -y, x, w]])
    assert np.array_equal(quat_right(q), [[w, -x, -y, -z], [x, w, z, -y], [y, -z, w, x],
                                          [z, y, -x, w]])
