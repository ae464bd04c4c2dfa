"""The C++ headers compute what the Python package computes, on both of its paths.

Every kernel of ``rigidmotion._generated`` has a C++ twin in ``cpp/include/rigidmotion/``,
printed from the same lowered expressions (:mod:`rigidmotion.codegen.emit_cpp`). Here the CMake
project of ``cpp/`` is built into a temporary directory with its test program
(``cpp/tests/evaluate.cpp``, ``-Wall -Wextra -Werror -O2``), whose dispatch table is written
from the kernels' signatures; the program evaluates every kernel on random items and on the
hard cases of the benchmark (half turns, tiny angles, signs of zero, zero, huge and non-finite
values), and its results are compared with the numpy kernels and with their loop twins
(compiled by numba when it is installed, else run as Python): the same items refused by a
guard, and the same outputs to a few units in the last place. A consumer project that finds
the installed package with ``find_package(rigidmotion)`` must compile too.

Nothing here is skipped: without a C++ compiler, CMake or Eigen the tests fail and say what
to install (``make cpp-deps``).
"""

from __future__ import annotations

import importlib
import importlib.util
import math
import pathlib
import pkgutil
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

import rigidmotion._generated as generated
from rigidmotion import _backend

ROOT = pathlib.Path(__file__).resolve().parents[1]
CPP = ROOT / "cpp"
HAVE_NUMBA = importlib.util.find_spec("numba") is not None
#: What the C++ tests need, and the command that installs it.
NEEDS = ("the C++ tests need a C++17 compiler (g++), CMake and Debian's libeigen3-dev: "
         "`make cpp-deps` installs them")
#: Items of each random case.
RANDOM_ITEMS = 200
#: Tolerance, in units of the double's epsilon, relative to the largest output component of
#: the item (and at least 1): libm's and numpy's sin, cos, atan2 and sqrt may differ by an
#: ulp, and the numpy kernels add some sums in another order than the loops. (Measured with
#: g++ 12 on x86-64: the compiled loops agree bit for bit, numpy within 1.8.)
ULPS = 4

pytestmark = pytest.mark.slow

#: The functions of ``cpp/include/rigidmotion.hpp`` (namespace ``rigidmotion``): each one's
#: inputs and outputs, with the item shapes of the Python function of the same name.
WRAPPERS = {
    "rotation_matrix_from_quat": ({"q": (4,)}, {"R": (3, 3)}),
    "dcm_from_quat": ({"q": (4,)}, {"C": (3, 3)}),
    "quat_rotate": ({"q": (4,), "v": (3,)}, {"v": (3,)}),
}


def modules() -> dict:
    """Each generated module's name -> its kernels (the numpy functions, with signatures)."""
    out = {}
    for info in pkgutil.iter_modules(generated.__path__):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{generated.__name__}.{info.name}")
        out[info.name] = [getattr(module, name) for name in module.__all__]
    return out


def _type(shape, scalar="double") -> str:
    if shape == ():
        return scalar
    rows, cols = (shape[0], 1) if len(shape) == 1 else shape
    return f"Eigen::Matrix<{scalar}, {rows}, {cols}>"


def kernel_table(mods) -> str:
    """The text of ``kernels.inc``: the headers, and ``evaluate`` with a branch per kernel."""
    lines = [f"#include <rigidmotion/{name}.hpp>" for name in mods] + ["#include <rigidmotion.hpp>"]
    lines += ["", "namespace {", "",
              "bool evaluate(const std::string& kernel, long items, std::istream& in) {",
              "  namespace g = rigidmotion::generated;"]
    for_double = set()
    for name in mods:
        header = (CPP / "include" / "rigidmotion" / f"{name}.hpp").read_text(encoding="utf-8")
        for_double |= set(re.findall(r'"(\w+): its bounds are for double or wider"', header))
    for kernels in mods.values():
        for k in kernels:
            sig = k.signature
            ins, outs = sig["inputs"], sig["outputs"]
            # the template compiles for another scalar type too: float where no bound ties it
            # to double (see emit_cpp), long double (wider) everywhere
            lines.append(f"  static_cast<void>(&g::{k.__name__}<long double>);")
            if k.__name__ not in for_double:
                lines.append(f"  static_cast<void>(&g::{k.__name__}<float>);")
            lines.append(f'  if (kernel == "{k.__name__}") {{')
            for a, shape in ins.items():
                lines.append(f"    {_type(shape)} {a}{{}};")
            for a, shape in outs.items():
                lines.append(f"    {_type(shape)} out_{a}{{}};")
            lines.append("    for (long i = 0; i < items; ++i) {")
            lines += [f"      read(in, {a});" for a in ins]
            args = ", ".join([*ins, *("out_" + a for a in outs)])
            if sig["guarded"]:
                lines += [f"      if (!g::{k.__name__}({args})) {{", '        std::printf("0\\n");',
                          "        continue;", "      }"]
            else:
                lines.append(f"      g::{k.__name__}({args});")
            lines.append('      std::printf("1");')
            lines += [f"      write(out_{a});" for a in outs]
            lines += ['      std::printf("\\n");', "    }", "    return true;", "  }"]
    for name, (ins, _) in WRAPPERS.items():
        lines.append(f'  if (kernel == "rigidmotion::{name}") {{')
        lines += [f"    {_type(shape)} {a}{{}};" for a, shape in ins.items()]
        lines.append("    for (long i = 0; i < items; ++i) {")
        lines += [f"      read(in, {a});" for a in ins]
        lines += [f"      const auto result = rigidmotion::{name}({', '.join(ins)});",
                  "      if (!result) {", '        std::printf("0\\n");', "        continue;",
                  "      }", '      std::printf("1");', "      write(*result);",
                  '      std::printf("\\n");', "    }", "    return true;", "  }"]
    lines += ["  return false;", "}", "", "}  // namespace", ""]
    return "\n".join(lines)


def _run(command, hint="", cwd=None):
    done = subprocess.run(command, capture_output=True, text=True, check=False, cwd=cwd)
    if done.returncode != 0:
        pytest.fail(f"{' '.join(map(str, command))} failed{hint}:\n{done.stdout}\n{done.stderr}")
    return done


def _eigen_flags(where) -> list[str]:
    """The compiler flags of Eigen, as CMake finds it (run in ``where``: it leaves files)."""
    return _run(["cmake", "--find-package", "-DNAME=Eigen3", "-DCOMPILER_ID=GNU",
                 "-DLANGUAGE=CXX", "-DMODE=COMPILE"], f" ({NEEDS})", cwd=where).stdout.split()


def _tools():
    missing = [tool for tool in ("cmake", "c++") if shutil.which(tool) is None]
    if missing:
        pytest.fail(f"{', '.join(missing)} not found: {NEEDS}")


@pytest.fixture(scope="module")
def program(tmp_path_factory):
    """The test program, built with the headers of ``cpp/include``."""
    _tools()
    return build(tmp_path_factory.mktemp("cpp"), CPP)


def build(where: pathlib.Path, source: pathlib.Path, mods=None) -> pathlib.Path:
    """Configure and build the project ``source`` (``cpp/`` or a copy) with its test program
    for the generated modules ``mods`` (all by default) in ``where``; the program's path."""
    (where / "table").mkdir(parents=True)
    (where / "table" / "kernels.inc").write_text(kernel_table(mods or modules()),
                                                 encoding="utf-8")
    _run(["cmake", "-S", str(source), "-B", str(where / "build"), "-DRIGIDMOTION_BUILD_TESTS=ON",
          f"-DRIGIDMOTION_TEST_TABLE={where / 'table'}", "-DCMAKE_BUILD_TYPE="], f" ({NEEDS})")
    _run(["cmake", "--build", str(where / "build")])
    return where / "build" / "tests" / "rigidmotion_evaluate"


# -- the items -------------------------------------------------------------------------------

def _hard():
    """The hard cases of the benchmark (``benchmarks/rmbench/cases.py``), by item shape, and
    zero, tiny, huge and non-finite values."""
    if str(ROOT / "benchmarks") not in sys.path:
        sys.path.insert(0, str(ROOT / "benchmarks"))
    from rmbench import cases

    q, _ = cases.hard_quaternions()
    r, _ = cases.hard_rotvecs()
    angles = np.array([t for _, t in cases.HARD_ANGLES])
    special = np.array([0.0, -0.0, 1e-200, -1e-300, 1e200, -1e300, np.inf, np.nan])
    R = cases.ref.matrix_from_quat(q).astype(np.float64)   # the benchmark's reference
    return {
        (4,): np.concatenate([q, special[:, None] * np.ones(4), q * 1e-160, q * 1e150]),
        (3,): np.concatenate([r, special[:, None] * np.ones(3), r * 1e-160]),
        (): np.concatenate([angles, -angles, [math.pi / 2, -math.pi / 2, 2 * math.pi], special]),
        (3, 3): np.concatenate([R, -R, R.transpose(0, 2, 1)[:, :, ::-1],
                                special[:, None, None] * np.ones((3, 3)), R * 1e-155]),
    }


def _random(rng, shape, n):
    """Random items of a shape: rotation matrices and normal ones, quaternions of several
    scales, angles in [-4, 4]."""
    if shape == ():
        return rng.uniform(-4.0, 4.0, size=n)
    items = rng.normal(size=(n, *shape))
    if shape == (3, 3):
        from scipy.spatial.transform import Rotation

        half = n // 2
        items[:half] = Rotation.random(half, random_state=int(rng.integers(2**31))).as_matrix()
    if shape == (4,):
        items[: n // 5] *= 1e-3
    return items


def _hard_items(hard, rng, shape, n):
    items = hard.get(shape)
    if items is None:
        items = rng.normal(size=(n, *shape)) * rng.choice([1e-150, 1.0, 1e150], size=n).reshape(
            (n,) + (1,) * len(shape))
    return items


def cases(seed=16):
    """(label, kernel, inputs) of every kernel: a random case and a hard one."""
    rng = np.random.default_rng(seed)
    hard = _hard()
    out = []
    for kernels in modules().values():
        for k in kernels:
            ins = k.signature["inputs"]
            out.append(("random", k, [_random(rng, s, RANDOM_ITEMS) for s in ins.values()]))
            items = [_hard_items(hard, rng, s, RANDOM_ITEMS) for s in ins.values()]
            n = max(len(i) for i in items)
            # every combination of the inputs' hard items would be too many: each input's
            # list cycled to the longest, shifted against the others
            items = [np.roll(np.resize(i, (n, *i.shape[1:])), 7 * j, axis=0)
                     for j, i in enumerate(items)]
            out.append(("hard", k, items))
    return out


def _name(k) -> str:
    """The name of a case's function in the test program: a kernel's, or a wrapper's."""
    return k if isinstance(k, str) else k.__name__


def write_cases(path, cases_):
    lines = []
    for _, k, ins in cases_:
        n = len(ins[0])
        lines.append(f"{_name(k)} {n}")
        flat = np.concatenate([np.reshape(a, (n, -1)) for a in ins], axis=1)
        lines += [" ".join(float(x).hex() for x in row) for row in flat]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def read_results(text, cases_):
    """The C++ results: per case, (written, outputs) with outputs a list of arrays per item."""
    lines = iter(text.splitlines())
    results = []
    for _, k, ins in cases_:
        head = next(lines).split()
        n = len(ins[0])
        assert head == [_name(k), str(n)], head
        written, values = [], []
        for _ in range(n):
            words = next(lines).split()
            written.append(words[0] == "1")
            values.append([float.fromhex(w) if "0x" in w else float(w) for w in words[1:]])
        results.append((np.array(written), values))
    return results


@pytest.fixture(scope="module")
def evaluated(program, tmp_path_factory):
    where = tmp_path_factory.mktemp("cases")
    cases_ = cases()
    cases_ += [(label, "rigidmotion::" + k.__name__, ins) for label, k, ins in cases_
               if k.__name__ in WRAPPERS]
    write_cases(where / "cases.txt", cases_)
    done = _run([str(program), str(where / "cases.txt")])
    return cases_, read_results(done.stdout, cases_)


# -- the Python paths ------------------------------------------------------------------------

def _outputs(k, n):
    return [np.zeros((n, *s)) for s in k.signature["outputs"].values()]


def _python(k, ins, path):
    """The kernel on a batch on one path: (count of refused items, outputs)."""
    outs = _outputs(k, len(ins[0]))
    args = [np.ascontiguousarray(a, dtype=np.float64) for a in ins]
    with np.errstate(all="ignore"):
        if path == "numpy":
            returned = k(*args, *outs)
        else:
            loop = _backend._compiled_variant(k) if HAVE_NUMBA else k.loop
            returned = loop(*args, *outs)
    failed = int(returned) if k.signature["guarded"] else 0
    return failed, outs


def _interpretable(k, ins) -> bool:
    """Whether the loop twin of ``k`` runs on ``ins`` under the Python interpreter, whose math
    raises where numba's returns an infinity or a NaN (``math.cos(inf)``, a power that
    overflows)."""
    try:
        _python(k, ins, "loop")
    except (ArithmeticError, ValueError):
        return False
    return True


def compare(label, k, ins, written, values, path):
    """The C++ results of one case against one Python path; a list of problems.

    Without numba the loop twins run as Python: the items on which the interpreter's math
    raises are compared on the numpy path only.
    """
    if path == "loop" and not HAVE_NUMBA:
        runs = np.array([_interpretable(k, [a[i:i + 1] for a in ins])
                         for i in range(len(written))], dtype=bool)
        ins = [a[runs] for a in ins]
        written = np.asarray(written)[runs]
        values = [v for v, run in zip(values, runs, strict=True) if run]
    problems = []
    refused = np.flatnonzero(~written)
    for i in refused:   # each item C++ refuses, Python refuses too
        failed, _ = _python(k, [a[i:i + 1] for a in ins], path)
        if failed != 1:
            problems.append(f"{k.__name__} ({label}, item {i}): refused in C++ only")
    keep = np.flatnonzero(written)
    if len(keep) == 0:
        return problems
    failed, outs = _python(k, [a[keep] for a in ins], path)
    if failed:
        problems.append(f"{k.__name__} ({label}): {failed} items refused in Python only")
        return problems
    py = np.concatenate([o.reshape(len(keep), -1) for o in outs], axis=1)
    cpp = np.array([values[i] for i in keep]).reshape(py.shape)
    finite = np.isfinite(py)
    scale = np.maximum(1.0, np.max(np.where(finite, np.abs(py), 0), axis=1, keepdims=True))
    same = (cpp == py) | (np.isnan(cpp) & np.isnan(py))
    with np.errstate(invalid="ignore"):   # inf - inf: the same infinity is ``same``
        close = np.abs(cpp - py) <= ULPS * np.finfo(float).eps * scale
    bad = ~(same | (finite & close))
    if bad.any():
        item, comp = np.argwhere(bad)[0]
        problems.append(
            f"{k.__name__} ({label}): {int(bad.any(axis=1).sum())} of {len(keep)} items differ, "
            f"the first item {keep[item]}, component {comp}: C++ {cpp[item, comp]!r}, "
            f"Python {py[item, comp]!r}, inputs {[a[keep[item]].tolist() for a in ins]}")
    return problems


@pytest.mark.parametrize("path", ["numpy", "loop"])
def test_every_cpp_kernel_computes_what_the_python_kernels_compute(evaluated, path):
    pairs = [(c, r) for c, r in zip(*evaluated, strict=True) if not isinstance(c[1], str)]
    cases_, results = zip(*pairs, strict=True)
    assert {k.__name__ for _, k, _ in cases_} == {k.__name__ for ks in modules().values()
                                                  for k in ks}
    problems = []
    for (label, k, ins), (written, values) in zip(cases_, results, strict=True):
        problems += compare(label, k, ins, written, values, path)
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("path", ["numpy", "numba"])
def test_the_cpp_functions_handle_invalid_input_as_the_python_functions(evaluated, path):
    """Where a guard refuses an item, ``rigidmotion.hpp`` does what the Python function does:
    std::nullopt exactly where it raises ValueError (zero, NaN, infinity), else its result."""
    import rigidmotion as rm

    problems = []
    with _backend.using(path if path in _backend.available() else "numpy"):
        for (label, name, ins), (written, values) in zip(*evaluated, strict=True):
            if not isinstance(name, str):
                continue
            func = getattr(rm, name.removeprefix("rigidmotion::"))
            for i in range(len(ins[0])):
                args = [a[i] for a in ins]
                try:
                    expected = np.ravel(func(*args))
                except ValueError:
                    expected = None
                if expected is None or not written[i]:
                    if (expected is None) != (not written[i]):
                        problems.append(f"{name} ({label}, item {i}): "
                                        f"{'nullopt' if not written[i] else 'a result'} in C++, "
                                        f"{'ValueError' if expected is None else 'a result'} in "
                                        f"Python, for {[a.tolist() for a in args]}")
                    continue
                got = np.array(values[i])
                scale = max(1.0, float(np.max(np.abs(expected))))
                if not np.all(np.abs(got - expected) <= ULPS * np.finfo(float).eps * scale):
                    problems.append(f"{name} ({label}, item {i}): C++ {got.tolist()}, Python "
                                    f"{expected.tolist()}, for {[a.tolist() for a in args]}")
    assert not problems, "\n".join(problems[:20])


def test_every_generated_module_has_its_header():
    headers = {p.stem for p in (CPP / "include" / "rigidmotion").glob("*.hpp")}
    assert headers == set(modules()), "regenerate with `make export`"
    for path in (CPP / "include" / "rigidmotion").glob("*.hpp"):
        head = path.read_text(encoding="utf-8").splitlines()[0]
        assert "do not edit" in head and ".ipynb" in head, path
    umbrella = (CPP / "include" / "rigidmotion.hpp").read_text(encoding="utf-8")
    included = set(re.findall(r"#include <rigidmotion/(\w+)\.hpp>", umbrella))
    assert included == headers, "cpp/include/rigidmotion.hpp includes every generated header"


def test_a_flipped_sign_in_a_header_fails(tmp_path):
    """The comparison bites: a copy of ``cpp/`` with one sign of one header flipped builds,
    and its results differ from the Python package's."""
    _tools()
    shutil.copytree(CPP, tmp_path / "cpp")
    target = tmp_path / "cpp" / "include" / "rigidmotion" / "quaternion.hpp"
    text = target.read_text(encoding="utf-8")
    line = "out_pq(0) = p_0*q_0 - p_1*q_1 - p_2*q_2 - p_3*q_3;"
    assert line in text
    target.write_text(text.replace(line, line.replace("- p_1*q_1", "+ p_1*q_1"), 1),
                      encoding="utf-8")
    program = build(tmp_path / "mutant", tmp_path / "cpp", {"quaternion": modules()["quaternion"]})
    cases_ = [c for c in cases() if c[1].__name__ == "quat_mul"]
    write_cases(tmp_path / "cases.txt", cases_)
    done = _run([str(program), str(tmp_path / "cases.txt")])
    results = read_results(done.stdout, cases_)
    for path in ("numpy", "loop"):
        problems = [p for (label, k, ins), (written, values) in zip(cases_, results, strict=True)
                    for p in compare(label, k, ins, written, values, path)]
        assert problems and all("quat_mul" in p for p in problems)


CONSUMER = """\
cmake_minimum_required(VERSION 3.16)
project(consumer LANGUAGES CXX)
find_package(rigidmotion REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rigidmotion::rigidmotion)
"""

CONSUMER_MAIN = """\
#include <cstdio>

#include <rigidmotion.hpp>

int main() {
  const Eigen::Vector4d q(0.5, 0.5, 0.5, 0.5);   // [w, x, y, z]: a third of a turn
  Eigen::Vector4d qq;
  rigidmotion::generated::quat_mul(q, q, qq);
  const auto R = rigidmotion::rotation_matrix_from_quat(q);
  const auto zero = rigidmotion::rotation_matrix_from_quat(Eigen::Vector4d(0, 0, 0, 0));
  std::printf("%d %.17g %.17g %.17g %d\\n", R.has_value(), qq(0), (*R)(0, 1), (*R)(1, 0),
              zero.has_value());
  return 0;
}
"""


def test_an_installed_package_is_found_by_a_consumer_project(tmp_path):
    """``cmake --install`` into a prefix, then a project of three lines that finds it."""
    _tools()
    _run(["cmake", "-S", str(CPP), "-B", str(tmp_path / "build")], f" ({NEEDS})")
    _run(["cmake", "--install", str(tmp_path / "build"), "--prefix", str(tmp_path / "prefix")])
    assert (tmp_path / "prefix" / "include" / "rigidmotion" / "quaternion.hpp").exists()
    project = tmp_path / "consumer"
    project.mkdir()
    (project / "CMakeLists.txt").write_text(CONSUMER, encoding="utf-8")
    (project / "main.cpp").write_text(CONSUMER_MAIN, encoding="utf-8")
    _run(["cmake", "-S", str(project), "-B", str(project / "build"),
          f"-DCMAKE_PREFIX_PATH={tmp_path / 'prefix'}", "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Werror"])
    _run(["cmake", "--build", str(project / "build")])
    done = _run([str(project / "build" / "consumer")])
    ok, w, r01, r10, zero = done.stdout.split()
    assert ok == "1" and float(w) == -0.5 and zero == "0"
    assert (float(r01), float(r10)) == (0.0, 1.0)   # R z-> ... x -> y: R(1, 0) = 1


def test_a_hand_edited_header_is_drift(tmp_path, monkeypatch):
    """The drift check covers the C++ header as it covers the two Python files."""
    import sympy as sp

    from rigidmotion import codegen

    def module():
        a = sp.Matrix(sp.symbols("a0:3", real=True))
        m = codegen.GeneratedModule("demo", notebook="book/demo.ipynb", title="Demo kernels.")
        m.add("norm", inputs={"a": a}, outputs={"n": sp.sqrt(a.dot(a))}, equations="(0.1)",
              doc="Test kernel.")
        return m

    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    module().export()
    header = tmp_path / "cpp" / "demo.hpp"
    text = header.read_text(encoding="utf-8")
    assert "out_n = std::sqrt((a_0*a_0) + (a_1*a_1) + (a_2*a_2));" in text
    header.write_text(text.replace("(a_0*a_0) + ", ""), encoding="utf-8")
    monkeypatch.delenv("RIGIDMOTION_EXPORT")
    with pytest.raises(codegen.GeneratedCodeDrift, match="cpp/include/rigidmotion/demo.hpp"):
        module().export()
    header.unlink()
    with pytest.raises(codegen.GeneratedCodeDrift, match=r"@@ -0,0 \+1,"):   # all new
        module().export()


def test_a_kernel_whose_guard_is_for_double_does_not_compile_for_float(tmp_path):
    """The bounds of a guard are a double's: ``float`` fails at compile time, with the reason
    (an expected failure, its diagnostic checked); ``double`` compiles."""
    _tools()
    eigen = _eigen_flags(tmp_path)
    source = tmp_path / "float.cpp"
    for scalar, compiles in (("double", True), ("float", False)):
        source.write_text("#include <rigidmotion/euler_parameters.hpp>\n"
                          f"template bool rigidmotion::generated::rotation_matrix_from_quat"
                          f"<{scalar}>(const Eigen::Matrix<{scalar}, 4, 1>&, "
                          f"Eigen::Matrix<{scalar}, 3, 3>&) noexcept;\n", encoding="utf-8")
        done = subprocess.run(["c++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-fsyntax-only",
                               f"-I{CPP / 'include'}", *eigen, str(source)],
                              capture_output=True, text=True, check=False)
        assert (done.returncode == 0) == compiles, done.stderr
        if not compiles:
            assert "its bounds are for double or wider" in done.stderr


def test_what_the_chapters_do_not_use_yet_compiles_too(tmp_path, monkeypatch):
    """Printing that no chapter's kernel needs yet (a choice without a last branch, sinc, a
    power that is not a square, a named step, a guard of finiteness only) compiles for double
    and float, without a warning."""
    import sympy as sp

    from rigidmotion import codegen

    _tools()
    x, y = sp.symbols("x y", real=True)
    a = sp.Matrix(sp.symbols("a0:2", real=True))
    s = sp.Symbol("s", real=True)
    m = codegen.GeneratedModule("demo_printing", notebook="book/demo.ipynb", title="Demo.")
    m.add("choices", inputs={"x": x, "y": y},
          outputs={"c": sp.Piecewise((x, x > y), (y, x < y)), "d": sp.sinc(x) + x ** 3 * y ** 5,
                   "e": sp.sqrt(x ** 2 + 1) ** 3 + sp.atan2(y, x) + sp.Rational(1, 3) * y},
          equations="(0)", doc="Demo.")
    m.add("step", inputs={"a": a}, outputs={"n": s * a}, steps={s: 1 / (1 + a.dot(a))},
          guard=sp.true, equations="(0)", doc="Demo.")
    monkeypatch.setenv("RIGIDMOTION_GENERATED_DIR", str(tmp_path))
    monkeypatch.setenv("RIGIDMOTION_EXPORT", "1")
    m.export()
    eigen = _eigen_flags(tmp_path)
    source = tmp_path / "use.cpp"
    uses = []
    for scalar in ("double", "float"):
        uses += [f"template void rigidmotion::generated::choices<{scalar}>({scalar}, {scalar}, "
                 f"{scalar}&, {scalar}&, {scalar}&) noexcept;",
                 f"template bool rigidmotion::generated::step<{scalar}>("
                 f"const Eigen::Matrix<{scalar}, 2, 1>&, Eigen::Matrix<{scalar}, 2, 1>&) noexcept;"]
    source.write_text('#include "demo_printing.hpp"\n' + "\n".join(uses) + "\n", encoding="utf-8")
    _run(["c++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-fsyntax-only",
          f"-I{tmp_path / 'cpp'}", *eigen, str(source)])


def test_the_readme_example_compiles_and_runs(tmp_path):
    """The C++ example of the README, in a ``main``, compiles without a warning against
    ``cpp/include`` and computes what the Python package computes."""
    import rigidmotion as rm

    _tools()
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```cpp\n(.*?)```", readme, flags=re.S)
    assert len(blocks) == 1, "the README has one C++ example"
    includes = [line for line in blocks[0].splitlines() if line.startswith("#include")]
    body = [line for line in blocks[0].splitlines() if not line.startswith("#include")]
    source = tmp_path / "readme.cpp"
    source.write_text("\n".join(["#include <cstdio>", *includes, "int main() {", *body,
                                 '  std::printf("%d %.17g %.17g %.17g %.17g\\n", R.has_value(),',
                                 "              qq(0), qq(1), (*R)(0, 1), (*R)(1, 0));",
                                 "  return 0;", "}", ""]), encoding="utf-8")
    exe = tmp_path / "readme"
    _run(["c++", "-std=c++17", "-Wall", "-Wextra", "-Werror", f"-I{CPP / 'include'}",
          *_eigen_flags(tmp_path), str(source), "-o", str(exe)], f" ({NEEDS})")
    ok, w, x, r01, r10 = _run([str(exe)]).stdout.split()
    q = np.array([0.5, 0.5, 0.5, 0.5])
    R = rm.rotation_matrix_from_quat(q)
    assert ok == "1"
    assert [float(w), float(x)] == rm.quat_mul(q, q)[:2].tolist()
    assert [float(r01), float(r10)] == [R[0, 1], R[1, 0]]
