"""Tests of rigidmotion.vectors (skew, vee) against independent references.

References: numpy's cross product (``np.cross``), the columns of the cross-product matrix
as cross products with the basis vectors, and scipy's rotations. Nothing here is computed
with the code under test alone.
"""

from __future__ import annotations

import re
import subprocess
import sys

import hypothesis.extra.numpy as hnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rigidmotion import vectors
from rigidmotion.vectors import skew, vee

FINITE = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False, allow_subnormal=False)
BATCH = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=4)
SETTINGS = settings(max_examples=60)


def batched(trailing):
    """Float arrays with a batch of leading dimensions and the given trailing shape."""
    return BATCH.flatmap(lambda b: hnp.arrays(np.float64, b + trailing, elements=FINITE))


def close(a, b, scale=1.0):
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * scale)


# -- skew -------------------------------------------------------------------------------------


@SETTINGS
@given(data=st.data(), shapes=hnp.mutually_broadcastable_shapes(num_shapes=2, max_dims=3))
def test_skew_times_v_is_the_cross_product_with_broadcasting(data, shapes):
    su, sv = shapes.input_shapes
    u = data.draw(hnp.arrays(np.float64, su + (3,), elements=FINITE))
    v = data.draw(hnp.arrays(np.float64, sv + (3,), elements=FINITE))
    got = (skew(u) @ v[..., None])[..., 0]
    want = np.cross(u, v)
    assert got.shape == shapes.result_shape + (3,)
    scale = max(1.0, float(np.max(np.abs(u), initial=0) * np.max(np.abs(v), initial=0)))
    close(got, want, scale)


@SETTINGS
@given(u=batched((3,)))
def test_columns_of_skew_are_cross_products_with_the_basis(u):
    S = skew(u)
    assert S.shape == u.shape + (3,)
    assert S.dtype == np.float64
    for n, e_n in enumerate(np.eye(3)):
        np.testing.assert_array_equal(S[..., :, n], np.cross(u, np.broadcast_to(e_n, u.shape)))


@SETTINGS
@given(u=batched((3,)))
def test_skew_is_skew_symmetric(u):
    S = skew(u)
    np.testing.assert_array_equal(np.swapaxes(S, -1, -2), -S)
    np.testing.assert_array_equal(np.diagonal(S, axis1=-2, axis2=-1), 0.0)


def test_skew_of_a_known_vector():
    # u x v for u = (1, 2, 3) and the basis vectors, written out by hand:
    # u x i = (0, 3, -2), u x j = (-3, 0, 1), u x k = (2, -1, 0) are the columns.
    want = np.array([[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]])
    np.testing.assert_array_equal(skew([1, 2, 3]), want)


def test_skew_accepts_integers_and_empty_batches():
    assert skew(np.array([1, 2, 3], dtype=np.int32)).dtype == np.float64
    assert skew(np.zeros((0, 3))).shape == (0, 3, 3)
    assert skew(np.zeros((2, 0, 3))).shape == (2, 0, 3, 3)


def test_skew_does_not_modify_its_input():
    u = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    before = u.copy()
    skew(u)
    np.testing.assert_array_equal(u, before)


# -- vee --------------------------------------------------------------------------------------


@SETTINGS
@given(u=batched((3,)))
def test_vee_undoes_skew(u):
    # exact up to the rounding of halving a number next to the subnormal range
    np.testing.assert_allclose(vee(skew(u)), u, rtol=0, atol=1e-300)


@SETTINGS
@given(S=batched((3, 3)))
def test_vee_of_any_matrix_is_the_vee_of_its_skew_part(S):
    A = (S - np.swapaxes(S, -1, -2)) / 2
    scale = max(1.0, float(np.max(np.abs(S), initial=0)))
    close(vee(S), vee(A), scale)
    # the symmetric part contributes nothing
    P = (S + np.swapaxes(S, -1, -2)) / 2
    close(vee(P), np.zeros(S.shape[:-1]), scale)


@SETTINGS
@given(data=st.data(), S=batched((3, 3)))
def test_vee_gives_the_vector_of_the_skew_part(data, S):
    # independent of skew: the skew part A acts on v as the cross product with vee(S)
    A = (S - np.swapaxes(S, -1, -2)) / 2
    v = data.draw(hnp.arrays(np.float64, (3,), elements=FINITE))
    scale = max(1.0, float(np.max(np.abs(S), initial=0) * np.max(np.abs(v))))
    close((A @ v), np.cross(vee(S), v), scale)


def test_vee_of_a_known_matrix():
    S = np.array([[5.0, -1.0, 4.0], [5.0, 7.0, 1.0], [0.0, 1.0, 9.0]])
    # (S32 - S23)/2, (S13 - S31)/2, (S21 - S12)/2
    np.testing.assert_array_equal(vee(S), [0.0, 2.0, 3.0])


# -- change of frame (theorem 2.1) -----------------------------------------------------------


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_skew_of_a_rotated_vector(seed):
    rng = np.random.default_rng(seed)
    C = Rotation.random(50, random_state=seed).as_matrix()   # rotations, det +1
    u = rng.standard_normal((50, 3))
    lhs = skew((C @ u[..., None])[..., 0])
    rhs = C @ skew(u) @ np.swapaxes(C, -1, -2)
    close(lhs, rhs)


def test_a_reflection_flips_the_sign():
    rng = np.random.default_rng(7)
    H = -Rotation.random(20, random_state=7).as_matrix()     # improper, det -1
    assert np.allclose(np.linalg.det(H), -1.0)
    u = rng.standard_normal((20, 3))
    lhs = skew((H @ u[..., None])[..., 0])
    rhs = H @ skew(u) @ np.swapaxes(H, -1, -2)
    close(lhs, -rhs)
    assert not np.allclose(lhs, rhs)


# -- bad input --------------------------------------------------------------------------------


@pytest.mark.parametrize("bad, shape", [(np.zeros(4), "(4,)"), (np.zeros((2, 2)), "(2, 2)"),
                                        (1.0, "()")])
def test_skew_rejects_a_wrong_shape(bad, shape):
    message = rf"skew: argument 'u' must have shape \(\.\.\., 3\), got shape {re.escape(shape)}"
    with pytest.raises(ValueError, match=message):
        skew(bad)


@pytest.mark.parametrize("bad, shape", [(np.zeros(3), "(3,)"), (np.zeros((3, 4)), "(3, 4)"),
                                        (np.zeros((4, 3)), "(4, 3)")])
def test_vee_rejects_a_wrong_shape(bad, shape):
    message = rf"vee: argument 'S' must have shape \(\.\.\., 3, 3\), got shape {re.escape(shape)}"
    with pytest.raises(ValueError, match=message):
        vee(bad)


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_values_are_rejected(value):
    u = np.array([[1.0, 2.0, 3.0], [1.0, value, 0.0]])
    with pytest.raises(ValueError, match="skew: argument 'u' contains NaN or infinite values"):
        skew(u)
    S = np.zeros((3, 3))
    S[1, 2] = value
    with pytest.raises(ValueError, match="vee: argument 'S' contains NaN or infinite values"):
        vee(S)


def test_complex_and_non_numeric_input_is_a_type_error():
    message = "skew: argument 'u' must hold real numbers, got dtype complex128"
    with pytest.raises(TypeError, match=message):
        skew(np.array([1.0, 2.0, 3.0 + 1j]))
    with pytest.raises(TypeError, match="vee: argument 'S' must hold real numbers"):
        vee(np.eye(3, dtype=complex))
    with pytest.raises(TypeError, match="skew: argument 'u' must hold real numbers"):
        skew(["a", "b", "c"])


# -- wiring -----------------------------------------------------------------------------------


def test_wrappers_call_the_generated_kernels(monkeypatch):
    calls = []

    class Fake:
        @staticmethod
        def skew(u, out_S):
            calls.append(("skew", u.shape, out_S.shape, out_S.dtype))
            return out_S

        @staticmethod
        def vee(S, out_u):
            calls.append(("vee", S.shape, out_u.shape, out_u.dtype))
            return out_u

    # Stand-ins are called like the kernels they replace: they carry those kernels' signatures.
    Fake.skew.signature = vectors._gen.skew.signature
    Fake.vee.signature = vectors._gen.vee.signature
    monkeypatch.setattr(vectors, "_gen", Fake)
    skew(np.zeros((4, 3)))
    vee(np.zeros((2, 5, 3, 3)))
    assert calls == [("skew", (4, 3), (4, 3, 3), np.float64),
                     ("vee", (2, 5, 3, 3), (2, 5, 3), np.float64)]


def test_import_rigidmotion_does_not_import_sympy():
    code = (
        "import sys, rigidmotion, rigidmotion.vectors\n"
        "print(','.join(m for m in ('sympy', 'scipy', 'matplotlib') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"import rigidmotion imported {out.stdout.strip()}"


# -- finite inputs of any magnitude ----------------------------------------------------------

def test_skew_is_exact_at_the_extremes(backend):
    u = np.array([5e-324, -1.7976931348623157e308, 1e-310])
    a, b, c = u
    assert np.array_equal(skew(u), [[0.0, -c, b], [c, 0.0, -a], [-b, a, 0.0]])


def test_vee_at_the_extremes(backend):
    from fractions import Fraction

    top = 1.7976931348623157e308
    S = np.array([[7.0, -top, top], [top, -3e-310, -5e-324], [-top, 5e-324, 1e300]])
    got = vee(S)
    assert np.isfinite(got).all()
    F = [[Fraction(float(x)) for x in row] for row in S]
    exact = [(F[2][1] - F[1][2]) / 2, (F[0][2] - F[2][0]) / 2, (F[1][0] - F[0][1]) / 2]
    for g, e in zip(got, exact, strict=True):
        # correctly rounded, except for the halving of a subnormal entry (one unit of 5e-324)
        assert abs(Fraction(float(g)) - e) <= Fraction(5e-324) + abs(e) * Fraction(2) ** -53
    assert got[1] == top and got[2] == top
