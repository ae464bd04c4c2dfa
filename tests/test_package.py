"""Properties of the package as a whole: what importing it costs, and its documentation."""

from __future__ import annotations

import doctest
import importlib
import inspect
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import rigidmotion

ROOT = pathlib.Path(__file__).resolve().parents[1]
PUBLIC = [getattr(rigidmotion, name) for name in rigidmotion.__all__]
MODULES = sorted({f.__module__ for f in PUBLIC})


def test_import_needs_numpy_only():
    code = (
        "import sys, rigidmotion\n"
        "bad = [m for m in ('sympy', 'scipy', 'matplotlib', 'numba') if m in sys.modules]\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"import rigidmotion imported {out.stdout.strip()}"


@pytest.mark.parametrize("func", PUBLIC, ids=lambda f: f.__name__)
def test_docstring_gives_shapes_equation_and_example(func):
    doc = inspect.getdoc(func) or ""
    for section in ("Parameters", "Returns", "Examples"):
        assert section in doc, f"{func.__name__}: docstring has no {section} section"
    assert "shape" in doc, f"{func.__name__}: docstring gives no shapes"
    # an equation of the notes, "(2.32)", or of the book's chapters beyond them, "(book: se3-exp)"
    assert re.search(r"\(\d\.\d+\)|\(book: [a-z0-9-]+", doc), (
        f"{func.__name__}: docstring names no equation")


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0, f"{name} has no doctest examples"
    assert result.failed == 0, f"{name}: {result.failed} doctest example(s) failed"


def test_generated_modules_say_where_they_come_from():
    files = sorted((ROOT / "src/rigidmotion/_generated").glob("[!_]*.py"))
    assert files, "no generated modules"
    for path in files:
        head = path.read_text(encoding="utf-8").splitlines()[:2]
        header = r"# Generated from book/\w+\.ipynb by rigidmotion\.codegen -- do not edit\."
        assert re.match(header, head[0]), f"{path.name}: missing generated header"
        notebook = ROOT / head[0].split()[3]
        assert notebook.exists(), f"{path.name} names a notebook that does not exist"
        assert "make export" in head[1]


_STRIPPED = """
import json, sys
import numpy as np
import rigidmotion as rm
from rigidmotion import _backend
assert rm.quat_mul.__doc__ is None, "docstrings were not stripped"
big = np.random.default_rng(3).normal(size=(_backend.PARALLEL, 4))   # the parallel loops too
rm.rotation_matrix_from_quat(big), rm.quat_mul(big, big), rm.quat_rotate(big, big[:, 1:])
q = np.array([1.0, 2.0, 3.0, 4.0])
print(json.dumps([rm.rotation_matrix_from_quat(q).tolist(),
                  rm.quat_mul(q, [1.0, 0.0, 0.0, 0.0]).tolist(),
                  rm.quat_rotate([1.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0]).tolist(),
                  rm.rotvec_from_rotation_matrix(np.eye(3)).tolist()]))
"""


@pytest.mark.slow
@pytest.mark.parametrize("backend", ["numpy", pytest.param("numba", marks=pytest.mark.skipif(
    importlib.util.find_spec("numba") is None, reason="numba is not installed"))])
def test_the_package_works_with_docstrings_stripped(backend):
    """``python -OO`` strips docstrings: the runtime reads kernel signatures, not prose."""
    import json
    import os

    env = dict(os.environ, RIGIDMOTION_BACKEND=backend)
    done = subprocess.run([sys.executable, "-OO", "-c", _STRIPPED], capture_output=True,
                          text=True, env=env)
    assert done.returncode == 0, done.stderr[-3000:]
    R, pq, v, r = json.loads(done.stdout)
    # [1, 2, 3, 4] / sqrt(30): the matrix of notes eq. (2.86) written out by hand
    w, x, y, z = 1 / 30 ** 0.5, 2 / 30 ** 0.5, 3 / 30 ** 0.5, 4 / 30 ** 0.5
    expected = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    np.testing.assert_allclose(R, expected, rtol=0, atol=1e-15)
    assert pq == [1.0, 2.0, 3.0, 4.0]
    assert v == [1.0, 2.0, 3.0]
    assert r == [0.0, 0.0, 0.0]


def test_every_generated_kernel_carries_its_signature_as_data():
    from rigidmotion import _backend

    files = sorted((ROOT / "src/rigidmotion/_generated").glob("[!_]*.py"))
    for path in files:
        module = importlib.import_module(f"rigidmotion._generated.{path.stem}")
        for name in module.__all__:
            kernel = getattr(module, name)
            sig = kernel.signature
            params = list(inspect.signature(kernel).parameters)
            assert params == list(sig["inputs"]) + ["out_" + a for a in sig["outputs"]], name
            assert isinstance(sig["guarded"], bool)
            assert _backend._spec(kernel)[1] == len(sig["inputs"])


def test_the_suite_runs_hypothesis_without_deadlines_and_reproducibly():
    """The profile of conftest.py holds for every property test, those with settings of their
    own (``@settings(max_examples=...)``) included: no deadline anywhere."""
    from hypothesis import settings

    assert settings.default.deadline is None
    assert settings.default.derandomize or settings._current_profile == "explore"
    assert settings.default.print_blob
    checked = 0
    for path in sorted((ROOT / "tests").glob("test_*.py")):
        module = importlib.import_module(path.stem)
        for name, func in vars(module).items():
            own = getattr(func, "_hypothesis_internal_use_settings", None)
            if name.startswith("test_") and own is not None:
                assert own.deadline is None, f"{path.name}::{name} has a deadline"
                checked += 1
    assert checked > 20, f"only {checked} property tests found"


def test_every_extreme_bound_in_the_generated_code_is_a_named_constant():
    """The guards of the notebooks are written with the bounds of rigidmotion.numerics, on
    which the careful paths of the runtime rely: no other extreme number may appear."""
    from rigidmotion import numerics

    named = {numerics.SQUARES_MIN, numerics.SQUARES_MAX, numerics.PRODUCT_SQUARES_MAX}
    generated = ROOT / "src/rigidmotion/_generated"
    found = {}
    for path in sorted(generated.rglob("*.py")):
        for literal in re.findall(r"\b\d+(?:\.\d*)?e[-+]?\d+\b", path.read_text(encoding="utf-8")):
            value = float(literal)
            if not 1e-100 < abs(value) < 1e100:
                found.setdefault(value, path.name)
    assert found, "no guard bound found in the generated code"
    strays = {v: name for v, name in found.items() if v not in named}
    assert not strays, f"bounds that are not constants of rigidmotion.numerics: {strays}"
