"""Turn expressions derived in the book's notebooks into numpy kernels and their loop twins.

This is the one place where the derivations meet the package. A notebook derives an
expression in sympy, hands it to a :class:`GeneratedModule` together with the symbols that
stand for the inputs, and ends with :meth:`GeneratedModule.export`. The exporter prints each
kernel three times from one shared description and writes (or checks) two modules and a
header: ``rigidmotion._generated.<name>``, functions that take numpy arrays with any leading
(batch) dimensions, ``rigidmotion._generated._loops.<name>``, the same kernels as loops
over a flattened batch, which :mod:`rigidmotion._backend` compiles with numba, and
``cpp/include/rigidmotion/<name>.hpp``, the same kernels as C++17 function templates over
Eigen types.

The package, in the order a kernel passes through it:

:mod:`~rigidmotion.codegen.kernel`
    What a kernel is: inputs, outputs, steps and guard, checked when it is added.
:mod:`~rigidmotion.codegen.lowering`
    What every target shares: input renaming, common subexpressions, the order of the
    steps, the guard's part and its finiteness sum (:func:`unfold` too).
:mod:`~rigidmotion.codegen.printing`
    What every target's printer shares: the order in which a sum is written.
:mod:`~rigidmotion.codegen.emit_numpy`, :mod:`~rigidmotion.codegen.emit_loop`
    One emitter per target, each a printer and a template over the lowered code; another
    target is one more such file.
:mod:`~rigidmotion.codegen.emit_cpp`
    The C++ target, one more such file: header-only function templates over Eigen types.
:mod:`~rigidmotion.codegen.text`
    Lines and blocks of generated source, and the formatter (ruff) that finishes them.
:mod:`~rigidmotion.codegen.module`
    :class:`GeneratedModule`, and its export: the drift check against the committed files,
    and the installation of the derived code into the live modules.

This package imports sympy, so ``import rigidmotion`` never imports it: only
``import rigidmotion.codegen`` does.
"""

from rigidmotion.codegen.lowering import unfold
from rigidmotion.codegen.module import (
    REGENERATE_COMMAND,
    GeneratedCodeDrift,
    GeneratedModule,
    generated_dir,
)

__all__ = ["GeneratedCodeDrift", "GeneratedModule", "REGENERATE_COMMAND", "generated_dir", "unfold"]
