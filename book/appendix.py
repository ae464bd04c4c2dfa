"""The plumbing of the appendices: the ledger, the errata and the function map.

It loads ``ledger.yml`` and ``errata.yml``, finds the code cell of a chapter that a marker
``# notes: ...`` names, and turns both into Markdown: the notes' numbers written as
"notes (2.21)" so that they never read as the book's own equation numbers, and a link to the
section of the chapter that holds the marked cell. This module is part of the book, not of
the installed package.

The anchor of a section is the id Sphinx gives it: docutils' ``make_id`` of the heading's
text, the text being what the heading shows (math by its TeX source, code and emphasis by
their text). Where two headings of a page would get the same id, or a heading has no
letters an id can keep, the link goes to the page.
"""

from __future__ import annotations

import json
import pathlib
import re
from collections import Counter
from typing import NamedTuple

import yaml
from docutils.nodes import make_id

__all__ = ["BOOK_CITATION", "HERE", "Section", "book_labels", "book_results", "chapter_title",
           "load", "marked_cells", "notes_chapter", "notes_refs", "section_link", "section_of",
           "text", "math"]

#: The directory of the book's sources (this file sits there).
HERE = pathlib.Path(__file__).resolve().parent

_ITEM = r"(?:\(\d\.\d+\)|(?:definition|theorem|lemma|table|figure) \d\.\d+(?!\d)|§\d(?:\.\d+)*)"
#: A run of the notes' references: "(2.89), (2.90)", "(3.15)-(3.17)", "lemma 3.3".
_RUN = re.compile(rf"(?<![\w.]){_ITEM}(?:(?:, | and |-|–){_ITEM})*")


def book_results():
    """The book's own results beyond the notes (the ``book`` list of ledger.yml), as dicts."""
    return yaml.safe_load((HERE / "ledger.yml").read_text(encoding="utf-8")).get("book") or []


#: A docstring's citation of the book's own equations: "(book: se3-exp, se3-V)".
BOOK_CITATION = re.compile(r"\(book: ([a-z0-9-]+(?:,\s+[a-z0-9-]+)*)\)")


def book_labels(doc):
    """The labels of the book's equations that a docstring cites, in order, once each."""
    found = []
    for run in BOOK_CITATION.findall(doc):
        found += [label for label in re.split(r",\s+", run) if label not in found]
    return found


def load():
    """The ledger entries, the errata records and the unchecked slips, as lists of dicts."""
    ledger = yaml.safe_load((HERE / "ledger.yml").read_text(encoding="utf-8"))["ledger"]
    errata = yaml.safe_load((HERE / "errata.yml").read_text(encoding="utf-8"))
    return ledger, errata["errata"], errata["unchecked"]


def notes_chapter(item):
    """1, 2 or 3: the chapter of the notes an item such as "(2.34)" or "lemma 3.1" is in."""
    return int(re.search(r"(\d)\.\d+", item).group(1))


def notes_refs(s):
    """``s`` with every reference to the notes prefixed "notes": "(2.21)" -> "notes (2.21)"."""
    return _RUN.sub(lambda m: m.group(0) if s[:m.start()].endswith("notes ")
                    else "notes " + m.group(0), s)


def text(s):
    """Plain text for Markdown (a table cell or a paragraph), the notes' numbers marked."""
    return re.sub(r"([\\`*_\[\]<>|$])", r"\\\1", notes_refs(s))


def math(s):
    """Inline math; a bare | would end a table cell."""
    return "$" + s.replace("|", r"\vert ") + "$"


def _cells(chapter):
    return json.loads((HERE / f"{chapter}.ipynb").read_text(encoding="utf-8"))["cells"]


def _first_line(cell):
    lines = "".join(cell["source"]).splitlines()
    return lines[0].rstrip() if lines else ""


def marked_cells(chapter, marker):
    """Indices of the code cells of ``chapter`` whose first line is ``marker``."""
    cells = _cells(chapter)
    return [i for i, c in enumerate(cells) if c["cell_type"] == "code" and _first_line(c) == marker]


_FENCE = re.compile(r"^(```|~~~)")
_HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def _headings(cell):
    """The (level, text) of the Markdown headings of a cell, outside code fences."""
    found, fenced = [], False
    for line in "".join(cell["source"]).splitlines():
        if _FENCE.match(line.strip()):
            fenced = not fenced
        elif not fenced and (m := _HEADING.match(line)):
            found.append((len(m.group(1)), m.group(2)))
    return found


def _display(heading):
    """A heading as Markdown for a link's text: roles and links by their text, math kept."""
    s = re.sub(r"\{[\w:-]+\}`([^`<]*?)(?:\s*<[^`]*>)?`", r"\1", heading)
    return re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", s).replace("|", "\\|")


def _shown(heading):
    """The text a heading shows, as docutils sees it before making its id."""
    s = re.sub(r"\{[\w:-]+\}`([^`<]*?)(?:\s*<[^`]*>)?`", r"\1", heading)   # {role}`text <target>`
    s = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", s)                        # [text](url)
    parts = re.split(r"\$+([^$]*)\$+", s)                              # $math$ -> its TeX
    return "".join(p if k % 2 else re.sub(r"[`*]|(?<!\w)_|_(?!\w)", "", p)  # code, emphasis
                   for k, p in enumerate(parts))


class Section(NamedTuple):
    chapter: str     # the notebook's name, "vectors"
    title: str       # the heading as Markdown; "" for the page itself
    anchor: str      # the section's id in the built page; "" for the page itself


def chapter_title(chapter):
    """The chapter's title: the text of its first level-1 heading."""
    for cell in _cells(chapter):
        if cell["cell_type"] == "markdown":
            for level, heading in _headings(cell):
                if level == 1:
                    return _display(heading)
    return chapter


def section_of(chapter, marker):
    """The section (nearest heading below the title) before the first cell ``marker`` names."""
    cells = _cells(chapter)
    found = marked_cells(chapter, marker)
    if not found:
        return None
    ids = Counter(make_id(_shown(h)) for c in cells if c["cell_type"] == "markdown"
                  for level, h in _headings(c) if level > 1)
    current = Section(chapter, "", "")
    for cell in cells[:found[0]]:
        if cell["cell_type"] != "markdown":
            continue
        for level, heading in _headings(cell):
            if level > 1:
                anchor = make_id(_shown(heading))
                unique = anchor and ids[anchor] == 1
                current = Section(chapter, _display(heading) if unique else current.title,
                                  anchor if unique else current.anchor)
    return current


def _html_escape(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def section_link(chapter, marker, label=None):
    """Markdown for a link to the section of ``chapter`` whose cell ``marker`` names.

    The link is a raw HTML anchor (MyST resolves a page's sections by id only for pages that
    declare heading anchors); without a marker, or with a marker no cell carries, it links the
    chapter with {doc}.
    """
    section = section_of(chapter, marker) if marker else None
    if section is None:
        return f"{{doc}}`{chapter}`" if label is None else f"{{doc}}`{label} <{chapter}>`"
    title = chapter_title(chapter)
    shown = label or (title if not section.anchor else f"{title} › {section.title}")
    href = f"{chapter}.html" + (f"#{section.anchor}" if section.anchor else "")
    return f'<a class="reference internal" href="{href}">{_html_escape(shown)}</a>'
