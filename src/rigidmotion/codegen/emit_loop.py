"""The loop target: each kernel as a plain Python loop over a flattened batch.

From the same lowered scalar code as the numpy module
(:func:`~rigidmotion.codegen.lowering.lower`), each kernel of :func:`module_source` is a loop
over a batch whose arguments all have one length along their first axis, evaluating the
printed scalar expressions item by item with :mod:`math` functions only.
:mod:`rigidmotion._backend` compiles these functions with
``numba.njit(cache=True, error_model="numpy")`` when numba is installed (numba is imported
only when the first kernel is called), and runs them uncompiled for a handful of items,
where a Python loop beats numpy's per-call overhead. The drift check covers both files, so
the compiled code can no more drift from the derivation than the numpy code can.

The item loop is written ``for _i in prange(n)`` with ``prange = range`` in the module, so
that the backend can also compile a parallel variant, with ``numba.prange``: each item reads
its own inputs and writes its own outputs, and the only value shared between items is the
count of refused items of a guarded kernel, a sum that numba reduces over the threads.

A kernel whose input items are small (quaternions, vectors) reads and writes its arrays
through flat views, ``_q[4 * _i + 1]`` instead of ``q[_i, 1]``, at a stride the compiler
knows, so that it vectorises the loop (see :func:`_flat_views`).

Printing
--------
A step or common subexpression that is a Piecewise of plain arithmetic is assigned as a
chain of two-way selects (see :func:`_assignment`), which the compiler makes without
branches; any other Piecewise is a conditional expression. Conditions print as ``&`` and
``|`` of comparisons, so that they, too, take no branch. ``sinc`` prints as a conditional
expression, finite at 0.
"""

from __future__ import annotations

import math
import re

import sympy
from sympy.printing.pycode import PythonCodePrinter

from rigidmotion.codegen import text
from rigidmotion.codegen.emit_numpy import COMMENT
from rigidmotion.codegen.kernel import _Kernel
from rigidmotion.codegen.lowering import doc_paragraphs, lower
from rigidmotion.codegen.printing import SignedSums

#: Its docstring: the title, and a paragraph that :func:`~rigidmotion.codegen.text.docstring`
#: wraps (the comment lines are the numpy module's).
DOCSTRING = [
    "{title} Loop variant.",
    "The kernels of ``rigidmotion._generated.{name}``, derived in {notebook}, printed from the "
    "same common-subexpression-eliminated scalar expressions as loops over a flattened batch: "
    "every argument has its batch flattened into the first axis, all of the same length, "
    "followed by the trailing dimensions given in the ``signature`` of its numpy twin "
    "(``rigidmotion._generated.{name}.<kernel>.signature``). :mod:`rigidmotion._backend` "
    "flattens and broadcasts the arguments, and compiles these functions with "
    '``numba.njit(cache=True, error_model="numpy")`` when numba is installed, and for large '
    "batches also with ``parallel=True`` and ``prange`` bound to ``numba.prange``: every item "
    "is independent of the others, so the items may be spread over threads.",
]


def _enclosed(code: str) -> str:
    """``code`` as one operand: in parentheses unless it is a name, a number, a call or
    already in one pair of parentheses."""
    head = re.match(r"[\w.]*", code).end()
    if head == len(code):
        return code
    if code[head] == "(":
        depth = 0
        for n, char in enumerate(code[head:], head):
            depth += (char == "(") - (char == ")")
            if depth == 0:
                return code if n == len(code) - 1 else f"({code})"
    return f"({code})"


class _LoopPrinter(SignedSums, PythonCodePrinter):
    """Python (:mod:`math`) printer for the loop variant, with ``sinc`` finite at 0 and sums
    as every target prints them (:mod:`rigidmotion.codegen.printing`)."""

    def _print_sinc(self, expr):
        arg = self._print(expr.args[0])
        return f"(math.sin({arg})/{_enclosed(arg)} if {_enclosed(arg)} != 0 else 1.0)"

    # Conditions as ``&`` and ``|`` of booleans instead of ``and`` and ``or``: every operand is
    # evaluated (they are comparisons of values already computed) and no branch is taken, so a
    # compiled loop has no branch to mispredict on random data.
    def _print_And(self, expr):
        return "(" + " & ".join(_enclosed(self._print(a)) for a in expr.args) + ")"

    def _print_Or(self, expr):
        return "(" + " | ".join(_enclosed(self._print(a)) for a in expr.args) + ")"


def _is_plain_arithmetic(expr) -> bool:
    """Sums and products of symbols, numbers and positive integer powers: nothing that can
    raise or divide."""
    if expr.is_Symbol or expr.is_Number:
        return True
    if isinstance(expr, sympy.Pow):
        return (expr.exp.is_Integer and expr.exp > 0) and _is_plain_arithmetic(expr.base)
    if isinstance(expr, (sympy.Add, sympy.Mul)):
        return all(_is_plain_arithmetic(a) for a in expr.args)
    return False


def _assignment(printer, sym, sub) -> list[str]:
    """The lines that assign ``sub`` to ``sym``.

    A Piecewise whose values are plain arithmetic is assigned as a chain of two-way choices,
    the last value first: ``v = d``, ``v = c if c2 else v``, ... Each is a select between two
    values already computed, which the compiler makes without a branch. A nested conditional
    expression instead joins all its values at one point, which becomes a branch per choice,
    mispredicted on random data (the choice of pivot of Shepperd's method, say).
    """
    if isinstance(sub, sympy.Piecewise) and all(_is_plain_arithmetic(v) for v, _ in sub.args):
        *pairs, (last, cond) = sub.args
        if cond == sympy.true:
            lines = [f"{sym} = {printer.doprint(last)}"]
            for value, condition in reversed(pairs):
                lines.append(f"{sym} = {printer.doprint(value)} "
                             f"if {printer.doprint(condition)} else {sym}")
            return lines
    return [f"{sym} = {printer.doprint(sub)}"]


#: The largest input item (in components) that a kernel with flat views reads; see
#: :func:`_flat_views`.
FLAT_INPUT_ITEM = 4


def _subscript(name: str, idx, shape=None) -> str:
    """``name`` indexed at item ``_i``, component ``idx`` of an item of ``shape``: through the
    flat view ``_<name>`` (see :func:`_flat_views`) if a ``shape`` is given, as ``size * _i +
    offset``, the item's size and the component's offset constants of the code."""
    if idx == ():
        return name + "[_i]"
    if shape is None:
        return name + "[_i, " + ", ".join(map(str, idx)) + "]"
    size, offset = 1, 0
    for i, n in reversed(list(zip(idx, shape, strict=True))):
        offset += i * size
        size *= n
    return f"_{name}[{size} * _i + {offset}]" if offset else f"_{name}[{size} * _i]"


def _flat_views(inputs, outputs) -> list[str]:
    """The flat (one-dimensional) view of each array of items, ``inputs`` and ``outputs``.

    ``a[_i, j]`` of a two-dimensional array is at ``_i * a.shape[1] + j``: the item size is a
    value the compiler only knows at run time, so a store may overlap any later load, and the
    loop over the items is not vectorised. Through the flat view ``_a`` the same component is
    ``_a[4 * _i + j]``, at a constant stride: the loads and stores of one item form
    interleaved groups, and the compiler vectorises the loop over the items (the arithmetic,
    and on AVX-512 also a guarded loop whose refused items are masked out).

    Only a kernel whose input items have at most :data:`FLAT_INPUT_ITEM` components has flat
    views: a group of 3 or 4 loads is vectorised as whole vectors and shuffles, but one of 9
    (a 3x3 matrix) as gathers of one component at a time, and that loop is slower than the
    scalar loop (on one thread at N = 1e5, the quaternion of a matrix 1.6 -> 2.7 ms, the
    product of quaternions 0.79 -> 0.58 ms and the rotation matrix of a rotation vector, whose
    9 outputs are scattered, 4.0 -> 3.5 ms). The other kernels keep the two-dimensional
    subscripts, which the compiler does not vectorise.

    An input's view is ``ravel()``: a view of a C-contiguous array, a contiguous copy of any
    other (which is only read). An output's is ``reshape(-1)``, a view, which numba only
    compiles for a C-contiguous array: the backend always passes such outputs, and a strided
    one would fail to compile instead of being written through a copy.
    """
    return ([f"_{name} = {name}.ravel()" for name in inputs]
            + [f"_{name} = {name}.reshape(-1)" for name in outputs])


def kernel_lines(k: _Kernel) -> list[str]:
    """The definition of one loop kernel."""
    printer = _LoopPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})
    low = lower(k)

    def assign(pairs):
        return [line for sym, sub in pairs for line in _assignment(printer, sym, sub)]

    # A scalar input's local (its own name) would shadow the array inside the loop: the
    # array argument of a batch of scalars is called <argument>_all instead.
    scalar = {arg for arg, arr in k.inputs.items() if arr.shape == ()}

    def array(arg):
        return arg + "_all" if arg in scalar else arg

    shapes = {**{array(a): arr.shape for a, arr in k.inputs.items()},
              **{"out_" + a: arr.shape for a, arr in k.outputs.items()}}
    flat = all(math.prod(arr.shape) <= FLAT_INPUT_ITEM for arr in k.inputs.values())

    def shape(name):
        return shapes[name] if flat else None

    inputs = [f"{local} = {_subscript(array(arg), idx, shape(array(arg)))}"
              for arg, idx, local in low.inputs]
    guard, count, ret = [], [], ", ".join("out_" + a for a in k.outputs)
    if low.guard is not None:
        finite = f"math.isfinite({low.finite})"
        valid = (finite if low.guard == sympy.true else
                 printer.doprint(low.guard) if not low.finite else
                 f"{finite} and {printer.doprint(low.guard)}")
        guard = [*assign(low.guard_steps),
                 *text.block(f"if not {_enclosed(valid)}:", ["_failed += 1", "continue"])]
        count, ret = ["_failed = 0"], "_failed"
    outputs = [f"{_subscript('out_' + arg, idx, shape('out_' + arg))} = "
               f"{printer.doprint(expr)}" for arg, idx, expr in low.outputs]
    views = [] if not flat else _flat_views(
        [a for a in dict.fromkeys(array(arg) for arg, _, _ in low.inputs) if shapes[a] != ()],
        [a for a in dict.fromkeys("out_" + arg for arg, _, _ in low.outputs) if shapes[a] != ()])
    params = [array(a) for a in k.inputs] + ["out_" + a for a in k.outputs]
    steps = "steps and common subexpressions" if low.named_steps else "common subexpressions"
    first = next(iter(k.outputs))
    return text.block(
        f"def {k.name}({', '.join(params)}):",
        text.docstring(doc_paragraphs(k), text.LINE_LENGTH - len(text.INDENT)),
        text.section("flat views of the arrays of items", views),
        count,
        text.block(f"for _i in prange(out_{first}.shape[0]):",
                   text.section("inputs", inputs),
                   text.section("guard", guard),
                   text.section(steps, assign(low.steps)),
                   text.section("outputs", outputs)),
        [f"return {ret}"],
    )


def module_source(name: str, notebook: str, title: str, kernels, command: str) -> str:
    """The formatted text of the loop module ``rigidmotion._generated._loops.<name>``."""
    body = []
    for k in kernels:
        body += ["", "", *kernel_lines(k)]
    imports = ["import math", ""] if text.uses_name(body, "math") else []
    lines = [
        *text.header(COMMENT, DOCSTRING, notebook=notebook, command=command, title=title,
                     name=name),
        *imports,
        "prange = range",
        "",
        "__all__ = [" + ", ".join(f'"{k.name}"' for k in kernels) + "]",
        *body,
    ]
    source = text.ruff_format("\n".join(lines) + "\n")
    return text.check_width(source, f"rigidmotion._generated._loops.{name}")
