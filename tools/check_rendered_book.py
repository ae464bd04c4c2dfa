"""Check the built book as a reader's browser shows it.

Serves ``_build/html`` on 127.0.0.1, opens every page in headless Chromium (Debian's
``chromium``) with every other host unreachable, lets MathJax typeset, and fails if

* a page that holds math has no typeset math (no ``mjx-container``), or any math failed to
  typeset (an ``mjx-merror`` element: a TeX error or an undefined macro);
* a page or an image, script or style sheet it loads is missing (the server answers 404);
* an internal link points at a page that does not exist or at an anchor that page lacks.

``--self-test`` breaks the math of one page on purpose in a copy of the build and checks that the
check then fails.

Usage: python tools/check_rendered_book.py [--self-test] [BUILD_DIR]
"""

from __future__ import annotations

import argparse
import functools
import html.parser
import http.server
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import urllib.parse

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-default-apps", "--disable-extensions",
    # Nothing may leave the machine: every host but the local server is unresolvable.
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
    "--virtual-time-budget=20000",
]


class _Page(html.parser.HTMLParser):
    """Collects what the check needs from one page's HTML."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids, self.links, self.images = set(), [], []
        self.mjx_containers = self.mjx_errors = self.math_sources = 0
        self.error_texts: list[str] = []
        self.untypeset: list[str] = []
        self._in_error = 0
        self._stack: list[list] = []  # [tag, is_math, typeset, text] of open elements

    _VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta",
             "source", "track", "wbr"}

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        classes = (a.get("class") or "").split()
        is_math = "math" in classes and tag in ("span", "div")
        if tag == "mjx-container":
            for entry in self._stack:
                entry[2] = True
        if tag not in self._VOID:
            self._stack.append([tag, is_math, False, ""])
        for key in ("id", "name"):
            if a.get(key):
                self.ids.add(a[key])
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])
        elif tag == "img":
            self.images.append(a.get("src", ""))
        elif tag == "mjx-container":
            self.mjx_containers += 1
        elif tag == "mjx-merror":
            self.mjx_errors += 1
            self._in_error += 1
            self.error_texts.append("")
        if is_math:
            self.math_sources += 1

    def handle_endtag(self, tag):
        if tag == "mjx-merror" and self._in_error:
            self._in_error -= 1
        while self._stack:
            open_tag, is_math, typeset, text = self._stack.pop()
            if is_math and not typeset:
                self.untypeset.append(text.strip())
            if open_tag == tag:
                break

    def handle_data(self, data):
        for entry in self._stack:
            if entry[1]:
                entry[3] += data
        if self._in_error and self.error_texts:
            self.error_texts[-1] += data


def _parse(text: str) -> _Page:
    page = _Page()
    page.feed(text)
    return page


class _Handler(http.server.SimpleHTTPRequestHandler):
    missing: list[str] = []

    def log_message(self, *args):  # quiet
        pass

    def send_error(self, code, message=None, explain=None):
        if code == 404:
            type(self).missing.append(urllib.parse.unquote(self.path))
        super().send_error(code, message, explain)


def _serve(root: pathlib.Path):
    handler = type("Handler", (_Handler,), {"missing": []})
    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(handler, directory=str(root)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, handler


def _redirect_target(text: str) -> str | None:
    match = re.search(r'<meta http-equiv="Refresh" content="0; url=([^"]+)"', text, re.I)
    return match.group(1) if match else None


def _render(chromium: str, url: str, profile: str) -> str:
    result = subprocess.run(
        [chromium, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
        capture_output=True, text=True, timeout=120, check=False)
    if result.returncode != 0 or "<html" not in result.stdout:
        raise RuntimeError(f"chromium failed on {url}: {result.stderr[-500:]}")
    return result.stdout


def check(build: pathlib.Path, chromium: str) -> list[str]:
    """Return the problems found in the build (empty if none)."""
    pages = sorted(p for p in build.rglob("*.html")
                   if "_static" not in p.parts and "_sources" not in p.parts)
    if not pages:
        return [f"no HTML pages under {build}"]
    problems: list[str] = []
    server, handler = _serve(build)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    rendered: dict[pathlib.Path, _Page] = {}
    try:
        with tempfile.TemporaryDirectory() as profile:
            for path in pages:
                rel = path.relative_to(build).as_posix()
                text = path.read_text(encoding="utf-8")
                redirect = _redirect_target(text)
                if redirect is not None:  # a stub such as the root index.html
                    if not (path.parent / redirect).resolve().is_file():
                        problems.append(f"{rel}: redirects to missing {redirect}")
                    continue
                page = _parse(_render(chromium, base + rel, profile))
                rendered[path] = page
                static = _parse(text)
                if static.math_sources and not page.mjx_containers:
                    problems.append(f"{rel}: {static.math_sources} math element(s), none typeset")
                if page.untypeset:
                    shown = "; ".join(t[:60] for t in page.untypeset[:3])
                    count = len(page.untypeset)
                    problems.append(f"{rel}: {count} formula(s) left untypeset: {shown}")
                if page.mjx_errors:
                    shown = "; ".join(t.strip()[:80] for t in page.error_texts[:3])
                    problems.append(f"{rel}: {page.mjx_errors} math error(s): {shown}")
                for src in page.images:
                    if not src or src.startswith("data:"):
                        continue
                    target = (path.parent / urllib.parse.unquote(src.split("#")[0])).resolve()
                    if not target.is_file():
                        problems.append(f"{rel}: missing image {src}")
    finally:
        server.shutdown()
    for missing in sorted(set(handler.missing) - {"/favicon.ico"}):
        problems.append(f"a page requested {missing}, which is not in the build")
    for path, page in rendered.items():
        rel = path.relative_to(build).as_posix()
        for href in page.links:
            parsed = urllib.parse.urlparse(href)
            if parsed.scheme or href.startswith(("mailto:", "//")):
                continue
            target = path if not parsed.path else (path.parent / urllib.parse.unquote(parsed.path))
            target = target.resolve()
            if target.is_dir():
                target = target / "index.html"
            if not target.is_file():
                problems.append(f"{rel}: broken link {href}")
                continue
            if parsed.fragment and target.suffix == ".html":
                ids = rendered[target].ids if target in rendered else _parse(
                    target.read_text(encoding="utf-8")).ids
                if urllib.parse.unquote(parsed.fragment) not in ids:
                    problems.append(f"{rel}: link {href} points at a missing anchor")
    return problems


def self_test(build: pathlib.Path, chromium: str) -> list[str]:
    """Break one page's math in a copy of the build; the check must catch it."""
    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp) / "html"
        shutil.copytree(build, copy)
        victim = next(p for p in sorted(copy.rglob("*.html"))
                      if "_static" not in p.parts and _parse(p.read_text("utf-8")).math_sources)
        text = victim.read_text(encoding="utf-8")
        marker = '<span class="math notranslate nohighlight">\\('
        assert marker in text, f"no inline math in {victim.name}"
        # One formula with an undefined macro (a TeX error), one that cannot be typeset at all.
        first, second, rest = text.split(marker, 2)
        broken = first + marker + r"\undefinedmacro " + second + marker + "{" + rest
        victim.write_text(broken, "utf-8")
        for p in copy.rglob("*.html"):
            if p != victim:
                p.unlink()
        problems = check(copy, chromium)
    found = []
    if not any("math error" in p for p in problems):
        found.append(f"self-test: an undefined macro in {victim.name} was not reported")
    if not any("untypeset" in p for p in problems):
        found.append(f"self-test: an untypeset formula in {victim.name} was not reported")
    return found


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default="_build/html", type=pathlib.Path)
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args(argv)
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("check_rendered_book: Debian's chromium is not installed "
              "(apt-get install chromium)", file=sys.stderr)
        return 2
    problems = (self_test if args.self_test else check)(args.build, chromium)
    for problem in problems:
        print("FAIL", problem)
    label = "self-test" if args.self_test else "rendered book"
    print(f"{label}: {'failed' if problems else 'passed'} ({len(problems)} problem(s))")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
