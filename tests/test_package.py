"""Properties of the package as a whole: what importing it costs, and its documentation."""

from __future__ import annotations

import doctest
import importlib
import inspect
import pathlib
import re
import subprocess
import sys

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
    assert re.search(r"\(\d\.\d+\)", doc), f"{func.__name__}: docstring names no equation"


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
