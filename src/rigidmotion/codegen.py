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

This module imports sympy, so ``import rigidmotion`` never imports it: only
``import rigidmotion.codegen`` does.
"""

from __future__ import annotations

import difflib
import os
import pathlib
from dataclasses import dataclass

import sympy
from sympy.printing.numpy import NumPyPrinter

__all__ = ["GeneratedCodeDrift", "GeneratedModule", "REGENERATE_COMMAND", "generated_dir"]

#: The one command that regenerates every generated module from its notebook.
REGENERATE_COMMAND = "make export"

_HEADER = '''\
# Generated from {notebook} by rigidmotion.codegen -- do not edit.
# Regenerate with `{command}` after changing the notebook.
"""{title}

Kernels derived in {notebook}. Each takes float arrays whose trailing
dimensions are given in its docstring and whose leading dimensions broadcast,
writes every output component into the preallocated ``out`` arrays, and returns
them. The public, validated functions that call these kernels live in the
modules of :mod:`rigidmotion`.
"""

import numpy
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


def _trailing(shape) -> str:
    return "(...)" if shape == () else "(..., " + ", ".join(str(n) for n in shape) + ")"


def _subscript(name: str, idx) -> str:
    return name + "[...]" if idx == () else name + "[..., " + ", ".join(map(str, idx)) + "]"


@dataclass
class _Kernel:
    name: str
    inputs: dict
    outputs: dict
    equations: str
    doc: str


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

    def add(self, name: str, inputs: dict, outputs: dict, equations: str, doc: str) -> None:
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
        """
        if any(k.name == name for k in self._kernels):
            raise ValueError(f"kernel {name!r} was added twice to module {self.name!r}")
        ins = {arg: _as_component_array(v) for arg, v in inputs.items()}
        outs = {arg: _as_component_array(v) for arg, v in outputs.items()}
        free = set().union(*(sympy.sympify(c).free_symbols for a in outs.values()
                             for _, c in _components(a)))
        known = set()
        for arr in ins.values():
            for _, sym in _components(arr):
                if not isinstance(sym, sympy.Symbol):
                    raise TypeError(f"input components of {name!r} must be symbols, got {sym!r}")
                known.add(sym)
        unknown = free - known
        if unknown:
            raise ValueError(
                f"kernel {name!r}: outputs use symbols that are not inputs: "
                + ", ".join(sorted(map(str, unknown)))
            )
        self._kernels.append(_Kernel(name, ins, outs, equations, doc))

    # -- printing -------------------------------------------------------------------------

    def _kernel_source(self, k: _Kernel) -> str:
        printer = NumPyPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})
        # Rename each input component to <argument>_<index> so that the printed code does not
        # depend on how the notebook spelled its symbols.
        rename = {}
        lines = []
        for arg, arr in k.inputs.items():
            for idx, sym in _components(arr):
                local = arg if idx == () else arg + "_" + "".join(map(str, idx))
                rename[sym] = sympy.Symbol(local, real=True)
                lines.append(f"    {local} = {_subscript(arg, idx)}")
        exprs, slots = [], []
        for arg, arr in k.outputs.items():
            for idx, comp in _components(arr):
                exprs.append(sympy.sympify(comp).xreplace(rename))
                slots.append((arg, idx))
        replacements, reduced = sympy.cse(exprs, symbols=sympy.numbered_symbols("x"))
        for sym, sub in replacements:
            lines.append(f"    {sym} = {printer.doprint(sub)}")
        for (arg, idx), expr in zip(slots, reduced, strict=True):
            lines.append(f"    {_subscript('out_' + arg, idx)} = {printer.doprint(expr)}")
        args = list(k.inputs) + ["out_" + a for a in k.outputs]
        shapes = "\n".join(
            [f"    {a} : array, shape {_trailing(arr.shape)}" for a, arr in k.inputs.items()]
            + [f"    out_{a} : array, shape {_trailing(arr.shape)}" for a, arr in k.outputs.items()]
        )
        ret = ", ".join("out_" + a for a in k.outputs)
        head = [
            f"def {k.name}({', '.join(args)}):",
            f'    """{k.doc} Notes eq. {k.equations}.',
            "",
            shapes,
            '    """',
        ]
        return "\n".join(head + lines + [f"    return {ret}"]) + "\n"

    def source(self) -> str:
        """The full text of the generated module."""
        header = _HEADER.format(notebook=self.notebook, command=REGENERATE_COMMAND,
                                title=self.title)
        body = "\n\n".join(self._kernel_source(k) for k in self._kernels)
        names = ", ".join(f'"{k.name}"' for k in self._kernels)
        return f"{header}\n__all__ = [{names}]\n\n\n{body}"

    # -- writing or checking ----------------------------------------------------------------

    def path(self) -> pathlib.Path:
        return generated_dir() / f"{self.name}.py"

    def export(self) -> str:
        """Write the module (under ``make export``) or check it against the committed file.

        Returns a one-line status. Raises :class:`GeneratedCodeDrift` with a unified diff
        when the committed file differs from what the notebook derived.
        """
        new = self.source()
        path = self.path()
        old = path.read_text(encoding="utf-8") if path.exists() else ""
        rel = f"src/rigidmotion/_generated/{self.name}.py"
        if os.environ.get("RIGIDMOTION_EXPORT") == "1":
            if new != old:
                path.write_text(new, encoding="utf-8")
            return f"{rel}: {len(self._kernels)} kernels written"
        if new != old:
            diff = "".join(difflib.unified_diff(
                old.splitlines(keepends=True), new.splitlines(keepends=True),
                fromfile=f"{rel} (committed)", tofile=f"{rel} (derived in {self.notebook})"))
            raise GeneratedCodeDrift(
                f"{rel} differs from what {self.notebook} derives.\n"
                "If the change to the derivation is intended, regenerate with "
                f"`{REGENERATE_COMMAND}` and commit the result.\n{diff or '(file is missing)'}")
        return f"{rel}: {len(self._kernels)} kernels match the committed file"
