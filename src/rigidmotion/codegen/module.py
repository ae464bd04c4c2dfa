"""A generated module under construction, and its export: written, checked, installed.

A notebook collects its kernels in a :class:`GeneratedModule` and ends with
:meth:`GeneratedModule.export`, which does three things:

Drift check
-----------
``export()`` does not write by default. It compares the source it would write with the file
committed in ``src/rigidmotion/_generated/`` and raises :class:`GeneratedCodeDrift` with a
unified diff if they differ, so a notebook whose derivation has changed fails under the
test suite (nbval) instead of passing silently. With the environment variable
``RIGIDMOTION_EXPORT=1`` (``make export``) it writes the files instead. Both the numpy
module and its loop variant (``_loops/<name>.py``) are written or checked.

The C++ header of the module (``cpp/include/rigidmotion/<name>.hpp``,
:mod:`rigidmotion.codegen.emit_cpp`) is written or checked in the same way, after the two
Python files; it is not installed into anything.

``RIGIDMOTION_GENERATED_DIR`` points the exporter at another directory (and the C++ header at
its subdirectory ``cpp``); the test suite uses it to check the drift check itself on a copy of
the generated files.

Installation
------------
After writing or checking, ``export()`` installs the derived code into the live modules:
``rigidmotion._generated._loops.<name>`` and then ``rigidmotion._generated.<name>``, each if
it is already imported (in :data:`sys.modules`), get the kernels they defined removed and
the new source executed into their namespace. Every public function of the package calls
its kernel through the module object (``_gen.<kernel>``) at call time, so from then on the
package runs exactly the code the notebook has just derived, in write mode as in check
mode. A notebook may therefore export first and test the package afterwards, in one run.
A module not imported yet needs nothing: importing it reads the file, which now holds the
same text.

The status line that ``export()`` returns is the same in both modes,
``src/rigidmotion/_generated/<name>.py: <n> kernels, as derived here``, so the stored output
of a notebook does not depend on the mode it last ran in.

Signature
---------
Each kernel of the numpy module carries its contract as data, attributes assigned beside
its definition: ``kernel.signature = {"inputs": {"q": (4,)}, "outputs": {"R": (3, 3)},
"guarded": True}`` gives every argument's trailing (per-item) shape, in the order of the
function's parameters, and whether a guard makes it return the number of refused items;
``kernel.loop`` is its twin in the loop variant. :mod:`rigidmotion._backend` reads only
these, never the docstring, which ``python -OO`` strips and Python 3.13 dedents.
"""

from __future__ import annotations

import difflib
import os
import pathlib
import sys

from rigidmotion.codegen import emit_cpp, emit_loop, emit_numpy
from rigidmotion.codegen.kernel import _Kernel, make_kernel

#: The one command that regenerates every generated module from its notebook.
REGENERATE_COMMAND = "make export"
#: The package of the generated modules (and, under it, ``_loops`` of their loop variants).
PACKAGE = "rigidmotion._generated"


class GeneratedCodeDrift(AssertionError):
    """The committed generated file differs from what the notebook derives."""


def generated_dir() -> pathlib.Path:
    """Directory that holds the generated modules (overridable for tests)."""
    override = os.environ.get("RIGIDMOTION_GENERATED_DIR")
    if override:
        return pathlib.Path(override)
    return pathlib.Path(__file__).resolve().parents[1] / "_generated"


def cpp_dir() -> pathlib.Path:
    """Directory that holds the generated C++ headers (``<generated_dir>/cpp`` under an
    override of :func:`generated_dir`, so that a test's export stays in its directory)."""
    override = os.environ.get("RIGIDMOTION_GENERATED_DIR")
    if override:
        return pathlib.Path(override) / "cpp"
    return pathlib.Path(__file__).resolve().parents[3] / "cpp" / "include" / "rigidmotion"


def install(module_name: str, source: str, path) -> bool:
    """Execute ``source`` into the live module ``module_name``, if it is imported.

    The names of the module's ``__all__`` (the kernels it defined) are removed first, so
    that a kernel the derivation no longer has does not survive. The code is compiled with
    the file's ``path``, whose text it is, so that tracebacks, :mod:`inspect` and numba's
    cache find it. Returns whether the module was live.
    """
    module = sys.modules.get(module_name)
    if module is None:
        return False
    namespace = module.__dict__
    for name in namespace.get("__all__", ()):
        namespace.pop(name, None)
    exec(compile(source, str(path), "exec"), namespace)
    return True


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
            The equations the kernel implements, comma-separated: the notes' numbers
            (``"(2.5)"``) and the labels of the book's own (``"(so3-jl)"``); the kernel's
            documentation cites them as "Notes eq." and "Book eq." (``lowering.cited``).
        doc : str
            One-sentence description.
        guard : sympy Boolean, optional
            Condition on the inputs under which the outputs are valid (see
            :mod:`rigidmotion.codegen.lowering`); ``sympy.true`` requires finite inputs
            only. A guarded kernel returns the number of items where it fails instead of its
            outputs.
        steps : dict of sympy Symbol to sympy expression, optional
            Named intermediate values (see :mod:`rigidmotion.codegen.kernel`), in the order
            they are computed. Each expression may use the inputs and earlier steps; the
            outputs and the guard may use every step. A step's name must be a Python
            identifier that is neither an input's local name nor of the form ``x<number>``
            (the names of common subexpressions).
        """
        if any(k.name == name for k in self._kernels):
            raise ValueError(f"kernel {name!r} was added twice to module {self.name!r}")
        self._kernels.append(make_kernel(name, inputs, outputs, equations, doc, guard, steps))

    # -- printing -------------------------------------------------------------------------

    def source(self) -> str:
        """The full text of the generated numpy module."""
        return emit_numpy.module_source(self.name, self.notebook, self.title, self._kernels,
                                        REGENERATE_COMMAND)

    def loop_source(self) -> str:
        """The full text of the loop variant of the module (compiled by numba if installed)."""
        return emit_loop.module_source(self.name, self.notebook, self.title, self._kernels,
                                       REGENERATE_COMMAND)

    def cpp_source(self) -> str:
        """The full text of the C++ header of the module."""
        return emit_cpp.module_source(self.name, self.notebook, self.title, self._kernels,
                                      REGENERATE_COMMAND)

    # -- writing or checking, then installing -----------------------------------------------

    def path(self) -> pathlib.Path:
        return generated_dir() / f"{self.name}.py"

    def loop_path(self) -> pathlib.Path:
        return generated_dir() / "_loops" / f"{self.name}.py"

    def cpp_path(self) -> pathlib.Path:
        return cpp_dir() / f"{self.name}.hpp"

    def export(self) -> str:
        """Write the module (under ``make export``) or check it, then install it.

        The numpy module, its loop variant (``_loops/<name>.py``) and the C++ header
        (``cpp/include/rigidmotion/<name>.hpp``) are written, with
        ``RIGIDMOTION_EXPORT=1``, or else checked against the committed files; either way
        they are then installed into the live modules (see "Installation" in
        :mod:`rigidmotion.codegen.module`), so the package runs what the notebook derived.
        Returns a one-line status, the same in both modes. Raises
        :class:`GeneratedCodeDrift` with a unified diff when a committed file differs from
        what the notebook derived (nothing is installed then).
        """
        rel = f"src/rigidmotion/_generated/{self.name}.py"
        loops = f"{PACKAGE}._loops.{self.name}"
        # The loop variant first: the numpy module imports it (``kernel.loop``).
        files = [(self.loop_path(), f"src/rigidmotion/_generated/_loops/{self.name}.py",
                  self.loop_source(), loops),
                 (self.path(), rel, self.source(), f"{PACKAGE}.{self.name}"),
                 (self.cpp_path(), f"cpp/include/rigidmotion/{self.name}.hpp",
                  self.cpp_source(), None)]
        if os.environ.get("RIGIDMOTION_EXPORT") == "1":
            for path, _, new, _ in files:
                old = path.read_text(encoding="utf-8") if path.exists() else ""
                if new != old:
                    path.parent.mkdir(parents=True, exist_ok=True)
                    if path.parent.name == "_loops" and not (path.parent / "__init__.py").exists():
                        (path.parent / "__init__.py").write_text("", encoding="utf-8")
                    path.write_text(new, encoding="utf-8")
        else:
            for path, name, new, _ in files:
                old = path.read_text(encoding="utf-8") if path.exists() else ""
                if new != old:
                    diff = "".join(difflib.unified_diff(
                        old.splitlines(keepends=True), new.splitlines(keepends=True),
                        fromfile=f"{name} (committed)",
                        tofile=f"{name} (derived in {self.notebook})"))
                    raise GeneratedCodeDrift(
                        f"{name} differs from what {self.notebook} derives.\n"
                        "If the change to the derivation is intended, regenerate with "
                        f"`{REGENERATE_COMMAND}` and commit the result.\n"
                        f"{diff or '(file is missing)'}")
        for path, _, new, module_name in files:
            if module_name is not None:
                install(module_name, new, path)
        return f"{rel}: {len(self._kernels)} kernels, as derived here"
