"""Lines and blocks of generated Python source, and the formatter that finishes them.

An emitter builds a kernel as nested blocks (:func:`block`), each a header line and the
lines it contains, indented one level per block; it never writes indentation itself. The
finished module is formatted with ruff (:func:`ruff_format`, the version pinned in
``requirements.txt``, at the repository's line length) and must then fit in
:data:`LINE_LENGTH` columns (:func:`check_width`).
"""

from __future__ import annotations

import ast
import subprocess
import sys
import textwrap

#: The repository's line length (``[tool.ruff]`` in pyproject.toml).
LINE_LENGTH = 100
#: One level of indentation.
INDENT = "    "


def indent(lines, levels: int = 1) -> list[str]:
    """``lines`` indented by ``levels`` levels (empty lines stay empty)."""
    return [INDENT * levels + line if line else line for line in lines]


def block(header: str, *bodies) -> list[str]:
    """A compound statement: ``header`` (``def f(x):``, ``for ...:``) and its body, the lines
    of ``bodies`` (lists of lines) one level in."""
    return [header, *indent([line for body in bodies for line in body])]


def section(title: str, lines) -> list[str]:
    """``lines`` under a comment ``# title``, or nothing if there are none."""
    lines = list(lines)
    return [f"# {title}", *lines] if lines else []


#: Words whose spaces textwrap does not break at (see docstring).
_CITES = ("Notes eq. ", "Book eq. ", "book eq. ")


def docstring(paragraphs, width: int) -> list[str]:
    """A docstring of ``paragraphs`` (lists of lines, each wrapped to ``width`` columns, the
    opening quotes included), separated by empty lines."""
    wrapped = []
    for paragraph in paragraphs:
        if wrapped:
            wrapped.append("")
        for line in paragraph:
            opening = '"""' if not wrapped else ""
            # "Notes eq." and "Book eq." stay on the line of the equations they introduce
            for words in _CITES:
                line = line.replace(words, words.replace(" ", "\x00"))
            wrapped += [w.replace("\x00", " ") for w in textwrap.wrap(
                line, width, initial_indent=opening, break_long_words=False,
                break_on_hyphens=False) or [opening]]
    return [*wrapped, '"""']


def header(comment, doc, **fields) -> list[str]:
    """The lines that open a generated module: ``comment`` lines, then the docstring of the
    title and paragraph ``doc``, with ``fields`` filled in, wrapped to :data:`LINE_LENGTH`."""
    return [*(line.format(**fields) for line in comment),
            *docstring([[doc[0].format(**fields)], [doc[1].format(**fields)]], LINE_LENGTH),
            ""]


def uses_name(lines, name: str) -> bool:
    """Whether the code of ``lines`` (a module body) reads the global ``name``."""
    tree = ast.parse("\n".join(lines))
    return any(isinstance(node, ast.Name) and node.id == name for node in ast.walk(tree))


def ruff_format(text: str) -> str:
    """``text`` formatted by ``ruff format`` at :data:`LINE_LENGTH` (reads stdin, no files)."""
    command = [sys.executable, "-m", "ruff", "format", "--isolated",
               "--line-length", str(LINE_LENGTH), "--target-version", "py311", "-"]
    done = subprocess.run(command, input=text, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"ruff format failed on the generated code:\n{done.stderr}")
    return done.stdout


def check_width(text: str, name: str) -> str:
    """``text``, after checking that no line of it is longer than :data:`LINE_LENGTH`."""
    long = [(n, line) for n, line in enumerate(text.splitlines(), 1) if len(line) > LINE_LENGTH]
    if long:
        n, line = long[0]
        raise ValueError(f"{name}: {len(long)} generated line(s) longer than {LINE_LENGTH} "
                         f"columns, the first at line {n} ({len(line)} columns): {line[:60]}...")
    return text
