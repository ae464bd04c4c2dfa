"""The equation ledger (book/ledger.yml) and the errata (book/errata.yml) are complete and true.

The expected items are written out here from the numbering of the notes, not read from the
ledger, so an item that drops out of the ledger fails the test. Every entry that claims a check
must point at a `# notes: ...` marker, the first line of a code cell of its chapter, and that cell
must be stored executed and must assert or show something that nbval compares. Each errata
record says whose error it is (the notes', the text extraction's, or cannot tell).
"""

from __future__ import annotations

import json
import pathlib
import re
from collections import Counter

import pytest
import sympy
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
LEDGER_FILE = yaml.safe_load((BOOK / "ledger.yml").read_text(encoding="utf-8"))
LEDGER = LEDGER_FILE["ledger"]
BOOK_RESULTS = LEDGER_FILE.get("book") or []
BIB_KEYS = set(re.findall(r"^@\w+\{([^,\s]+),",
                          (BOOK / "references.bib").read_text(encoding="utf-8"), re.MULTILINE))
ERRATA_FILE = yaml.safe_load((BOOK / "errata.yml").read_text(encoding="utf-8"))
ERRATA = ERRATA_FILE["errata"]
UNCHECKED = ERRATA_FILE.get("unchecked", [])

STATUSES = {"verified", "definition", "erratum", "not applicable", "figure"}
CHECKED = {"verified", "erratum", "figure"}
KINDS = {"typo", "sign", "swapped symbols", "wrong index", "wrong formula", "flawed argument",
         "omission", "extraction loss"}
SOURCES = {"notes", "extraction", "cannot tell"}


def _numbered(prefix, chapter, first, last):
    return [f"{prefix}{chapter}.{n}" for n in range(first, last + 1)]


def _equations(chapter, last):
    return [f"({chapter}.{n})" for n in range(1, last + 1)]


# The numbered items of chapters 1-3 of the notes. Automatically numbered equations do not skip
# a number: (2.55) and (2.102), missing from the extracted text, are losses of the extraction.
EXPECTED = (
    _equations(1, 8) + _equations(2, 107) + _equations(3, 17)
    + _numbered("definition ", 1, 1, 3) + _numbered("definition ", 2, 1, 9)
    + _numbered("theorem ", 2, 1, 9)
    + ["lemma 2.1"] + _numbered("lemma ", 3, 1, 4)
    + _numbered("table ", 2, 1, 3)
    + _numbered("figure ", 1, 1, 2) + _numbered("figure ", 2, 1, 11)
)

ITEM_RE = re.compile(r"\(\d\.\d+\)|(?:definition|theorem|lemma|table|figure) \d\.\d+(?!\d)")


def _listed(marker):
    """The items a marker line lists: those before the optional ' -- ' comment."""
    head = marker.removeprefix("# notes:").split(" -- ")[0]
    return set(ITEM_RE.findall(head))


def _marked_cells(chapter, marker):
    path = BOOK / f"{chapter}.ipynb"
    nb = json.loads(path.read_text(encoding="utf-8"))
    cells = []
    for cell in nb["cells"]:
        if cell["cell_type"] != "code":
            continue
        lines = "".join(cell["source"]).splitlines()
        if lines and lines[0].rstrip() == marker:
            cells.append(cell)
    return cells


def _check_pointer(entry):
    """The chapter exists, the marker lists the item, and its cells are executed checks."""
    chapter, marker, item = entry["chapter"], entry["marker"], entry["item"]
    assert (BOOK / f"{chapter}.ipynb").exists(), f"{item}: book/{chapter}.ipynb does not exist"
    assert isinstance(marker, str) and marker.startswith("# notes: "), (
        f"{item}: marker {marker!r} is not a '# notes: ...' line")
    assert item in _listed(marker), f"{item}: the marker {marker!r} does not list it"
    cells = _marked_cells(chapter, marker)
    assert cells, f"{item}: no code cell of {chapter}.ipynb starts with {marker!r}"
    for cell in cells:
        source = "".join(cell["source"])
        assert isinstance(cell["execution_count"], int), (
            f"{item}: the cell marked {marker!r} in {chapter}.ipynb is stored unexecuted")
        assert "assert" in source or cell.get("outputs"), (
            f"{item}: the cell marked {marker!r} in {chapter}.ipynb neither asserts nor shows "
            "anything")


def test_the_expected_list_is_the_notes_numbering():
    assert len(EXPECTED) == len(set(EXPECTED)) == 132 + 12 + 9 + 5 + 3 + 13


def test_every_numbered_item_is_in_the_ledger():
    missing = [item for item in EXPECTED if item not in {e["item"] for e in LEDGER}]
    assert not missing, f"items of the notes missing from book/ledger.yml: {missing}"


def test_no_item_appears_twice_and_nothing_else_is_listed():
    counts = Counter(e["item"] for e in LEDGER)
    assert not [i for i, n in counts.items() if n > 1], "items listed twice in book/ledger.yml"
    assert set(counts) <= set(EXPECTED), f"unknown items: {sorted(set(counts) - set(EXPECTED))}"


@pytest.mark.parametrize("entry", LEDGER, ids=lambda e: e["item"])
def test_ledger_entry(entry):
    assert set(entry) - {"see"} == {"item", "status", "chapter", "marker", "note"}, entry
    assert entry["status"] in STATUSES, f"{entry['item']}: unknown status {entry['status']!r}"
    assert isinstance(entry["note"], str) and entry["note"].strip(), f"{entry['item']}: no note"
    if entry["status"] == "not applicable":
        assert entry["marker"] is None, f"{entry['item']}: a not-applicable item has no marker"
    elif entry["status"] in CHECKED:
        _check_pointer(entry)
    elif entry["marker"] is not None:          # a definition may point at the cell that models it
        _check_pointer(entry)


@pytest.mark.parametrize("item", ["(2.55)", "(2.102)"])
def test_the_gaps_of_the_extracted_text_are_extraction_losses(item):
    entry = {e["item"]: e for e in LEDGER}[item]
    assert entry["status"] == "erratum", f"{item}: {entry['status']!r}, not an erratum"
    assert item in _listed(entry["marker"]), f"{item}: marker {entry['marker']!r} does not list it"
    records = [r for r in ERRATA if r["item"] == item]
    assert records and all(r["kind"] == "extraction loss" and r["source"] == "extraction"
                           for r in records), f"{item}: not recorded as an extraction loss"


def test_the_lost_step_of_2_55_is_the_product_ki_j():
    # the record of (2.55) must state the product the lost line derives, with Hamilton's table
    record = next(r for r in ERRATA if r["item"] == "(2.55)")
    i, j, k = (sympy.Quaternion(*row) for row in ([0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]))
    assert record["corrected"].replace(" ", "") == "ki=j" and k * i == j


def test_nothing_is_left_not_applicable():
    assert not [e["item"] for e in LEDGER if e["status"] == "not applicable"]


def test_figures_are_counted_apart():
    figures = {e["item"] for e in LEDGER if e["status"] == "figure"}
    assert figures == {i for i in EXPECTED if i.startswith("figure ")}, (
        "the status 'figure' must be exactly the figure items")


@pytest.mark.parametrize("item,see", [("definition 2.3", "(2.21)"), ("definition 2.8", "(2.64)")])
def test_definitions_that_print_an_error_point_at_its_record(item, see):
    entry = {e["item"]: e for e in LEDGER}[item]
    assert entry["status"] == "erratum" and entry.get("see") == see, entry
    assert any(r["item"] == see for r in ERRATA), f"{see} has no errata record"


def test_the_identity_of_2_10_as_the_ledger_states_it():
    # (Cu)^x = det(C) C^{-T} u^x C^{-1} for every invertible C; det(C) C u^x C^T only for an
    # orthogonal C (C = 2I is a counterexample), and C u^x C^T for a rotation
    u = sympy.Matrix(sympy.symbols("u1:4"))
    C = sympy.Matrix(3, 3, sympy.symbols("c1:10"))

    def hat(v):
        return sympy.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])

    # times C on the right: (Cu)^x C = det(C) C^{-T} u^x = adj(C)^T u^x, a polynomial identity
    assert sympy.expand(hat(C * u) * C - C.adjugate().T * hat(u)) == sympy.zeros(3, 3)
    assert sympy.expand(C.adjugate().T * C.T - C.det() * sympy.eye(3)) == sympy.zeros(3, 3)
    two = 2 * sympy.eye(3)
    assert hat(two * u) != two.det() * two * hat(u) * two.T
    note = {e["item"]: e for e in LEDGER}["(2.10)"]
    assert note["status"] == "verified"
    assert "det(C) C^{-T} u^x C^{-1}" in note["note"] and "orthogonal C" in note["note"]


def test_errata_and_ledger_agree():
    with_record = {r["item"] for r in ERRATA}
    seen = {e["item"] for e in LEDGER if e.get("see") in with_record}
    erratum_entries = {e["item"] for e in LEDGER if e["status"] == "erratum"}
    missing = sorted(erratum_entries - with_record - seen)
    assert not missing, f"erratum entries without an errata.yml record: {missing}"
    erratum_entries -= seen
    stray = sorted(with_record - erratum_entries)
    assert not stray, f"errata.yml records whose item is not an erratum entry: {stray}"


@pytest.mark.parametrize("record", ERRATA, ids=lambda r: f"{r['item']} {r['where']}")
def test_errata_record(record):
    assert set(record) == {"item", "chapter", "marker", "where", "printed", "corrected", "kind",
                           "source", "note"}, record
    assert record["kind"] in KINDS, (
        f"{record['item']}: kind {record['kind']!r} not in {sorted(KINDS)}")
    _check_source(record)
    assert record["printed"].strip() and record["corrected"].strip()
    assert record["printed"] != record["corrected"]
    chapter = {e["item"]: e["chapter"] for e in LEDGER}[record["item"]]
    assert record["chapter"] == chapter, f"{record['item']}: chapter differs from the ledger's"
    _check_pointer(record)


@pytest.mark.parametrize("slip", UNCHECKED, ids=lambda r: f"{r['item']} {r['where']}")
def test_unchecked_slip(slip):
    assert set(slip) == {"item", "chapter", "where", "printed", "corrected", "kind", "source",
                         "note"}, slip
    assert slip["kind"] in KINDS
    assert slip["item"] in EXPECTED
    _check_source(slip)


def _check_source(record):
    """Whose error: an extraction loss is the extraction's; a note never contradicts the source."""
    where = f"{record['item']} ({record['where']})"
    assert record["source"] in SOURCES, f"{where}: source {record['source']!r}"
    assert (record["kind"] == "extraction loss") == (record["source"] == "extraction"), (
        f"{where}: kind {record['kind']!r} with source {record['source']!r}")
    says_cannot_tell = "cannot tell" in record["note"].lower()
    assert says_cannot_tell == (record["source"] == "cannot tell"), (
        f"{where}: source {record['source']!r}, but the note reads {record['note']!r}")


def test_single_glyph_slips_are_not_attributed():
    # the places where a letter, an index or a superscript differs and nothing else in the text
    # tells whose slip it is (written out here from the notes, not read from errata.yml)
    undecided = {("(2.1)", "(2.1)"), ("(2.7)", "(2.7), left-hand side"), ("(2.18)", "(2.18)"),
                 ("(2.51)", "(2.51), first line"), ("(2.52)", "(2.52), middle step"),
                 ("(2.64)", "(2.64)"),
                 ("lemma 3.2", "proof, third line of the right-hand side")}
    records = {(r["item"], r["where"]): r["source"] for r in ERRATA + UNCHECKED}
    wrong = {k: records.get(k) for k in undecided if records.get(k) != "cannot tell"}
    assert not wrong, f"attributed without evidence: {wrong}"


def test_the_check_fails_on_a_missing_marker():
    # the pointer check itself must reject a marker that no cell carries
    entry = {"item": "(2.1)", "chapter": "vectors", "marker": "# notes: (2.1) -- no such cell"}
    with pytest.raises(AssertionError):
        _check_pointer(entry)


# The book's own results, beyond the notes: each is a labelled equation of a chapter, checked
# by a marked cell, with the references it follows.

BOOK_MARKER = re.compile(r"^# book: \(([a-z0-9-]+(?:, [a-z0-9-]+)*)\)(?: -- .*)?$")


LABEL = re.compile(r"^:label: ([\w-]+)\s*$|\$\$ *\(([\w-]+)\)", re.MULTILINE)


def _labels(chapter):
    """The labels of the displayed equations of a chapter's Markdown: a ``:label:`` line of a
    math block, or the ``$$ (label)`` that closes a dollar-math display."""
    nb = json.loads((BOOK / f"{chapter}.ipynb").read_text(encoding="utf-8"))
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    return {a or b for a, b in LABEL.findall(text)}


def _check_book_pointer(entry):
    chapter, marker, item = entry["chapter"], entry["marker"], entry["item"]
    assert (BOOK / f"{chapter}.ipynb").exists(), f"{item}: book/{chapter}.ipynb does not exist"
    m = BOOK_MARKER.match(marker or "")
    assert m and item in m.group(1).split(", "), (
        f"{item}: marker {marker!r} is not a '# book: (<labels>)' line that lists it")
    assert item in _labels(chapter), f"{item}: no displayed equation of {chapter} has this label"
    cells = _marked_cells(chapter, marker)
    assert cells, f"{item}: no code cell of {chapter}.ipynb starts with {marker!r}"
    for cell in cells:
        assert isinstance(cell["execution_count"], int), f"{item}: its cell is stored unexecuted"
        assert "assert" in "".join(cell["source"]) or cell.get("outputs"), (
            f"{item}: the cell marked {marker!r} neither asserts nor shows anything")


@pytest.mark.parametrize("entry", BOOK_RESULTS, ids=lambda e: e["item"])
def test_book_result(entry):
    assert set(entry) == {"item", "status", "chapter", "marker", "references", "note"}, entry
    assert entry["status"] == "derived", f"{entry['item']}: status {entry['status']!r}"
    assert isinstance(entry["note"], str) and entry["note"].strip(), f"{entry['item']}: no note"
    refs = entry["references"]
    assert refs and set(refs) <= BIB_KEYS, (
        f"{entry['item']}: references {refs} not all keys of book/references.bib")
    _check_book_pointer(entry)


def test_book_results_are_listed_once_and_apart_from_the_notes():
    counts = Counter(e["item"] for e in BOOK_RESULTS)
    assert not [i for i, n in counts.items() if n > 1], "book results listed twice"
    assert not set(counts) & set(EXPECTED)


def test_every_book_equation_a_function_cites_is_in_the_ledger():
    import inspect

    import rigidmotion

    listed = {e["item"] for e in BOOK_RESULTS}
    cited = {}
    for name in rigidmotion.__all__:
        doc = inspect.getdoc(getattr(rigidmotion, name)).split("Parameters\n")[0]
        for run in re.findall(r"\(book: ([a-z0-9-]+(?:,\s+[a-z0-9-]+)*)\)", doc):
            for label in re.split(r",\s+", run):
                cited.setdefault(label, name)
    missing = {label: name for label, name in cited.items() if label not in listed}
    assert not missing, f"book equations cited by docstrings but not in ledger.yml: {missing}"


def test_the_book_pointer_check_fails_on_a_wrong_label():
    entry = {"item": "no-such-label", "chapter": "vectors", "marker": "# book: (no-such-label)"}
    with pytest.raises(AssertionError):
        _check_book_pointer(entry)
