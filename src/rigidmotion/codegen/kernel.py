"""What a kernel is: its inputs, outputs, steps and guard, checked when it is added.

A kernel is a record (:class:`_Kernel`) of what a notebook derived: the symbols that stand
for each input's components, the expressions of each output, and optionally *steps* and a
*guard*. :func:`make_kernel` checks that record as :meth:`GeneratedModule.add
<rigidmotion.codegen.GeneratedModule.add>` receives it, before anything is printed: every
symbol an output, a step or the guard uses is an input or an earlier step.

Layout
------
An input or output is a sympy scalar, a column vector (an n x 1 Matrix) or a matrix. A
column vector becomes an argument of shape ``(..., n)``, matching numpy's layout of a batch
of vectors; a matrix one of shape ``(..., n, m)``; a scalar one of shape ``(...)``.

Steps
-----
A kernel may name intermediate values, *steps*: ``steps={n_0: expr_0, n_1: expr_1}``, each
computed once, in order, before the outputs, and used by later steps, the outputs and the
guard through its symbol. This keeps a value that the derivation chose once (a column picked
by a Piecewise, say) a single value in the printed code: sympy folds a power or a sum of a
Piecewise into its branches, and its common-subexpression elimination cannot undo that. The
expression of a kernel is that of its outputs with the steps substituted back
(:func:`rigidmotion.codegen.unfold`).

Guards
------
A kernel may carry a *guard*: a condition on its inputs (a sympy Boolean, e.g. that a
squared norm lies in a range where dividing by it can neither overflow nor lose digits)
under which its closed form is valid; ``sympy.true`` requires finite inputs only. A guarded
kernel returns the number of items it refused instead of its outputs. How a guard is
printed is described in :mod:`rigidmotion.codegen.lowering`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy

#: The names sympy's common-subexpression elimination gives (``x0``, ``x1``, ...).
CSE_NAME = re.compile(r"^x\d+$")


@dataclass
class _Kernel:
    """One kernel as derived: arrays of input symbols and of output expressions."""

    name: str
    inputs: dict
    outputs: dict
    equations: str
    doc: str
    guard: object = None
    steps: dict = None


def as_component_array(value) -> sympy.Array:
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


def components(array: sympy.Array):
    """Pairs (index tuple, component) in row-major order."""
    if array.shape == ():
        return [((), array[()])]
    indices = [()]
    for n in array.shape:
        indices = [idx + (i,) for idx in indices for i in range(n)]
    return [(idx, array[idx]) for idx in indices]


def local_names(arg, arr) -> list[str]:
    """The local names of the components of the input ``arg``: ``<argument>_<index>``."""
    return [arg if idx == () else arg + "_" + "".join(map(str, idx)) for idx, _ in components(arr)]


def make_kernel(name, inputs, outputs, equations, doc, guard=None, steps=None) -> _Kernel:
    """The checked record of a kernel (the parameters of :meth:`GeneratedModule.add`).

    Raises TypeError for an input component that is not a symbol or a guard that is not a
    condition, and ValueError for a step that is not a new symbol or uses a later one, and
    for an output or a guard that uses a symbol that is neither an input nor a step.
    """
    ins = {arg: as_component_array(v) for arg, v in inputs.items()}
    outs = {arg: as_component_array(v) for arg, v in outputs.items()}
    free = set().union(*(sympy.sympify(c).free_symbols for a in outs.values()
                         for _, c in components(a)))
    if guard is not None:
        guard = sympy.sympify(guard)
        if not isinstance(guard, sympy.logic.boolalg.Boolean) or guard == sympy.false:
            raise TypeError(f"kernel {name!r}: guard must be a sympy condition, got {guard!r}")
        free |= guard.free_symbols
    known = set()
    for arr in ins.values():
        for _, sym in components(arr):
            if not isinstance(sym, sympy.Symbol):
                raise TypeError(f"input components of {name!r} must be symbols, got {sym!r}")
            known.add(sym)
    steps = dict(steps or {})
    taken = {local for arg, arr in ins.items() for local in local_names(arg, arr)}
    for sym, expr in steps.items():
        if (not isinstance(sym, sympy.Symbol) or not sym.name.isidentifier()
                or sym.name in taken or CSE_NAME.match(sym.name) or sym in known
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
    return _Kernel(name, ins, outs, equations, doc, guard, steps)
