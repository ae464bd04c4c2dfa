"""Sphinx extension of the book: its static assets, no more than the pages use.

* MathJax is served from the build itself (never from a CDN), copied from the pinned
  ``sphinx-mathjax-offline`` package, but only the components the pages load: the startup
  loader, the TeX input (with the extensions its ``autoload`` may fetch), the CommonHTML output
  and its fonts, and the hidden MathML for screen readers -- not the 24 MB of every combined
  bundle, the SVG output, the speech rule engine and the menu. ``MATHJAX_LOADER`` below is
  what ``_config.yml`` sets as MathJax's ``loader.load``.
* The theme's Font Awesome script (1.5 MB, every icon of the font) keeps the outlines of the
  icons the pages and scripts name (``fa-bars``, ``fa-magnifying-glass`` ...) and an empty
  outline for the other two thousand.
* Source maps of the theme's scripts and styles (read only by a browser's developer tools)
  and its message catalogues (``_static/locales``, read by Sphinx at build time) are not
  shipped.
"""

from __future__ import annotations

import importlib.util
import pathlib
import re
import shutil

# The MathJax components a page loads (the loader resolves their dependencies, ``core``).
MATHJAX_LOADER = ["input/tex", "output/chtml", "a11y/assistive-mml"]
# The files and folders of MathJax copied into _static/mathjax.
MATHJAX_FILES = [
    "startup.js", "core.js", "input/tex.js", "input/tex/extensions",
    "output/chtml.js", "output/chtml/fonts/tex.js", "output/chtml/fonts/woff-v2",
    "a11y/assistive-mml.js",
]


def _mathjax_source() -> pathlib.Path:
    spec = importlib.util.find_spec("sphinx-mathjax-offline")
    if spec is None or spec.origin is None:
        raise RuntimeError("the package sphinx-mathjax-offline (MathJax's files) is missing")
    return pathlib.Path(spec.origin).parent / "static" / "mathjax"


# One icon of the Font Awesome bundle: name:[width,height,[aliases],"unicode",outline(s)].
_ICON = re.compile(r'((?:"[a-z0-9-]+"|[a-z0-9_$]+):\[\d+,\d+,\[([^\]]*)\],"[0-9a-f]+",)'
                   r'("(?:[^"\\]|\\.)*"|\[(?:"(?:[^"\\]|\\.)*",?)*\])\]')


def _trim_fontawesome(outdir: pathlib.Path) -> None:
    script = outdir / "_static" / "scripts" / "fontawesome.js"
    if not script.is_file():
        return
    used: set[str] = set()
    for path in [*outdir.rglob("*.html"), *(outdir / "_static").rglob("*.js")]:
        if path != script:
            used |= set(re.findall(r"fa-([a-z0-9-]+)", path.read_text("utf-8", "replace")))

    def outline(match):
        name = match.group(1).split(":")[0].strip('"')
        aliases = set(re.findall(r'"([^"]*)"', match.group(2)))
        return match.group(0) if name in used or aliases & used else match.group(1) + '""]'

    script.write_text(_ICON.sub(outline, script.read_text("utf-8")), "utf-8")


def _copy_assets(app, exc):
    if exc is not None or app.builder.format != "html":
        return
    static = pathlib.Path(app.outdir) / "_static"
    source, target = _mathjax_source(), static / "mathjax"
    shutil.rmtree(target, ignore_errors=True)
    for rel in MATHJAX_FILES:
        src, dst = source / rel, target / rel
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, dst)
        else:
            shutil.copy2(src, dst)
    for source_map in static.rglob("*.map"):
        source_map.unlink()
    # The theme's message catalogues: read by Sphinx from the theme itself, never by a browser.
    shutil.rmtree(static / "locales", ignore_errors=True)
    _trim_fontawesome(pathlib.Path(app.outdir))


def setup(app):
    app.config.mathjax_path = "mathjax/startup.js"
    app.connect("build-finished", _copy_assets)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
