"""Check the built book as a reader's browser shows it.

Serves ``_build/html`` on 127.0.0.1 and opens every page in headless Chromium (Debian's
``chromium``, driven over the DevTools protocol) at a 1400 px wide window, with every other host
unreachable and with no CJK font on the system (a fontconfig configuration hides them, as on a
machine that has none). After MathJax has typeset, it reports, page by page:

* ``math``: a page that holds math has no typeset math, a formula was left untypeset, or a
  formula failed to typeset (``mjx-merror``: a TeX error or an undefined macro);
* ``raw-tex``: TeX source shown as text -- ``$``, ``\\mathbf``, ``\\frac``, ``\\,``, ``_{`` ...
  outside code blocks and MathJax's own containers (a ``$...$`` that a line break turned into
  a list item, a formula in a place where MathJax does not look);
* ``display-overflow``: a display equation wider than its box (it scrolls or is cut off);
* ``code-overflow``: a code block, input or output, wider than its box;
* ``image``: an image that did not load, or whose alt text says nothing (empty, a file name or
  a hash);
* ``caption``: a figure (an image in the text) without a caption;
* ``title``: a title with nested parentheses (sphinx-proof writes "Definition 4.1 (title)", so
  a title "Rotations (notes definition 2.3)" shows as "(Rotations (notes definition 2.3))");
* ``console``: an error in the browser's console (a script error, a resource that failed);
* ``cjk-tofu``: a Chinese character drawn as a missing-glyph box;
* ``missing``/``link``: a page, image, script or style sheet the server does not have; an
  internal link to a missing page or anchor.

It exits 1 if anything is found. ``--self-test`` builds small synthetic pages, one clean and one
per defect, and checks that each detector fires on its page and that nothing fires on the
clean one. ``--weight`` also prints the bytes each page loads (with the cache off).

Usage: python tools/check_rendered_book.py [--self-test] [--weight] [BUILD_DIR]
"""

from __future__ import annotations

import argparse
import collections
import functools
import html.parser
import http.server
import json
import os
import pathlib
import re
import select
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse

WIDTH, HEIGHT = 1400, 900
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-default-apps", "--disable-extensions", "--hide-scrollbars",
    f"--window-size={WIDTH},{HEIGHT}", "--force-device-scale-factor=1",
    # Nothing may leave the machine: every host but the local server is unresolvable.
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
]

# A fontconfig configuration that hides every font covering Chinese, Japanese or Korean.
NO_CJK_FONTS = """<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "urn:fontconfig:fonts.dtd">
<fontconfig>
  <include ignore_missing="yes">/etc/fonts/fonts.conf</include>
  <selectfont><rejectfont>
    <pattern><patelt name="lang"><string>zh-cn</string></patelt></pattern>
    <pattern><patelt name="lang"><string>zh-tw</string></patelt></pattern>
    <pattern><patelt name="lang"><string>zh-hk</string></patelt></pattern>
    <pattern><patelt name="lang"><string>ja</string></patelt></pattern>
    <pattern><patelt name="lang"><string>ko</string></patelt></pattern>
  </rejectfont></selectfont>
</fontconfig>
"""
# --- the DevTools protocol over a pipe --------------------------------------------------------


class Browser:
    """Headless Chromium driven over the DevTools protocol (``--remote-debugging-pipe``)."""

    def __init__(self, chromium: str, profile: str, env: dict | None = None):
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()

        def _fds():  # the protocol's pipe: the browser reads fd 3 and writes fd 4
            a, b = os.dup(to_child_r), os.dup(from_child_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.proc = subprocess.Popen(
            [chromium, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "--remote-debugging-pipe",
             "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=_fds, close_fds=False, env=env)
        os.close(to_child_r)
        os.close(from_child_w)
        self._buffer = b""
        self._next_id = 0
        self.events: list[dict] = []
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        attached = self.call("Target.attachToTarget", targetId=target, flatten=True)
        self.session = attached["sessionId"]

    def _read(self, deadline: float) -> dict:
        while b"\0" not in self._buffer:
            timeout = deadline - time.monotonic()
            if timeout <= 0 or not select.select([self._from_child], [], [], timeout)[0]:
                raise TimeoutError("chromium did not answer")
            chunk = os.read(self._from_child, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method: str, session: str | None = None, timeout: float = 60, **params):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self._to_child, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error'].get('message')}")
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def page(self, method: str, **params):
        return self.call(method, session=self.session, **params)

    def wait_for(self, method: str, timeout: float = 60) -> dict:
        deadline = time.monotonic() + timeout
        while True:
            for i, event in enumerate(self.events):
                if event["method"] == method:
                    return self.events.pop(i)
            self.events.append(self._read(deadline))

    def evaluate(self, expression: str, timeout: float = 60):
        result = self.call("Runtime.evaluate", session=self.session, timeout=timeout,
                           expression=expression, awaitPromise=True, returnByValue=True)
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            raise RuntimeError(details.get("exception", {}).get("description")
                               or details.get("text"))
        return result["result"].get("value")

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except (RuntimeError, TimeoutError, OSError):
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._to_child)
        os.close(self._from_child)

# --- what runs in the page --------------------------------------------------------------------

# Resolves once the page has loaded, MathJax has typeset and the fonts are in. No clock decides
# what is found: a page that never gets there stops the check with an error instead.
READY_JS = """(async () => {
  if (document.readyState !== "complete")
    await new Promise((r) => addEventListener("load", r, {once: true}));
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
  await document.fonts.ready;
  return document.readyState;
})()"""

DETECT_JS = r"""
(() => {
  const out = {rawtex: [], display: [], code: [], images: [], captions: []};
  // Folded cells (hidden input or output) are opened: what a reader unfolds is checked too.
  for (const d of document.querySelectorAll("details")) d.open = true;
  const clip = (s, n = 70) => {
    s = s.replace(/\s+/g, " ").trim();
    return s.length > n ? s.slice(0, n - 1) + "…" : s;
  };
  const visible = (el) => !!(el && el.getClientRects().length)
                          && getComputedStyle(el).visibility !== "hidden";
  // a. raw TeX in rendered text: outside code, MathJax's containers and untypeset math sources.
  const SKIP = "pre, code, kbd, samp, script, style, noscript, textarea, template, " +
               "mjx-container, " +
               "mjx-assistive-mml, .math, .highlight, svg, [aria-hidden='true']";
  const TEX = /\$|\\(?:[a-zA-Z]{2,}|[,;:!{}()\[\]|\\])|(?:^|[^\w\s])[_^]\{|(?:^|\s)[_^]\{/;
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const seen = new Set();
  for (let node; (node = walker.nextNode());) {
    const text = node.nodeValue;
    const m = TEX.exec(text);
    if (!m) continue;
    const parent = node.parentElement;
    if (!parent || parent.closest(SKIP) || !visible(parent)) continue;
    const block = parent.closest("p, li, dd, dt, td, th, h1, h2, h3, h4, h5, h6, figcaption, " +
                                 "a, div") || parent;
    if (seen.has(block)) continue;
    seen.add(block);
    const copy = block.cloneNode(true);  // the excerpt: typeset formulas shown as [math]
    for (const c of copy.querySelectorAll("mjx-container")) c.replaceWith("[math]");
    const full = copy.textContent;
    const at = Math.max(0, full.indexOf(m[0]));
    out.rawtex.push(clip(full.slice(Math.max(0, at - 30), at + 50)));
  }
  // b. display equations wider than their box.
  const texOf = new Map();
  try {
    for (const item of MathJax.startup.document.math) texOf.set(item.typesetRoot, item.math);
  } catch (e) {}
  for (const c of document.querySelectorAll("mjx-container[display='true']")) {
    if (!visible(c)) continue;
    const math = c.querySelector("mjx-math");
    const inner = Math.max(c.scrollWidth, math ? math.getBoundingClientRect().width : 0);
    const box = c.clientWidth;
    if (inner > box + 1) {
      const div = c.closest("div.math");
      const eqno = div && div.querySelector(".eqno");
      const label = eqno ? clip(eqno.textContent.replace(/#\s*$/, ""), 12) + " " : "";
      out.display.push(`${label}${Math.round(inner)} px in ${Math.round(box)} px: ` +
                       clip(texOf.get(c) || c.textContent, 60));
    }
  }
  // c. code blocks (input and output) wider than their box.
  const canvas = document.createElement("canvas").getContext("2d");
  for (const pre of document.querySelectorAll("pre")) {
    if (!visible(pre) || pre.closest("mjx-container")) continue;
    if (pre.scrollWidth > pre.clientWidth + 1) {
      const cs = getComputedStyle(pre);
      canvas.font = `${cs.fontSize} ${cs.fontFamily}`;
      const charWidth = canvas.measureText("0").width || 8;
      const pad = parseFloat(cs.paddingLeft) + parseFloat(cs.paddingRight);
      const fits = Math.floor((pre.clientWidth - pad) / charWidth);
      const lines = pre.textContent.split("\n");
      const long = lines.filter((l) => l.length > fits);
      const longest = lines.reduce((a, b) => (b.length > a.length ? b : a), "");
      const kind = pre.closest(".cell_output, .output") ? "output"
                 : pre.closest(".cell_input") ? "input" : "code";
      out.code.push({kind, lines: long.length, fits, longest: longest.length,
                     text: `${kind}, ${long.length} line(s) over ${fits} characters, ` +
                           `longest ${longest.length}: ` + clip(longest, 60)});
    }
  }
  // d. images: loaded, and with an alt text that says something.
  const article = document.querySelector("article.bd-article, article, main") || document.body;
  const HASHY = /^(?:.*\/)?[0-9a-f]{16,}(?:\.\w+)?$/i;
  for (const img of document.querySelectorAll("img")) {
    const src = img.getAttribute("src") || "";
    const name = src.split("/").pop();
    if (!img.complete || img.naturalWidth === 0) out.images.push(`not loaded: ${clip(src, 80)}`);
    if (img.getAttribute("role") === "presentation"
        || img.getAttribute("alt") === "" && img.closest("a.navbar-brand")) continue;
    const alt = (img.getAttribute("alt") || "").trim();
    const altName = alt.split("/").pop();
    if (!alt || HASHY.test(alt) || altName === name
        || /^(image|figure|img|png|svg|output|plot)$/i.test(alt))
      out.images.push(`no meaningful alt text (alt="${clip(alt, 40)}"): ${clip(name, 40)}`);
    if (article.contains(img)) {
      const fig = img.closest("figure");
      const cap = fig && fig.querySelector("figcaption");
      if (!cap || !cap.textContent.trim())
        out.captions.push(clip(alt && !HASHY.test(alt) ? alt : name, 60));
    }
  }
  // Titles with nested parentheses: "Definition 4.1 (Elementary rotation matrices (notes ...))",
  // sphinx-proof's parentheses around a title that has its own.
  out.titles = [];
  for (const el of document.querySelectorAll(".admonition-title, h1, h2, h3, h4, figcaption")) {
    if (!visible(el)) continue;
    const copy = el.cloneNode(true);
    for (const c of copy.querySelectorAll("mjx-container, .headerlink")) c.remove();
    const text = copy.textContent.replace(/\s+/g, " ").trim();
    if (/\([^()]*\([^()]*\)[^()]*\)/.test(text)) out.titles.push(clip(text, 90));
  }
  // f. CJK characters: collected here, their rendering tested by the caller.
  const cjk = new Map();
  const CJK = /[\u3000-\u303f\u3400-\u4dbf\u4e00-\u9fff\uf900-\ufaff\uff00-\uffef]/g;
  const w2 = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let node; (node = w2.nextNode());) {
    const chars = node.nodeValue.match(CJK);
    if (!chars) continue;
    const parent = node.parentElement;
    if (!parent || !visible(parent) || parent.closest("script, style, mjx-container")) continue;
    const cs = getComputedStyle(parent);
    const font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
    for (const ch of chars) {
      if (!cjk.has(ch)) cjk.set(ch, {font, where: clip(node.nodeValue, 40)});
    }
  }
  out.cjkChars = [...cjk.entries()].map(([ch, v]) => [ch, v.font, v.where]);
  return out;
})()
"""

# Draws each character with the font of its element, and the same for a private-use code point
# that no font has: a character that comes out as the same box is a missing glyph ("tofu").
TOFU_JS = r"""(async (items) => {
  const canvas = document.createElement("canvas");
  canvas.width = canvas.height = 64;
  const ctx = canvas.getContext("2d", {willReadFrequently: true});
  const draw = (font, ch) => {
    ctx.clearRect(0, 0, 64, 64);
    ctx.font = font;
    ctx.textBaseline = "top";
    ctx.fillStyle = "#000";
    ctx.fillText(ch, 4, 4);
    return ctx.getImageData(0, 0, 64, 64).data.join(",");
  };
  const tofu = [];
  for (const [ch, font, where] of items) {
    const sized = font.replace(/\b\d+(\.\d+)?px\b/, "40px");
    try { await document.fonts.load(sized, ch); } catch (e) {}
    if (draw(sized, ch) === draw(sized, "\uE000")) tofu.push([ch, where]);
  }
  return tofu;
})"""


# --- the static HTML ---------------------------------------------------------------------------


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


def _no_cjk_environment(tmp: pathlib.Path) -> dict:
    """The environment of a browser that finds no CJK font on the system."""
    conf = tmp / "fonts.conf"
    conf.write_text(NO_CJK_FONTS, encoding="utf-8")
    env = dict(os.environ, FONTCONFIG_FILE=str(conf))
    if shutil.which("fc-list"):
        left = subprocess.run(["fc-list", ":lang=zh-cn", "family"], env=env, capture_output=True,
                              text=True, check=False, timeout=120).stdout.strip()
        if left:
            raise RuntimeError(f"the fontconfig configuration did not hide the CJK fonts: {left}")
    return env


# --- one page -----------------------------------------------------------------------------------


def _console_errors(events: list[dict]) -> list[str]:
    errors = []
    for event in events:
        method, params = event["method"], event.get("params", {})
        if method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            text = details.get("exception", {}).get("description") or details.get("text", "")
            errors.append(text.splitlines()[0] if text else "an uncaught exception")
        elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            args = params.get("args", [])
            errors.append(" ".join(str(a.get("value", a.get("description", ""))) for a in args))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            if entry.get("url", "").endswith("/favicon.ico"):  # asked for by the browser itself
                continue
            errors.append(f"{entry.get('text', '')} {entry.get('url', '')}".strip())
    return errors


def _clip(text: str, n: int = 100) -> str:
    text = " ".join(text.split())
    return text if len(text) <= n else text[: n - 1] + "…"


def _inspect(browser: Browser, url: str, weight: bool) -> tuple[str, dict, list[str], int]:
    """Open one page; return its DOM, what the detectors found, console errors, bytes loaded."""
    browser.events.clear()
    browser.page("Page.navigate", url=url)
    browser.wait_for("Page.loadEventFired")
    try:
        browser.evaluate(READY_JS, timeout=300)
    except TimeoutError as error:
        raise RuntimeError(f"{url}: MathJax or the fonts never finished (5 minutes)") from error
    dom = browser.evaluate("document.documentElement.outerHTML")
    found = browser.evaluate(DETECT_JS)
    found["tofu"] = browser.evaluate(f"({TOFU_JS})({json.dumps(found.pop('cjkChars'))})")
    errors = _console_errors(browser.events)
    loaded = sum(e["params"].get("encodedDataLength", 0) for e in browser.events
                 if e["method"] == "Network.loadingFinished") if weight else 0
    return dom, found, errors, loaded


def _start(chromium: str, profile: str, env: dict, weight: bool) -> Browser:
    browser = Browser(chromium, profile, env)
    for domain in ("Page", "Runtime", "Log"):
        browser.page(f"{domain}.enable")
    if weight:
        browser.page("Network.enable")
        browser.page("Network.setCacheDisabled", cacheDisabled=True)
    browser.page("Emulation.setDeviceMetricsOverride", width=WIDTH, height=HEIGHT,
                  deviceScaleFactor=1, mobile=False)
    return browser


# --- the whole build ----------------------------------------------------------------------------


def check(build: pathlib.Path, chromium: str, weight: bool = False) -> list[tuple[str, str, str]]:
    """Return the problems found in the build as (page, kind, excerpt), empty if none."""
    pages = sorted(p for p in build.rglob("*.html")
                   if "_static" not in p.parts and "_sources" not in p.parts)
    if not pages:
        return [(str(build), "missing", "no HTML pages")]
    problems: list[tuple[str, str, str]] = []
    server, handler = _serve(build)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    rendered: dict[pathlib.Path, _Page] = {}
    weights: dict[str, int] = {}
    try:
        with tempfile.TemporaryDirectory() as tmp:
            env = _no_cjk_environment(pathlib.Path(tmp))
            browser = _start(chromium, str(pathlib.Path(tmp) / "profile"), env, weight)
            try:
                for path in pages:
                    rel = path.relative_to(build).as_posix()
                    text = path.read_text(encoding="utf-8")
                    redirect = _redirect_target(text)
                    if redirect is not None:  # a stub such as the root index.html
                        if not (path.parent / redirect).resolve().is_file():
                            problems.append((rel, "link", f"redirects to missing {redirect}"))
                        continue
                    dom, found, errors, loaded = _inspect(browser, base + rel, weight)
                    weights[rel] = loaded
                    page = _parse(dom)
                    rendered[path] = page
                    found = _page_problems(path, text, page, found, errors)
                    problems += [(rel, kind, excerpt) for kind, excerpt in found]
            finally:
                browser.close()
    finally:
        server.shutdown()
    for missing in sorted(set(handler.missing) - {"/favicon.ico"}):
        problems.append((missing.lstrip("/"), "missing", "requested by a page, not in the build"))
    problems += _link_problems(build, rendered)
    if weight:
        for rel, loaded in weights.items():
            print(f"weight {rel}: {loaded / 1e6:.2f} MB")
        if weights:
            values = sorted(weights.values())
            print(f"weight: {len(values)} pages, median {values[len(values) // 2] / 1e6:.2f} MB, "
                  f"max {values[-1] / 1e6:.2f} MB per page (cache off); build "
                  f"{sum(f.stat().st_size for f in build.rglob('*') if f.is_file()) / 1e6:.1f} MB")
    return problems


def _page_problems(path, text, page, found, errors):
    static = _parse(text)
    if static.math_sources and not page.mjx_containers:
        yield "math", f"{static.math_sources} math element(s), none typeset"
    for source in page.untypeset:
        yield "math", f"left untypeset: {_clip(source, 80)}"
    for error in page.error_texts:
        yield "math", f"math error: {_clip(error, 80)}"
    for excerpt in found["rawtex"]:
        yield "raw-tex", excerpt
    for excerpt in found["display"]:
        yield "display-overflow", excerpt
    for block in found["code"]:
        yield "code-overflow", block["text"]
    for excerpt in found["images"]:
        yield "image", excerpt
    for excerpt in found["titles"]:
        yield "title", f"nested parentheses: {excerpt}"
    for excerpt in found["captions"]:
        yield "caption", f"figure without a caption: {excerpt}"
    for error in errors:
        yield "console", _clip(error, 160)
    for ch, where in found["tofu"]:
        yield "cjk-tofu", f"{ch} (U+{ord(ch):04X}) drawn as a missing glyph in: {where}"
    for src in page.images:
        if not src or src.startswith(("data:", "http:", "https:")):
            continue
        target = (path.parent / urllib.parse.unquote(src.split("#")[0].split("?")[0])).resolve()
        if not target.is_file():
            yield "image", f"missing file {src}"


def _link_problems(build, rendered):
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
                yield rel, "link", f"broken link {href}"
                continue
            if parsed.fragment and target.suffix == ".html":
                ids = rendered[target].ids if target in rendered else _parse(
                    target.read_text(encoding="utf-8")).ids
                if urllib.parse.unquote(parsed.fragment) not in ids:
                    yield rel, "link", f"link {href} points at a missing anchor"


# --- the self-test ------------------------------------------------------------------------------


def _png() -> bytes:
    """A 4x4 grey PNG."""
    import struct
    import zlib

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    rows = b"".join(b"\0" + b"\x80" * 4 for _ in range(4))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 4, 4, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


_CJK = re.compile(r"[\u4e00-\u9fff]")
_LONG_TEX = r"\begin{bmatrix} " + " & ".join(
    rf"\cos\theta_{{{i}}} \sin\phi_{{{i}}}" for i in range(30)) + r" \end{bmatrix}"

# Each synthetic page: its body, and the kinds of problem the check must report on it.
_CASES = {
    "clean": ("", set()),
    "raw_tex": ("<p>The matrix $\\mathbf{R}$ rotates, and</p><ul><li>$q \\otimes p$ too</li></ul>",
                {"raw-tex"}),
    "display_overflow": (f'<div class="math notranslate nohighlight">\\[{_LONG_TEX}\\]</div>',
                         {"display-overflow"}),
    "code_overflow": ('<div class="cell_input"><div class="highlight"><pre>x = ['
                      + ", ".join(str(i) for i in range(200)) + "]</pre></div></div>",
                      {"code-overflow"}),
    "output_overflow": ('<div class="cell_output"><div class="output text_plain">'
                        "<pre>" + " ".join(f"{i:.6f}" for i in range(120)) + "</pre></div></div>",
                        {"code-overflow"}),
    "image_missing": ('<figure><img src="nowhere.png" alt="A plot of the rotation angle">'
                      "<figcaption>The angle.</figcaption></figure>",
                      {"image", "missing", "console"}),
    "image_alt": ('<figure><img src="plot.png" alt="../_images/'
                  '0f75000d45208d84eb9b6d30c0011aa79f6ff2dc3557a3c24b416aa29fd1398b.png">'
                  "<figcaption>The angle.</figcaption></figure>", {"image"}),
    "caption": ('<img src="plot.png" alt="A plot of the rotation angle">', {"caption"}),
    "title": ('<div class="admonition"><p class="admonition-title">Definition 4.1 (Elementary '
              "rotation matrices (notes definition 2.3))</p></div>", {"title"}),
    "console": ("<script>const TWICE = 1;</script><script>const TWICE = 2;</script>", {"console"}),
    "cjk_tofu": ("<p>{missing_cjk}</p>", {"cjk-tofu"}),
    "untypeset": ('<p><span class="math notranslate nohighlight">x^2 without delimiters</span></p>',
                  {"math"}),
    "math_error": ('<p><span class="math notranslate nohighlight">'
                   '\\(\\undefinedmacro x\\)</span></p>',
                   {"math"}),
}


def _synthetic_page(head: str, body: str) -> str:
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>synthetic</title>{head}</head><body><main><article class=\"bd-article\" "
            f"style=\"width: 760px; margin: 2em\">{body}</article></main></body></html>\n")


def self_test(build: pathlib.Path, chromium: str) -> list[str]:
    """Synthetic pages, one per defect and a clean one: each detector must fire where it should."""
    real = [p for p in sorted(build.rglob("*.html")) if "_static" not in p.parts
            and "mjx" not in p.name and _parse(p.read_text("utf-8")).math_sources]
    if not real:
        return [f"self-test: no page with math in {build} to take MathJax's set-up from"]
    text = real[0].read_text("utf-8")
    root = "../" * (len(real[0].relative_to(build).parts) - 1)
    # The style sheets, MathJax and its configuration exactly as the book's pages load them.
    head = "".join(re.findall(r'<link rel="stylesheet"[^>]*>|<link href="[^"]*\.css[^"]*"[^>]*>'
                              r"|<script>window\.MathJax = .*?</script>"
                              r'|<script[^>]*src="[^"]*mathjax/[^"]*"[^>]*></script>', text))
    head = head.replace(f'="{root}_static/', '="../_static/')
    used = {ch for p in build.rglob("*.html") for ch in _CJK.findall(p.read_text("utf-8"))}
    clean_cjk = "".join(sorted(used)[:6])
    missing_cjk = next(chr(c) for c in range(0x9FA5, 0x4E00, -1) if chr(c) not in used)
    cases = dict(_CASES)
    cases["clean"] = (
        "<h1>A clean page</h1><p>Inline math "
        '<span class="math notranslate nohighlight">\\(C_{ba} = R_{ba}^\\mathsf{T}\\)</span>, '
        f"Chinese {clean_cjk}, a price of 5 euros.</p>"
        '<div class="math notranslate nohighlight">\\[ q \\otimes p = p \\otimes q \\]</div>'
        '<div class="cell_input"><div class="highlight"><pre>x = 1</pre></div></div>'
        '<figure><img src="plot.png" alt="A plot of the rotation angle">'
        "<figcaption>The angle.</figcaption></figure>", set())
    cases["cjk_tofu"] = (cases["cjk_tofu"][0].format(missing_cjk=missing_cjk), {"cjk-tofu"})
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        site = pathlib.Path(tmp) / "html"
        (site / "book").mkdir(parents=True)
        (site / "_static").symlink_to((build / "_static").resolve(), target_is_directory=True)
        (site / "book" / "plot.png").write_bytes(_png())
        for name, (body, _) in cases.items():
            (site / "book" / f"{name}.html").write_text(_synthetic_page(head, body), "utf-8")
        problems = check(site, chromium)
    by_page = collections.defaultdict(set)
    for page, kind, excerpt in problems:
        name = pathlib.PurePosixPath(page).stem
        by_page[name].add(kind)
        if name in cases and kind not in cases[name][1]:
            failures.append(f"self-test: {name}.html: unexpected {kind}: {excerpt}")
    by_page["image_missing"] |= by_page.pop("nowhere", set())  # the 404 is the image's
    for name, (_, expected) in cases.items():
        for kind in sorted(expected - by_page[name]):
            failures.append(f"self-test: {name}.html: the {kind} detector did not fire")
    if not failures:
        for name, (_, expected) in cases.items():
            print(f"self-test: {name}.html: {', '.join(sorted(expected)) or 'nothing'} reported, "
                  "as expected")
    return failures


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default="_build/html", type=pathlib.Path)
    parser.add_argument("--self-test", action="store_true")
    parser.add_argument("--weight", action="store_true",
                        help="also print the bytes each page loads")
    args = parser.parse_args(argv)
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("check_rendered_book: Debian's chromium is not installed "
              "(apt-get install chromium)", file=sys.stderr)
        return 2
    start = time.monotonic()
    if args.self_test:
        failures = self_test(args.build, chromium)
        for failure in failures:
            print("FAIL", failure)
        print(f"self-test: {'failed' if failures else 'passed'} ({len(failures)} problem(s))")
        return 1 if failures else 0
    problems = check(args.build, chromium, weight=args.weight)
    for page, kind, excerpt in problems:
        print(f"FAIL {page}: {kind}: {excerpt}")
    if problems:
        kinds = collections.Counter(kind for _, kind, _ in problems)
        pages = collections.Counter(page for page, _, _ in problems)
        print("by kind: " + ", ".join(f"{k} {n}" for k, n in sorted(kinds.items())))
        print("by page: " + ", ".join(f"{p} {n}" for p, n in sorted(pages.items())))
    print(f"rendered book: {'failed' if problems else 'passed'} ({len(problems)} problem(s), "
          f"{time.monotonic() - start:.0f} s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
