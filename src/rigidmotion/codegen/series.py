"""Where a kernel leaves a closed form for its Taylor series: a switch point derived, not typed.

Many closed forms of the Lie-group chapters are ratios that are 0/0 at a zero angle, such as
:math:`(\\theta - \\sin\\theta)/\\theta^3`. Near zero they cancel: computed in float64, their
relative error grows like :math:`u/\\theta^2` (:math:`u = 2^{-53}`), while a Taylor
polynomial of a few terms is accurate there and loses accuracy as :math:`\\theta` grows. The
right place to switch is where the two errors cross, and it depends on the number of terms.

:func:`small_argument` derives the series with sympy and finds that crossing from two models,
evaluated with mpmath at 50 digits, so that the switch is the same on every machine:

* the **truncation error** of the series, :math:`|f(x) - s(x)| / |f(x)|`, evaluated exactly
  (to 50 digits);
* a first-order **rounding-error model** of the closed form in float64, built from its
  expression tree: every operation adds one unit :math:`u` of relative error, a sum
  amplifies the errors of its terms by :math:`\\sum |t_i| / |\\sum t_i|` (cancellation),
  a product adds its factors' relative errors (a factor :math:`\\pm 2^k` is exact), and a
  function :math:`g(v)` multiplies the error of its argument by its condition number
  :math:`|v g'(v) / g(v)|`. Inputs are exact.

The model is the usual running error bound of numerical analysis (Higham, *Accuracy and
Stability of Numerical Algorithms*, ch. 3), to first order in :math:`u`; the book's figures
show both curves and the switch. The closed form is used above the switch, the series at and
below it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mpmath
import sympy

__all__ = ["ROUNDING", "SmallArgument", "small_argument"]

#: The unit roundoff of float64, :math:`u = 2^{-53}`.
ROUNDING = 2.0**-53

_DIGITS = 50


def _is_exact(number) -> bool:
    """Whether a sympy number is a float64 exactly (an integer, or a dyadic fraction)."""
    if number.is_Integer:
        return True
    if number.is_Rational:
        q = int(number.q)
        return q & (q - 1) == 0
    return False


def _is_power_of_two(number) -> bool:
    """Whether a positive sympy number is 2^k for an integer k."""
    if not number.is_Rational or number <= 0:
        return False
    p, q = int(number.p), int(number.q)
    return p & (p - 1) == 0 and q & (q - 1) == 0


class _Model:
    """The value and the relative rounding error of every node of an expression in ``x``."""

    def __init__(self, x):
        self.x = x
        self._value = {}
        self._condition = {}

    def value(self, node, at):
        f = self._value.get(node)
        if f is None:
            f = self._value[node] = sympy.lambdify(self.x, node, "mpmath")
        return mpmath.mpf(f(at))

    def _cond(self, node):
        """|v g'(v) / g(v)| of a function node g(v), as a function of v."""
        f = self._condition.get(node.func)
        if f is None:
            v = sympy.Dummy("v")
            g = node.func(v)
            f = self._condition[node.func] = sympy.lambdify(v, v * sympy.diff(g, v) / g,
                                                            "mpmath")
        return f

    def relative(self, node, at):
        """First-order bound of the relative error of ``node`` computed in float64 at ``at``."""
        u = mpmath.mpf(ROUNDING)
        if node == self.x or node.is_Symbol:
            return mpmath.mpf(0)
        if node.is_Number:
            return mpmath.mpf(0) if _is_exact(node) else u
        args = node.args
        if node.is_Add:
            values = [self.value(a, at) for a in args]
            total = abs(sum(values))
            spread = sum(abs(v) for v in values)
            carried = sum(abs(v) * self.relative(a, at) for a, v in zip(args, values,
                                                                            strict=True))
            return (carried + (len(args) - 1) * u * spread) / total
        if node.is_Mul:
            # a factor +-2^k (a negation, a halving) scales exactly: no rounding of its own
            inexact = [a for a in args if not (a.is_Number and _is_power_of_two(abs(a)))]
            return (sum(self.relative(a, at) for a in args)
                    + max(len(inexact) - 1, 0) * u)
        if node.is_Pow:
            base, exponent = args
            if exponent.is_Number:
                return abs(mpmath.mpf(exponent)) * self.relative(base, at) + u
            # b^e = exp(e log b): the errors of both, through e log b
            e_log_b = self.value(exponent * sympy.log(base), at)
            return (abs(e_log_b) * self.relative(exponent, at)
                    + abs(self.value(exponent, at)) * self.relative(base, at) + u)
        if isinstance(node, sympy.Function) and len(args) == 1:
            v = self.value(args[0], at)
            return u + abs(mpmath.mpf(self._cond(node)(v))) * self.relative(args[0], at)
        raise TypeError(f"small_argument: no rounding model for {node.func.__name__}")


def _taylor(expr, x, terms):
    """The first ``terms`` non-zero terms of the Taylor series of ``expr`` at 0."""
    order = terms + 1
    while True:
        poly = sympy.series(expr, x, 0, order).removeO()
        found = sympy.Add.make_args(sympy.expand(poly))
        if len(found) >= terms:
            kept = sorted(found, key=lambda t: sympy.degree(t, x))[:terms]
            return sympy.Add(*kept)
        order += 2


def _nested(poly, x):
    """``poly`` in Horner form (in x^2 when it is even), so that a kernel evaluates it with
    one multiplication and one addition per term."""
    if all(sympy.degree(t, x) % 2 == 0 for t in sympy.Add.make_args(poly)):
        y = sympy.Dummy("y")
        return sympy.horner(poly.subs(x, sympy.sqrt(y)), y).subs(y, x**2)
    return sympy.horner(poly, x)


@dataclass(frozen=True)
class SmallArgument:
    """A closed form ``expr`` of ``x``, its series, and the switch between them.

    Made by :func:`small_argument`; see the module docstring for the two error models.
    """

    expr: sympy.Expr
    x: sympy.Symbol
    terms: int
    series: sympy.Expr
    switch: float
    error: float
    _model: _Model = field(repr=False, compare=False, default=None)

    def truncation(self, at) -> float:
        """Relative error of the series at ``at``, to 50 digits.

        The closed form cancels as ``at`` shrinks (a coefficient of the fourth order loses
        four digits per decade): the working precision grows with the decades below 1.
        """
        decades = max(0, math.ceil(-math.log10(at))) if at > 0 else 0
        with mpmath.workdps(_DIGITS + 8 * decades):
            at = mpmath.mpf(at)
            exact = self._model.value(self.expr, at)
            return float(abs(exact - self._model.value(self.series, at)) / abs(exact))

    def rounding(self, at) -> float:
        """The first-order model of the closed form's relative rounding error at ``at``."""
        with mpmath.workdps(_DIGITS):
            return float(self._model.relative(self.expr, mpmath.mpf(at)))

    def curves(self, xs):
        """``(truncation, rounding)``: both models at each of the floats ``xs``."""
        return [self.truncation(a) for a in xs], [self.rounding(a) for a in xs]

    def steps(self, x_expr, name: str) -> dict:
        """Kernel steps for ``GeneratedModule.add(steps=...)``: the value ``name``.

        ``{name_x: x_expr where it exceeds the switch, else 1; name: the closed form of
        name_x there, else the series (in Horner form) of x_expr}``. Every branch is finite
        for every input, as the numpy target requires (it evaluates both).
        """
        safe = sympy.Symbol(f"{name}_x", positive=True)
        value = sympy.Symbol(name, real=True)
        above = sympy.StrictGreaterThan(x_expr, sympy.Float(self.switch))
        return {safe: sympy.Piecewise((x_expr, above), (1, True)),
                value: sympy.Piecewise((self.expr.subs(self.x, safe), above),
                                       (_nested(self.series, self.x).subs(self.x, x_expr),
                                        True))}


def small_argument(expr, x, terms: int | None = None, *, target: float | None = None,
                   low: float = 1e-8, high: float = 4.0) -> SmallArgument:
    """Derive the series of ``expr`` at ``x = 0`` and the switch point of :class:`SmallArgument`.

    Give either ``terms``, or ``target``: then the fewest terms (up to 16) whose error at
    the switch is at most ``target`` are taken.

    Parameters
    ----------
    expr : sympy expression
        A closed form in ``x`` with a removable singularity at 0 (``x >= 0``).
    x : sympy.Symbol
    terms : int, optional
        How many non-zero terms of the Taylor series to keep.
    target : float, optional
        The largest relative error accepted at the switch, instead of ``terms``.
    low, high : float
        The interval searched for the crossing of the two error models.

    The switch is the crossing, found by bisection on ``log x`` with mpmath, rounded to two
    significant digits; ``error`` is the larger model at the rounded switch.
    """
    if target is not None:
        if terms is not None:
            raise ValueError("small_argument: give 'terms' or 'target', not both")
        for n in range(1, 17):
            try:
                found = small_argument(expr, x, n, low=low, high=high)
            except ValueError:   # too few terms for a crossing in the interval
                continue
            if found.error <= target:
                return found
        raise ValueError(f"small_argument: no series of at most 16 terms of {expr} reaches "
                         f"{target:g} at its switch")
    if terms is None or terms < 1:
        raise ValueError(f"small_argument: 'terms' must be at least 1, got {terms}")
    model = _Model(x)
    series = _taylor(expr, x, terms)
    probe = SmallArgument(expr, x, terms, series, math.nan, math.nan, model)

    def gap(at):
        truncation = probe.truncation(at)
        if truncation == 0.0:   # exact to 50 digits: the series is better here
            return -math.inf
        return math.log(truncation) - math.log(probe.rounding(at))

    a, b = math.log(low), math.log(high)
    if not (gap(math.exp(a)) < 0 < gap(math.exp(b))):
        raise ValueError(f"small_argument: the error models of {expr} with {terms} terms do "
                         f"not cross between {low} and {high}")
    for _ in range(60):
        m = 0.5 * (a + b)
        a, b = (m, b) if gap(math.exp(m)) < 0 else (a, m)
    crossing = math.exp(0.5 * (a + b))
    switch = float(f"{crossing:.1e}")
    error = max(probe.truncation(switch), probe.rounding(switch))
    return SmallArgument(expr, x, terms, series, switch, error, model)
