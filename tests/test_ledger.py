"""The equation ledger (book/ledger.yml) and the errata (book/errata.yml) are complete and true.

The expected items are written out here from the numbering of the notes, not read from the
ledger, so an item that drops out of the ledger fails the test. Every entry that claims a check
must point at a `# notes: ...` marker, the first line of a code cell of its chapter, and that cell
must be stored executed and must assert or show something that nbval compares.
"""

from __future__ import annotations

import json
import pathlib
import re
from collections import Counter

import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
LEDGER = yaml.safe_load((BOOK / "ledger.yml").read_text(encoding="utf-8"))["ledger"]
ERRATA_FILE = yaml.safe_load((BOOK / "errata.yml").read_text(encoding="utf-8"))
ERRATA = ERRATA_FILE["errata"]
UNCHECKED = ERRATA_FILE.get("unchecked", [])

STATUSES = {"verified", "definition", "erratum", "not applicable", "figure"}
CHECKED = {"verified", "erratum", "figure"}
KINDS = {"typo", "sign", "swapped symbols", "wrong index", "flawed argument", "omission",
         "extraction loss"}


def _numbered(prefix, chapter, first, last):
    return [f"{prefix}{chapter}.{n}" for n in range(first, last + 1)]


def _equations(chapter, last):
    return [f"({chapter}.{n})" for n in range(1, last + 1)]


# The numbered items of chapters 1-3 of the notes. (2.55) is in the list: the notes skip it, and
# the ledger must say so ("not applicable"). (2.102) is lost in the text extraction.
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
    assert set(entry) == {"item", "status", "chapter", "marker", "note"}, entry
    assert entry["status"] in STATUSES, f"{entry['item']}: unknown status {entry['status']!r}"
    assert isinstance(entry["note"], str) and entry["note"].strip(), f"{entry['item']}: no note"
    if entry["status"] == "not applicable":
        assert entry["marker"] is None, f"{entry['item']}: a not-applicable item has no marker"
    elif entry["status"] in CHECKED:
        _check_pointer(entry)
    elif entry["marker"] is not None:          # a definition may point at the cell that models it
        _check_pointer(entry)


def test_the_gaps_of_the_notes_are_recorded():
    by_item = {e["item"]: e for e in LEDGER}
    assert by_item["(2.55)"]["status"] == "not applicable"
    assert by_item["(2.102)"]["status"] == "erratum"
    assert any(r["item"] == "(2.102)" and r["kind"] == "extraction loss" for r in ERRATA)


def test_errata_and_ledger_agree():
    with_record = {r["item"] for r in ERRATA}
    erratum_entries = {e["item"] for e in LEDGER if e["status"] == "erratum"}
    assert not erratum_entries - with_record, (
        f"erratum entries without an errata.yml record: {sorted(erratum_entries - with_record)}")
    stray = sorted(with_record - erratum_entries)
    assert not stray, f"errata.yml records whose item is not an erratum entry: {stray}"


@pytest.mark.parametrize("record", ERRATA, ids=lambda r: f"{r['item']} {r['where']}")
def test_errata_record(record):
    assert set(record) == {"item", "chapter", "marker", "where", "printed", "corrected", "kind",
                           "note"}, record
    assert record["kind"] in KINDS, (
        f"{record['item']}: kind {record['kind']!r} not in {sorted(KINDS)}")
    assert record["printed"].strip() and record["corrected"].strip()
    assert record["printed"] != record["corrected"]
    chapter = {e["item"]: e["chapter"] for e in LEDGER}[record["item"]]
    assert record["chapter"] == chapter, f"{record['item']}: chapter differs from the ledger's"
    _check_pointer(record)


@pytest.mark.parametrize("slip", UNCHECKED, ids=lambda r: f"{r['item']} {r['where']}")
def test_unchecked_slip(slip):
    assert slip["kind"] in KINDS
    assert slip["item"] in EXPECTED


def test_the_check_fails_on_a_missing_marker():
    # the pointer check itself must reject a marker that no cell carries
    entry = {"item": "(2.1)", "chapter": "vectors", "marker": "# notes: (2.1) -- no such cell"}
    with pytest.raises(AssertionError):
        _check_pointer(entry)
