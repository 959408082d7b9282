"""The book: it builds with warnings as errors, and every built page works offline in a browser.

The build executes every notebook afresh (``execute_notebooks: force``) into a temporary folder;
the browser checks open every page in headless Debian Chromium (driven by Playwright with
``executable_path``; no browser is ever downloaded) served from localhost, and assert:

* 0 requests leave localhost (MathJax, require.js, the ipywidgets manager and plotly.js are
  served by the book itself);
* math is typeset: every math node holds a MathJax container and no raw ``$``/``\\(`` is left;
* every image loads;
* a kernel-free widget twin changes its figure when its slider is moved;
* at 1366×900 and at 390×844, on a cold cache (one browser, a fresh context per page): every
  page stays within its weight budget (bytes transferred, :data:`WEIGHT_BUDGET`) and within
  the budget of what its ``load`` event waits for (:data:`LOAD_BUDGET`); its load time is
  recorded, not asserted (no wall-clock assertions); no horizontal page overflow; no clipped
  heading or caption; no raw TeX in the text; 0 console errors; and in every twin no legend,
  axis title or tick label overlaps the slider, and the legend overlaps no plot area;
* the course can be taken home: the served wheel and notebooks zip exist, and (slow) a fresh
  virtual environment installs the wheel and executes a downloaded chapter.
"""

from __future__ import annotations

import functools
import html
import http.server
import json
import os
import re
import subprocess
import sys
import threading
import urllib.request
import zipfile
from pathlib import Path
from urllib.parse import urlparse

import pytest
from bookbuild import ROOT, build

# The book is built once per session and shared by the xdist workers (conftest.py); these
# tests are scheduled last, so that both workers share the browser checks.
pytestmark = pytest.mark.book

PAGE_BUDGET = 5 * 1024 * 1024  # bytes of HTML per page (issue 2, budgets)
WEIGHT_BUDGET = 6 * 1024 * 1024  # bytes transferred per page on a cold cache (issue 15)
#: bytes transferred before the ``load`` event (what it waits for): the deterministic side of
#: the "load event ≤ 4 s" budget of issue 15 (plotly.js and the figures come after it)
LOAD_BUDGET = 4 * 1024 * 1024
VIEWPORTS = {"desktop": {"width": 1366, "height": 900}, "phone": {"width": 390, "height": 844}}


@pytest.fixture(scope="module")
def built_book(book_build: Path) -> Path:
    """The HTML of the session's test book (``book_build`` in conftest.py)."""
    return book_build / "_build" / "html"


def _pages(html: Path) -> list[Path]:
    skip = {"genindex.html", "search.html", "index.html"}
    return sorted(p for p in html.rglob("*.html")
                  if "_static" not in p.parts and "_sources" not in p.parts
                  and p.name not in skip)


def test_book_lists_every_page_of_the_toc(built_book: Path) -> None:
    import yaml

    toc = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text())
    files = [toc["root"]] + [c["file"] for part in toc["parts"] for c in part["chapters"]]
    for f in files:
        assert (built_book / f"{f}.html").is_file(), f
    # every notebook of notebooks/ is in the book
    for nb in (ROOT / "notebooks").glob("*.ipynb"):
        assert f"notebooks/{nb.stem}" in files, f"{nb.name} is not in book/_toc.yml"


def test_book_pages_within_size_budget(built_book: Path) -> None:
    sizes = {p.name: p.stat().st_size for p in _pages(built_book)}
    assert sizes
    too_big = {k: v for k, v in sizes.items() if v > PAGE_BUDGET}
    assert not too_big, f"pages over 5 MB: {too_big}"
    # plotly.js is served once, never inlined into a page
    for p in _pages(built_book):
        assert "Copyright 2012-20" not in p.read_text(errors="ignore"), p.name


def test_book_has_search_bibliography_errata_and_notation(built_book: Path) -> None:
    assert (built_book / "searchindex.js").is_file()
    assert (built_book / "search.html").is_file()
    bib = (built_book / "bibliography.html").read_text()
    for key in ("Bendrikov", "Borovoy", "Golubev", "Koryukin"):
        assert key in bib
    assert "Исследование" in bib  # the Russian original titles are cited
    errata = (built_book / "errata.html").read_text()
    assert "Bendrikov" in errata and "Traceback" not in errata
    assert (built_book / "notation.html").is_file()
    # the theme's dark mode switch
    assert "theme-switch" in (built_book / "intro.html").read_text()


def test_progress_bars_read_as_one_line_in_the_book(built_book: Path) -> None:
    """A viz.progress bar is printed a block at a time (many stream outputs); the book joins
    them as Jupyter does (rootstab_ext.coalesce_streams_exactly), not one block per line."""
    import re

    page = (built_book / "notebooks" / "01_root_trajectories.html").read_text()
    bars = re.findall(r"\[(█+)\] (\d+)/(\d+)", page)
    assert bars and all(len(b) == 30 and n == t for b, n, t in bars), bars
    assert "█\n█" not in page


def test_stream_merge_joins_texts_exactly() -> None:
    import sys

    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        from rootstab_ext import coalesce_streams_exactly
    finally:
        sys.path.pop(0)
    outs = [{"output_type": "stream", "name": "stdout", "text": "⏳ x …\n["},
            {"output_type": "display_data", "data": {"text/plain": "t"}, "metadata": {}},
            *({"output_type": "stream", "name": "stdout", "text": "█"} for _ in range(3)),
            {"output_type": "stream", "name": "stderr", "text": "w\n"},
            {"output_type": "stream", "name": "stdout", "text": "] 3/3\n\n"}]
    merged = coalesce_streams_exactly(outs)
    assert [o["output_type"] for o in merged] == ["stream", "display_data", "stream"]
    assert merged[0]["text"] == "⏳ x …\n[███] 3/3\n" and merged[2]["text"] == "w\n"
    assert outs[0]["text"] == "⏳ x …\n["  # copies: the notebook's own outputs are kept


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args: object) -> None:  # noqa: D102
        pass


@pytest.fixture(scope="module")
def server(built_book: Path):
    handler = functools.partial(_QuietHandler, directory=str(built_book))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()


_MATH_READY = """async () => {
  if (!document.querySelector('.math')) return true;
  for (let i = 0; i < 200 && !(window.MathJax && MathJax.startup && MathJax.startup.promise); i++)
    await new Promise(r => setTimeout(r, 50));
  await MathJax.startup.promise;
  return true;
}"""

_MATH_STATE = """() => {
  const nodes = [...document.querySelectorAll('.math')];
  const untypeset = nodes.filter(n => !n.querySelector('mjx-container')).map(n => n.textContent.slice(0, 80));
  const clone = document.querySelector('article') || document.body;
  const walker = document.createTreeWalker(clone, NodeFilter.SHOW_TEXT);
  const raw = [];
  for (let t = walker.nextNode(); t; t = walker.nextNode()) {
    const el = t.parentElement;
    if (el.closest('pre, code, script, style, mjx-container, .highlight, .cell_output, .output')) continue;
    const s = t.textContent;
    if (/\\$[^$]+\\$|\\\\\\(|\\\\\\[|\\$\\$/.test(s)) raw.push(s.slice(0, 80));
  }
  return {count: nodes.length, untypeset, raw};
}"""

_IMAGES = """async () => {
  const imgs = [...document.images];
  await Promise.all(imgs.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; })));
  return imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src.slice(0, 120));
}"""


def _quiet(page, inflight: dict[str, int], quiet_ms: int = 150, timeout_ms: int = 30_000) -> None:
    """Wait until no request of the page has been in flight for ``quiet_ms`` (Playwright's
    "networkidle" waits a fixed 500 ms, which over ~60 page loads is half a minute of idling);
    after ``timeout_ms`` go on anyway (a page that never goes quiet is busy with its own files:
    a request to the outside fails at once on a closed network)."""
    waited = still = 0
    while still < quiet_ms and waited < timeout_ms:
        page.wait_for_timeout(50)
        waited += 50
        still = still + 50 if inflight["n"] <= 0 else 0


def _track(page) -> dict[str, int]:
    inflight = {"n": 0}

    def done(_r: object) -> None:
        inflight["n"] -= 1

    page.on("request", lambda _r: inflight.__setitem__("n", inflight["n"] + 1))
    page.on("requestfinished", done)
    page.on("requestfailed", done)
    return inflight


def _open(browser, url: str):
    page = browser.new_page()
    requests: list[str] = []
    errors: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.set_default_timeout(90_000)  # CI machines are slow while the other worker runs tests
    inflight = _track(page)
    page.goto(url, wait_until="load")
    _quiet(page, inflight)
    return page, requests, errors


def _external(requests: list[str]) -> list[str]:
    bad = []
    for u in requests:
        parsed = urlparse(u)
        if parsed.scheme in ("data", "blob", "about"):
            continue
        if parsed.hostname not in ("127.0.0.1", "localhost"):
            bad.append(u)
    return bad


_PAGE_FIT = """() => {
  const W = document.documentElement.clientWidth;
  const overflow = document.documentElement.scrollWidth > W + 1
    ? document.documentElement.scrollWidth : 0;
  const clipped = [...document.querySelectorAll('.bd-article h1, .bd-article h2, .bd-article h3, .rootstab-caption, .bd-footer-content')]
    .filter(e => e.offsetParent !== null && e.scrollWidth > e.clientWidth + 1)
    .map(e => e.tagName + ': ' + e.textContent.trim().slice(0, 60));
  const walker = document.createTreeWalker(document.querySelector('article') || document.body,
                                           NodeFilter.SHOW_TEXT);
  const tex = [];
  for (let t = walker.nextNode(); t; t = walker.nextNode()) {
    if (t.parentElement.closest('pre, code, script, style, mjx-container, .highlight')) continue;
    if (/\\$\\$|\\frac|\\begin\\{/.test(t.textContent)) tex.push(t.textContent.trim().slice(0, 80));
  }
  return {overflow, clipped, tex, footer: !!document.querySelector('.bd-footer-content .extra_footer'),
          search: [...document.querySelectorAll('.search-button-field, form.bd-search')]
                    .filter(e => e.offsetParent !== null && e.getBoundingClientRect().width > 0).length,
          twins: document.querySelectorAll('.rootstab-plotly').length};
}"""

_TWIN_FIT = """(i) => {
  const gd = document.querySelectorAll('.rootstab-plotly')[i];
  const box = e => { const r = e.getBoundingClientRect();
                     return {x: r.left, y: r.top, r: r.right, b: r.bottom, w: r.width, h: r.height}; };
  const hit = (a, b) => a.w > 0 && a.h > 0 && b.w > 0 && b.h > 0 &&
    a.x < b.r - 1 && b.x < a.r - 1 && a.y < b.b - 1 && b.y < a.b - 1;
  const name = e => (e.getAttribute('class') || e.tagName) + ' "' + (e.textContent || '').slice(0, 30) + '"';
  const legend = gd.querySelector('g.legend rect.bg');
  const slider = gd.querySelector('g.slider-container');
  const plots = [...gd.querySelectorAll('.draglayer .nsewdrag')];
  const labels = [...gd.querySelectorAll('text.xtitle, text.x2title, text.ytitle, text.y2title, g.xtick text, g.x2tick text')];
  const bad = [];
  if (slider) for (const e of [legend, ...labels]) if (e && hit(box(e), box(slider))) bad.push('slider × ' + name(e));
  if (legend) for (const e of [...plots, ...labels]) if (hit(box(legend), box(e))) bad.push('legend × ' + name(e));
  const svg = gd.querySelector('svg.main-svg');
  if (svg && box(svg).r > box(gd).r + 1) bad.push('figure wider than its box');
  const t = gd.querySelector('.gtitle');
  if (t && t.textContent && box(t).r > box(svg).r + 1) bad.push('clipped title ' + name(t));
  return bad;
}"""


def _cold_open(browser, url: str, viewport: dict[str, int]):
    """Open ``url`` in a fresh context (a cold cache); count bytes as they arrive."""
    ctx = browser.new_context(viewport=viewport)
    page = ctx.new_page()
    cdp = ctx.new_cdp_session(page)
    cdp.send("Network.enable")
    cdp.send("Network.setCacheDisabled", {"cacheDisabled": True})
    net = {"bytes": 0, "before_load": 0, "loaded": False}

    def finished(e: dict) -> None:
        net["bytes"] += e["encodedDataLength"]
        if not net["loaded"]:
            net["before_load"] += e["encodedDataLength"]

    cdp.on("Network.loadingFinished", finished)
    requests: list[str] = []
    errors: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("load", lambda: net.__setitem__("loaded", True))
    page.set_default_timeout(90_000)
    inflight = _track(page)
    page.goto(url, wait_until="load")
    _quiet(page, inflight)
    return ctx, page, net, requests, errors


def _toc_files(entries: list[dict]) -> list[str]:
    out = []
    for e in entries:
        out.append(e["file"])
        out += _toc_files(e.get("sections", []))
    return out


def _book_pages() -> list[str]:
    """Every page the browser checks open, known before the build (from book/_toc.yml, plus
    Sphinx's module index): one test per page and viewport, so that the two xdist workers share
    them evenly. ``test_browser_checks_cover_every_built_page`` proves the list complete."""
    import yaml

    toc = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text())
    files = [toc["root"]] + _toc_files([c for part in toc["parts"] for c in part["chapters"]])
    return [f"{f}.html" for f in files] + ["py-modindex.html"]


BOOK_PAGES = _book_pages()


def test_browser_checks_cover_every_built_page(built_book: Path) -> None:
    built = {p.relative_to(built_book).as_posix() for p in _pages(built_book)}
    assert built == set(BOOK_PAGES), (sorted(built - set(BOOK_PAGES)),
                                      sorted(set(BOOK_PAGES) - built))


@pytest.mark.parametrize("rel", BOOK_PAGES)
@pytest.mark.parametrize("label", list(VIEWPORTS))
def test_every_page_fits_is_light_offline_and_clean(built_book: Path, server: str, browser,
                                                    record_property, label: str,
                                                    rel: str) -> None:
    """Every page at a desktop and at a phone width (issue 15); typeset and offline (issue 2)."""
    ctx, page, net, requests, errors = _cold_open(browser, f"{server}/{rel}", VIEWPORTS[label])
    try:
        page.evaluate(_MATH_READY)
        math = page.evaluate(_MATH_STATE)
        broken = page.evaluate(_IMAGES)
        fit = page.evaluate(_PAGE_FIT)
        twins = []
        for i in range(fit["twins"]):
            page.locator(".rootstab-plotly").nth(i).scroll_into_view_if_needed()
            page.wait_for_function(
                "(i) => { const g = document.querySelectorAll('.rootstab-plotly')[i];"
                " return g && g._fullLayout; }", arg=i, timeout=30_000)
            twins += [f"twin {i}: {b}" for b in page.evaluate(_TWIN_FIT, i)]
        load_s = page.evaluate("() => performance.getEntriesByType('navigation')[0]"
                               ".loadEventEnd / 1000")
        nodes = page.evaluate("() => document.getElementsByTagName('*').length")
    finally:
        ctx.close()
    figures = {"MB": round(net["bytes"] / 2**20, 2),
               "MB_before_load": round(net["before_load"] / 2**20, 2),
               "load_s": round(load_s, 2), "dom_nodes": nodes}
    record_property("page_figures", json.dumps(figures))
    print(label, rel, json.dumps(figures))
    ext = _external(requests)
    found = {"external": ext[:5], "untypeset": math["untypeset"][:5],
             "raw_math": math["raw"][:5], "raw_tex": fit["tex"][:5],
             "broken_images": broken[:5], "console_errors": errors[:5],
             "page_overflow_px": fit["overflow"], "clipped": fit["clipped"][:5],
             "twin_overlaps": twins[:8],
             "over_weight_budget": net["bytes"] if net["bytes"] > WEIGHT_BUDGET else 0,
             "over_load_budget": (net["before_load"]
                                  if net["before_load"] > LOAD_BUDGET else 0),
             "no_footer": not fit["footer"],
             "search_boxes": fit["search"] if fit["search"] > 1 else 0}
    found = {k: v for k, v in found.items() if v}
    assert not found, json.dumps(found, indent=1, ensure_ascii=False)


_SLIDER_STATE = """() => {
  const gd = document.querySelector('.rootstab-plotly');
  if (!gd || !gd._fullLayout || !gd._fullLayout.sliders || !gd._fullLayout.sliders.length) return null;
  const svg = gd.querySelector('.main-svg').innerHTML;
  const rail = gd.querySelector('.slider-rail-rect, rect.slider-rail-touch-rect');
  const r = rail.getBoundingClientRect();
  return {active: gd._fullLayout.sliders[0].active, svgLength: svg.length,
          svgHash: [...svg].reduce((h, c) => (h * 31 + c.charCodeAt(0)) | 0, 0),
          title: (gd._fullLayout.title && gd._fullLayout.title.text) || '',
          rail: {x: r.x, y: r.y, w: r.width, h: r.height}};
}"""


def test_static_widget_twin_responds_to_its_slider(built_book: Path, server: str, browser) -> None:
    """Find the pages with a kernel-free twin and drag each first slider to both ends."""
    twins = [p for p in _pages(built_book) if 'class="rootstab-plotly"' in p.read_text()]
    assert twins, "no page holds a kernel-free widget twin"
    for p in twins:
        rel = p.relative_to(built_book).as_posix()
        page, requests, errors = _open(browser, f"{server}/{rel}")
        # figures are drawn (and plotly.js loaded) when they come near the viewport
        page.locator(".rootstab-plotly").first.scroll_into_view_if_needed()
        page.wait_for_function("() => { const g = document.querySelector('.rootstab-plotly');"
                               " return g && g._fullLayout; }", timeout=20000)
        before = page.evaluate(_SLIDER_STATE)
        if before is None:
            page.close()
            continue
        rail = before["rail"]
        y = rail["y"] + rail["h"] / 2
        # click near the right end, then near the left end of the rail: at least one moves it
        page.mouse.click(rail["x"] + rail["w"] - 2, y)
        page.wait_for_timeout(300)
        right = page.evaluate(_SLIDER_STATE)
        page.mouse.click(rail["x"] + 2, y)
        page.wait_for_timeout(300)
        left = page.evaluate(_SLIDER_STATE)
        assert right["active"] != left["active"], (rel, before, right, left)
        assert right["svgHash"] != left["svgHash"], f"{rel}: figure did not change"
        assert not _external(requests), rel
        assert not errors, (rel, errors)
        page.close()


def test_search_snippets_come_from_the_matching_text(built_book: Path, server: str,
                                                     browser) -> None:
    """A search result's snippet is a passage of its page's text, not of its table of contents
    (which, read as one string, never occurs in the page's text)."""
    page, requests, errors = _open(browser, f"{server}/search.html?q=misprint")
    page.wait_for_selector("#search-results li p.context", timeout=60_000)
    page.wait_for_timeout(1_500)
    results = page.evaluate("""async () => Promise.all(
      [...document.querySelectorAll('#search-results li')].map(async e => {
        const href = e.querySelector('a').href;
        const snippet = (e.querySelector('p.context') || {}).textContent || '';
        // the page's text as the search page sees it: its HTML, parsed, not yet typeset
        const doc = new DOMParser().parseFromString(await (await fetch(href)).text(), 'text/html');
        const a = doc.querySelector('article.bd-article');
        if (a) a.querySelectorAll('.headerlink, script, style').forEach(x => x.remove());
        return [href, snippet, a ? a.textContent : ''];
      }))""")
    page.close()
    assert len(results) >= 3, results
    checked = 0
    for href, snippet, article in results:
        words = snippet.strip().strip(".").split()[1:-1]  # the cut ends may be partial words
        if len(words) < 5:
            continue
        assert "misprint" in snippet.lower(), (href, snippet)
        assert " ".join(words) in " ".join(article.split()), (href, snippet)
        checked += 1
    assert checked >= 3
    assert not errors and not _external(requests)


def _served_downloads(built_book: Path) -> tuple[Path, Path]:
    d = built_book / "_static" / "download"
    wheels = sorted(d.glob("rootstab_lib-*-py3-none-any.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0], d / "rootstab-notebooks.zip"


def test_book_serves_the_library_wheel_and_the_notebooks(built_book: Path) -> None:
    wheel, nbzip = _served_downloads(built_book)
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
    assert "rootstab_lib/__init__.py" in names and "rootstab_lib/viz/frontends.py" in names
    assert not [n for n in names if "__pycache__" in n or n.startswith("tests/")]
    with zipfile.ZipFile(nbzip) as z:
        names = z.namelist()
    for nb in (ROOT / "notebooks").glob("*.ipynb"):
        assert f"rootstab-notebooks/{nb.name}" in names
    assert "rootstab-notebooks/README.txt" in names
    intro = (built_book / "intro.html").read_text()
    # the landing page links both and says how to run a chapter (three lines)
    assert f'href="_static/download/{wheel.name}"' in intro
    assert 'href="_static/download/rootstab-notebooks.zip"' in intro
    text = html.unescape(re.sub(r"<[^>]+>", "", intro))
    assert f'pip install "{wheel.name}[book,control]" jupyterlab' in text
    assert "jupyter lab 01_root_trajectories.ipynb" in text


@pytest.mark.slow
def test_a_fresh_venv_installs_the_served_wheel_and_runs_a_downloaded_chapter(
        built_book: Path, server: str, tmp_path: Path) -> None:
    """What a reader does: download, ``pip install`` into a new venv, run a chapter.

    The venv is made by ``python -m venv`` (no system site-packages); pip installs the wheel's
    dependencies from the package index. The chapter is the tutorial (chapter 5, the quickest
    to run; it needs the ``control`` extra), downloaded from the page's own download button
    (``_sources``), executed by a kernel of the new venv, out of the checkout (``PYTHONPATH``
    unset), so ``rootstab_lib`` is the wheel's.
    """
    wheel, _ = _served_downloads(built_book)
    local = tmp_path / "wheel" / wheel.name
    local.parent.mkdir()
    with urllib.request.urlopen(f"{server}/_static/download/{wheel.name}") as r:
        local.write_bytes(r.read())
    nb = tmp_path / "05_your_own_system.ipynb"
    with urllib.request.urlopen(f"{server}/_sources/notebooks/05_your_own_system.ipynb") as r:
        nb.write_bytes(r.read())
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    base = getattr(sys, "_base_executable", sys.executable)
    venv = tmp_path / "venv"
    subprocess.run([base, "-m", "venv", str(venv)], check=True, env=env, timeout=120)
    py = venv / "bin" / "python"
    # --no-compile: byte-compiling the dependencies costs minutes and tests nothing here
    subprocess.run([str(py), "-m", "pip", "install", "--quiet", "--no-compile",
                    f"{local}[book,control]", "ipykernel", "nbclient"],
                   check=True, env=env, timeout=900)
    where = subprocess.run([str(py), "-c", "import rootstab_lib; print(rootstab_lib.__file__)"],
                           check=True, env=env, cwd=tmp_path, capture_output=True, text=True)
    assert str(venv) in where.stdout
    run = ("import nbformat, nbclient, sys; nb = nbformat.read(sys.argv[1], as_version=4); "
           "nbclient.NotebookClient(nb, timeout=600, kernel_name='python3').execute(); "
           "print('executed', sum(c.cell_type == 'code' for c in nb.cells))")
    res = subprocess.run([str(py), "-c", run, str(nb)], env=env, cwd=tmp_path,
                         capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stderr[-4000:]
    assert "executed" in res.stdout


def test_a_failing_cell_fails_the_build(tmp_path: Path) -> None:
    """With the book's configuration, a notebook cell that raises makes the build fail."""
    import nbformat

    book = tmp_path / "book"
    book.mkdir()
    (book / "_toc.yml").write_text("format: jb-book\nroot: intro\nchapters:\n  - file: bad\n")
    (book / "intro.md").write_text("# Intro\n")
    (book / "references.bib").write_text((ROOT / "book" / "references.bib").read_text())
    (book / "vendor").symlink_to(ROOT / "book" / "vendor")
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# Bad"),
                nbformat.v4.new_code_cell("raise RuntimeError('a failing cell')")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, book / "bad.ipynb")
    res = build(tmp_path / "out", execute="force", book=book, timeout=300)
    log = res.stdout + res.stderr
    assert res.returncode != 0
    assert "a failing cell" in log and "RuntimeError" in log
    assert "html_static_path entry" not in log  # failed because of the cell, not the setup


def test_book_config_execution_settings() -> None:
    import yaml

    cfg = yaml.safe_load((ROOT / "book" / "_config.yml").read_text())
    assert cfg["execute"]["timeout"] >= 300  # raised from the 30 s default
    assert cfg["sphinx"]["config"]["nb_execution_raise_on_error"] is True
    assert cfg["sphinx"]["config"]["mathjax_path"].startswith("mathjax/")
    assert all(not k.startswith("http") for k in cfg["sphinx"]["config"]["nb_ipywidgets_js"])
