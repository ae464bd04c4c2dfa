"""The C++ target: each kernel as a header-only C++17 function template over Eigen types.

From the same lowered scalar code as the numpy module and its loop twin
(:func:`~rigidmotion.codegen.lowering.lower`: the input renaming, the common subexpressions,
the order of the steps and the guard's part), :func:`module_source` prints the header
``cpp/include/rigidmotion/<name>.hpp``: one function template per kernel, in the namespace
``rigidmotion::generated`` (the C++ twin of ``rigidmotion._generated``), under the kernel's
name.

Types
-----
Every kernel is a template on its ``Scalar`` (``double``; ``float`` or ``long double`` where
the kernel allows it, see *Guards*). The shapes of its signature choose the types at the
boundary: an item of shape ``(n,)`` is an ``Eigen::Matrix<Scalar, n, 1>`` (a quaternion is a
4-vector ``[w, x, y, z]``, scalar first, as in the Python package), one of shape ``(n, m)``
an ``Eigen::Matrix<Scalar, n, m>`` (component ``[i, j]`` of the Python array is ``(i, j)``,
whatever Eigen's storage order), one of shape ``()`` a ``Scalar``. Inputs are passed by
``const`` reference (a scalar by value), outputs by reference, named ``out_<output>`` as in
Python. Every input component a kernel reads is loaded into a local before any output is
written, so an output may be the same object as an input (``quat_mul(p, q, q)``). Nothing is
allocated, nothing throws: every function is ``noexcept``. (None is ``constexpr``: the
functions of ``<cmath>`` are not, in C++17.)

Guards
------
A guarded kernel returns ``bool``: ``true`` when its guard holds and every output is
written, ``false`` when the guard refuses the item (a NaN or an infinity among the inputs,
or a value outside the range where the closed form is valid: a zero quaternion, say), and
then *no output is written*: the guard and what it needs are computed first, and the kernel
returns before anything else. The Python package's careful path for the refused items is not
printed; a caller decides what an invalid item means to it. An unguarded kernel returns
``void``.

The bounds that guards test are those of :mod:`rigidmotion.numerics`, chosen for
``double``, and so is the point where a choice switches from a closed form to its series: a
kernel that compares a value with a number other than 0 (in its guard or in a choice) asserts
at compile time (``static_assert``) that its ``Scalar`` has at least the range and the
precision of ``double``, so ``float`` fails to compile there with a message instead of
overflowing inside the guard's range or switching at the wrong point.

Printing
--------
Sums are written as every target writes them (:mod:`rigidmotion.codegen.printing`), the
positive terms first, so that C++ adds in the order of the loop kernels; a positive integer
power is a product (``x*x``, as numpy and numba compute ``x**2``), a reciprocal a division, a
square root ``std::sqrt``. (Compiled with g++ at ``-O2``, the kernels agree with the loops
compiled by numba bit for bit, and with the numpy kernels to two units in the last place.)
Piecewise expressions are nested conditional expressions (``c ? a : b``), conditions ``&&``
and ``||`` of comparisons (every operand a value already computed), functions those of
``<cmath>`` (``std::atan2``, ``std::sin``...). A rational is ``Scalar(1)/Scalar(2)``, a float
``Scalar(1e-280)`` (its shortest round trip); an integer stays an ``int``, which the
arithmetic it is in converts (a rational or an integer beyond 2**53 is the nearest double,
see :class:`_CppPrinter`). The lines are wrapped at the repository's line length by
:func:`wrap` (between tokens; no formatter is needed to regenerate the headers, so the drift
check does not depend on a tool's version).
"""

from __future__ import annotations

import re
import textwrap

import sympy
from sympy.printing.cxx import CXX17CodePrinter
from sympy.printing.precedence import precedence

from rigidmotion.codegen import text
from rigidmotion.codegen.kernel import _Kernel, components
from rigidmotion.codegen.lowering import doc_paragraphs, finite_sum, lower, renaming
from rigidmotion.codegen.printing import SignedSums

#: The comment that opens a generated header (then the title and :data:`ABOUT`).
COMMENT = [
    "Generated from {notebook} by rigidmotion.codegen — do not edit.",
    "Regenerate with `{command}` after changing the notebook.",
]
#: What every header says of its kernels (wrapped).
ABOUT = (
    "The kernels of rigidmotion._generated.{name}, derived in {notebook}, printed from the same "
    "common-subexpression-eliminated scalar expressions, as function templates on the scalar "
    "type in the namespace rigidmotion::generated. A vector item is an Eigen::Matrix<Scalar, n, "
    "1> (a quaternion [w, x, y, z], scalar first), a matrix item an Eigen::Matrix<Scalar, n, m>; "
    "outputs are written through the references out_<name>, and may be the same objects as "
    "inputs. A guarded kernel returns true when every output is written, and false, writing "
    "nothing, when its guard refuses the item (non-finite input, or outside the range where the "
    "closed form is valid); its bounds are those of rigidmotion.numerics, for double."
)
#: The namespace of the generated kernels.
NAMESPACE = "rigidmotion::generated"
#: The largest integer below which every integer is a double, 2**53.
EXACT_INTEGER = 2**53
#: One level of indentation in a header.
INDENT = "  "
#: Words that a local name of a kernel must not be (C++ keywords and the template parameter).
RESERVED = frozenset("""alignas alignof and and_eq asm auto bitand bitor bool break case catch
char char16_t char32_t class compl const constexpr const_cast continue decltype default delete
do double dynamic_cast else enum explicit export extern false float for friend goto if inline
int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private protected
public register reinterpret_cast return short signed sizeof static static_assert static_cast
struct switch template this thread_local throw true try typedef typeid typename union unsigned
using virtual void volatile wchar_t while xor xor_eq Scalar Eigen std""".split())


class _CppPrinter(SignedSums, CXX17CodePrinter):
    """sympy's C++17 printer with numbers as ``Scalar``, powers as products, Piecewise as
    conditional expressions on one line and sums as every target prints them."""

    def __init__(self):
        super().__init__({"math_macros": {}, "allow_unknown_functions": False})

    # An integer or a rational whose integers a double holds exactly is printed with them: a
    # rational's quotient is then rounded once, in Scalar. Larger ones (the coefficients of a
    # series: 1/802857662698291200000) overflow C++'s integer literals; they are printed as
    # the double nearest to them, Python's ``p/q`` (rounded once), as the numpy kernels have.
    def _print_Integer(self, expr):
        return str(expr.p) if abs(expr.p) <= EXACT_INTEGER else f"Scalar({float(expr.p)!r})"

    def _print_Rational(self, expr):
        if abs(expr.p) <= EXACT_INTEGER and expr.q <= EXACT_INTEGER:
            return f"Scalar({expr.p})/Scalar({expr.q})"   # parenthesised by its precedence
        return f"Scalar({expr.p / expr.q!r})"

    def _print_Float(self, expr):
        return f"Scalar({float(expr)!r})"

    def _print_NaN(self, expr):
        return "std::numeric_limits<Scalar>::quiet_NaN()"

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.base, expr.exp
        operand = self.parenthesize(base, precedence(expr))
        if exp.is_Integer and 0 < exp <= 4:
            return "(" + "*".join([operand] * int(exp)) + ")"
        if exp == -1:
            return f"(1/{operand})"
        if exp.is_Integer and -4 <= exp < 0:
            return "(1/(" + "*".join([operand] * int(-exp)) + "))"
        if exp == sympy.S.Half:
            return f"std::sqrt({self._print(base)})"
        if exp == -sympy.S.Half:
            return f"(1/std::sqrt({self._print(base)}))"
        return f"std::pow({self._print(base)}, {self._print(exp)})"

    def _print_Piecewise(self, expr):
        *pairs, (last, cond) = expr.args
        out = (self._print(last) if cond == sympy.true else
               f"({self._print(cond)} ? {self._print(last)} : "
               f"{self._print_NaN(sympy.nan)})")
        for value, condition in reversed(pairs):
            out = f"({self._print(condition)} ? {self._print(value)} : {out})"
        return out

    def _print_And(self, expr):
        return "(" + " && ".join(self._print(a) for a in expr.args) + ")"

    def _print_Or(self, expr):
        return "(" + " || ".join(self._print(a) for a in expr.args) + ")"

    def _print_Not(self, expr):
        return "!(" + self._print(expr.args[0]) + ")"

    def _print_Relational(self, expr):
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_BooleanTrue(self, expr):
        return "true"

    def _print_BooleanFalse(self, expr):
        return "false"

    def _print_sinc(self, expr):
        arg = self._print(expr.args[0])
        return f"(({arg}) != 0 ? std::sin({arg})/({arg}) : Scalar(1))"


def wrap(line: str, width: int = text.LINE_LENGTH, hanging: int = 4) -> list[str]:
    """``line`` broken between tokens into lines of at most ``width`` columns if it can be,
    the continuation lines indented ``hanging`` more than the first.

    Printed C++ has a space only between tokens (a binary operator of a sum or a comparison
    has one on each side), so it may be broken at any space: each line takes as many pieces as
    fit, and a continuation line starts with the operator that joins it or the argument after
    a comma. A piece that does not fit on a line of its own (a long product of calls, which
    has no space) is broken after its ``*`` and ``/`` too, also between tokens.
    """
    if len(line) <= width:
        return [line]
    lead = len(line) - len(line.lstrip(" "))
    prefix, cont = " " * lead, " " * (lead + hanging)
    pieces = []                           # (separator before the piece, piece)
    for word in line[lead:].split(" "):
        if len(cont) + len(word) <= width:
            pieces.append((" ", word))
            continue
        parts = re.split(r"(?<=[*/])", word)
        pieces += [(" " if n == 0 else "", part) for n, part in enumerate(parts) if part]
    lines, current = [], prefix + pieces[0][1]
    for sep, piece in pieces[1:]:
        if len(current) + len(sep) + len(piece) <= width:
            current += sep + piece
            continue
        lines.append(current)
        current = cont + piece
    lines.append(current)
    return lines


def _fill(opening: str, items, closing: str) -> list[str]:
    """``opening``, the ``items`` joined by commas and ``closing``, as many items on a line as
    fit in the line length, the continuation lines indented by four columns."""
    lines, current = [], opening
    for n, item in enumerate(items):
        piece = item + ("," if n < len(items) - 1 else closing)
        if current not in (opening, "    ") and len(current) + 1 + len(piece) > text.LINE_LENGTH:
            lines.append(current)
            current = "    "
        current += ("" if current in (opening, "    ") else " ") + piece
    return [*lines, current]


def _comment(paragraphs, indent: str = "") -> list[str]:
    """``// `` comment lines of ``paragraphs`` (lists of lines), wrapped, blank-separated."""
    out = []
    for paragraph in paragraphs:
        if out:
            out.append(indent + "//")
        for line in paragraph:
            out += [indent + "// " + w for w in textwrap.wrap(
                line, text.LINE_LENGTH - len(indent) - 3, break_long_words=False,
                break_on_hyphens=False)]
    return out


def _type(shape) -> str:
    if shape == ():
        return "Scalar"
    rows, cols = (shape[0], 1) if len(shape) == 1 else shape
    return f"Eigen::Matrix<Scalar, {rows}, {cols}>"


def _element(name: str, idx) -> str:
    return name if idx == () else f"{name}({', '.join(map(str, idx))})"


def _for_double(k: _Kernel) -> bool:
    """Whether the kernel compares a value with a number other than 0: a guard's bound, or the
    switch point of a choice (from a closed form to its series, say), chosen for a double's
    range and rounding."""
    exprs = [sympy.sympify(e) for e in (k.steps or {}).values()]
    exprs += [sympy.sympify(c) for arr in k.outputs.values() for _, c in components(arr)]
    if k.guard is not None and k.guard != sympy.true:
        exprs.append(k.guard)
    # a relation ``a < b`` with a number in ``a - b`` (``n_sq - 1e-280``), not one of signs or
    # of two values (``x < 0``, ``a - b < 0``, ``x <= y``)
    return any(not sympy.expand(rel.lhs - rel.rhs).as_coeff_Add()[0].is_zero
               for e in exprs for rel in e.atoms(sympy.core.relational.Relational))


def _doc(k: _Kernel) -> list[list[str]]:
    """The comment of a kernel: its summary, its arguments, and what its guard returns."""
    summary = doc_paragraphs(k)[0]
    args = ([f"{a} : {_type(arr.shape)}" for a, arr in k.inputs.items()]
            + [f"out_{a} : {_type(arr.shape)}" for a, arr in k.outputs.items()])
    paragraphs = [summary, args]
    if k.guard is not None:
        _, inputs = renaming(k)
        total = finite_sum(k)
        everything = " + ".join(local for _, _, local in inputs)
        finite = ("the sum of the inputs is finite" if total == everything else
                  f"{total} is finite" if total else "")
        parts = [finite] if finite else []
        if k.guard != sympy.true:
            parts.append("the bounds tested first hold")
        paragraphs.append(["Guard: " + ", and ".join(parts) + ". Returns false where the guard "
                           "fails (no output is written), true when every output is written."])
    return paragraphs


def _check_names(k: _Kernel, low) -> None:
    names = ([local for _, _, local in low.inputs] + list(k.inputs)
             + ["out_" + a for a in k.outputs]
             + [str(sym) for sym, _ in low.guard_steps + low.steps])
    bad = sorted({n for n in names if n in RESERVED or n.startswith("_")})
    if bad:
        raise ValueError(f"kernel {k.name!r}: names that C++ reserves: {', '.join(bad)}")


def kernel_lines(k: _Kernel) -> list[str]:
    """The definition of one kernel as a C++ function template."""
    printer = _CppPrinter()
    low = lower(k)
    _check_names(k, low)

    def assign(pairs):
        out = []
        for sym, sub in pairs:
            kind = "bool" if isinstance(sub, sympy.logic.boolalg.Boolean) else "Scalar"
            out.append(f"const {kind} {sym} = {printer.doprint(sub)};")
        return out

    read = {arg for arg, _, _ in low.inputs}
    params = []
    for arg, arr in k.inputs.items():
        name = arg if arg in read else f"/*{arg}*/"
        params.append(f"const Scalar {name}" if arr.shape == () else
                      f"const {_type(arr.shape)}& {name}")
    params += [f"{_type(arr.shape)}& out_{a}" for a, arr in k.outputs.items()]
    result = "bool" if k.guard is not None else "void"
    inputs = [f"const Scalar {local} = {_element(arg, idx)};"
              for arg, idx, local in low.inputs if idx != ()]
    guard = []
    if k.guard is not None:
        finite = f"std::isfinite({low.finite})"
        valid = (finite if low.guard == sympy.true else
                 printer.doprint(low.guard) if not low.finite else
                 f"{finite} && {printer.doprint(low.guard)}")
        guard = [*assign(low.guard_steps), f"if (!({valid})) {{", INDENT + "return false;", "}"]
    outputs = [f"{_element('out_' + arg, idx)} = {printer.doprint(expr)};"
               for arg, idx, expr in low.outputs]
    static = []
    if _for_double(k):
        static = ["static_assert(std::numeric_limits<Scalar>::digits >= "
                  "std::numeric_limits<double>::digits &&",
                  INDENT * 2 + "std::numeric_limits<Scalar>::max_exponent >= "
                  "std::numeric_limits<double>::max_exponent &&",
                  INDENT * 2 + "std::numeric_limits<Scalar>::min_exponent <= "
                  "std::numeric_limits<double>::min_exponent,",
                  INDENT * 2 + f'"{k.name}: its bounds are for double or wider");']
    steps = "steps and common subexpressions" if low.named_steps else "common subexpressions"
    body = [*static,
            *_section("inputs", inputs),
            *_section("guard", guard),
            *_section(steps, assign(low.steps)),
            *_section("outputs", outputs)]
    if k.guard is not None:
        body.append("return true;")
    head = _fill(f"{result} {k.name}(", params, ") noexcept {")
    lines = [*_comment(_doc(k)), "template <typename Scalar>", *head]
    for line in body:
        lines += wrap(INDENT + line)
    return [*lines, "}"]


def _section(title: str, lines) -> list[str]:
    lines = list(lines)
    return [f"// {title}", *lines] if lines else []


def module_source(name: str, notebook: str, title: str, kernels, command: str) -> str:
    """The text of the header ``cpp/include/rigidmotion/<name>.hpp``."""
    body = []
    for k in kernels:
        body += ["", *kernel_lines(k)]
    code = "\n".join(body)
    guard = "RIGIDMOTION_" + re.sub(r"\W", "_", name).upper() + "_HPP"
    includes = ["#include <cmath>"]
    if "std::numeric_limits" in code:
        includes.append("#include <limits>")
    fields = dict(notebook=notebook, command=command, name=name)
    lines = [
        *_comment([[line.format(**fields) for line in COMMENT], [title],
                   [ABOUT.format(**fields)]]),
        f"#ifndef {guard}",
        f"#define {guard}",
        "",
        *includes,
        "",
        "#include <Eigen/Core>",
        "",
        f"namespace {NAMESPACE} {{",
        *body,
        "",
        f"}}  // namespace {NAMESPACE}",
        "",
        f"#endif  // {guard}",
    ]
    return text.check_width("\n".join(lines) + "\n", f"cpp/include/rigidmotion/{name}.hpp")
