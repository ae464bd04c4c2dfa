"""The shared input checks: every bad value is found, in small and in large arrays."""

from __future__ import annotations

import numpy as np
import pytest

import rigidmotion as rm


@pytest.mark.parametrize("n", [1, 10, 5000, 200_000])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_single_non_finite_value_is_reported(n, bad):
    q = np.ones((n, 4))
    q[n // 2, 3] = bad
    with pytest.raises(ValueError, match="argument 'q' contains NaN or infinite values"):
        rm.quat_norm(q)


@pytest.mark.parametrize("n", [10, 5000])
def test_huge_finite_values_are_accepted_without_warnings(n):
    # Their sum overflows; the check must then look at the values themselves, silently
    # (the suite turns every warning into an error).
    q = np.full((n, 4), 1e308)
    np.testing.assert_array_equal(rm.quat_conj(q), q * np.array([1.0, -1.0, -1.0, -1.0]))


def test_wrong_trailing_shape_names_the_argument_and_both_shapes():
    with pytest.raises(ValueError, match=r"argument 'q' must have shape \(\.\.\., 4\), got shape"
                                         r" \(2, 3\)"):
        rm.quat_conj(np.zeros((2, 3)))


def test_complex_input_is_a_type_error():
    with pytest.raises(TypeError, match="argument 'u' must hold real numbers"):
        rm.skew(np.zeros(3, dtype=complex))


def test_a_masked_array_is_refused_instead_of_losing_its_mask():
    q = np.ma.array([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]], mask=[[0, 0, 0, 0], [1, 0, 0, 0]])
    with pytest.raises(TypeError, match=r"quat_rotate: argument 'q' is a masked array"):
        rm.quat_rotate(q, [1.0, 2.0, 3.0])


@pytest.mark.parametrize("ragged", [[[1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
                                    [1.0, [2.0, 3.0], 4.0, 5.0]])
def test_a_ragged_list_is_refused_with_the_argument_named(ragged):
    with pytest.raises(ValueError, match=r"quat_mul: argument 'p' must be an array of shape "
                                         r"\(\.\.\., 4\); got a ragged nested sequence"):
        rm.quat_mul(ragged, [1.0, 0.0, 0.0, 0.0])
