"""Turn expressions derived in the book's notebooks into plain numpy kernels.

This is the one place where the derivations meet the package. A notebook derives an
expression in sympy, hands it to a :class:`GeneratedModule` together with the symbols that
stand for the inputs, and ends with :meth:`GeneratedModule.export`. The exporter prints each
expression with sympy's lambdify printer (:class:`sympy.printing.numpy.NumPyPrinter`) after
common-subexpression elimination (:func:`sympy.cse`) and produces a module of functions that
take numpy arrays with any leading (batch) dimensions.

Drift check
-----------
``export()`` does not write by default. It compares the source it would write with the file
committed in ``src/rigidmotion/_generated/`` and raises :class:`GeneratedCodeDrift` with a
unified diff if they differ, so a notebook whose derivation has changed fails under the
test suite (nbval) instead of passing silently. ``make export`` re-runs the notebooks with
the environment variable ``RIGIDMOTION_EXPORT=1``, which makes ``export()`` write the files.

``RIGIDMOTION_GENERATED_DIR`` points the exporter at another directory; the test suite uses
it to check the drift check itself on a copy of the generated files.

Signature
---------
Each kernel of the numpy module carries its signature as data, an attribute assigned beside
its definition: ``kernel.signature = {"inputs": {"q": (4,)}, "outputs": {"R": (3, 3)},
"guarded": True}`` gives every argument's trailing (per-item) shape, in the order of the
function's parameters, and whether a guard makes it return the number of refused items.
:mod:`rigidmotion._backend` reads only that, never the docstring, which ``python -OO``
strips and Python 3.13 dedents.

Compiled variant
----------------
From the same common-subexpression-eliminated scalar expressions the exporter also writes a
loop variant of every module, ``_generated/_loops/<name>.py``: each kernel is a plain Python
loop over a flattened batch (all arguments of one length along their first axis) that
evaluates the printed scalar expressions item by item, with :mod:`math` functions only.
:mod:`rigidmotion._backend` compiles these functions with
``numba.njit(cache=True, error_model="numpy")`` when numba is installed (numba is imported
only when the first kernel is called), and runs them uncompiled for a handful of items,
where a Python loop beats numpy's per-call overhead. The drift check covers both files, so
the compiled code can no more drift from the derivation than the numpy code can.
The item loop is written ``for _i in prange(n)`` with ``prange = range`` in the module, so
that the backend can also compile a parallel variant, with ``numba.prange``: each item reads
its own inputs and writes its own outputs, and the only value shared between items is the
count of refused items of a guarded kernel, a sum that numba reduces over the threads.

Steps
-----
A kernel may name intermediate values, *steps*: ``steps={n_0: expr_0, n_1: expr_1}``, each
computed once, in order, before the outputs, and used by later steps, the outputs and the
guard through its symbol. This keeps a value that the derivation chose once (a column picked
by a Piecewise, say) a single value in the printed code: sympy folds a power or a sum of a
Piecewise into its branches, and its common-subexpression elimination cannot undo that. The
expression of a kernel is that of its outputs with the steps substituted back.

Guarded kernels
---------------
A kernel may carry a *guard*: a condition on its inputs (a sympy Boolean, e.g. that a
squared norm lies in a range where dividing by it can neither overflow nor lose digits)
under which its closed form is valid. Every guard also requires the sum of all input
components to be finite, which holds exactly when each is finite unless the sum overflows
(such inputs are refused too, and only take the slow path): so a public function may leave
the check for NaN and infinity of its inputs to the kernel, in the same pass over memory.
Components that the guard bounds through a sum of squares, ``q.q <= 1e290`` say, are left
out of that sum: a NaN or an infinity among them already makes the guard false.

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

Piecewise expressions evaluate every branch in the numpy variant: they are used only where
each branch is a value already computed (a pivot, a sign, a step), never where a branch
could fail; a quotient whose divisor may vanish is written as one choice over another (see
the rotation vector of the Euler-parameters chapter). They print as nested ``numpy.where``,
several times cheaper than ``numpy.select``. In the loop variant a step or common
subexpression that is a Piecewise of plain arithmetic is assigned as a chain of two-way
selects (see :func:`_loop_assignment`), which the compiler makes without branches; any other
Piecewise is a conditional expression. Conditions print as ``&`` and ``|`` of comparisons,
so that they, too, take no branch. ``sinc`` prints as ``numpy.sinc`` (which is finite at 0)
and as a conditional expression in the loop variant; a reciprocal prints as a division
(sympy's ``x**(-1.0)`` is several times slower in numpy).

This module imports sympy, so ``import rigidmotion`` never imports it: only
``import rigidmotion.codegen`` does.
"""

from __future__ import annotations

import difflib
import os
import pathlib
import re
from dataclasses import dataclass

import sympy
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

__all__ = ["GeneratedCodeDrift", "GeneratedModule", "REGENERATE_COMMAND", "generated_dir", "unfold"]

#: The one command that regenerates every generated module from its notebook.
REGENERATE_COMMAND = "make export"

_HEADER = '''\
# Generated from {notebook} by rigidmotion.codegen -- do not edit.
# Regenerate with `{command}` after changing the notebook.
"""{title}

Kernels derived in {notebook}. Each takes float arrays whose trailing
dimensions are given in its ``signature`` and whose leading dimensions broadcast,
and writes every output component into the preallocated ``out`` arrays. It returns
them, or, if its signature says it is guarded, the number of items it refused. The
public, validated functions that call these kernels live in the modules of
:mod:`rigidmotion`.
"""

import numpy
'''


_LOOP_HEADER = '''\
# Generated from {notebook} by rigidmotion.codegen -- do not edit.
# Regenerate with `{command}` after changing the notebook.
"""{title} Loop variant.

The kernels of ``rigidmotion._generated.{name}``, derived in {notebook}, printed from
the same common-subexpression-eliminated scalar expressions as loops over a flattened
batch: every argument has its batch flattened into the first axis, all of the same
length, followed by the trailing dimensions given in the docstrings.
:mod:`rigidmotion._backend` flattens and broadcasts the arguments, and compiles these
functions with ``numba.njit(cache=True, error_model="numpy")`` when numba is installed,
and for large batches also with ``parallel=True`` and ``prange`` bound to ``numba.prange``:
every item is independent of the others, so the items may be spread over threads.
"""

import math

prange = range
'''


class GeneratedCodeDrift(AssertionError):
    """The committed generated file differs from what the notebook derives."""


def generated_dir() -> pathlib.Path:
    """Directory that holds the generated modules (overridable for tests)."""
    override = os.environ.get("RIGIDMOTION_GENERATED_DIR")
    if override:
        return pathlib.Path(override)
    return pathlib.Path(__file__).resolve().parent / "_generated"


def _as_component_array(value) -> sympy.Array:
    """A sympy scalar, column vector or matrix as an Array of its components.

    A column vector (n x 1 Matrix) becomes shape (n,), so that it matches numpy's
    ``(..., n)`` layout; a matrix keeps its shape; a scalar becomes shape ().
    """
    if isinstance(value, sympy.MatrixBase):
        if value.shape[1] == 1:
            return sympy.Array(list(value), (value.shape[0],))
        return sympy.Array(value.tolist())
    if isinstance(value, sympy.NDimArray):
        return value
    return sympy.Array(sympy.sympify(value))


def _components(array: sympy.Array):
    """Pairs (index tuple, component) in row-major order."""
    if array.shape == ():
        return [((), array[()])]
    shape = array.shape
    indices = [()]
    for n in shape:
        indices = [idx + (i,) for idx in indices for i in range(n)]
    return [(idx, array[idx]) for idx in indices]


def _loop_subscript(name: str, idx) -> str:
    return name + "[_i]" if idx == () else name + "[_i, " + ", ".join(map(str, idx)) + "]"


def _trailing(shape) -> str:
    return "(...)" if shape == () else "(..., " + ", ".join(str(n) for n in shape) + ")"


def _subscript(name: str, idx) -> str:
    return name + "[...]" if idx == () else name + "[..., " + ", ".join(map(str, idx)) + "]"


class _ArrayPrinter(NumPyPrinter):
    """sympy's numpy printer, with Piecewise as nested ``numpy.where``.

    ``numpy.select`` (sympy's choice) costs several times more per call than ``numpy.where``
    on a cache-sized chunk; both evaluate every branch, which the kernels allow only where
    each branch is a value already computed.
    """

    def _print_Piecewise(self, expr):
        *pairs, (last, cond) = expr.args
        text = (self._print(last) if cond == sympy.true
                else f"numpy.where({self._print(cond)}, {self._print(last)}, numpy.nan)")
        for value, condition in reversed(pairs):
            text = f"numpy.where({self._print(condition)}, {self._print(value)}, {text})"
        return text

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
        text = self._print(args[0])
        for arg in args[1:]:
            text = f"{func}({text}, {self._print(arg)})"
        return text


class _LoopPrinter(PythonCodePrinter):
    """Python (:mod:`math`) printer for the loop variant, with ``sinc`` finite at 0."""

    def _print_sinc(self, expr):
        arg = self._print(expr.args[0])
        return f"(math.sin({arg})/({arg}) if ({arg}) != 0 else 1.0)"

    # Conditions as ``&`` and ``|`` of booleans instead of ``and`` and ``or``: every operand is
    # evaluated (they are comparisons of values already computed) and no branch is taken, so a
    # compiled loop has no branch to mispredict on random data.
    def _print_And(self, expr):
        return "(" + " & ".join(f"({self._print(a)})" for a in expr.args) + ")"

    def _print_Or(self, expr):
        return "(" + " | ".join(f"({self._print(a)})" for a in expr.args) + ")"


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


def _loop_assignment(printer, sym, sub) -> list[str]:
    """The loop variant's lines that assign ``sub`` to ``sym``.

    A Piecewise whose values are plain arithmetic is assigned as a chain of two-way choices,
    the last value first: ``v = d``, ``v = c if c2 else v``, ... Each is a select between two
    values already computed, which the compiler makes without a branch. A nested conditional
    expression instead joins all its values at one point, which becomes a branch per choice,
    mispredicted on random data (the choice of pivot of Shepperd's method, say).
    """
    if isinstance(sub, sympy.Piecewise) and all(_is_plain_arithmetic(v) for v, _ in sub.args):
        *pairs, (last, cond) = sub.args
        if cond == sympy.true:
            lines = [f"        {sym} = {printer.doprint(last)}"]
            for value, condition in reversed(pairs):
                lines.append(f"        {sym} = ({printer.doprint(value)}) "
                             f"if {printer.doprint(condition)} else {sym}")
            return lines
    return [f"        {sym} = {printer.doprint(sub)}"]


def unfold(expr, steps: dict):
    """``expr`` with the ``steps`` of a kernel substituted back, the last step first.

    The expression of the inputs alone that a kernel with these steps evaluates: what a
    notebook compares with its derivation.
    """
    for sym, value in reversed(list(steps.items())):
        expr = expr.subs(sym, value)
    return expr


def _covered_by_guard(k) -> set:
    """Input components whose NaN or infinity the guard itself refuses.

    A guard that bounds a sum of squares from above, ``c_1 x_1**2 + ... <= b`` with positive
    numbers ``c_i`` (the steps substituted back), is false for a NaN or an infinity in any of
    the ``x_i``: the sum is then NaN or infinite. Those components need no finiteness check
    of their own. Returns their local names.
    """
    if k.guard is None or k.guard == sympy.true:
        return set()
    rename, _ = _renaming(k)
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


def _finite_sum(k) -> str:
    """The sum of the input components that the guard does not cover: finite exactly when
    each is finite, or else refused (a sum that overflows refuses finite inputs too, which
    only costs the slow path). Empty if the guard covers them all."""
    covered = _covered_by_guard(k)
    return " + ".join(local for _, _, local in _renaming(k)[1] if local not in covered)


_CSE_NAME = re.compile(r"^x\d+$")


def _renaming_of(arg, arr) -> list[str]:
    """The local names of the components of the input ``arg``."""
    return [arg if idx == () else arg + "_" + "".join(map(str, idx)) for idx, _ in _components(arr)]


def _renaming(k) -> tuple[dict, list]:
    """Each input component's symbol -> ``<argument>_<index>``, and (argument, index, name)."""
    rename, inputs = {}, []
    for arg, arr in k.inputs.items():
        for (idx, sym), local in zip(_components(arr), _renaming_of(arg, arr), strict=True):
            rename[sym] = sympy.Symbol(local, real=True)
            inputs.append((arg, idx, local))
    return rename, inputs


def _signature(k) -> str:
    """The line that attaches a kernel's signature to it, as data.

    ``{"inputs": {name: trailing shape}, "outputs": {name: trailing shape}, "guarded": bool}``:
    what :mod:`rigidmotion._backend` needs to call the kernel. It is an attribute, not prose
    in the docstring, so that it survives ``python -OO`` and every Python's docstring layout.
    """
    def shapes(arrays):
        return "{" + ", ".join(f'"{a}": {tuple(arr.shape)!r}' for a, arr in arrays.items()) + "}"
    return (f'{k.name}.signature = {{"inputs": {shapes(k.inputs)}, '
            f'"outputs": {shapes(k.outputs)}, "guarded": {k.guard is not None}}}')


@dataclass
class _Kernel:
    name: str
    inputs: dict
    outputs: dict
    equations: str
    doc: str
    guard: object = None
    steps: dict = None


class GeneratedModule:
    """A generated kernel module under construction.

    Parameters
    ----------
    name : str
        Module name; the file is ``_generated/<name>.py``.
    notebook : str
        Path of the notebook that derives it, relative to the repository root.
    title : str
        One-line description for the module docstring.
    """

    def __init__(self, name: str, notebook: str, title: str):
        self.name = name
        self.notebook = notebook
        self.title = title
        self._kernels: list[_Kernel] = []

    def add(self, name: str, inputs: dict, outputs: dict, equations: str, doc: str,
            guard=None, steps=None) -> None:
        """Add a kernel.

        Parameters
        ----------
        name : str
            Kernel (function) name.
        inputs : dict of str to sympy Symbol, column Matrix or Matrix
            Argument name -> the symbols that stand for its components. A column vector of n
            symbols becomes an argument of shape ``(..., n)``, a matrix of symbols one of shape
            ``(..., n, m)``, a single symbol one of shape ``(...)``.
        outputs : dict of str to sympy expression, column Matrix or Matrix
            Output name -> derived expression(s), in the same layout convention.
        equations : str
            The equations of the notes the kernel implements, e.g. ``"(2.5)"``.
        doc : str
            One-sentence description.
        guard : sympy Boolean, optional
            Condition on the inputs under which the outputs are valid (see "Guarded kernels"
            above); ``sympy.true`` requires finite inputs only. A guarded kernel returns the
            number of items where it fails instead of its outputs.
        steps : dict of sympy Symbol to sympy expression, optional
            Named intermediate values (see "Steps" above), in the order they are computed.
            Each expression may use the inputs and earlier steps; the outputs and the guard
            may use every step. A step's name must be a Python identifier that is neither
            an input's local name nor of the form ``x<number>`` (the names of common
            subexpressions).
        """
        if any(k.name == name for k in self._kernels):
            raise ValueError(f"kernel {name!r} was added twice to module {self.name!r}")
        ins = {arg: _as_component_array(v) for arg, v in inputs.items()}
        outs = {arg: _as_component_array(v) for arg, v in outputs.items()}
        free = set().union(*(sympy.sympify(c).free_symbols for a in outs.values()
                             for _, c in _components(a)))
        if guard is not None:
            guard = sympy.sympify(guard)
            if not isinstance(guard, sympy.logic.boolalg.Boolean) or guard == sympy.false:
                raise TypeError(f"kernel {name!r}: guard must be a sympy condition, got {guard!r}")
            free |= guard.free_symbols
        known = set()
        for arr in ins.values():
            for _, sym in _components(arr):
                if not isinstance(sym, sympy.Symbol):
                    raise TypeError(f"input components of {name!r} must be symbols, got {sym!r}")
                known.add(sym)
        steps = dict(steps or {})
        taken = {local for arg, arr in ins.items() for local in _renaming_of(arg, arr)}
        for sym, expr in steps.items():
            if (not isinstance(sym, sympy.Symbol) or not sym.name.isidentifier()
                    or sym.name in taken or _CSE_NAME.match(sym.name) or sym in known
                    or sym.name.startswith("_")):
                raise ValueError(f"kernel {name!r}: step {sym!r} must be a new symbol whose name "
                                 "is an identifier, not an input's or x<number>")
            later = sympy.sympify(expr).free_symbols - known
            if later:
                raise ValueError(f"kernel {name!r}: step {sym} uses symbols that are neither "
                                 "inputs nor earlier steps: " + ", ".join(sorted(map(str, later))))
            known.add(sym)
            taken.add(sym.name)
        unknown = free - known
        if unknown:
            raise ValueError(
                f"kernel {name!r}: outputs use symbols that are not inputs: "
                + ", ".join(sorted(map(str, unknown)))
            )
        self._kernels.append(_Kernel(name, ins, outs, equations, doc, guard, steps))

    # -- printing -------------------------------------------------------------------------

    def _scalar_code(self, k: _Kernel):
        """Input renaming and the CSE'd expressions shared by both printed variants.

        Returns ``(inputs, replacements, slots, reduced)``: ``inputs`` lists
        ``(argument, index, local name)``; ``replacements`` and ``reduced`` are
        :func:`sympy.cse`'s output, and ``slots[j] = (output, index)`` says where
        ``reduced[j]`` goes.
        """
        # Rename each input component to <argument>_<index> so that the printed code does not
        # depend on how the notebook spelled its symbols.
        rename, inputs = _renaming(k)
        steps = k.steps or {}
        exprs = [sympy.sympify(e).xreplace(rename) for e in steps.values()]
        slots = []
        for arg, arr in k.outputs.items():
            for idx, comp in _components(arr):
                exprs.append(sympy.sympify(comp).xreplace(rename))
                slots.append((arg, idx))
        if k.guard is not None:
            exprs.append(k.guard.xreplace(rename))
        replacements, reduced = sympy.cse(exprs, symbols=sympy.numbered_symbols("x"))
        # Each step is assigned as soon as what it uses is: the order of sympy.cse, with the
        # steps' own values in between.
        pending = list(replacements) + list(zip(steps, reduced[:len(steps)], strict=True))
        names = {sym for sym, _ in pending}
        ordered, done = [], set()
        while pending:
            ready = next(j for j, (_, sub) in enumerate(pending)
                         if (sub.free_symbols & names) <= done)
            sym, sub = pending.pop(ready)
            ordered.append((sym, sub))
            done.add(sym)
        return inputs, ordered, slots, reduced[len(steps):]

    @staticmethod
    def _split_for_guard(replacements, guard):
        """Replacements the guard needs (in order) and the others, also in order."""
        needed = set(guard.free_symbols)
        for sym, sub in reversed(replacements):
            if sym in needed:
                needed |= sub.free_symbols
        first = [(sym, sub) for sym, sub in replacements if sym in needed]
        rest = [(sym, sub) for sym, sub in replacements if sym not in needed]
        return first, rest

    def _head(self, k: _Kernel, args) -> list[str]:
        shapes = "\n".join(
            [f"    {a} : array, shape {_trailing(arr.shape)}" for a, arr in k.inputs.items()]
            + [f"    out_{a} : array, shape {_trailing(arr.shape)}" for a, arr in k.outputs.items()]
        )
        guard = []
        if k.guard is not None:
            total = _finite_sum(k)
            everything = " + ".join(local for _, _, local in _renaming(k)[1])
            parts = ["the sum of the inputs is finite" if total == everything else
                     f"{total} is finite" if total else ""]
            if k.guard != sympy.true:
                text = str(k.guard.xreplace(_renaming(k)[0]))
                parts.append(text if len(text) <= 120 else "the condition ``_valid`` below")
            line = ", and ".join(p for p in parts if p)
            line += "." if k.guard == sympy.true else (
                "" if total else " (false for a NaN or an infinity in any input)")
            guard = ["", f"    Guard: {line}",
                     "    Returns the number of items where the guard fails (0: every output",
                     "    is written; otherwise the outputs are not valid)."]
        return [
            f"def {k.name}({', '.join(args)}):",
            f'    """{k.doc} Notes eq. {k.equations}.',
            "",
            shapes,
            *guard,
            '    """',
        ]

    def _kernel_source(self, k: _Kernel) -> str:
        printer = _ArrayPrinter({"fully_qualified_modules": True,
                                 "allow_unknown_functions": False})
        inputs, replacements, slots, reduced = self._scalar_code(k)
        lines = [f"    {local} = {_subscript(arg, idx)}" for arg, idx, local in inputs]
        ret = ", ".join("out_" + a for a in k.outputs)
        if k.guard is not None:
            guard, reduced = reduced[-1], reduced[:-1]
            first, replacements = self._split_for_guard(replacements, guard)
            # What the guard tests may overflow or be invalid (inf - inf) on exactly the items
            # it refuses; nothing computed here reaches an output.
            lines.append('    with numpy.errstate(over="ignore", invalid="ignore"):')
            for sym, sub in first:
                lines.append(f"        {sym} = {printer.doprint(sub)}")
            total = _finite_sum(k)
            finite = f"numpy.isfinite({total})"
            lines.append(f"        _valid = {finite}" if guard == sympy.true else
                         f"        _valid = {printer.doprint(guard)}" if not total else
                         f"        _valid = numpy.logical_and({finite}, {printer.doprint(guard)})")
            lines.append("    _failed = numpy.size(_valid) - numpy.count_nonzero(_valid)")
            lines.append("    if _failed:")
            lines.append("        return _failed")
            ret = "0"
        for sym, sub in replacements:
            lines.append(f"    {sym} = {printer.doprint(sub)}")
        for (arg, idx), expr in zip(slots, reduced, strict=True):
            lines.append(f"    {_subscript('out_' + arg, idx)} = {printer.doprint(expr)}")
        args = list(k.inputs) + ["out_" + a for a in k.outputs]
        return "\n".join(self._head(k, args) + lines + [f"    return {ret}", "",
                                                          _signature(k)]) + "\n"

    def _loop_kernel_source(self, k: _Kernel) -> str:
        """The scalar code of :meth:`_kernel_source` as a loop over the flattened batch."""
        printer = _LoopPrinter({"fully_qualified_modules": True,
                                "allow_unknown_functions": False})
        inputs, replacements, slots, reduced = self._scalar_code(k)
        # A scalar input's local (its own name) would shadow the array inside the loop: the
        # array argument of a batch of scalars is called <argument>_all instead.
        scalar = {arg for arg, arr in k.inputs.items() if arr.shape == ()}
        params = [a + "_all" if a in scalar else a for a in k.inputs]
        first = next(iter(k.outputs))
        lines = [f"    for _i in prange(out_{first}.shape[0]):"]
        ret = ", ".join("out_" + a for a in k.outputs)
        if k.guard is not None:
            lines.insert(0, "    _failed = 0")
            ret = "_failed"
        for arg, idx, local in inputs:
            name = arg + "_all" if arg in scalar else arg
            lines.append(f"        {local} = {_loop_subscript(name, idx)}")
        if k.guard is not None:
            guard, reduced = reduced[-1], reduced[:-1]
            first_part, replacements = self._split_for_guard(replacements, guard)
            for sym, sub in first_part:
                lines.extend(_loop_assignment(printer, sym, sub))
            total = _finite_sum(k)
            finite = f"math.isfinite({total})"
            lines.append(f"        if not {finite}:" if guard == sympy.true else
                         f"        if not {printer.doprint(guard)}:" if not total else
                         f"        if not ({finite} and {printer.doprint(guard)}):")
            lines.append("            _failed += 1")
            lines.append("            continue")
        for sym, sub in replacements:
            lines.extend(_loop_assignment(printer, sym, sub))
        for (arg, idx), expr in zip(slots, reduced, strict=True):
            lines.append(f"        {_loop_subscript('out_' + arg, idx)} = {printer.doprint(expr)}")
        args = params + ["out_" + a for a in k.outputs]
        return "\n".join(self._head(k, args) + lines + [f"    return {ret}"]) + "\n"

    def source(self) -> str:
        """The full text of the generated module."""
        header = _HEADER.format(notebook=self.notebook, command=REGENERATE_COMMAND,
                                title=self.title)
        body = "\n\n".join(self._kernel_source(k) for k in self._kernels)
        names = ", ".join(f'"{k.name}"' for k in self._kernels)
        return f"{header}\n__all__ = [{names}]\n\n\n{body}"

    def loop_source(self) -> str:
        """The full text of the loop variant of the module (compiled by numba if installed)."""
        header = _LOOP_HEADER.format(notebook=self.notebook, command=REGENERATE_COMMAND,
                                      title=self.title, name=self.name)
        body = "\n\n".join(self._loop_kernel_source(k) for k in self._kernels)
        names = ", ".join(f'"{k.name}"' for k in self._kernels)
        return f"{header}\n__all__ = [{names}]\n\n\n{body}"

    # -- writing or checking ----------------------------------------------------------------

    def path(self) -> pathlib.Path:
        return generated_dir() / f"{self.name}.py"

    def loop_path(self) -> pathlib.Path:
        return generated_dir() / "_loops" / f"{self.name}.py"

    def export(self) -> str:
        """Write the module (under ``make export``) or check it against the committed file.

        Both the numpy module and its loop variant (``_loops/<name>.py``) are written or
        checked. Returns a one-line status. Raises :class:`GeneratedCodeDrift` with a unified
        diff when a committed file differs from what the notebook derived.
        """
        rel = f"src/rigidmotion/_generated/{self.name}.py"
        files = [(self.path(), rel, self.source()),
                 (self.loop_path(), f"src/rigidmotion/_generated/_loops/{self.name}.py",
                  self.loop_source())]
        if os.environ.get("RIGIDMOTION_EXPORT") == "1":
            for path, _, new in files:
                old = path.read_text(encoding="utf-8") if path.exists() else ""
                if new != old:
                    path.parent.mkdir(parents=True, exist_ok=True)
                    if path.parent.name == "_loops" and not (path.parent / "__init__.py").exists():
                        (path.parent / "__init__.py").write_text("", encoding="utf-8")
                    path.write_text(new, encoding="utf-8")
            return f"{rel}: {len(self._kernels)} kernels written"
        for path, name, new in files:
            old = path.read_text(encoding="utf-8") if path.exists() else ""
            if new != old:
                diff = "".join(difflib.unified_diff(
                    old.splitlines(keepends=True), new.splitlines(keepends=True),
                    fromfile=f"{name} (committed)", tofile=f"{name} (derived in {self.notebook})"))
                raise GeneratedCodeDrift(
                    f"{name} differs from what {self.notebook} derives.\n"
                    "If the change to the derivation is intended, regenerate with "
                    f"`{REGENERATE_COMMAND}` and commit the result.\n{diff or '(file is missing)'}")
        return f"{rel}: {len(self._kernels)} kernels match the committed file"
