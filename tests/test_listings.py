"""The C++ listings of the chapter "From Eigen to NumPy" compile, run and print what it says.

``cpp/listings/`` holds the notes' listing of §4.1.1 (``eigen_matrix.cpp``, line for line, with
the one line the errata add), the chapter's geometry program (``eigen_geometry.cpp``), a program
that prints the type facts the chapter states (``is_same.cpp``), and the snippets of the notes
that must not compile. Here each program is compiled with g++ against Eigen and run. What it
prints, less its timing lines (``time of ...``) and the trailing whitespace of each line, must
equal its stored reference (``<name>.stdout``) line for line: the reference that the chapter
reads and compares with numpy (nbval checks that comparison). The numbers of the live output
are recomputed here too, as the chapter computes them, with its own model of Eigen's
``Random()`` (taken from the notebook's cell, not copied): "reproduced to the last printed
digit" holds on every run. And what must fail does, as ``cpp/listings/expected.yml`` says: g++
refuses each snippet with the diagnostics listed there (the compiler runs in the C locale, so
its quotes are ASCII), and the product of dynamic-size matrices of the wrong sizes aborts at run
time, unless ``NDEBUG`` is defined. Nothing here measures time.

Nothing here is skipped: without g++, CMake or Eigen the tests fail and say what to install
(``make cpp-deps``).
"""

from __future__ import annotations

import concurrent.futures
import difflib
import json
import math
import os
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest
import yaml

from rigidmotion.axis_angle import rotation_matrix_from_axis_angle
from rigidmotion.euler import dcm_from_euler
from rigidmotion.transforms import transform, transform_inv, transform_point

ROOT = pathlib.Path(__file__).resolve().parents[1]
LISTINGS = ROOT / "cpp" / "listings"
CHAPTER = ROOT / "book" / "eigen_to_numpy.ipynb"
EXPECTED = yaml.safe_load((LISTINGS / "expected.yml").read_text(encoding="utf-8"))
#: What the tests need, and the command that installs it.
NEEDS = ("the listings' tests need g++ (C++17), CMake and Debian's libeigen3-dev: "
         "`make cpp-deps` installs them")
#: The programs that run, each with its reference ``<name>.stdout``.
PROGRAMS = ("eigen_matrix", "eigen_geometry", "is_same")
#: The diagnostics of expected.yml are g++'s, in English and with ASCII quotes.
COMPILER = "g++"
ENV = {**os.environ, "LC_ALL": "C", "LANG": "C", "LANGUAGE": "C"}
#: The chapter's code cells that the checks reuse (ids kept stable by the notebook tools):
#: ``glibc_rand`` and ``EigenRandom``, the model of Eigen's Random(); ``cpp_values``, the parser
#: of a printed block.
RANDOM_CELL, PARSER_CELL = "c8bb4a12", "e7243f06"

pytestmark = pytest.mark.slow


def _run(command, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, check=False, env=ENV,
                          **kwargs)


@pytest.fixture(scope="module")
def eigen(tmp_path_factory) -> list[str]:
    """The compiler flags of Eigen, as CMake finds it (in a directory of its own: it leaves
    files where it runs)."""
    missing = [tool for tool in (COMPILER, "cmake") if shutil.which(tool) is None]
    if missing:
        pytest.fail(f"{', '.join(missing)} not found: {NEEDS}")
    done = _run(["cmake", "--find-package", "-DNAME=Eigen3", "-DCOMPILER_ID=GNU",
                 "-DLANGUAGE=CXX", "-DMODE=COMPILE"], cwd=tmp_path_factory.mktemp("eigen"))
    if done.returncode != 0:
        pytest.fail(f"CMake does not find Eigen ({NEEDS}):\n{done.stdout}\n{done.stderr}")
    return done.stdout.split()


def compile_cpp(source: pathlib.Path, eigen, out: pathlib.Path | None = None, flags=()):
    """g++ -std=c++17 on ``source``: into the program ``out``, or a syntax check only (which
    instantiates the templates, so it reports everything but the linker's errors)."""
    target = ["-o", str(out)] if out else ["-fsyntax-only"]
    return _run([COMPILER, "-std=c++17", *flags, *eigen, str(source), *target])


def printed(stdout: str) -> str:
    """What a program printed, as its reference stores it: without the lines of timings,
    which change from run to run, and without the whitespace at the end of each line."""
    lines = [line.rstrip() for line in stdout.splitlines() if not line.startswith("time of ")]
    return "".join(line + "\n" for line in lines)


def differences(name: str, live: str, reference: str) -> str:
    """A unified diff of the reference and the live output; empty if they are equal."""
    return "".join(difflib.unified_diff(reference.splitlines(keepends=True),
                                        live.splitlines(keepends=True),
                                        f"cpp/listings/{name}.stdout", f"{name} (this run)"))


def refusal(done, diagnostics) -> list[str]:
    """What is wrong with a compilation that should have failed with ``diagnostics``."""
    if done.returncode == 0:
        return ["it compiles"]
    return [f"g++ does not say {d!r}" for d in diagnostics if d not in done.stderr]


def label(entry) -> str:
    """The name of a source that must not compile: the listing without its fix is
    "eigen_matrix.cpp as printed"."""
    return entry["source"] + (" as printed" if entry.get("without") else "")


def as_printed(entry, where: pathlib.Path) -> pathlib.Path:
    """The source of an entry of expected.yml, as the notes print it (``without`` its fix)."""
    source = LISTINGS / entry["source"]
    if not entry.get("without"):
        return source
    text = source.read_text(encoding="utf-8")
    assert text.count(entry["without"]) == 1, f"{entry['source']}: the fix is not there once"
    copy = where / entry["source"]
    copy.write_text(text.replace(entry["without"], ""), encoding="utf-8")
    return copy


#: The snippet whose refusal the mutation test removes: line 57 with the cast of line 60.
MUTANT = ("mixed_scalars.cpp", "= matrix_23 * v_3d", "= matrix_23.cast<double>() * v_3d")


@pytest.fixture(scope="module")
def compiled(eigen, tmp_path_factory) -> dict:
    """Every compilation of the module, side by side (Eigen's templates take a while): the
    programs of :data:`PROGRAMS` and the dynamic-size product with and without NDEBUG, and a
    syntax check of each source that must not compile and of :data:`MUTANT`. Each name maps
    to its finished compilation and, for a program, its path."""
    where = tmp_path_factory.mktemp("listings")
    builds = {name: (LISTINGS / f"{name}.cpp", where / name, ("-O2",)) for name in PROGRAMS}
    for entry in EXPECTED["fails_at_run_time"]:
        stem = entry["source"].removesuffix(".cpp")
        builds[stem] = (LISTINGS / entry["source"], where / stem, ("-O2",))
        builds[stem + "-ndebug"] = (LISTINGS / entry["source"], where / f"{stem}-ndebug",
                                    ("-O2", "-DNDEBUG"))
    for entry in EXPECTED["does_not_compile"]:
        builds[label(entry)] = (as_printed(entry, where), None, ())
    name, old, new = MUTANT
    text = (LISTINGS / name).read_text(encoding="utf-8")
    assert text.count(old) == 1
    (where / "mutant.cpp").write_text(text.replace(old, new), encoding="utf-8")
    builds["mutant"] = (where / "mutant.cpp", None, ())
    # eigen_matrix, the longest, first: the others fill the other cores meanwhile
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        jobs = {name: pool.submit(compile_cpp, source, eigen, out, flags)
                for name, (source, out, flags) in builds.items()}
    return {name: (jobs[name].result(), out) for name, (_, out, _) in builds.items()}


def run(compiled, name) -> subprocess.CompletedProcess:
    done, program = compiled[name]
    if done.returncode != 0:
        pytest.fail(f"{name} does not compile:\n{done.stderr}")
    return _run([str(program)], timeout=120)


@pytest.fixture(scope="module")
def outputs(compiled) -> dict[str, str]:
    """What each program of :data:`PROGRAMS` printed, as its reference stores it."""
    out = {}
    for name in PROGRAMS:
        done = run(compiled, name)
        assert done.returncode == 0, f"{name} exits with {done.returncode}:\n{done.stderr}"
        out[name] = printed(done.stdout)
    return out


# -- what the programs print -----------------------------------------------------------------

@pytest.mark.parametrize("name", PROGRAMS)
def test_a_program_prints_its_stored_reference(outputs, name):
    reference = (LISTINGS / f"{name}.stdout").read_text(encoding="utf-8")
    diff = differences(name, outputs[name], reference)
    assert not diff, f"the live output differs from the stored reference:\n{diff}"


def test_the_listing_prints_its_timings_and_the_references_leave_them_out(compiled):
    """The three timing lines are what the references leave out, and nothing else is."""
    stdout = run(compiled, "eigen_matrix").stdout
    timings = [line for line in stdout.splitlines() if line.startswith("time of ")]
    assert [t.split(" is ")[0] for t in timings] == [
        "time of normal inverse", "time of Qr decomposition", "time of ldlt decomposition"]
    assert all(re.fullmatch(r"time of .+ is [0-9.e+-]+ms", t) for t in timings), timings
    assert len(printed(stdout).splitlines()) == len(stdout.splitlines()) - 3


def chapter_cell(cell_id: str, namespace: dict) -> dict:
    """Run the chapter's code cell ``cell_id`` in ``namespace``; the namespace."""
    cells = json.loads(CHAPTER.read_text(encoding="utf-8"))["cells"]
    source = next(("".join(c["source"]) for c in cells if c.get("id") == cell_id), None)
    assert source is not None, f"{CHAPTER.name} has no cell {cell_id} any more"
    exec(compile(source, f"{CHAPTER.name}, cell {cell_id}", "exec"), namespace)
    return namespace


def six_digits(value) -> np.ndarray:
    """``value`` as a C++ stream prints it by default: six significant digits."""
    return np.vectorize(lambda v: float(f"{v:.6g}"))(np.atleast_2d(value))


def check_matrix_listing(stdout: str) -> list[str]:
    """The numbers the listing printed against those the chapter computes: a list of the
    blocks that differ in a printed digit."""
    model = chapter_cell(RANDOM_CELL, {"np": np})
    cpp_values = chapter_cell(PARSER_CELL, {"np": np, "re": re,
                                            "CPP_STDOUT": stdout})["cpp_values"]
    rnd = model["EigenRandom"](seed=1)
    A = rnd(3, 3)                                    # line 71, Matrix3d::Random()
    lam, V = np.linalg.eigh(A.T @ A)
    M = rnd(50, 50)                                  # lines 97-99
    x = np.linalg.solve(M @ M.T, rnd(50, 1)[:, 0])
    m23 = np.array([[1.0, 2, 3], [4, 5, 6]])
    expected = {
        "matrix 2x3 from 1 to 6:": m23, "print matrix 2x3:": m23,
        "[1,2,3;4,5,6]*[3;2;1]=": m23 @ [3, 2, 1], "[1,2,3;4,5,6]*[4;5;6]:": m23 @ [4, 5, 6],
        "random matrix:": A, "transpose:": A.T, "sum:": A.sum(), "trace:": np.trace(A),
        "times 10:": 10 * A, "inverse:": np.linalg.inv(A), "det:": np.linalg.det(A),
        "Eigen values =": lam[:, None],
    }
    wrong = [label for label, value in expected.items()
             if not np.array_equal(six_digits(value), cpp_values(label))]
    # eigenvectors: each column up to its sign, which is the algorithm's choice
    if not np.array_equal(six_digits(np.abs(V)), np.abs(cpp_values("Eigen vectors ="))):
        wrong.append("Eigen vectors =")
    solutions = [np.array(line[4:].split(), dtype=float)
                 for line in stdout.splitlines() if line.startswith("x = ")]
    if len(solutions) != 3 or not all(np.array_equal(six_digits(x)[0], s) for s in solutions):
        wrong.append("x = (the three solutions of lines 112, 119 and 126)")
    return wrong


def test_the_listing_prints_what_the_chapter_computes(outputs):
    """Every number of the listing's output, to its sixth digit: the products, the random
    matrix (glibc's rand() after the default seed, as the chapter models it), its transpose,
    sum, trace, multiple, inverse and determinant, the eigenvalues of A^T A and (up to sign)
    its eigenvectors, and the three solutions of the 50x50 system."""
    wrong = check_matrix_listing(outputs["eigen_matrix"])
    assert not wrong, f"the listing's output differs from the chapter's numbers: {wrong}"


def test_a_changed_digit_is_found():
    """The comparisons bite: one digit of the reference changed, in the random matrix and in
    a solution, is a difference for both checks."""
    reference = (LISTINGS / "eigen_matrix.stdout").read_text(encoding="utf-8")
    assert check_matrix_listing(reference) == []
    for old, new in ((" 0.680375   0.59688", " 0.680376   0.59688"), ("-298.793", "-298.794")):
        assert reference.count(old) >= 1
        mutant = reference.replace(old, new, 1)
        assert check_matrix_listing(mutant)
        assert differences("eigen_matrix", mutant, reference)


def _block(stdout: str, label: str) -> np.ndarray:
    lines = stdout.splitlines()
    start = lines.index(label)
    rows = []
    for line in lines[start + 1:]:
        if not re.match(r"\s*[-0-9]", line):
            break
        rows.append([float(v) for v in line.split()])
    return np.array(rows)


def test_the_geometry_program_prints_what_the_package_computes(outputs):
    """The values the chapter's correspondence table takes from the compiled program: the
    isometry of AngleAxisd(2, e) and t, its action and its inverse (the package's transform,
    transform_point, transform_inv), Eigen's Euler angles (a triple of the same rotation, and
    the twin triple for yaw -0.3, pitch 0.2, roll 0.1), and the quaternion's storage order."""
    out = outputs["eigen_geometry"]
    e, t, p = np.array([1.0, 2.0, 2.0]) / 3, np.array([0.5, -1.0, 2.0]), np.array([1.0, 2, 3])
    R = rotation_matrix_from_axis_angle(e, 2.0)
    T = transform(R, t)
    close = {"rtol": 0.0, "atol": 1e-15}
    assert np.allclose(_block(out, "T.matrix() ="), T, **close)
    assert np.allclose(_block(out, "T * p =")[0], transform_point(T, p), **close)
    assert np.allclose(_block(out, "T.inverse().matrix() ="), transform_inv(T), **close)
    angles = _block(out, "eulerAngles(2, 1, 0) =")[0]
    assert np.allclose(dcm_from_euler(angles, "zyx").T, R, **close)
    assert 0.0 <= angles[0] <= math.pi          # Eigen 3.4's range of the first angle
    yaw = np.array([-0.3, 0.2, 0.1])
    twin = _block(out, "eulerAngles(2, 1, 0) of yaw -0.3 =")[0]
    assert np.allclose(twin, [yaw[0] + math.pi, math.pi - yaw[1], yaw[2] - math.pi], **close)
    assert np.allclose(dcm_from_euler(twin, "zyx"), dcm_from_euler(yaw, "zyx"), **close)
    q = np.array([0.5, 0.5, -0.5, 0.5])         # Quaterniond(w, x, y, z)
    assert np.array_equal(_block(out, "coeffs =")[0], q[[1, 2, 3, 0]])
    assert out.splitlines()[-1] == "x of Quaterniond(Vector4d(1,2,3,4)) = 1"


def test_the_chapter_reads_the_references_and_pastes_no_output():
    """The chapter's printed outputs come from the reference files, not from a pasted copy."""
    cells = json.loads(CHAPTER.read_text(encoding="utf-8"))["cells"]
    code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    for name in ("eigen_matrix", "eigen_geometry"):
        assert f"{name}.stdout" in code
    assert not re.search(r"(CPP|GEOMETRY)_STDOUT\s*=\s*[rbu]?['\"]", code), (
        "the chapter pastes a program's output instead of reading its reference")


# -- the listing and its snippets ------------------------------------------------------------

def test_the_listing_has_the_notes_lines_and_the_one_fix():
    """127 lines, as in the notes, so that the chapter's line numbers are this file's; the
    snippets that uncomment a line of it hold that line."""
    lines = (LISTINGS / "eigen_matrix.cpp").read_text(encoding="utf-8").splitlines()
    assert len(lines) == 127
    fix = next(e for e in EXPECTED["does_not_compile"] if e.get("without"))
    assert [n for n, line in enumerate(lines, 1) if fix["without"] in line] == [fix["line"]]
    code = [line for line in lines[:fix["line"] - 1] if not line.lstrip().startswith("//")]
    assert not any("time_stt" in line for line in code)     # nothing declares it before
    assert lines[56].strip() == "// Matrix<double, 2, 1> result_wrong_type = matrix_23 * v_3d;"
    mixed = (LISTINGS / "mixed_scalars.cpp").read_text(encoding="utf-8")
    assert lines[56].strip().removeprefix("// ") in mixed
    assert lines[25].strip() == "Matrix<float, 3, 1> vd_3d;"      # line 26, "这是一样的"


@pytest.mark.parametrize("entry", EXPECTED["does_not_compile"], ids=label)
def test_a_snippet_that_must_not_compile_is_refused_with_its_diagnostic(entry, compiled):
    done, _ = compiled[label(entry)]
    problems = refusal(done, entry["diagnostics"])
    assert not problems, f"{entry['claim']}: {problems}\n{done.stderr[-3000:]}"


def test_a_wrong_expectation_fails(compiled):
    """The refusal check bites: a diagnostic g++ does not print is reported, and so is a
    snippet that compiles (line 57 with the cast that the listing's line 60 writes)."""
    entry = next(e for e in EXPECTED["does_not_compile"] if e["source"] == MUTANT[0])
    done, _ = compiled[label(entry)]
    assert refusal(done, entry["diagnostics"]) == []
    assert refusal(done, ["YOU_MIXED_MATRICES_OF_DIFFERENT_SIZES"]) != []
    assert refusal(compiled["mutant"][0], entry["diagnostics"]) == ["it compiles"]


@pytest.mark.parametrize("entry", EXPECTED["fails_at_run_time"], ids=lambda e: e["source"])
def test_a_product_of_dynamic_sizes_fails_only_at_run_time(entry, compiled):
    """It compiles; Eigen's assertion aborts it, and with NDEBUG it runs to its end."""
    stem = entry["source"].removesuffix(".cpp")
    done = run(compiled, stem)
    assert done.returncode != 0, f"{entry['claim']}: runs to its end\n{done.stdout}"
    missing = [d for d in entry["diagnostics"] if d not in done.stderr]
    assert not missing, f"{entry['claim']}: the assertion does not say {missing}\n{done.stderr}"
    done = run(compiled, stem + "-ndebug")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == entry["with_ndebug_prints"]
