"""The book: it builds with warnings as errors, and every built page works offline in a browser.

The build executes every notebook afresh (``execute_notebooks: force``) into a temporary folder;
the browser checks open every page in headless Debian Chromium (driven by Playwright with
``executable_path``; no browser is ever downloaded) served from localhost, and assert:

* 0 requests leave localhost (MathJax, require.js, the ipywidgets manager and plotly.js are
  served by the book itself);
* math is typeset: every math node holds a MathJax container and no raw ``$``/``\\(`` is left;
* every image loads;
* a kernel-free widget twin changes its figure when its slider is moved.
"""

from __future__ import annotations

import functools
import http.server
import json
import shutil
import threading
from pathlib import Path
from urllib.parse import urlparse

import pytest
from bookbuild import ROOT, build
from playwright.sync_api import TimeoutError as PlaywrightTimeoutError

# One xdist worker runs every test that starts Jupyter kernels, one after another: kernels
# started at the same moment by two processes can race for the same ports and hang.
pytestmark = [pytest.mark.book, pytest.mark.xdist_group("kernels")]

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
PAGE_BUDGET = 5 * 1024 * 1024  # bytes of HTML per page (issue 2, budgets)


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


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"Debian chromium not found at {CHROMIUM} (.ci/run installs it with apt-get)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        yield b
        b.close()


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


def _open(browser, url: str):
    page = browser.new_page()
    requests: list[str] = []
    errors: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.set_default_timeout(90_000)  # CI machines are slow while the other worker runs tests
    page.goto(url, wait_until="load")
    try:
        # best effort: a request to the outside fails at once on a closed network, so a page
        # that never goes idle is busy with its own files (MathJax fonts, widget views)
        page.wait_for_load_state("networkidle", timeout=30_000)
    except PlaywrightTimeoutError:
        page.wait_for_timeout(2_000)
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


def test_every_page_offline_typeset_images_load(built_book: Path, server: str, browser) -> None:
    pages = _pages(built_book)
    assert len(pages) >= 4
    problems = {}
    for p in pages:
        rel = p.relative_to(built_book).as_posix()
        page, requests, errors = _open(browser, f"{server}/{rel}")
        page.evaluate(_MATH_READY)
        math = page.evaluate(_MATH_STATE)
        broken = page.evaluate(_IMAGES)
        ext = _external(requests)
        if ext or math["untypeset"] or math["raw"] or broken or errors:
            problems[rel] = {"external": ext[:5], "untypeset": math["untypeset"][:5],
                             "raw_math": math["raw"][:5], "broken_images": broken[:5],
                             "js_errors": errors[:5]}
        page.close()
    assert not problems, json.dumps(problems, indent=1)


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
        page.wait_for_function("() => { const g = document.querySelector('.rootstab-plotly');"
                               " return g && g._fullLayout; }", timeout=20000)
        page.locator(".rootstab-plotly").first.scroll_into_view_if_needed()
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
