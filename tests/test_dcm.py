"""Tests of rigidmotion.dcm against references that do not use the generated code.

References: scipy's Rotation (its matrices are *active*; the direction cosine matrix is their
transpose), and the Gram matrix C @ C.T - I computed directly with numpy.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

from rigidmotion import _backend, dcm_constraints, is_rotation_matrix

RNG_SEED = 20261213


def _dcms(n, seed=RNG_SEED):
    """n passive direction cosine matrices C = R^T of random scipy rotations, shape (n, 3, 3)."""
    R = Rotation.random(n, rng=np.random.default_rng(seed)).as_matrix()
    return np.swapaxes(R, -1, -2)


def _reference_residuals(C):
    """The six residuals from the entries of C C^T - I, computed without the package."""
    C = np.asarray(C, dtype=float)
    M = C @ np.swapaxes(C, -1, -2) - np.eye(3)
    return np.stack([M[..., 0, 0], M[..., 1, 1], M[..., 2, 2],
                     M[..., 0, 1], M[..., 0, 2], M[..., 1, 2]], axis=-1)


def _householder(n):
    """Reflections I - 2 n n^T / |n|^2 for a batch of vectors n, shape (..., 3, 3)."""
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    return np.eye(3) - 2.0 * n[..., :, None] * n[..., None, :]


# -- dcm_constraints ---------------------------------------------------------------------------

def test_residuals_vanish_for_random_rotations():
    C = _dcms(500)
    r = dcm_constraints(C)
    assert r.shape == (500, 6)
    assert np.abs(r).max() < 1e-14


def test_residuals_of_scipy_active_matrices_vanish_too():
    # R and R^T are both orthogonal, so the convention does not matter here.
    R = Rotation.random(50, rng=np.random.default_rng(1)).as_matrix()
    assert np.abs(dcm_constraints(R)).max() < 1e-14


@pytest.mark.parametrize("batch", [(), (1,), (7,), (2, 3), (4, 1, 5), (0,), (3, 0)])
def test_residual_shapes_follow_the_batch(batch):
    n = int(np.prod(batch)) if batch else 1
    C = _dcms(max(n, 1))[:n].reshape(batch + (3, 3))
    r = dcm_constraints(C)
    assert r.shape == batch + (6,)
    assert r.dtype == np.float64


def test_single_matrix_and_batch_agree():
    C = _dcms(5)
    batched = dcm_constraints(C)
    for k in range(5):
        np.testing.assert_array_equal(dcm_constraints(C[k]), batched[k])


def test_residual_formula_against_gram_matrix():
    rng = np.random.default_rng(3)
    C = rng.normal(size=(4, 6, 3, 3))
    np.testing.assert_allclose(dcm_constraints(C), _reference_residuals(C), rtol=1e-13,
                               atol=1e-13)


@settings(max_examples=200)
@given(arrays(np.float64, (3, 3), elements=st.floats(-10.0, 10.0)))
def test_residual_formula_property(C):
    np.testing.assert_allclose(dcm_constraints(C), _reference_residuals(C), rtol=1e-12,
                               atol=1e-12)


def test_residuals_by_hand():
    # rows (1, 1, 0), (0, 2, 0), (0, 0, 1): |i|^2 - 1 = 1, |j|^2 - 1 = 3, i.j = 2
    C = np.array([[1.0, 1.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_array_equal(dcm_constraints(C), [1.0, 3.0, 0.0, 2.0, 0.0, 0.0])


def test_residuals_are_nonzero_for_perturbed_rotations():
    rng = np.random.default_rng(4)
    C = _dcms(200)
    P = C + 1e-4 * rng.normal(size=C.shape)
    r = dcm_constraints(P)
    assert (np.abs(r).max(axis=-1) > 1e-7).all()
    np.testing.assert_allclose(r, _reference_residuals(P), atol=1e-15)


def test_residuals_of_a_scaled_rotation():
    # (s C)(s C)^T = s^2 I: the norm residuals are s^2 - 1, the dot products stay zero.
    s = 1.5
    r = dcm_constraints(s * _dcms(10))
    np.testing.assert_allclose(r[:, :3], s**2 - 1.0, atol=1e-14)
    np.testing.assert_allclose(r[:, 3:], 0.0, atol=1e-14)


def test_residuals_vanish_for_reflections():
    # Reflections satisfy all six constraints: the constraints do not fix the sign of det C.
    rng = np.random.default_rng(5)
    F = np.concatenate([_householder(rng.normal(size=(50, 3))), -_dcms(50),
                        np.diag([1.0, 1.0, -1.0])[None]])
    assert np.abs(dcm_constraints(F)).max() < 1e-14
    np.testing.assert_allclose(np.linalg.det(F), -1.0, atol=1e-12)


def test_integer_input_is_accepted():
    np.testing.assert_array_equal(dcm_constraints(np.eye(3, dtype=np.int64)), np.zeros(6))
    np.testing.assert_array_equal(dcm_constraints([[0, 1, 0], [1, 0, 0], [0, 0, 1]]),
                                  np.zeros(6))


def test_input_is_not_modified():
    C = _dcms(3)
    before = C.copy()
    dcm_constraints(C)
    is_rotation_matrix(C)
    np.testing.assert_array_equal(C, before)


# -- is_rotation_matrix ------------------------------------------------------------------------

def test_random_rotations_are_rotation_matrices():
    C = _dcms(500)
    result = is_rotation_matrix(C)
    assert result.shape == (500,)
    assert result.dtype == np.bool_
    assert result.all()


def test_products_of_many_rotations_still_pass():
    C = _dcms(200)
    P = np.eye(3)
    for k in range(200):
        P = C[k] @ P
    assert is_rotation_matrix(P)


def test_reflections_are_not_rotation_matrices():
    rng = np.random.default_rng(6)
    for F in (np.diag([1.0, 1.0, -1.0]), -np.eye(3),
              np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])):
        assert not np.any(dcm_constraints(F))          # all six constraints hold exactly
        assert not is_rotation_matrix(F)
        assert not is_rotation_matrix(F, atol=0.5)     # det = -1 < 0, whatever atol
    F = np.concatenate([_householder(rng.normal(size=(50, 3))), -_dcms(50)])
    assert not is_rotation_matrix(F).any()


def test_scaled_rotations_are_not_rotation_matrices():
    C = _dcms(20)
    assert not is_rotation_matrix(1.01 * C).any()
    assert not is_rotation_matrix(0.99 * C).any()
    assert not is_rotation_matrix(np.zeros((3, 3)))


def test_general_matrices_are_not_rotation_matrices():
    rng = np.random.default_rng(8)
    assert not is_rotation_matrix(rng.normal(size=(100, 3, 3))).any()


def test_atol_on_a_scaled_rotation():
    # (1 + d) C: norm residuals (1 + d)^2 - 1 ~ 2.000001e-6; the determinant only needs to be
    # positive (it is (1 + d)^3 ~ 1 + 3e-6).
    d = 1e-6
    C = (1.0 + d) * _dcms(10)
    assert is_rotation_matrix(C, atol=1e-5).all()
    assert is_rotation_matrix(C, atol=2.1e-6).all()
    assert not is_rotation_matrix(C, atol=1.9e-6).any()   # the norms fail
    assert not is_rotation_matrix(C).any()                # default atol 1e-6


def test_atol_on_a_skewed_rotation():
    # Rows i = (1, 0, 0), j = (g, 1, 0)/|.|, k = (0, 0, 1): i.j ~ g, exact norms,
    # det = 1/sqrt(1 + g^2) ~ 1 - g^2/2.
    g = 1e-4
    j = np.array([g, 1.0, 0.0]) / np.hypot(g, 1.0)
    C = np.array([[1.0, 0.0, 0.0], j, [0.0, 0.0, 1.0]])
    r = dcm_constraints(C)
    np.testing.assert_allclose(r[3], g / np.hypot(g, 1.0), rtol=1e-12)
    assert is_rotation_matrix(C, atol=2e-4)
    assert not is_rotation_matrix(C, atol=5e-5)


def test_atol_zero_accepts_exact_matrices():
    exact = np.array([np.eye(3),
                      [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
                      [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])
    assert is_rotation_matrix(exact, atol=0).all()
    assert not is_rotation_matrix(exact * (1.0 + 2.0**-50), atol=0).any()


def test_default_atol_accepts_rounding_error():
    C = _dcms(100) + 1e-12
    assert is_rotation_matrix(C).all()


@pytest.mark.parametrize("batch", [(), (3,), (2, 4), (0,)])
def test_is_rotation_matrix_shapes(batch):
    n = int(np.prod(batch)) if batch else 1
    C = _dcms(max(n, 1))[:n].reshape(batch + (3, 3))
    result = is_rotation_matrix(C)
    assert np.shape(result) == batch
    assert np.all(result)


def test_is_rotation_matrix_mixed_batch():
    C = _dcms(4)
    C[1] = np.diag([1.0, -1.0, 1.0])
    C[3] *= 2.0
    assert is_rotation_matrix(C.reshape(2, 2, 3, 3)).tolist() == [[True, False], [True, False]]


def test_is_rotation_matrix_agrees_with_independent_test():
    rng = np.random.default_rng(9)
    C = np.concatenate([_dcms(100), -_dcms(100), 1.0001 * _dcms(100),
                        _dcms(100) + 1e-7 * rng.normal(size=(100, 3, 3))])
    tol = 1e-6
    expected = ((np.abs(_reference_residuals(C)) <= tol).all(axis=-1)
                & (np.linalg.det(C) > 0.0))
    np.testing.assert_array_equal(is_rotation_matrix(C, atol=tol), expected)
    assert expected[:100].all() and not expected[100:300].any()


# -- bad input ---------------------------------------------------------------------------------

@pytest.mark.parametrize("func", [dcm_constraints, is_rotation_matrix])
@pytest.mark.parametrize("shape, shown", [((3,), "(3,)"), ((3, 4), "(3, 4)"),
                                          ((2, 4, 3), "(2, 4, 3)"), ((), "()"), ((9,), "(9,)")])
def test_wrong_shape_is_named(func, shape, shown):
    message = f"{func.__name__}: argument 'C' must have shape (..., 3, 3), got shape {shown}"
    with pytest.raises(ValueError, match=re.escape(message)):
        func(np.zeros(shape))


@pytest.mark.parametrize("func", [dcm_constraints, is_rotation_matrix])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_values_are_rejected(func, bad):
    C = _dcms(4)
    C[2, 1, 0] = bad
    message = rf"{func.__name__}: argument 'C' contains NaN or infinite values"
    with pytest.raises(ValueError, match=message):
        func(C)


@pytest.mark.parametrize("func", [dcm_constraints, is_rotation_matrix])
@pytest.mark.parametrize("value, dtype", [(np.eye(3) + 0j, "complex128"),
                                          (np.full((3, 3), "a"), "<U1"),
                                          (np.array([[None] * 3] * 3), "object")])
def test_wrong_dtype_is_rejected(func, value, dtype):
    with pytest.raises(TypeError, match=rf"{func.__name__}: argument 'C' must hold real numbers, "
                                        rf"got dtype {dtype}"):
        func(value)


@pytest.mark.parametrize("atol", [-1e-9, np.nan, np.inf])
def test_bad_atol_value(atol):
    message = r"is_rotation_matrix: argument 'atol' must be finite and >= 0"
    with pytest.raises(ValueError, match=message):
        is_rotation_matrix(np.eye(3), atol=atol)


@pytest.mark.parametrize("atol", ["1e-9", None, True, [1e-9], 1e-9 + 0j])
def test_bad_atol_type(atol):
    message = r"is_rotation_matrix: argument 'atol' must be a real number"
    with pytest.raises(TypeError, match=message):
        is_rotation_matrix(np.eye(3), atol=atol)


def test_numpy_scalar_atol_is_accepted():
    assert is_rotation_matrix(np.eye(3), atol=np.float32(1e-6))
    assert is_rotation_matrix(np.eye(3), atol=np.int64(0))


# -- the one rotation check, scale-safe, on both backends --------------------------------------


def _verdicts(C):
    """Whether each of the four rotation checks of the package accepts each matrix."""
    import warnings

    from rigidmotion import euler_from_dcm, transform, transform_inv

    def accepts(call):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")     # gimbal lock of a few test matrices
                call()
        except ValueError:
            return False
        return True

    return [[bool(is_rotation_matrix(M)), accepts(lambda M=M: euler_from_dcm(M, "zyx")),
             accepts(lambda M=M: transform(M, np.zeros(3))),
             accepts(lambda M=M: transform_inv(np.block([[M, np.zeros((3, 1))],
                                                         [np.zeros((1, 3)), np.ones((1, 1))]])))]
            for M in C]


def test_one_tolerance_in_one_place():
    from rigidmotion import dcm, euler, transforms
    assert dcm.ROTATION_ATOL == 1e-6
    assert transforms.ROTATION_ATOL is dcm.ROTATION_ATOL
    assert not hasattr(euler, "_ORTHONORMAL_TOL")


def test_the_four_checks_agree_at_the_tolerance(backend):
    # (1 + d) C has row residuals 2d + d^2: just inside and just outside 1e-6; a reflection
    # passes the six constraints but not the sign of the determinant; a shear of 0.9e-6 (the
    # residual is the product of two rows) passes, 1.1e-6 does not.
    C = _dcms(4, seed=41)
    shear = [np.array([[1.0, g, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]) for g in (9e-7, 1.1e-6)]
    cases = [C[0], (1 + 0.49e-6) * C[1], (1 + 0.51e-6) * C[2], -C[3], np.diag([1.0, 1.0, -1.0]),
             shear[0] @ C[0], shear[1] @ C[0], 1e308 * np.eye(3), 1e-300 * C[1],
             np.zeros((3, 3)), 5e-324 * np.eye(3)]
    expected = [True, True, False, False, False, True, False, False, False, False, False]
    residual = np.abs(_reference_residuals(np.array(cases[:7]))).max(axis=-1)
    assert ((residual <= 1e-6) & (np.linalg.det(cases[:7]) > 0)).tolist() == expected[:7]
    assert _verdicts(cases) == [[e] * 4 for e in expected]


@settings(max_examples=60)
@given(st.integers(-1074, 1023), st.integers(0, 2**31 - 1))
def test_scaled_rotations_are_refused_without_overflow(k, seed):
    # C 2^k is a rotation only for k = 0; no warning (the suite turns them into errors) and no
    # floating-point error for any k, even under np.errstate(all="raise") around the call.
    C = Rotation.random(3, random_state=seed).as_matrix()
    M = C * 2.0**k
    for name in _backend.available():
        with _backend.using(name), np.errstate(all="raise"):
            got = is_rotation_matrix(M)
        assert got.tolist() == [k == 0] * 3


@pytest.mark.parametrize("atol", [1.0, 2.0, 1e300])
def test_atol_of_one_or_more_is_refused(atol):
    # it would accept the zero matrix's residuals of -1
    with pytest.raises(ValueError, match=r"is_rotation_matrix: argument 'atol' must be finite "
                                         r"and >= 0 \(and < 1\)"):
        is_rotation_matrix(np.eye(3), atol=atol)
