"""The numpy target: whole-array kernels over any leading (batch) dimensions.

Each kernel of :func:`module_source` loads every input component it reads as a view
(``q_0 = q[..., 0]``), evaluates the lowered assignments
(:func:`~rigidmotion.codegen.lowering.lower`) with sympy's numpy printer and writes each
output component into its preallocated ``out`` array. Beside each definition it assigns the
kernel's contract as data: ``kernel.signature`` (every argument's trailing shape and whether
it is guarded) and ``kernel.loop``, its twin in the loop variant
(:mod:`rigidmotion.codegen.emit_loop`).

Printing
--------
Piecewise expressions evaluate every branch: they are used only where each branch is a
value already computed (a pivot, a sign, a step), never where a branch could fail; a
quotient whose divisor may vanish is written as one choice over another (see the rotation
vector of the Euler-parameters chapter). They print as nested ``numpy.where``, several
times cheaper than ``numpy.select``. Conditions print as pairwise ``numpy.logical_and``
and ``numpy.logical_or``. ``sinc`` prints as ``numpy.sinc`` (which is finite at 0); a
reciprocal prints as a division (sympy's ``x**(-1.0)`` is several times slower in numpy).
The guard's assignments run under ``numpy.errstate(over="ignore", invalid="ignore")``: they
may overflow on exactly the items the guard refuses, and none of them reaches an output.

Every numpy call costs about a microsecond before it touches the data, and each one passes
over the whole chunk: the kernels make as few as the expressions allow. An output component
that is a sum, a difference, a product or a negation is written by its last ufunc straight
into the output (:func:`_store`), not computed into a temporary and copied. A guard that
bounds named values by numbers is first tested on the whole chunk by their ``min`` and
``max`` (:func:`_quick_test`); only a chunk that fails that test is counted item by item.
"""

from __future__ import annotations

import sympy
from sympy.printing.numpy import NumPyPrinter

from rigidmotion.codegen import text
from rigidmotion.codegen.kernel import _Kernel
from rigidmotion.codegen.lowering import doc_paragraphs, lower
from rigidmotion.codegen.printing import SignedSums, signed_terms

#: The comment lines that open a generated module.
COMMENT = [
    "# Generated from {notebook} by rigidmotion.codegen -- do not edit.",
    "# Regenerate with `{command}` after changing the notebook.",
]
#: Its docstring: the title, and a paragraph that :func:`~rigidmotion.codegen.text.docstring`
#: wraps.
DOCSTRING = [
    "{title}",
    "Kernels derived in {notebook}. Each takes float arrays whose trailing dimensions are given "
    "in its ``signature`` and whose leading dimensions broadcast, and writes every output "
    "component into the preallocated ``out`` arrays. A kernel whose signature says it is not "
    "guarded returns its ``out`` arrays; a guarded one returns the number of items its guard "
    "refused (0: every output is written). Each kernel's ``loop`` is its twin in "
    "``rigidmotion._generated._loops.{name}``. The public, validated functions that call these "
    "kernels live in the modules of :mod:`rigidmotion`.",
]


class _ArrayPrinter(SignedSums, NumPyPrinter):
    """sympy's numpy printer, with Piecewise as nested ``numpy.where`` and sums as every
    target prints them (:mod:`rigidmotion.codegen.printing`).

    ``numpy.select`` (sympy's choice) costs several times more per call than ``numpy.where``
    on a cache-sized chunk; both evaluate every branch, which the kernels allow only where
    each branch is a value already computed.
    """

    def _print_Piecewise(self, expr):
        *pairs, (last, cond) = expr.args
        out = (self._print(last) if cond == sympy.true
               else f"numpy.where({self._print(cond)}, {self._print(last)}, numpy.nan)")
        for value, condition in reversed(pairs):
            out = f"numpy.where({self._print(condition)}, {self._print(value)}, {out})"
        return out

    # A reciprocal as a division: sympy's numpy printer writes ``x**(-1.0)``, and numpy's
    # power with a negative exponent costs several times a division.
    def _print_Pow(self, expr, rational=False):
        if expr.exp == -1:
            return "1/" + self.parenthesize(expr.base, 1000)
        return super()._print_Pow(expr, rational=rational)

    # ``numpy.logical_and(a, b)`` pairwise: sympy's ``numpy.logical_and.reduce((a, b, c))``
    # first copies its operands into one stacked array.
    def _print_And(self, expr):
        return self._pairwise("numpy.logical_and", expr.args)

    def _print_Or(self, expr):
        return self._pairwise("numpy.logical_or", expr.args)

    def _pairwise(self, func, args):
        out = self._print(args[0])
        for arg in args[1:]:
            out = f"{func}({out}, {self._print(arg)})"
        return out


#: The ufuncs that write an output component directly, by the operation at the top of its
#: expression: a sum, a difference or a product (and ``numpy.negative`` for ``-x``).
_UFUNCS = {"add": "numpy.add", "subtract": "numpy.subtract", "multiply": "numpy.multiply"}


def _store(printer, target: str, expr) -> str:
    """The statement that writes ``expr`` into the output component ``target``.

    A sum, a difference, a product or a negation is computed by its last ufunc straight into
    the output (``numpy.add(a, b, out=...)``): assigning the result instead (``target = a +
    b``) would make a temporary and then copy it, one more pass over the chunk per
    component. Anything else (a single value, a choice, a function) is assigned.
    """
    args = expr.args
    if isinstance(expr, sympy.Add) and len(args) > 1:
        positive, negative = signed_terms(expr)
        if not positive:   # (0 - x, not -x: +0, not -0, where x is 0; see printing)
            return f"numpy.subtract(0, {printer.doprint(sympy.Add(*negative))}, out={target})"
        if negative:
            func, first, second = (_UFUNCS["subtract"], sympy.Add(*positive),
                                   sympy.Add(*negative))
        else:
            func, first, second = _UFUNCS["add"], sympy.Add(*positive[:-1]), positive[-1]
    elif isinstance(expr, sympy.Mul) and len(args) == 2 and args[0] == -1:
        return f"numpy.negative({printer.doprint(args[1])}, out={target})"
    elif isinstance(expr, sympy.Mul) and len(args) > 1 and not all(a.is_Number for a in args):
        func, first = _UFUNCS["multiply"], args[0]
        second = sympy.Mul(*args[1:])
    else:
        return f"{target} = {printer.doprint(expr)}"
    return f"{func}({printer.doprint(first)}, {printer.doprint(second)}, out={target})"


def _extremes(guard):
    """The guard with each bound on a named value tested on the whole chunk, or ``None``.

    ``x >= c`` becomes ``c <= min(x)`` and ``x <= c`` becomes ``max(x) <= c`` (printed as
    ``numpy.minimum.reduce(x, axis=None)``, half the cost of ``numpy.min`` on a chunk of a
    thousand items: no Python wrapper); conjunctions and disjunctions stay as they are. Both
    are monotone, so if the result is true, the guard is true for every item of the chunk
    (for a conjunction of bounds, exactly then). ``None`` for a guard with any other part (a
    bound on an expression, a bound that is not a finite number).
    """
    if isinstance(guard, (sympy.And, sympy.Or)):
        parts = [_extremes(arg) for arg in guard.args]
        if any(p is None for p in parts):
            return None
        joiner = " and " if isinstance(guard, sympy.And) else " or "
        return "(" + joiner.join(parts) + ")"
    if not isinstance(guard, (sympy.GreaterThan, sympy.LessThan)):
        return None
    small, large = ((guard.rhs, guard.lhs) if isinstance(guard, sympy.GreaterThan)
                    else (guard.lhs, guard.rhs))       # small <= large
    if large.is_Symbol and small.is_Number and small.is_finite:
        return f"{float(small)!r} <= numpy.minimum.reduce({large.name}, axis=None)"
    if small.is_Symbol and large.is_Number and large.is_finite:
        return f"numpy.maximum.reduce({small.name}, axis=None) <= {float(large)!r}"
    return None


def _quick_test(guard, finite: str):
    """A test of the whole chunk at once that, if true, no item fails the guard.

    For a guard of bounds on named values by numbers (``x5 >= 1e-280 & x5 <= 1e290``),
    joined by conjunctions and disjunctions: the smallest and the largest value of each
    (:func:`_extremes`), a few reductions instead of a comparison, a logical operation and a
    count per item. A NaN makes ``min`` and ``max`` NaN, so the test is false; only then
    does the kernel count the failing items item by item (``None``: no such test, the kernel
    always counts).
    """
    tests = []
    if guard != sympy.true:
        extremes = _extremes(guard)
        if extremes is None:
            return None
        tests.append(extremes)
    if finite:
        tests.append(f"numpy.isfinite(numpy.sum({finite}))")
    if not tests:
        return None
    # (an empty batch has no min or max, and no item that fails)
    names = sorted(s.name for s in guard.free_symbols) if guard != sympy.true else []
    sizes = [f"numpy.size({name}) == 0" for name in names]
    return " or ".join([*sizes, "(" + " and ".join(tests) + ")"])


def _subscript(name: str, idx) -> str:
    return name + "[...]" if idx == () else name + "[..., " + ", ".join(map(str, idx)) + "]"


def _signature(k: _Kernel) -> str:
    """The line that attaches a kernel's signature to it, as data.

    ``{"inputs": {name: trailing shape}, "outputs": {name: trailing shape}, "guarded": bool}``:
    what :mod:`rigidmotion._backend` needs to call the kernel. It is an attribute, not prose
    in the docstring, so that it survives ``python -OO`` and every Python's docstring layout.
    """
    def shapes(arrays):
        return "{" + ", ".join(f'"{a}": {tuple(arr.shape)!r}' for a, arr in arrays.items()) + "}"
    return (f'{k.name}.signature = {{"inputs": {shapes(k.inputs)}, '
            f'"outputs": {shapes(k.outputs)}, "guarded": {k.guard is not None}}}')


def kernel_lines(k: _Kernel) -> list[str]:
    """The definition of one numpy kernel, its signature and its loop twin."""
    printer = _ArrayPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})
    low = lower(k)

    def assign(pairs):
        return [f"{sym} = {printer.doprint(sub)}" for sym, sub in pairs]

    inputs = [f"{local} = {_subscript(arg, idx)}" for arg, idx, local in low.inputs]
    guard, ret = [], ", ".join("out_" + a for a in k.outputs)
    if low.guard is not None:
        finite = f"numpy.isfinite({low.finite})"
        valid = (finite if low.guard == sympy.true else
                 printer.doprint(low.guard) if not low.finite else
                 f"numpy.logical_and({finite}, {printer.doprint(low.guard)})")
        count = [f"_valid = {valid}",
                 "_failed = numpy.size(_valid) - numpy.count_nonzero(_valid)"]
        quick = _quick_test(low.guard, low.finite)
        if quick is not None:
            count = [*text.block(f"if not ({quick}):", count)]
        guard = [*text.block('with numpy.errstate(over="ignore", invalid="ignore"):',
                             assign(low.guard_steps), (["_failed = 0"] if quick else []) + count),
                 *text.block("if _failed:", ["return _failed"])]
        ret = "0"
    outputs = [_store(printer, _subscript("out_" + arg, idx), expr)
               for arg, idx, expr in low.outputs]
    params = list(k.inputs) + ["out_" + a for a in k.outputs]
    steps = "steps and common subexpressions" if low.named_steps else "common subexpressions"
    return [
        *text.block(f"def {k.name}({', '.join(params)}):",
                    text.docstring(doc_paragraphs(k), text.LINE_LENGTH - len(text.INDENT)),
                    text.section("inputs", inputs),
                    text.section("guard", guard),
                    text.section(steps, assign(low.steps)),
                    text.section("outputs", outputs),
                    [f"return {ret}"]),
        "",
        "",
        _signature(k),
        f"{k.name}.loop = _loops.{k.name}",
    ]


def module_source(name: str, notebook: str, title: str, kernels, command: str) -> str:
    """The formatted text of the numpy module ``rigidmotion._generated.<name>``."""
    body = []
    for k in kernels:
        body += ["", "", *kernel_lines(k)]
    imports = ["import numpy", ""] if text.uses_name(body, "numpy") else []
    lines = [
        *text.header(COMMENT, DOCSTRING, notebook=notebook, command=command, title=title,
                     name=name),
        *imports,
        f"from rigidmotion._generated._loops import {name} as _loops",
        "",
        "__all__ = [" + ", ".join(f'"{k.name}"' for k in kernels) + "]",
        *body,
    ]
    source = text.ruff_format("\n".join(lines) + "\n")
    return text.check_width(source, f"rigidmotion._generated.{name}")
