"""The switch points of rigidmotion.codegen.series, against crossings worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy

from rigidmotion.codegen.series import ROUNDING, small_argument

x = sympy.Symbol("x", nonnegative=True)


def test_the_series_is_sympys_taylor_polynomial():
    sw = small_argument((x - sympy.sin(x)) / x**3, x, 3)
    assert sympy.expand(sw.series - (sympy.Rational(1, 6) - x**2 / 120 + x**4 / 5040)) == 0


def test_sinc_switches_where_its_truncation_meets_three_roundings():
    # sin(x)/x: rounding of sin, of 1/x and of the product, 3u; the series 1 - x^2/6 leaves
    # x^4/120 relative: the crossing x^4 / 120 = 3u.
    sw = small_argument(sympy.sin(x) / x, x, 2)
    assert sw.switch == float(f"{(360 * ROUNDING) ** 0.25:.1e}")
    assert sw.error < 1e-15


def test_cancellation_is_modelled_as_the_ratio_of_the_terms_to_their_sum():
    # (1 - cos x)/x^2 at small x: the sum 1 - cos x carries the rounding of cos (u) and of
    # the subtraction (u times the sum of the terms' sizes, 2) against its value x^2/2:
    # 6u/x^2; then the rounding of 1/x^2 and of the product, 2u.
    sw = small_argument((1 - sympy.cos(x)) / x**2, x, 3)
    at = 1e-3
    assert sw.rounding(at) == pytest.approx(6 * ROUNDING / at**2 + 2 * ROUNDING, rel=1e-3)
    assert sw.truncation(at) == pytest.approx(at**6 / 40320 * 2, rel=1e-3)


def test_more_terms_move_the_switch_out_and_lower_the_error():
    few, many = (small_argument((x - sympy.sin(x)) / x**3, x, n) for n in (2, 5))
    assert few.switch < many.switch
    assert many.error < few.error


def test_a_target_takes_the_fewest_terms_that_reach_it():
    sw = small_argument((1 - sympy.cos(x)) / x**2, x, target=1e-13)
    assert sw.error <= 1e-13
    assert small_argument((1 - sympy.cos(x)) / x**2, x, sw.terms - 1).error > 1e-13


def test_the_kernel_steps_are_finite_at_zero_and_follow_the_closed_form_above():
    sw = small_argument((x - sympy.sin(x)) / x**3, x, 4)
    t = sympy.Symbol("t", nonnegative=True)
    steps = sw.steps(t, "b")
    (safe, safe_expr), (value, value_expr) = steps.items()
    points = np.array([0.0, 1e-12, sw.switch, 2 * sw.switch, 1.0])
    safe_values = sympy.lambdify(t, safe_expr, "numpy")(points)
    with np.errstate(all="raise"):   # no branch divides by zero
        got = sympy.lambdify((t, safe), value_expr, "numpy")(points, safe_values)
    exact = [1 / 6 if p == 0 else float((sympy.Float(p, 50) - sympy.sin(sympy.Float(p, 50)))
                                         / sympy.Float(p, 50) ** 3) for p in points]
    np.testing.assert_allclose(got, exact, rtol=1e-12)


def test_no_crossing_in_the_interval_is_an_error():
    with pytest.raises(ValueError, match="do not cross"):
        small_argument((1 - sympy.cos(x)) / x**2, x, 1, high=1e-6)
    with pytest.raises(ValueError, match="at least 1"):
        small_argument(sympy.sin(x) / x, x, 0)
    assert math.isfinite(small_argument(sympy.sin(x) / x, x, 1).switch)
