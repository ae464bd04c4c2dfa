"""How every target prints a sum: its positive terms first, then each negative one subtracted.

sympy prints ``1 - a - b`` as ``-a - b + 1``: a negation, a subtraction and an addition. On
the numpy target each operation is a pass over a chunk, so ``1 - a - b``, two operations, is
cheaper; and every target must add the terms in the same order, so that the numpy kernels and
their loop twins round alike (the tests compare them to a few ulps). A sum of negative terms
only is subtracted from 0: ``-(a + b)`` is ``-0.0`` where ``a + b`` is 0, which a rotation
matrix would print as ``-0.``.
"""

from __future__ import annotations

import sympy
from sympy.printing.precedence import precedence

__all__ = ["SignedSums", "signed_terms"]


def signed_terms(expr) -> tuple[list, list]:
    """The terms of a sum: those with a plus sign, and the others without their minus sign."""
    positive, negative = [], []
    for term in sympy.Add.make_args(expr):
        if term.could_extract_minus_sign():
            negative.append(-term)
        else:
            positive.append(term)
    return positive, negative


class SignedSums:
    """A printer mixin: a sum as ``p_1 + p_2 + ... - n_1 - n_2 ...`` (see the module)."""

    def _print_Add(self, expr, order=None):
        positive, negative = signed_terms(expr)
        level = precedence(expr)
        if not positive:   # 0 - (a + b), not -(a + b): +0, not -0, where a + b is 0
            return "0 - " + self.parenthesize(sympy.Add(*negative), level + 1)
        text = " + ".join(self.parenthesize(t, level) for t in positive)
        return text + "".join(" - " + self.parenthesize(t, level + 1) for t in negative)
