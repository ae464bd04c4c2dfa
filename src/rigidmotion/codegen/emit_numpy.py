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
"""

from __future__ import annotations

import sympy
from sympy.printing.numpy import NumPyPrinter

from rigidmotion.codegen import text
from rigidmotion.codegen.kernel import _Kernel
from rigidmotion.codegen.lowering import doc_paragraphs, lower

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


class _ArrayPrinter(NumPyPrinter):
    """sympy's numpy printer, with Piecewise as nested ``numpy.where``.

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
        guard = [*text.block('with numpy.errstate(over="ignore", invalid="ignore"):',
                             assign(low.guard_steps), [f"_valid = {valid}"]),
                 "_failed = numpy.size(_valid) - numpy.count_nonzero(_valid)",
                 *text.block("if _failed:", ["return _failed"])]
        ret = "0"
    outputs = [f"{_subscript('out_' + arg, idx)} = {printer.doprint(expr)}"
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
