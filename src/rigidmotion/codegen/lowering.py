"""What every target shares: a kernel lowered to named scalar assignments.

:func:`lower` turns a kernel (:class:`~rigidmotion.codegen.kernel._Kernel`) into the scalar
code that every emitter prints, so that the numpy module and its loop variant (and any
later target) evaluate the same expressions in the same order:

1. *Input renaming.* Each input component becomes a local ``<argument>_<index>``
   (``q_0``, ``C_12``), so that the printed code does not depend on how the notebook
   spelled its symbols.
2. *Common subexpressions.* The steps, the output components and the guard are passed
   together to :func:`sympy.cse`, which names what they share ``x0``, ``x1``, ...
3. *Step ordering.* Each step is assigned as soon as what it uses is: the order of
   :func:`sympy.cse`, with the steps' own values in between.
4. *The guard first.* The assignments that the guard needs are split out, so that an
   emitter computes them, tests the guard and refuses the item before it computes anything
   else.
5. *The finiteness sum.* Every guard also requires the sum of the input components to be
   finite (see below); :func:`finite_sum` gives that sum, without the components the guard
   covers already (:func:`covered_by_guard`).
6. *Used inputs.* Only the components that some assignment, output or the guard reads are
   loaded.

Guarded kernels
---------------
A guard is a condition on the inputs under which the closed form is valid. Every guard also
requires the sum of all input components to be finite, which holds exactly when each is
finite unless the sum overflows (such inputs are refused too, and only take the slow path):
so a public function may leave the check for NaN and infinity of its inputs to the kernel,
in the same pass over memory. Components that the guard bounds through a sum of squares,
``q.q <= 1e290`` say, are left out of that sum: a NaN or an infinity among them already
makes the guard false.

The guard's subexpressions are printed first; a numpy kernel whose guard fails anywhere
returns the number of failing items before it evaluates anything else, and a loop kernel
skips each failing item and returns the count. They are evaluated with numpy's overflow and
invalid-operation warnings off: they may overflow on exactly the items the guard refuses,
and none of them reaches an output before the guard has passed. (The uncompiled loop
variant, run on numpy scalars by the backend with numpy's errors raised, raises there
instead; the backend then runs the numpy variant.) A guarded kernel therefore never divides
by zero or produces a warning on the items it refuses, and a result of 0 means every output
was written. The public function then handles the refused batch by a slower path that is
valid everywhere (or raises a clear error).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy

from rigidmotion.codegen.kernel import _Kernel, components, local_names


def unfold(expr, steps: dict):
    """``expr`` with the ``steps`` of a kernel substituted back, the last step first.

    The expression of the inputs alone that a kernel with these steps evaluates: what a
    notebook compares with its derivation.
    """
    for sym, value in reversed(list(steps.items())):
        expr = expr.subs(sym, value)
    return expr


def renaming(k: _Kernel) -> tuple[dict, list]:
    """Each input component's symbol -> ``<argument>_<index>``, and (argument, index, name)."""
    rename, inputs = {}, []
    for arg, arr in k.inputs.items():
        for (idx, sym), local in zip(components(arr), local_names(arg, arr), strict=True):
            rename[sym] = sympy.Symbol(local, real=True)
            inputs.append((arg, idx, local))
    return rename, inputs


def covered_by_guard(k: _Kernel) -> set:
    """Input components whose NaN or infinity the guard itself refuses.

    A guard that bounds a sum of squares from above, ``c_1 x_1**2 + ... <= b`` with positive
    numbers ``c_i`` (the steps substituted back), is false for a NaN or an infinity in any of
    the ``x_i``: the sum is then NaN or infinite. Those components need no finiteness check
    of their own. Returns their local names.
    """
    if k.guard is None or k.guard == sympy.true:
        return set()
    rename, _ = renaming(k)
    covered = set()
    parts = k.guard.args if isinstance(k.guard, sympy.And) else (k.guard,)
    for rel in parts:
        if isinstance(rel, (sympy.LessThan, sympy.StrictLessThan)):
            side, bound = rel.lhs, rel.rhs
        elif isinstance(rel, (sympy.GreaterThan, sympy.StrictGreaterThan)):
            side, bound = rel.rhs, rel.lhs
        else:
            continue
        if not (bound.is_Number and bound.is_finite):
            continue
        side = sympy.expand(unfold(side, k.steps or {}).xreplace(rename))
        terms = side.args if isinstance(side, sympy.Add) else (side,)
        squares = []
        for term in terms:
            coeff, rest = term.as_coeff_Mul()
            if not (coeff.is_positive and isinstance(rest, sympy.Pow) and rest.exp == 2
                    and rest.base.is_Symbol):
                break
            squares.append(rest.base.name)
        else:
            covered |= set(squares)
    return covered


def finite_sum(k: _Kernel) -> str:
    """The sum of the input components that the guard does not cover: finite exactly when
    each is finite, or else refused (a sum that overflows refuses finite inputs too, which
    only costs the slow path). Empty if the guard covers them all."""
    covered = covered_by_guard(k)
    return " + ".join(local for _, _, local in renaming(k)[1] if local not in covered)


@dataclass
class Lowered:
    """A kernel as named scalar assignments, in the order an emitter prints them.

    ``inputs`` lists ``(argument, index, local name)`` of the components that are read;
    ``guard_steps`` are the assignments the guard needs, ``steps`` the others (named steps
    and common subexpressions, as ``(symbol, expression)``); ``outputs`` lists
    ``(output, index, expression)``. ``guard`` is the guard's expression in those names
    (``sympy.true`` if it only asks for finite inputs, ``None`` for an unguarded kernel) and
    ``finite`` the sum whose finiteness it also requires (``""`` if none).
    """

    inputs: list
    guard_steps: list
    steps: list
    outputs: list
    guard: object
    finite: str
    named_steps: bool


def _ordered(replacements, steps, values):
    """The common subexpressions and the steps, each as soon as what it uses is assigned."""
    pending = list(replacements) + list(zip(steps, values, strict=True))
    names = {sym for sym, _ in pending}
    ordered, done = [], set()
    while pending:
        ready = next(j for j, (_, sub) in enumerate(pending)
                     if (sub.free_symbols & names) <= done)
        sym, sub = pending.pop(ready)
        ordered.append((sym, sub))
        done.add(sym)
    return ordered


def split_for_guard(replacements, guard):
    """Replacements the guard needs (in order) and the others, also in order."""
    needed = set(guard.free_symbols)
    for sym, sub in reversed(replacements):
        if sym in needed:
            needed |= sub.free_symbols
    first = [(sym, sub) for sym, sub in replacements if sym in needed]
    rest = [(sym, sub) for sym, sub in replacements if sym not in needed]
    return first, rest


def lower(k: _Kernel) -> Lowered:
    """The scalar code of a kernel, shared by every emitter (see the module docstring)."""
    rename, inputs = renaming(k)
    steps = k.steps or {}
    exprs = [sympy.sympify(e).xreplace(rename) for e in steps.values()]
    slots = []
    for arg, arr in k.outputs.items():
        for idx, comp in components(arr):
            exprs.append(sympy.sympify(comp).xreplace(rename))
            slots.append((arg, idx))
    if k.guard is not None:
        exprs.append(k.guard.xreplace(rename))
    replacements, reduced = sympy.cse(exprs, symbols=sympy.numbered_symbols("x"))
    ordered = _ordered(replacements, steps, reduced[:len(steps)])
    reduced = reduced[len(steps):]
    guard, first, finite = None, [], ""
    if k.guard is not None:
        guard, reduced = reduced[-1], reduced[:-1]
        first, ordered = split_for_guard(ordered, guard)
        finite = finite_sum(k)
    outputs = [(arg, idx, expr) for (arg, idx), expr in zip(slots, reduced, strict=True)]
    read = {s.name for _, sub in first + ordered for s in sub.free_symbols}
    read |= {s.name for _, _, expr in outputs for s in sympy.sympify(expr).free_symbols}
    if guard is not None:
        read |= {s.name for s in guard.free_symbols} | set(finite.split(" + "))
    used = [(arg, idx, local) for arg, idx, local in inputs if local in read]
    return Lowered(used, first, ordered, outputs, guard, finite, bool(steps))



#: A label of the book's own equations, as a kernel cites it: ``(so3-jl)``.
BOOK_LABEL = re.compile(r"\([a-z][a-z0-9]*(?:-[a-z0-9]+)*\)")


def cited(equations: str) -> str:
    """The citation of a kernel's ``equations`` (comma-separated): "Notes eq." before the
    notes' numbers (``(2.59)-(2.60)``, with words such as ``corrected``), "Book eq." before the
    labels of the book's own equations (``(so3-jl)``), both when it has both.

    >>> cited("(2.59)-(2.60), (ao-adjugate)")
    'Notes eq. (2.59)-(2.60); book eq. (ao-adjugate)'
    """
    parts = [part.strip() for part in equations.split(",")]
    book = [part for part in parts if BOOK_LABEL.fullmatch(part)]
    notes = [part for part in parts if part not in book]
    text = [f"Notes eq. {', '.join(notes)}"] if notes else []
    if book:
        text.append(f"{'book' if notes else 'Book'} eq. {', '.join(book)}")
    return "; ".join(text)


def doc_paragraphs(k: _Kernel) -> list[list[str]]:
    """The text of a kernel's documentation, as paragraphs of lines (not yet wrapped).

    The summary with the equations of the notes; each argument's trailing shape; for a
    guarded kernel, the guard and what the kernel returns. Every target prints this text in
    its own comment syntax.
    """
    def trailing(shape):
        return "(...)" if shape == () else "(..., " + ", ".join(str(n) for n in shape) + ")"

    paragraphs = [[f"{k.doc} {cited(k.equations)}."],
                  [f"{a} : array, shape {trailing(arr.shape)}" for a, arr in k.inputs.items()]
                  + [f"out_{a} : array, shape {trailing(arr.shape)}"
                     for a, arr in k.outputs.items()]]
    if k.guard is not None:
        rename, inputs = renaming(k)
        total = finite_sum(k)
        everything = " + ".join(local for _, _, local in inputs)
        parts = ["the sum of the inputs is finite" if total == everything else
                 f"{total} is finite" if total else ""]
        if k.guard != sympy.true:
            text = str(k.guard.xreplace(rename))
            parts.append(text if len(text) <= 120 else "the condition tested below")
        line = ", and ".join(p for p in parts if p)
        line += "." if k.guard == sympy.true else (
            "" if total else " (false for a NaN or an infinity in any input)")
        paragraphs.append([f"Guard: {line}",
                           "Returns the number of items where the guard fails (0: every output "
                           "is written; otherwise the outputs are not valid)."])
    return paragraphs
