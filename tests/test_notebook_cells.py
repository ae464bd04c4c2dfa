"""No code cell of the book throws a computed value away.

A notebook shows the value of a cell's *last* expression only. An expression statement
anywhere else (``a == b, c == d`` followed by another line, or a comparison left in a
function body) is evaluated and discarded: a check that looks like a check but can never
fail and is never seen. Calls (``plt.show()``, ``verify(...)``), docstrings and other string
literals, ``...`` and assignment expressions are kept for their effect and are allowed, and
so is an expression directly in the body of a ``try`` with an ``except`` clause: it is there
to raise (``a @ b`` of mismatched shapes), not for its value.
"""

from __future__ import annotations

import ast
import json
import pathlib

import pytest

BOOK = pathlib.Path(__file__).resolve().parents[1] / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))

#: Expression statements that are evaluated for their effect, not for their value.
KEPT_FOR_EFFECT = (ast.Call, ast.Await, ast.Yield, ast.YieldFrom, ast.NamedExpr)


def _python_source(source: str) -> str:
    """The cell without IPython magics and shell escapes (blanked, so line numbers stay)."""
    return "\n".join("" if line.lstrip().startswith(("%", "!")) else line
                     for line in source.splitlines())


def discarded_expressions(source: str) -> list[int]:
    """Line numbers of the expression statements of a cell whose value is thrown away.

    The last top-level statement is exempt (the notebook displays it); so are the
    statements in :data:`KEPT_FOR_EFFECT`, string literals, ``...`` and the expressions
    of a ``try`` body that has handlers. Statements inside function and class bodies and
    inside loops count like top-level ones.
    """
    tree = ast.parse(_python_source(source))
    exempt = {id(tree.body[-1])} if tree.body else set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Try) and node.handlers:
            exempt.update(id(statement) for statement in node.body)
    lines = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Expr) or id(node) in exempt:
            continue
        value = node.value
        if isinstance(value, KEPT_FOR_EFFECT):
            continue
        if isinstance(value, ast.Constant) and (isinstance(value.value, str)
                                                or value.value is Ellipsis):
            continue
        lines.append(node.lineno)
    return sorted(lines)


def discarded_in_notebook(notebook: dict) -> list[tuple[str, int]]:
    """``(cell id or index, line)`` of every discarded expression in a notebook's code cells."""
    found = []
    for index, cell in enumerate(notebook.get("cells", [])):
        if cell.get("cell_type") != "code":
            continue
        source = cell.get("source", "")
        source = "".join(source) if isinstance(source, list) else source
        for line in discarded_expressions(source):
            found.append((str(cell.get("id", index)), line))
    return found


def _cell(source: str) -> dict:
    return {"cell_type": "code", "id": "synthetic", "metadata": {}, "outputs": [],
            "execution_count": None, "source": source}


# --- the checker itself ---------------------------------------------------------------

def test_flags_a_tuple_of_comparisons_followed_by_another_statement():
    source = ("x = 1\n"
              "(x == 1).real, x == 2,\n"      # a trailing comma makes a tuple, then ...
              "x == 3\n")                     # ... only this last comparison is shown
    assert discarded_expressions(source) == [2]
    notebook = {"cells": [{"cell_type": "markdown", "source": "x == 1"}, _cell(source)]}
    assert discarded_in_notebook(notebook) == [("synthetic", 2)]


def test_flags_bare_names_attributes_and_comparisons_anywhere():
    source = ("import math\n"
              "math.pi\n"
              "def f(y):\n"
              "    y > 0\n"
              "    return y\n"
              "for k in range(2):\n"
              "    k\n"
              "f(1)\n")
    assert discarded_expressions(source) == [2, 4, 7]


def test_accepts_an_expression_that_is_meant_to_raise():
    source = ("try:\n"
              "    [1, 2] + 3\n"
              "except TypeError as err:\n"
              "    print(err)\n"
              "try:\n"
              "    [1, 2] + 3\n"
              "finally:\n"
              "    pass\n"
              "x = 0\n")
    assert discarded_expressions(source) == [6]   # no handler: nothing to raise for


def test_accepts_last_expression_calls_strings_and_magics():
    source = ('"""A docstring."""\n'
              "%matplotlib inline\n"
              "import math\n"
              "print(math.pi)\n"
              "def g():\n"
              '    """Docstring."""\n'
              "    ...\n"
              "(n := 3)\n"
              "math.pi, math.e\n")
    assert discarded_expressions(source) == []
    assert discarded_expressions("") == []


def test_source_given_as_a_list_of_lines():
    notebook = {"cells": [dict(_cell(""), source=["a = 1\n", "a\n", "a + 1\n"])]}
    assert discarded_in_notebook(notebook) == [("synthetic", 2)]


# --- the book -------------------------------------------------------------------------

def test_the_book_has_notebooks():
    assert NOTEBOOKS, f"no notebooks found in {BOOK}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_discarded_expression_in_book_cells(path):
    notebook = json.loads(path.read_text(encoding="utf-8"))
    found = discarded_in_notebook(notebook)
    assert not found, (f"{path.name}: expression statements whose value is thrown away "
                       f"(cell id, line): {found}")
