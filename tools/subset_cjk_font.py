"""Write the book's CJK fallback font: Noto Sans SC cut down to the characters the book uses.

The book is in English with Chinese terms and titles from the notes. A reader whose system has
no CJK font (many Linux installations, CI machines) would see boxes for them, so the style
sheet names the usual system fonts first and this subset last (``book/_static/rigidmotion.css``);
a browser downloads it only for a character no earlier font has.

Source: Noto Sans CJK SC Regular (SIL Open Font License 1.1), from Debian's ``fonts-noto-cjk``
(``apt-get install fonts-noto-cjk``). Output: ``book/_static/fonts/rigidmotion-cjk-sc.woff``.
Re-run after adding Chinese characters to the book; ``--check`` only tells whether every CJK
character of the sources is in the font (exit 1 if not).

Usage: python tools/subset_cjk_font.py [--check]
"""

from __future__ import annotations

import argparse
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
FONT = ROOT / "book" / "_static" / "fonts" / "rigidmotion-cjk-sc.woff"
SOURCES = ["book/*.md", "book/*.ipynb", "book/*.yml", "book/*.bib", "book/*.py", "_config.yml",
           "_toc.yml"]
# CJK punctuation, ideographs (with extension A and compatibility ones), full-width forms.
CJK = re.compile(r"[\u3000-\u303f\u3400-\u4dbf\u4e00-\u9fff\uf900-\ufaff\uff00-\uffef]")
# The font family the style sheet names; the name table of the subset says the same.
FAMILY = "Rigidmotion CJK SC"


def used_characters() -> set[str]:
    chars: set[str] = set()
    for pattern in SOURCES:
        for path in sorted(ROOT.glob(pattern)):
            chars |= set(CJK.findall(path.read_text(encoding="utf-8")))
    return chars


def _source_font() -> tuple[str, int]:
    result = subprocess.run(["fc-match", "Noto Sans CJK SC:style=Regular",
                             "--format=%{family}\n%{file}\n%{index}"],
                            capture_output=True, text=True, check=True)
    family, path, index = result.stdout.splitlines()
    if "Noto Sans CJK SC" not in family:
        raise SystemExit("Noto Sans CJK SC is not installed: apt-get install fonts-noto-cjk")
    return path, int(index)


def write_subset(chars: set[str]) -> None:
    from fontTools import subset, ttLib

    path, index = _source_font()
    font = ttLib.TTFont(path, fontNumber=index, lazy=False, recalcTimestamp=False)
    options = subset.Options()
    options.flavor = "woff"
    options.layout_features = ["*"]
    options.name_IDs = ["*"]
    options.notdef_outline = True
    subsetter = subset.Subsetter(options)
    subsetter.populate(text="".join(sorted(chars)))
    subsetter.subset(font)
    for record in font["name"].names:  # a renamed subset, as the licence asks of a modified font
        if record.nameID in (1, 4, 16):
            record.string = FAMILY
        elif record.nameID == 6:
            record.string = FAMILY.replace(" ", "")
    font.flavor = "woff"
    FONT.parent.mkdir(parents=True, exist_ok=True)
    font.save(FONT, reorderTables=True)


def missing_characters(chars: set[str]) -> set[str]:
    from fontTools import ttLib

    if not FONT.is_file():
        return chars
    cmap = ttLib.TTFont(FONT).getBestCmap()
    return {ch for ch in chars if ord(ch) not in cmap and not ch.isspace()}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args(argv)
    chars = used_characters()
    if not args.check:
        write_subset(chars)
        print(f"{FONT.relative_to(ROOT)}: {len(chars)} characters, {FONT.stat().st_size} bytes")
    missing = missing_characters(chars)
    if missing:
        print(f"not in {FONT.relative_to(ROOT)}: {''.join(sorted(missing))} "
              "(run python tools/subset_cjk_font.py)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
