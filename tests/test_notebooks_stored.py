"""The stored notebooks are complete references for nbval.

nbval compares each code cell's new outputs with the stored ones, but it silently skips cells
stored without an execution count, and it cannot compare images. These tests make sure every
chapter is stored fully executed, top to bottom, with nothing switched off.
"""

from __future__ import annotations

import json
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
TOC = (ROOT / "_toc.yml").read_text(encoding="utf-8")


def _code_cells(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    return [c for c in nb["cells"] if c["cell_type"] == "code"]


def test_there_are_chapters():
    assert len(NOTEBOOKS) >= 4


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_every_code_cell_is_stored_executed_in_order(path):
    cells = [c for c in _code_cells(path) if "".join(c["source"]).strip()]
    counts = [c["execution_count"] for c in cells]
    unexecuted = [i for i, n in enumerate(counts) if n is None]
    assert not unexecuted, f"{path.name}: code cells {unexecuted} are stored unexecuted"
    assert counts == list(range(1, len(cells) + 1)), (
        f"{path.name}: execution counts {counts} are not 1..n; re-run it top to bottom "
        "(make export NB=book/" + path.name + ")")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_cell_is_skipped_and_only_timings_are_ignored(path):
    for cell in _code_cells(path):
        src = "".join(cell["source"])
        assert "NBVAL_SKIP" not in src and "NBVAL_RAISES_EXCEPTION" not in src, (
            f"{path.name}: a cell switches nbval off:\n{src}")
        if "NBVAL_IGNORE_OUTPUT" in src:
            # Timings truly vary from run to run; nothing else may hide from the comparison.
            assert re.search(r"perf_counter|timeit", src) and "assert" not in src, (
                f"{path.name}: NBVAL_IGNORE_OUTPUT on a cell that is not a timing:\n{src}")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_error_and_no_volatile_output(path):
    for cell in _code_cells(path):
        for out in cell.get("outputs", []):
            assert out["output_type"] != "error", f"{path.name}: a stored output is an error"
            text = json.dumps(out.get("data", out.get("text", "")))
            assert not re.search(r" at 0x[0-9a-f]{6,}", text), (
                f"{path.name}: an output holds a memory address, which differs on every run")
            data = out.get("data", {})
            assert not ("image/png" in data and "text/latex" in data), (
                f"{path.name}: a sympy expression is stored as a PNG; use "
                "sp.init_printing(use_latex='mathjax') so the book typesets it")
            assert "/tmp/" not in text and "/home/" not in text, (
                f"{path.name}: an output holds a path of the machine that ran it")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_chapter_is_in_the_toc(path):
    assert f"book/{path.stem}" in TOC, f"{path.name} is not listed in _toc.yml"


GENERATING = [p for p in NOTEBOOKS if "GeneratedModule(" in p.read_text(encoding="utf-8")]


#: What a chapter uses the package's kernels with: the generated modules, or the public
#: functions (the figure helpers of ``rigidmotion.figures`` are not derivations under test).
_USES_KERNELS = re.compile(r"rigidmotion\._generated"
                           r"|from rigidmotion(\.(?!figures|codegen|numerics)\w+)? import"
                           r"|import rigidmotion\b(?!\.)")


@pytest.mark.parametrize("path", GENERATING, ids=lambda p: p.name)
def test_a_chapter_exports_its_kernels_before_it_tests_them(path):
    """One pass of ``make export``: the export cell (write, or drift check, then install) comes
    before the first cell that uses the package's kernels, and its stored output is the status
    line, the same in both modes."""
    cells = _code_cells(path)
    exports = [i for i, c in enumerate(cells) if ".export()" in "".join(c["source"])]
    assert exports, f"{path.name} builds a module but never exports it"
    uses = [i for i, c in enumerate(cells) if _USES_KERNELS.search("".join(c["source"]))]
    assert not uses or exports[0] < uses[0], (
        f"{path.name}: code cell {uses[0]} uses the package before the export cell "
        f"{exports[0]}: the chapter would test the committed kernels, not what it derived")
    outputs = "".join("".join(o.get("text", "")) for o in cells[exports[0]].get("outputs", []))
    assert "kernels, as derived here" in outputs, (
        f"{path.name}: the stored output of the export cell must be its status line")


def test_every_generated_module_comes_from_a_stored_notebook():
    generated = ROOT / "src/rigidmotion/_generated"
    for module in sorted(generated.glob("[!_]*.py")):
        notebook = ROOT / module.read_text(encoding="utf-8").split()[3]
        assert notebook.exists(), f"{module.name} comes from {notebook.name}, which is missing"
        sources = "".join("".join(c["source"]) for c in _code_cells(notebook))
        assert re.search(rf"GeneratedModule\(\s*[\"']{module.stem}[\"']", sources), (
            f"{notebook.name} does not build the module {module.stem}")
