"""Print the single-page build of the book to one PDF, with the math typeset.

``jupyter-book build . --builder singlehtml`` writes the whole book as one page; this serves it on
127.0.0.1, opens it in headless Chromium (as the browser check does: no other host reachable),
waits until MathJax has typeset every formula, lays the page out for A4 paper (the style sheet's
``@media print`` rules: no navigation, code lines wrapped), shrinks the few display equations
and tables wider than the paper until they fit instead of being cut off, and prints it with
page numbers. It fails if the math is left untypeset (a formula with a TeX error is named).

Usage: python tools/print_pdf.py [SINGLEHTML_DIR] [PDF]   (defaults: _build/singlehtml,
_build/pdf/rigidmotion.pdf)
"""

from __future__ import annotations

import base64
import pathlib
import re
import shutil
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_rendered_book as cr  # noqa: E402  (the browser, the server)

# A4 with 15 mm margins, in inches, and the width of its text in CSS pixels.
PAPER = {"paperWidth": 8.27, "paperHeight": 11.69, "marginTop": 0.6, "marginBottom": 0.6,
         "marginLeft": 0.6, "marginRight": 0.6}
TEXT_WIDTH = round((PAPER["paperWidth"] - PAPER["marginLeft"] - PAPER["marginRight"]) * 96)

TYPESET_JS = """(async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
  await document.fonts.ready;
  return {
    containers: document.querySelectorAll("mjx-container").length,
    errors: [...document.querySelectorAll("mjx-merror")].map((e) => e.textContent).slice(0, 5),
    untypeset: [...document.querySelectorAll("span.math, div.math")]
      .filter((m) => !m.querySelector("mjx-container")).map((m) => m.textContent).slice(0, 5),
  };
})()"""

# Whatever is still wider than its box on paper is scaled down to fit it.
FIT_JS = """(() => {
  let fitted = 0;
  const fit = (el, box) => {
    const wide = el.scrollWidth;
    if (wide > box + 1) { el.style.zoom = (box / wide).toFixed(3); fitted++; }
  };
  for (const c of document.querySelectorAll("mjx-container[display='true']"))
    fit(c, c.clientWidth);
  for (const t of document.querySelectorAll("article table"))
    fit(t, t.parentElement.clientWidth);
  return fitted;
})()"""


def print_pdf(site: pathlib.Path, pdf: pathlib.Path, chromium: str) -> int:
    index = site / "index.html"
    target = cr._redirect_target(index.read_text("utf-8")) if index.is_file() else None
    page = (site / target) if target else index
    # Sphinx writes the single page where the root document is (book/intro.html) but with links
    # relative to the top of the build (_static/..., _images/...): it is printed from there.
    printed = site / "_print.html"
    printed.write_text(page.read_text("utf-8"), "utf-8")
    try:
        return _print(site, printed.name, pdf, chromium)
    finally:
        printed.unlink()


def _print(site: pathlib.Path, rel: str, pdf: pathlib.Path, chromium: str) -> int:
    server, handler = cr._serve(site)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            browser = cr.Browser(chromium, str(pathlib.Path(tmp) / "profile"))
            try:
                browser.page("Page.enable")
                browser.page("Emulation.setDeviceMetricsOverride", width=TEXT_WIDTH, height=1100,
                             deviceScaleFactor=1, mobile=False)
                browser.page("Emulation.setEmulatedMedia", media="print")
                url = f"http://127.0.0.1:{server.server_address[1]}/{rel}"
                browser.page("Page.navigate", url=url)
                browser.wait_for("Page.loadEventFired", timeout=300)
                state = browser.evaluate(TYPESET_JS, timeout=600)
                if state["untypeset"] or not state["containers"]:
                    print(f"print_pdf: math not typeset: {state}", file=sys.stderr)
                    return 1
                for error in state["errors"]:  # the browser check fails on these
                    print(f"print_pdf: warning: a formula failed to typeset: {error}")
                print(f"print_pdf: {state['containers']} formulas typeset", flush=True)
                fitted = browser.evaluate(FIT_JS)
                result = browser.call(
                    "Page.printToPDF", session=browser.session, timeout=1800, printBackground=True,
                    displayHeaderFooter=True, headerTemplate="<span></span>",
                    footerTemplate='<div style="font-size:8px;width:100%;text-align:center">'
                                   '<span class="pageNumber"></span> / '
                                   '<span class="totalPages"></span></div>',
                    transferMode="ReturnAsStream", **PAPER)
                chunks = []
                while True:  # the PDF, read from its stream a piece at a time
                    piece = browser.page("IO.read", handle=result["stream"], size=1 << 22)
                    chunks.append(base64.b64decode(piece["data"]) if piece.get("base64Encoded")
                                  else piece["data"].encode("latin-1"))
                    if piece.get("eof"):
                        break
                browser.page("IO.close", handle=result["stream"])
            finally:
                browser.close()
    finally:
        server.shutdown()
    data = b"".join(chunks)
    pdf.parent.mkdir(parents=True, exist_ok=True)
    pdf.write_bytes(data)
    pages = len(re.findall(rb"/Type\s*/Page[^s]", data))
    # The single-page build has no search index (nor any use for one on paper).
    missing = sorted(set(handler.missing) - {"/favicon.ico", "/searchindex.js"})
    print(f"{pdf}: {pages} pages, {len(data) / 1e6:.1f} MB, {state['containers']} formulas "
          f"typeset, {fitted} wide display(s) or table(s) shrunk to the page")
    if missing:
        print(f"print_pdf: the page requested missing files: {missing}", file=sys.stderr)
        return 1
    return 0


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    site = pathlib.Path(args[0] if args else "_build/singlehtml")
    pdf = pathlib.Path(args[1] if len(args) > 1 else "_build/pdf/rigidmotion.pdf")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("print_pdf: Debian's chromium is not installed (apt-get install chromium)",
              file=sys.stderr)
        return 2
    return print_pdf(site, pdf, chromium)


if __name__ == "__main__":
    sys.exit(main())
