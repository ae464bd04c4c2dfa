"""The book's symbolic toolkit: the few sympy helpers that several chapters use.

Each helper but the first is *derived* in one chapter, which checks this definition against
its own derivation, and only then used by the later chapters (which import it from here
instead of defining it again). The first, :func:`verify`, derives nothing: it is the book's
convention for a check, shared by the chapters so that every check fails the same way.

============================  ==========================================================
helper                        derived and checked in
============================  ==========================================================
:func:`verify`                none: the book's convention for a check
:func:`cross_matrix`          ``vectors.ipynb`` (the matrix of ``u x``, notes (2.5))
:func:`vee`                   ``vectors.ipynb`` (the inverse of the cross-product matrix)
:func:`quat`, :func:`pure`    ``quaternions.ipynb`` (the pair ``[s, v]``)
:func:`qmul`                  ``quaternions.ipynb`` (the product from the table of units)
:func:`conj`                  ``quaternions.ipynb`` (notes definition 2.8, corrected)
:func:`on_unit_sphere`        ``euler_parameters.ipynb`` (a remainder modulo ``x.x = 1``)
:func:`on_unit_axis_angle`    ``axis_angle.ipynb`` (modulo ``e.e = 1``, ``c^2 + s^2 = 1``)
============================  ==========================================================

Quaternions are 4x1 sympy columns ``[w, x, y, z]`` (Hamilton, scalar first), as in the
package. This module is part of the book, not of the installed package.
"""

from __future__ import annotations

import sys
import textwrap

import sympy as sp

__all__ = ["conj", "cross_matrix", "on_unit_axis_angle", "on_unit_sphere", "pure", "qmul",
           "quat", "vee", "verify"]

#: Characters per line of a code cell's output in the rendered book (its code column).
WIDTH = 86


def verify(claim: str, *conditions) -> None:
    """Check every condition, then print ``claim``, the statement they establish together.

    The book's convention for a check, not a derived result. Each condition is a truth value
    (a Python ``bool``, or a sympy one such as ``M.is_zero_matrix``) and is taken with
    ``bool``, so that sympy's undecided ``None`` counts as false. If any is false, the check
    stops the notebook with an ``AssertionError`` that names the claim and the positions
    (from 1) of the failing conditions, and the claim is not printed. It raises explicitly
    rather than with an ``assert`` statement, so that it fails under ``python -O`` too; a
    call without any condition is refused, since it would check nothing. A claim longer than
    :data:`WIDTH` characters is printed over several lines.
    """
    if not conditions:
        raise ValueError(f"{claim}: no condition given, nothing is checked")
    failed = [n for n, ok in enumerate(conditions, 1) if not bool(ok)]
    if failed:
        raise AssertionError(f"{claim}: condition(s) {failed} of {len(conditions)} fail")
    # One write, so that the claim and its newline stay in one output; a long claim wrapped
    # to the width of the book's code column.
    sys.stdout.write(textwrap.fill(claim, WIDTH, subsequent_indent="  ") + "\n")


def cross_matrix(v) -> sp.Matrix:
    """``v^x``, the 3x3 matrix with ``cross_matrix(v) * w == v x w`` (notes (2.5))."""
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def vee(M) -> sp.Matrix:
    """``M^vee``: the vector of the skew-symmetric part of the 3x3 matrix ``M``.

    The least-squares inverse of :func:`cross_matrix`: ``vee(cross_matrix(v)) == v``.
    """
    return sp.Matrix([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]]) / 2


def quat(s, v) -> sp.Matrix:
    """The quaternion ``[s, v]`` as a 4x1 column ``[w, x, y, z]``."""
    return sp.Matrix([s]).col_join(sp.Matrix(v))


def pure(v) -> sp.Matrix:
    """The pure quaternion ``[0, v]`` of a 3-vector."""
    return quat(0, v)


def conj(q) -> sp.Matrix:
    """The conjugate ``[w, -x, -y, -z]``."""
    return quat(q[0], -sp.Matrix(q)[1:, :])


def qmul(p, q) -> sp.Matrix:
    """The Hamilton product ``pq`` of two 4x1 columns, in the Grassmann form
    ``[s t - v.u, s u + t v + v x u]``."""
    p, q = sp.Matrix(p), sp.Matrix(q)
    s, v, t, u = p[0], p[1:, :], q[0], q[1:, :]
    return quat(s * t - v.dot(u), s * u + t * v + v.cross(u))


def on_unit_sphere(x, variables, eliminate=None):
    """``x`` reduced modulo ``variables . variables = 1``: the remainder of the polynomial
    division by ``sum(v**2) - 1`` in the variable ``eliminate`` (the last one by default).

    The remainder is 0 exactly when ``x`` vanishes wherever the variables lie on the unit
    sphere. Entrywise for a matrix; a fraction is reduced in its numerator and denominator.
    """
    variables = list(variables)
    eliminate = variables[-1] if eliminate is None else eliminate
    sphere = sum(v**2 for v in variables) - 1

    def reduce(y):
        num, den = sp.fraction(sp.together(sp.sympify(y)))
        num = sp.expand(sp.rem(sp.expand(num), sphere, eliminate))
        return num if num == 0 or den == 1 else num / sp.expand(sp.rem(sp.expand(den), sphere,
                                                                       eliminate))
    return x.applyfunc(reduce) if isinstance(x, sp.MatrixBase) else reduce(x)


def on_unit_axis_angle(x, axis, angle, k=1):
    """``x`` reduced modulo ``axis . axis = 1`` and ``cos^2 + sin^2 = 1`` of ``angle / k``.

    ``angle`` is replaced by ``k theta``, the trigonometric functions of ``theta`` expanded and
    written as ``c = cos(theta)``, ``s = sin(theta)``, and the result reduced by remainders in
    the last axis component and in ``s``. It is 0 exactly when ``x`` vanishes for every unit
    axis and every angle. Entrywise; a fraction is reduced in its numerator and denominator.
    """
    axis = list(axis)
    c, s, theta = sp.symbols("c s theta", real=True)
    sphere = sum(v**2 for v in axis) - 1

    def poly_rem(y):
        y = sp.expand(sp.rem(sp.expand(y), sphere, axis[-1]))
        return sp.expand(sp.rem(y, c**2 + s**2 - 1, s))

    def reduce(y):
        y = sp.expand_trig(sp.expand(sp.sympify(y)).subs(angle, k * theta))
        y = sp.together(y.subs({sp.cos(theta): c, sp.sin(theta): s}))
        num, den = sp.fraction(y)
        num = poly_rem(num)
        return num if num == 0 or den == 1 else num / poly_rem(den)
    return x.applyfunc(reduce) if isinstance(x, sp.MatrixBase) else reduce(x)
